// OpenEXR output (linear float channels, every channel of the view: R G B A and AOVs) and the
// reading of such files back (nsc merge).
//
// Design note. OpenEXR (with Imath, Iex and IlmThread) lives in the module nsc_exr.so, loaded on
// the first .exr write, so a render to PNG or a `nsc check` maps none of it. Like nsc_osd.so the
// module passes C++ types (ImageView, IoStatus), built from the same sources in the same build;
// the handshake compares a stamp of that interface (NSC_BUILD_ID) and refuses another.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "renderer/image/image_data.h"

namespace nsc::image {

/// Writes all channels of `view` as 32-bit float, ZIP-compressed scanlines (through the module).
IoStatus WriteExr(const std::string& path, const ImageView& view);

/// \brief An EXR file's pixels as it stores them: its data window's size and every channel, by
/// name in the file's (alphabetical) order, as floats.
struct ExrPlanes {
    int width = 0, height = 0;
    int originX = 0, originY = 0;  ///< the data window's top left
    std::vector<std::pair<std::string, std::vector<float>>> channels;
};

/// Reads every channel of the EXR at `path` (through the module); `nsc merge` reads tiles so.
IoStatus ReadExr(const std::string& path, ExrPlanes* out);

/// What nsc_exr.so exports through its one entry point, "nsc_exr_module" (extern "C").
struct ExrModuleApi {
    const char* buildId;
    IoStatus (*write)(const std::string& path, const ImageView& view);
    IoStatus (*read)(const std::string& path, ExrPlanes* out);
};
using ExrModuleEntryFn = const ExrModuleApi* (*)();

}  // namespace nsc::image
