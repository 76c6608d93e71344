// Small helpers shared by the NURBS methods' unit tests: an instance of a surface, and random
// unit directions.
#pragma once

#include <random>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "renderer/methods/nurbs_method.h"

namespace nsc::render::testing {

/// An instance of `s` placed by worldFromObject.
inline NurbsInstance Instance(const nurbs::Surface& s, int index = 0,
                              const glm::dmat4& worldFromObject = glm::dmat4(1.0)) {
    NurbsInstance in;
    in.surface = &s;
    in.instanceIndex = index;
    in.worldFromObject = worldFromObject;
    in.objectFromWorld = glm::inverse(worldFromObject);
    return in;
}

/// A direction uniformly distributed on the unit sphere.
inline glm::dvec3 RandomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0, 1);
    glm::dvec3 d;
    do d = {n(rng), n(rng), n(rng)};
    while (glm::length(d) < 1e-3);
    return glm::normalize(d);
}

}  // namespace nsc::render::testing
