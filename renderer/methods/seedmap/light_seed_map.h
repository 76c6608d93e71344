// Shadow-ray seed maps: the camera seed map carried to a point light or spotlight.
//
// Design note. A shadow ray from a shading point toward the light is the reverse of a ray from
// the light through a map pixel, so the light's view of the NURBS instances, rasterised once
// with the camera map's SeedRasterizer (its pooled OSMesa context and shaders), gives each
// shadow ray an instance and a (u, v) to start Newton–Cramer from. The view is a cube of six
// perspective faces around the light, each widened by kFaceMarginPixels on every side so that
// a pixel's 3x3 ring never leaves its face; only the faces whose pyramid meets an instance's
// world box are drawn (for a spotlight, also only those its cone meets).
//
// What the map answers, and why it equals clip's answer (docs/methods.md, "Shadow-ray seed
// maps"):
// - Blocked: Newton from a ring seed converged (|F| below the method's 1e-9 × the scene
//   diagonal, (u, v) in the render range and outside trim holes) to a root whose t lies inside
//   the segment by kSegmentMargin × the scene diagonal at either end, met at |cos| >= minCosine
//   (a transversal root, which clip's subdivision cannot miss), on an instance other than the
//   one the ray leaves. Any root blocks an any-hit query; the caller still asks the material.
// - narrowed: which instances can lie on the segment at all. Each instance is cut into Bézier
//   sub-pieces (de Casteljau, exact) whose control-point boxes hold the surface (positive
//   weights: the convex hull property); each box's projection onto the face, its corners'
//   pixel rectangle widened by a pixel, is marked with the instance's id (two ids per pixel;
//   a third makes the pixel "many"). A segment to the light lies along one direction, so it can
//   meet only the instances marked at its pixel: the caller asks clip about those alone (the
//   one the ray leaves included: it may shadow itself), and none at all when none is marked
//   (clear proved). Unlike the raster, this coverage is conservative by construction. Each id
//   also keeps its boxes' least depth along the face axis at the pixel: depth grows along a
//   ray from the light, so an instance whose boxes there all lie deeper than the ray's origin
//   (the far side of the object it leaves) cannot lie on the segment either. The segment's end
//   misses the light by its origin's offset, so near the light it may point anywhere: boxes
//   near the light mark the whole face, and a ray whose end is too far off is not narrowed.
// - everything else goes to clip on every instance (a pixel of "many").
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/piece_set.h"
#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/methods/seedmap/seed_rasterizer.h"

namespace nsc::render {

class SeedMapMethod;

struct LightSeedMapOptions {
    /// Face size in pixels (square); 0: LightSeedMap::ChooseSize's.
    int size = 0;
    double seedTolerancePixels = 1.0;  ///< chordal error of the tessellation, in map pixels
    int maxPerSpan = 48;               ///< tessellation cap, segments per knot span
    /// Roots met more grazing than this (|cos| between ray and normal) go to clip: near a
    /// tangency clip's subdivision may report no root where Newton converged to one.
    double minCosine = 0.05;
    /// Count into per-thread fields, added to the map only in FlushCounters (counter_batch.h).
    bool batchCounters = false;
};

/// \brief Where a shadow ray's direction falls in the cube: face, pixel, continuous position.
struct CubeLookup {
    int face = -1;
    int px = 0, py = 0;
    double x = 0, y = 0;
    double depth = 0;  ///< along the face's axis from the light
};

/// \brief What the map says about one shadow ray.
enum class LightAnswer {
    Blocked,   ///< an occluder found and verified (instance, hit filled in)
    Narrowed,  ///< only the instances of the LightKeep list can lie on the segment
    Unknown    ///< any instance may: ask clip about all
};

/// \brief The instances (indices into the map's list) a Narrowed shadow ray can meet; empty:
/// clear proved.
struct LightKeep {
    int index[3] = {-1, -1, -1};
    int count = 0;
    bool Holds(int k) const {
        for (int i = 0; i < count; ++i)
            if (index[i] == k) return true;
        return false;
    }
};

class LightSeedMap {
  public:
    /// One face of the cube: looking along `axis` from the light, image right and up.
    struct Face {
        glm::dvec3 axis, right, up;
    };
    static const std::array<Face, 6>& Faces();
    /// The face a direction from the light falls on: its dominant axis (ties: x, then y).
    static int FaceOf(const glm::dvec3& direction);
    static constexpr int kFaceMarginPixels = 2;

