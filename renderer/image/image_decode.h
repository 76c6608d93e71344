// An image file's stored values to linear light, as POV-Ray 3.7 decodes what it reads.
//
// Design note. OpenImageIO gives the stored values untouched (oiio_abi.h's nsc_oiio_read);
// which curve turns them into light is POV-Ray's rule, kept here apart from any library so it
// can be tested alone. Measured with povray 3.7.0.10 (docs/image_maps.md): 8- and 16-bit PNG
// (without a gAMA chunk), TGA, JPEG, BMP, GIF, IFF, TIFF are sRGB; a PNG's gAMA chunk gives its
// own power; PPM/PGM, EXR and HDR are linear; `gamma G` / `gamma srgb` override the file.
// image_pattern and bump_map read the values as they are unless `gamma` is given.
#pragma once

#include "renderer/image/oiio_abi.h"
#include "renderer/scene/image_map.h"

namespace nsc::image {

/// \brief The curve a file's values are decoded with.
struct DecodeCurve {
    enum class Kind { Identity, Srgb, Power };
    Kind kind = Kind::Identity;
    double power = 1.0;
};

/// The curve POV-Ray 3.7 decodes `file` with, given what the file holds (`info`).
DecodeCurve CurveOf(const scene::ImageFile& file, const NscImageInfo& info);

/// One stored value (0..1) through `curve`.
float Decode(const DecodeCurve& curve, float stored);

/// The stored samples (`info.channels` a pixel, row 0 at the top) as linear RGBA pixels.
/// Grey becomes R = G = B; a missing alpha is 1. An 8-bit grey PNG that is decoded keeps
/// POV-Ray's 8-bit storage of the decoded value (truncated to a multiple of 1/255).
scene::ImagePixels DecodePixels(const scene::ImageFile& file, const NscImageInfo& info,
                                const float* stored);

}  // namespace nsc::image
