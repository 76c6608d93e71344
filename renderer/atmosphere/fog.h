// POV-Ray 3.7's fog: constant fog and ground fog, with turbulence, as its ComputeFog,
// ComputeConstantFogColour and ComputeGroundFogColour compute them.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "renderer/atmosphere/atmosphere.h"
#include "renderer/scene/description.h"

namespace nsc::atmosphere {

/// The fraction of light that crosses `depth` of constant fog along the ray from `origin` in
/// the unit direction `direction`: exp(-depth / distance). With turbulence the depth is first
/// shortened by up to turb_depth times the turbulence at the ray's middle (scaled by the
/// turbulence vector), less so the longer the ray: depth * (1 - exp(-depth / distance) *
/// min(1, turbulence * turb_depth)).
double ConstantFogAttenuation(const scene::Fog& fog, const glm::dvec3& origin,
                              const glm::dvec3& direction, double depth, int noiseGenerator);

/// The same for ground fog: density 1 below fog_offset and 1 / (1 + h^2) above it, h the height
/// over the offset along `up` in units of fog_alt, averaged over the ray (its integral is
/// atan(h)), so exp(-depth * density / distance); turbulence as for constant fog.
double GroundFogAttenuation(const scene::Fog& fog, const glm::dvec3& origin,
                            const glm::dvec3& direction, double depth, int noiseGenerator);

/// `color` seen through every fog along the ray: each fog leaves at least its transmit, its
/// filter tints what passes, and what it takes away it replaces with its colour. The
/// attenuations multiply and the fog colours add, so the order of the fogs does not matter.
/// Fogs with a distance of 0 (|distance| <= 1e-10) are none.
RayColor ApplyFogs(const std::vector<scene::Fog>& fogs, const glm::dvec3& origin,
                   const glm::dvec3& direction, double depth, RayColor color, int noiseGenerator);

}  // namespace nsc::atmosphere
