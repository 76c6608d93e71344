// nsc's anti-aliasing options (--aa, --aa-method, --aa-depth, --jitter, --aa-gamma), read
// into the renderer's AntialiasOptions.
#pragma once

#include <string>
#include <vector>

#include "renderer/cli/arguments.h"
#include "renderer/render/antialias.h"

namespace nsc::cli {

/// The valued options ReadAntialias reads, for a command's Arguments.
std::vector<std::string> AntialiasOptionNames();

/// The anti-aliasing `args` ask for (method 0 without --aa). Throws UsageError for a value
/// out of range, for the other options without --aa, and for --aa beside --spp.
render::AntialiasOptions ReadAntialias(const Arguments& args);

}  // namespace nsc::cli
