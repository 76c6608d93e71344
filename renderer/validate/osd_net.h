// OpenSubdiv's view of a uniform bicubic B-spline net: limit evaluation and limit meshes.
//
// Design note. A regular Catmull-Clark limit surface is the uniform bicubic B-spline surface of
// the same control net (docs/method.md §5), so OpenSubdiv evaluates our eligible surfaces
// independently of the NURBS kernel. This file is the only one that includes OpenSubdiv; its
// types stay behind a pimpl. The net is padded by one ring (P[-1] = 2 P[0] - P[1]) so every
// face that carries surface is interior with regular vertices (docs/dependencies.md).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace nsc::validate {

/// \brief A uniform bicubic B-spline net and the surface parameters it covers.
///
/// Net index coordinates x in [1, countU-2] (vertex i sits at x = i) map to surface parameter
/// u = u0 + (x - 1) * du; likewise v. A uniform knot vector with spacing h gives u0 = U[3],
/// du = h; a cubic Bézier patch after the basis change gives u0 = its u0, du = its width.
struct UniformNet {
    int countU = 4, countV = 4;      ///< >= 4 each
    std::vector<glm::dvec3> points;  ///< u fastest
    double u0 = 0, du = 1, v0 = 0, dv = 1;
};

/// \brief Vertices on the limit surface with their surface parameters, and quads over them.
struct ReferenceMesh {
    std::vector<glm::dvec3> vertices;
    std::vector<glm::dvec2> uv;
    std::vector<std::array<std::uint32_t, 4>> quads;  ///< counter-clockwise in (u, v)
};

class OsdNet {
  public:
    /// Builds OpenSubdiv's refiner and adaptive patch table for `net`. Throws
    /// std::invalid_argument for a net smaller than 4 x 4 or with a wrong point count.
    explicit OsdNet(UniformNet net);
    ~OsdNet();
    OsdNet(OsdNet&&) noexcept;
    OsdNet& operator=(OsdNet&&) noexcept;

    /// OpenSubdiv's limit position at surface parameters (u, v) (clamped to the net's range).
    glm::dvec3 EvaluateLimit(double u, double v) const;
    /// Uniform refinement to `level`, every vertex projected to the limit surface; only quads
    /// inside the surface's parameter range (and inside [uLo,uHi] x [vLo,vHi] by their centres)
    /// are kept.
    ReferenceMesh LimitMesh(int level, glm::dvec2 uRange, glm::dvec2 vRange) const;

    const UniformNet& Net() const { return net_; }

  private:
    struct Impl;
    UniformNet net_;
    std::unique_ptr<Impl> impl_;
};

/// \brief The uniform B-spline net of a cubic Bézier patch (4 x 4 points, u fastest):
/// P = M B in each direction with M = [6 -7 2 0; 0 2 -1 0; 0 -1 2 0; 0 2 -7 6].
std::array<glm::dvec3, 16> BezierToBSpline(const std::array<glm::dvec3, 16>& bezier);

}  // namespace nsc::validate
