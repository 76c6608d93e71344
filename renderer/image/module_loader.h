// Finds and opens one of nsc's loadable modules (nsc_oiio.so, nsc_osd.so).
#pragma once

#include <string>

namespace nsc::image {

/// dlopen()s the module `file`: $`envVar` if set, else `file` beside the running executable
/// (or one folder up, where test binaries sit; or the installed module folder), else the
/// library search path. Null on failure, with every path tried and why in *tried.
void* OpenModule(const std::string& file, const char* envVar, std::string* tried);

}  // namespace nsc::image