    /// The face size for an image of width x height seen through `camera`, instances in
    /// `bounds`, lit from `light`: one map pixel per kCameraPixelsPerMapPixel camera pixels'
    /// footprint at the instances (a seed that near converges in a few steps; a finer map only
    /// costs raster time and memory), between 32 and the image's larger side.
    static int ChooseSize(const scene::Camera& camera, int width, int height,
                          const glm::dvec3& light, const glm::dvec3& boundsLo,
                          const glm::dvec3& boundsHi);
    static constexpr double kCameraPixelsPerMapPixel = 2.0;

    /// `newton` serves the Newton solve and its instance k is instances[k] (its Build ran on
    /// them, or on a list beginning with them).
    LightSeedMap(const SeedMapMethod& newton, std::span<const NurbsInstance> instances,
                 LightSeedMapOptions options = {});
    ~LightSeedMap();
    LightSeedMap(const LightSeedMap&) = delete;
    LightSeedMap& operator=(const LightSeedMap&) = delete;

    /// Draws the faces around `position` that the instances (and, when spotCos > -1, the cone
    /// along spotAxis with cos(half-angle) spotCos) need. False (and *error) on a GL failure:
    /// the map then answers Unknown to every ray.
    bool Build(const glm::dvec3& position, const glm::dvec3& spotAxis, double spotCos,
               SeedRasterizer& rasterizer, std::string* error);

    /// The cube position of world point p seen from the light (face -1: p is the light).
    CubeLookup Lookup(const glm::dvec3& p) const;

    /// The answer for the shadow ray from ray.origin toward the light, over (tMin, tMax), which
    /// leaves instance startInstance (-1: none). On Blocked, *instance and *hit name the
    /// occluder (hit->t in the ray's parameter); on Narrowed, *keep the instances to ask.
    LightAnswer Query(const WorldRay& ray, double tMin, double tMax, int startInstance,
                      int* instance, NurbsHit* hit, LightKeep* keep,
                      MethodCounters& counters) const;

    /// Adds the calling thread's batched counters (lightmap.*) to `counters`.
    void FlushCounters(MethodCounters& counters) const;

    int Size() const { return size_; }
    int FacesDrawn() const;
    double TessellateSeconds() const { return tessellateSeconds_; }
    double RasterSeconds() const { return rasterSeconds_; }
    std::size_t Triangles() const { return triangles_; }
    const SeedMap& FaceMap(int face) const { return faces_[std::size_t(face)].map; }

  private:
    enum class FaceState { Empty, Skipped, Drawn };
    struct FaceData {
        FaceState state = FaceState::Empty;
        CameraProjection projection;
        SeedMap map;
        PixelRect cover;  ///< the held rectangle of `covered`
        /// Per pixel of `cover`, two instance ids + 1 whose sub-piece boxes project there (0:
        /// none; second kMany: three or more), and the least depth of those boxes there.
        struct Cover {
            std::uint32_t id[2] = {0u, 0u};
            float depth[2] = {HUGE_VALF, HUGE_VALF};
        };
        std::vector<Cover> covered;
    };
    static constexpr std::uint32_t kMany = 0xffffffffu;
    void MarkCoverage(FaceData& fd, int k, const PieceSet& sub, int n) const;

    const SeedMapMethod& newton_;
    std::vector<NurbsInstance> instances_;
    std::vector<glm::dvec3> boxLo_, boxHi_;  ///< world boxes (empty box: lo > hi)
    LightSeedMapOptions options_;
    glm::dvec3 position_{0};
    double diagonal_ = 1;
    int size_ = 0;
    std::array<FaceData, 6> faces_;
    double tessellateSeconds_ = 0, rasterSeconds_ = 0;
    std::size_t triangles_ = 0;
    std::uint64_t counterKey_;
};

}  // namespace nsc::render
