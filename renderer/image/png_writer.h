// PNG output through libpng: 8-bit sRGB-encoded RGB from linear light.
#pragma once

#include <string>

#include "renderer/image/image_data.h"

namespace nsc::image {

/// Writes `view` to `path` (not atomically: callers go through WriteImage).
IoStatus WritePng(const std::string& path, const ImageView& view);

/// Writes already-encoded interleaved 8-bit pixels (3 channels).
IoStatus WritePng8(const std::string& path, int width, int height,
                   const unsigned char* rgb);

}  // namespace nsc::image
