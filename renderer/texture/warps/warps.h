// POV-Ray 3.7's warps, one function each (one file each): what `warp { ... }` does to the
// point a pattern is evaluated at. renderer/texture/pattern_value.cpp applies a pattern's list
// in order (ApplyWarp); docs/patterns.md says what each does.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/pattern.h"

namespace nsc::texture::warps {

/// The point after `warp` (a transform between warps included).
glm::dvec3 ApplyWarp(const scene::Warp& warp, const glm::dvec3& p);

glm::dvec3 TurbulenceWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 RepeatWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 BlackHoleWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 CylindricalWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 SphericalWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 ToroidalWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 PlanarWarp(const scene::Warp& warp, const glm::dvec3& p);
glm::dvec3 CubicWarp(const glm::dvec3& p);

/// The mapped coordinates (u, v, w) of the cylindrical, spherical, toroidal and planar warps
/// turned to the warp's orientation: as they are for the default <0, 0, 1>, else mixed by the
/// orientation's components as POV-Ray mixes them.
inline glm::dvec3 Orient(const glm::dvec3& o, double u, double v, double w) {
    if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0) return {u, v, w};
    return {o.x * w + o.y * u + o.z * u, o.x * v + o.y * -w + o.z * v,
            o.x * -u + o.y * v + o.z * w};
}

/// The angle of (x, z) from the +x axis, 0 to 2π, as POV-Ray's image-map warps compute it
/// (acos of x / len, mirrored below the x axis). len must be > 0.
double AngleAroundY(double x, double z, double len);

}  // namespace nsc::texture::warps
