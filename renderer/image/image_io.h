// Writing a rendered frame to a file, the format chosen by the extension.
//
// Design note. The formats of BuiltinFormats() (.png: 8-bit sRGB, zlib; .exr: linear float with
// every channel, OpenEXR) are written by code linked into nsc; any other extension OpenImageIO
// knows goes through the dlopen'd module. Every write is atomic (atomic_file.h).
#pragma once

#include <span>
#include <string>

#include "renderer/image/image_data.h"

namespace nsc::image {

/// \brief A format nsc writes with code of its own; every other extension goes to OpenImageIO.
struct BuiltinFormat {
    const char* extension;  ///< lower case, with its dot
    IoStatus (*write)(const std::string& path, const ImageView& view, int threads);
    bool allChannels;  ///< keeps every channel in float (the AOVs need it)
    const char* summary;
};

/// The built-in formats: the one table WriteImage, --aov's check and `nsc --help` read.
std::span<const BuiltinFormat> BuiltinFormats();
/// The built-in format `path`'s extension names (any case), or null (OpenImageIO's).
const BuiltinFormat* BuiltinFormatOf(const std::string& path);

/// Checks, before rendering, that `path` can be written (an extension, and CheckWritable of
/// atomic_file.h: writable folder, not write-protected, not an input); so a render is not
/// wasted on an output that will fail.
IoStatus CheckOutputPath(const std::string& path);

/// Writes `view` to `path` atomically; PNG encoding uses up to `threads` threads (the file is
/// the same for any number).
IoStatus WriteImage(const std::string& path, const ImageView& view, int threads = 1);

}  // namespace nsc::image
