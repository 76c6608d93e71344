// POV-Ray 3.7's normal perturbations, one file each; normal.cpp's table picks one by the
// normal's kind. Each adds its tilt to `n`, the normal in pattern space, at the pattern-space
// point `p` (already transformed and displaced by the turbulence warp); `noise` holds the
// resolved noise generator and the number of wave sources.
#pragma once

#include <functional>

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::texture::normals {

/// \brief What a perturbation reads besides the normal and the point: the resolved noise
/// generator (1, 2 or 3) and global_settings' number_of_waves (the sources ripples and waves
/// sum).
struct NormalNoise {
    int generator = 2;
    int waveCount = 10;
};

using PerturbFn = void (*)(const scene::Normal& normal, const glm::dvec3& p,
                           const NormalNoise& noise, glm::dvec3& n);

void Bumps(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
           glm::dvec3& n);
void Dents(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
           glm::dvec3& n);
void Ripples(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
             glm::dvec3& n);
void Waves(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
           glm::dvec3& n);
void Wrinkles(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
              glm::dvec3& n);
void Quilted(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
             glm::dvec3& n);
/// bump_map: the normal of the triangle through three texels lifted by their grey.
void BumpMap(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
             glm::dvec3& n);
void Facets(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
            glm::dvec3& n);
/// Every other pattern: the pattern's value (through the slope_map) at four points `accuracy`
/// from p, on the corners of a tetrahedron, pushes the normal away from where it is high.
void Generic(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
             glm::dvec3& n);

/// The generic tilt with the pattern's value given by `valueAt` (a point in pattern space,
/// already warped): how pigment_pattern, whose value needs the surface point, is sampled.
void GenericSampled(const scene::Normal& normal, const glm::dvec3& p,
                    const std::function<double(const glm::dvec3&)>& valueAt, glm::dvec3& n);

/// The pattern as a normal samples it around its warped centre: without its warps, its own
/// transforms and its turbulence (except what marble and wood fold into their own formula).
scene::Pattern SamplePattern(const scene::Pattern& pattern);

/// The pattern's value at a point already in pattern space and warped (SamplePattern's).
double WarpedPatternValue(const scene::Pattern& pattern, const glm::dvec3& p, int generator);

/// POV-Ray stores a normal's amount and accuracy in single precision.
inline double Single(double v) {
    return static_cast<double>(static_cast<float>(v));
}

}  // namespace nsc::texture::normals
