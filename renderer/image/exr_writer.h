// OpenEXR output: linear float channels, every channel of the view (R G B A and AOVs).
#pragma once

#include <string>

#include "renderer/image/image_data.h"

namespace nsc::image {

/// Writes all channels of `view` as 32-bit float, ZIP-compressed scanlines.
IoStatus WriteExr(const std::string& path, const ImageView& view);

}  // namespace nsc::image
