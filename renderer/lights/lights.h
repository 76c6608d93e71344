// POV-Ray 3.7's light sources: the ray from a lit point toward a light, the light's own
// attenuation (spotlight and cylinder cones, fade_distance / fade_power) and an area light's
// grid of samples with POV-Ray's adaptive subdivision.
//
// Design note. Each kind of light is one row of a table (lights.cpp): how the ray toward it
// runs (point and spotlight: to the light's position; cylinder: back along its axis) and how
// its cone attenuates it. `parallel` and `area_light` modify any kind and live in their own
// files. The renderer's integrator asks only RayToLight, Attenuation and AreaShadow; the shadow
// walk through the scene stays in the integrator, handed to AreaShadow as a function. The
// formulas follow POV-Ray's ComputeOneWhiteLightRay, Attenuate_Light and
// TraceAreaLightSubsetShadowRay; jitter is a hash of the lit point (never a shared random
// generator), so images do not depend on the thread count (docs/lights.md).
#pragma once

#include <cstdint>
#include <functional>

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::lights {

using Rgb = glm::dvec3;

/// \brief The ray from a lit point toward a light: unit direction and the distance the shadow
/// ray runs (for a parallel or cylinder light the distance along the ray to the light's plane;
/// it may be negative for a point beyond that plane).
struct LightRay {
    glm::dvec3 direction{0, 0, 1};
    double depth = 0;
};

/// \brief One kind of light: its name and its two formulas.
struct LightKind {
    scene::Light::Kind kind;
    const char* name;
    /// The ray from `p` toward the light whose centre is `center` (the position, or an area
    /// light's sample).
    LightRay (*ray)(const scene::Light& light, const glm::dvec3& center, const glm::dvec3& p);
    /// The kind's own attenuation (1: none) of the light reaching `p` along `ray`.
    double (*cone)(const scene::Light& light, const LightRay& ray, const glm::dvec3& p);
};

/// The table's row for `kind`.
const LightKind& KindOf(scene::Light::Kind kind);

/// The ray from `p` toward the light moved by `offset` (an area light's sample): the kind's
/// ray, then made parallel for a parallel light (POV-Ray's ComputeOneWhiteLightRay).
LightRay RayToLight(const scene::Light& light, const glm::dvec3& p,
                    const glm::dvec3& offset = glm::dvec3(0.0));

/// The cone and the fade of the light reaching `p` along `ray` (POV-Ray's Attenuate_Light).
double Attenuation(const scene::Light& light, const LightRay& ray, const glm::dvec3& p);

/// fade_distance / fade_power at distance `depth`: 2 / (1 + (depth / fade_distance)^power).
double Fade(const scene::Light& light, double depth);

// ---- the kinds (point.cpp, spotlight.cpp, cylinder.cpp, parallel.cpp) ----

LightRay PointRay(const scene::Light& light, const glm::dvec3& center, const glm::dvec3& p);
double NoCone(const scene::Light& light, const LightRay& ray, const glm::dvec3& p);
double SpotCone(const scene::Light& light, const LightRay& ray, const glm::dvec3& p);
LightRay CylinderRay(const scene::Light& light, const glm::dvec3& center, const glm::dvec3& p);
double CylinderCone(const scene::Light& light, const LightRay& ray, const glm::dvec3& p);
/// A parallel light's ray: along the light's axis (an area light: from the sample toward
/// point_at), its depth the distance to the light's plane.
LightRay MakeParallel(const scene::Light& light, const glm::dvec3& center, const LightRay& ray,
                      bool sampled);
/// POV-Ray's cubic_spline: 0 below `low`, 1 from `high`, a smooth cubic between.
double CubicSpline(double low, double high, double pos);

// ---- area lights (area.cpp) ----

/// The light a shadow ray along `ray` lets through of `color` (the integrator's walk).
using ShadowFunction = std::function<Rgb(const LightRay& ray, const Rgb& color)>;

/// The seed of an area light's jitter at a lit point: a hash of the point and the light.
std::uint64_t JitterSeed(const glm::dvec3& p, std::size_t lightIndex);

/// The two axes of an area light's grid for the point `p`: its own, or with `orient` turned
/// to face `p` (a square of the first axis's length).
void GridAxes(const scene::Light& light, const glm::dvec3& p, glm::dvec3& axis1, glm::dvec3& axis2);

/// The offset from the light's centre of grid point (u, v), jittered when the light says so
/// (by `seed`), on the rectangle or, `circular`, the disc the axes span.
glm::dvec3 GridOffset(const scene::AreaLight& area, const glm::dvec3& axis1,
                      const glm::dvec3& axis2, int u, int v, std::uint64_t seed);

/// What an area light lets through of `color` to `p`: its grid of shadow rays, subdivided
/// adaptively as POV-Ray does (corners first; a quarter is split further while the level is
/// below `adaptive` or two neighbouring corners differ by more than 0.1), averaged.
Rgb AreaShadow(const scene::Light& light, const glm::dvec3& p, const Rgb& color, std::uint64_t seed,
               const ShadowFunction& shadow);

}  // namespace nsc::lights
