// `mesh`: tessellation and a triangle BVH, the way POV-Ray, pbrt-v3 and Blender intersect NURBS.
//
// Design note. Build() tessellates each distinct surface with the kernel (nurbs::Tessellate):
// N×N quads (two triangles each) per knot span, i.e. per Bézier piece, or as many as a chordal
// tolerance needs (nurbs::ChooseResolution). One grid per surface, so a surface has no internal
// cracks; neighbouring surfaces tessellated at different densities can crack along their common
// edge, and silhouettes are polygonal — that is the method's nature and what the evaluation
// charts against density. The triangles (object space, shared by instances) go into a binned-SAH,
// flattened BVH (accel::Bvh). A hit reports the triangle's t and (u, v) interpolated
// barycentrically from its vertices' exact parameters; the shading normal is then the exact
// surface normal at that interpolated (u, v) (NurbsPrimitive::MakeHit evaluates it), not an
// interpolated vertex normal. Degenerate triangles (poles, collapsed edges) are never hit.
//
// Counters: mesh.rays, mesh.triangle_tests, mesh.hits.
#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include "renderer/accel/bvh.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/nurbs/tessellate.h"

namespace nsc::render {

struct MeshOptions {
    int segmentsPerSpan = 8;      ///< N (when chordalTolerance <= 0)
    double chordalTolerance = 0;  ///< × the surface's hull-box diagonal; > 0 selects it
    int maxSegmentsPerSpan = 256;
    bool batchCounters = false;
};

class MeshMethod final : public NurbsMethod {
  public:
    ~MeshMethod() override;
    explicit MeshMethod(MeshOptions options = {}) : options_(options) {}
    const char* Name() const override { return "mesh"; }
    void Build(std::span<const NurbsInstance> instances) override;
    bool Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin, double tMax,
                   NurbsHit* hit, MethodCounters& counters) const override;
    void ReportTimings(std::map<std::string, double>& timings) const override;
    void FlushCounters(MethodCounters& counters) const override;

    struct Mesh {
        nurbs::Tessellation tess;
        accel::Bvh bvh;
    };
    /// The mesh of a surface given to Build, or null.
    const Mesh* MeshOf(const nurbs::Surface* surface) const;
    std::size_t TriangleCount() const;

  private:
    MeshOptions options_;
    std::unordered_map<const nurbs::Surface*, std::unique_ptr<Mesh>> meshes_;
    double buildSeconds_ = 0;
};

}  // namespace nsc::render
