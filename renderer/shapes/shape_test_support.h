// Helpers the shape tests and the POV-Ray parity scenes share.
#pragma once

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "renderer/math/rng.h"
#include "renderer/scene/description.h"

namespace nsc::shapes::testing {

/// A uniformly random unit direction: a point of the unit ball (rejection sampling), scaled.
inline glm::dvec3 RandomUnit(math::Rng& rng) {
    for (;;) {
        glm::dvec3 v(rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1);
        const double l = glm::length(v);
        if (l > 1e-3 && l <= 1) return v / l;
    }
}

/// The quadric f(p) = g(R^T (p - t)) of the axis-aligned g(x) = x^T diag(d) x + k, written in
/// POV-Ray's ten coefficients: a rotated, moved quadric has mixed and linear terms.
inline scene::Quadric PlacedQuadric(glm::dvec3 d, double k, const glm::dmat3& R, glm::dvec3 t) {
    const glm::dmat3 M = R * glm::dmat3(d.x, 0, 0, 0, d.y, 0, 0, 0, d.z) * glm::transpose(R);
    scene::Quadric q;
    q.square = {M[0][0], M[1][1], M[2][2]};
    q.mixed = {2 * M[1][0], 2 * M[2][0], 2 * M[2][1]};
    q.linear = -2.0 * (M * t);
    q.constant = glm::dot(t, M * t) + k;
    return q;
}

}  // namespace nsc::shapes::testing
