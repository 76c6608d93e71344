// PNG output: 8-bit sRGB-encoded RGB from linear light, deflated by zlib in strips that up to
// `threads` threads compress side by side (the bytes do not depend on the thread count).
#pragma once

#include <string>

#include "renderer/image/image_data.h"

namespace nsc::image {

/// Writes `view` to `path` (not atomically: callers go through WriteImage).
IoStatus WritePng(const std::string& path, const ImageView& view, int threads = 1);

/// Writes already-encoded interleaved 8-bit pixels (3 channels).
IoStatus WritePng8(const std::string& path, int width, int height, const unsigned char* rgb,
                   int threads = 1);

}  // namespace nsc::image
