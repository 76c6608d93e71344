// Tessellation of a NURBS surface into a grid of triangles, resolution chosen by a tolerance.
//
// Design note. The seed map rasterises these triangles and the mesh method intersects them, so
// the grid samples every knot span uniformly (span boundaries are always grid lines, where the
// surface may have only C0 continuity) and carries the exact (u, v) of each vertex. Resolution is
// per span and uniform over the surface, so one surface's grid has no cracks. The chordal bound
// (ChooseResolution) is conservative: it uses second differences of the Bézier control nets.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace nsc::nurbs {

class Surface;

/// \brief A (nu+1) x (nv+1) vertex grid over the render range, u fastest.
struct Tessellation {
    int verticesU = 0, verticesV = 0;    ///< grid size; vertex index = i + j*verticesU
    std::vector<glm::dvec2> uv;          ///< surface parameters of each vertex
    std::vector<glm::dvec3> points;      ///< S(u, v), object space
    std::vector<glm::dvec3> normals;     ///< unit normals (limit direction at poles)
    std::vector<std::uint32_t> indices;  ///< three per triangle, two triangles per grid cell
};

/// \brief What one Tessellate call computes; the defaults are those of Tessellate() above.
struct TessellateOptions {
    /// false: `normals` stays empty (the seed map draws positions only). Points are the same
    /// bits either way.
    bool normals = true;
    /// When set, only the cells of the knot spans (iu, iv) of the render range it accepts are
    /// triangulated, and only the vertices of those cells evaluated: the others keep their
    /// (u, v) and a zero point, and no index refers to them. The grid (its size, its vertex
    /// numbering, the triangles kept) is the full one's, so what is drawn does not change.
    std::function<bool(int iu, int iv)> keepSpan;
};

/// \brief Segments per knot span in u and v.
struct Resolution {
    int perSpanU = 1, perSpanV = 1;
};

/// \brief Tessellates the render range with `resolution` segments per span (>= 1 each; capped
/// so the grid stays below `maxVertices`, which is then honoured approximately per direction).
/// Triangles wind so (b-a)x(c-a) points along Su x Sv.
Tessellation Tessellate(const Surface& surface, Resolution resolution,
                        std::size_t maxVertices = 1u << 22);

/// \brief The same grid into *out, reusing its storage (a caller tessellating many small
/// surfaces allocates once), computing what `options` asks.
void Tessellate(const Surface& surface, Resolution resolution, const TessellateOptions& options,
                Tessellation* out, std::size_t maxVertices = 1u << 22);

/// \brief Segments per span so the piecewise-bilinear grid is within `tolerance` (world units of
/// object space) of the surface, by the bound |S - lerp| <= (du²·Muu + 2du·dv·Muv + dv²·Mvv)/8
/// with M bounds of the second derivatives from each Bézier net. For rational nets that bound
/// (scaled by the weight ratio) is a heuristic, so the grid is then measured at the midpoints of
/// cell edges and diagonals and refined until it holds. Result clamped to [1, maxPerSpan].
Resolution ChooseResolution(const Surface& surface, double tolerance, int maxPerSpan = 64);

}  // namespace nsc::nurbs
