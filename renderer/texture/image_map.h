// Image maps: the colour (image_map) or value (image_pattern) of an image at a pattern-space
// point, as POV-Ray 3.7 computes them (its imageutil.cpp).
//
// Design note. POV-Ray maps the point to image coordinates first (map_pos: planar, spherical,
// cylindrical or torus, `once` and the repeat, in pixels, y downwards), then reads the
// pixels with its interpolation. Both steps are separate functions here so the tests can
// check each: the texel a point lands on, and the mix of texels a coordinate gives. The image
// is read-only shared data (scene::ImagePixels), so evaluation is pure and thread-safe.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::texture {

/// \brief Image coordinates: x to the right, y downwards, in pixels, each in [0, size).
struct ImageCoordinates {
    double x = 0, y = 0;
};

/// POV-Ray's map_pos: where the pattern-space point `p` falls on a width x height image; false
/// when it is off the image (`once`, or a point the mapping has no place for, such as the
/// centre of a spherical map).
bool MapToImage(const scene::ImageMap& map, int width, int height, const glm::dvec3& p,
                ImageCoordinates* at);

/// The pixel under image coordinates `at`, without interpolation (wrapped, or held at the
/// edge with `once`, as the colour lookup does): its offset in the image's pixels, row by row.
std::size_t TexelOffset(const scene::ImageMap& map, const scene::ImagePixels& image,
                        const ImageCoordinates& at);

/// The image's colour at image coordinates with the map's interpolation: red, green, blue,
/// filter and transmit (1 - alpha for an image with alpha, plus `filter all`/`transmit all`),
/// in POV-Ray's single precision.
scene::Color ImageColorAt(const scene::ImageMap& map, const scene::ImagePixels& image,
                          const ImageCoordinates& at);

/// The image_map pigment's colour at pattern-space `p`: clear (1, 1, 1, 0, 1) off the image
/// or before the image is loaded.
scene::Color ImageMapColor(const scene::ImageMap& map, const glm::dvec3& p);

/// The image_pattern value at pattern-space `p`, in [0, 1]: the colour's grey (use_color,
/// use_index) or its transmit, else its red (use_alpha); 0 off the image.
double ImagePatternValue(const scene::ImageMap& map, const glm::dvec3& p);

}  // namespace nsc::texture
