// The seed-map rasteriser: an off-screen OpenGL (OSMesa, core profile) pass that writes, per
// pixel, which NURBS instance is nearest and the surface parameters there.
//
// Design note. Unlike the paper's 8-bit colour encoding (254 patches, seeds quantised to 1/255),
// the framebuffer has an R32UI attachment for the instance id + 1 (0: no surface) and an RGBA32F
// attachment for (u, v, depth, 1) interpolated from exact per-vertex values, plus a 32-bit
// float depth buffer. Vertices arrive already in clip space: the caller projects in double
// precision (CameraProjection), so the shaders are trivial pass-throughs and large world
// coordinates lose nothing to float matrices. Draws are indexed (vertex cost dominates
// llvmpipe). The context is made current only inside Render(), so any one thread may use it.
// A destroyed rasteriser leaves its context (with its shaders and framebuffer) to the next
// Create() in the process: creating one costs tens of milliseconds (llvmpipe's screen and
// threads, compiling the shaders), which an animation or a benchmark sweep would otherwise pay
// per image.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace nsc::render {

/// \brief One vertex: clip position, (u, v, depth, coverage = 1) and the id written to R32UI.
struct SeedVertex {
    float clip[4];
    float params[4];
    std::uint32_t id;  ///< instance index + 1
};

struct SeedMesh {
    std::vector<SeedVertex> vertices;
    std::vector<std::uint32_t> indices;  ///< three per triangle
};

/// \brief The read-back map; row 0 is the top of the image.
struct SeedMap {
    int width = 0, height = 0;
    std::vector<std::uint32_t> ids;  ///< width*height; instance index + 1, 0 for none
    std::vector<float> params;       ///< 4 per pixel: u, v, depth (= camera-ray t), coverage
    std::uint32_t Id(int x, int y) const { return ids[size_t(y) * width + x]; }
    const float* Params(int x, int y) const { return &params[(size_t(y) * width + x) * 4]; }
};

class SeedRasterizer {
  public:
    /// Creates the context and shaders; null (and *error) when OSMesa is unavailable.
    static std::unique_ptr<SeedRasterizer> Create(std::string* error);
    ~SeedRasterizer();
    SeedRasterizer(const SeedRasterizer&) = delete;
    SeedRasterizer& operator=(const SeedRasterizer&) = delete;

    /// Rasterises mesh into a width x height map. False (and *error) on GL failure or when the
    /// size exceeds the implementation's limits.
    bool Render(const SeedMesh& mesh, int width, int height, SeedMap* out, std::string* error);

    /// Seconds of the last Create (context + shaders; about 0 when it reused a pooled one) and
    /// Render (upload, draw, readback).
    double CreateSeconds() const { return createSeconds_; }
    double RenderSeconds() const { return renderSeconds_; }
    int MaxSize() const { return maxSize_; }

  private:
    SeedRasterizer() = default;
    struct Impl;
    struct Pool;  // contexts of destroyed rasterisers, for the next Create
    std::unique_ptr<Impl> impl_;
    double createSeconds_ = 0, renderSeconds_ = 0;
    int maxSize_ = 0;
};

}  // namespace nsc::render
