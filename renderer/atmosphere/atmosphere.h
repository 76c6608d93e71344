// The atmosphere: what a ray meets besides the objects. The integrator asks it twice per ray, at
// ray level: for the colour of a ray that misses everything (the sky sphere over the
// background), and for the change the rainbows and fogs make to a ray's colour over the
// ray's length, as POV-Ray 3.7's Trace::TraceRay does for every camera and secondary ray
// (ComputeSky, then ComputeRainbow, then ComputeFog).
//
// Design note. Each kind is its own file (sky_sphere, fog, rainbow) with pure functions of the
// scene description; this one composes them in POV-Ray's order. A ray's colour carries, beside
// its RGB, POV-Ray's transmit channel: how much of what lies behind it (the image's
// transparent background) shows through, which the alpha channel reports. Shadow rays see no
// atmosphere: POV-Ray applies fog to them only for lights with media_attenuation, which nsc
// does not have.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::atmosphere {

/// \brief A ray's colour: linear RGB and POV-Ray's transmit (0 opaque, 1 fully see-through;
/// the alpha channel is 1 - transmit).
struct RayColor {
    glm::dvec3 rgb{0.0};
    double transmit = 0.0;
};

/// The length POV-Ray gives a ray that hits nothing (BOUND_HUGE, its intersection depth
/// before any hit): the fogs and rainbows of a missed ray are computed at this distance.
inline constexpr double kMissDepth = 2.0e10;

/// True when the scene has fogs or rainbows, which change every ray's colour.
bool HasAtmosphere(const scene::Description& scene);

/// The colour of a ray that misses every object, leaving in the unit direction `direction`:
/// the sky sphere over the background (POV-Ray 3.7's ComputeSky).
RayColor MissColor(const scene::Description& scene, const glm::dvec3& direction);

/// `color` as it arrives at the ray's origin through the rainbows and then the fogs, for a ray
/// from `origin` in the unit direction `direction` whose nearest hit is `depth` away
/// (kMissDepth for none).
RayColor ApplyAtmosphere(const scene::Description& scene, const glm::dvec3& origin,
                         const glm::dvec3& direction, double depth, RayColor color);

}  // namespace nsc::atmosphere
