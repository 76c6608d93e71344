// POV-Ray 3.7's rainbow: a band of colours at a fixed angle around the antisolar direction,
// as its ComputeRainbow draws it.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "renderer/atmosphere/atmosphere.h"
#include "renderer/scene/description.h"

namespace nsc::atmosphere {

/// Where the unit direction `direction` falls across the rainbow's band: 0 at its inner edge,
/// 1 at its outer one (outside [0, 1): not in the band), before any jitter.
double RainbowIndex(const scene::Rainbow& rainbow, const glm::dvec3& direction);

/// The angle, in radians, between the rainbow's up vector and `direction` projected onto the
/// rainbow's plane (up, right): the arc extends up to arc_angle / 2 from up.
double RainbowArcAngle(const scene::Rainbow& rainbow, const glm::dvec3& direction);

/// `color` with the rainbows in front of it, for a ray in the unit direction `direction` whose
/// nearest hit is `depth` away: each rainbow it crosses mixes its colour in by
/// 1 - exp(-depth / distance) (less where the arc fades out; a colour's transmit keeps at least
/// that much of the ray's colour, its filter tints it), and several rainbows average. Jitter
/// moves the index by a value that is a hash of the direction, so a render does not depend
/// on threads or order.
RayColor ApplyRainbows(const std::vector<scene::Rainbow>& rainbows, const glm::dvec3& direction,
                       double depth, RayColor color);

}  // namespace nsc::atmosphere
