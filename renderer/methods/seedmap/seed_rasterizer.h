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

#include <cstddef>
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

/// \brief A rectangle of image pixels: columns [x0, x1), rows [y0, y1), row 0 at the top.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int Width() const { return x1 - x0; }
    int Height() const { return y1 - y0; }
};

/// \brief The read-back map of a width x height image; row 0 is the top of the image. It holds
/// the pixels of `rect` only (the caller's bound on where the mesh can project); every pixel
/// outside it shows no surface.
struct SeedMap {
    int width = 0, height = 0;  ///< the image's size
    PixelRect rect;             ///< the pixels held
    std::vector<std::uint32_t>
        ids;                    ///< per held pixel, rows of rect; instance index + 1, 0 for none
    std::vector<float> params;  ///< 4 per held pixel: u, v, depth (= camera-ray t), coverage
    bool Holds(int x, int y) const {
        return x >= rect.x0 && y >= rect.y0 && x < rect.x1 && y < rect.y1;
    }
    /// Index of a held pixel (x, y are image coordinates).
    std::size_t Index(int x, int y) const {
        return std::size_t(y - rect.y0) * std::size_t(rect.Width()) + std::size_t(x - rect.x0);
    }
    std::uint32_t Id(int x, int y) const { return ids[Index(x, y)]; }
    const float* Params(int x, int y) const { return &params[Index(x, y) * 4]; }
};

class SeedRasterizer {
  public:
    /// Creates the context and shaders; null (and *error) when OSMesa is unavailable. Waits
    /// for a start-up begun by BeginStartup and takes its context.
    static std::unique_ptr<SeedRasterizer> Create(std::string* error);
    /// Begins the OpenGL start-up (library load, context, program) on its own thread, for the
    /// next Create to take from the pool: a renderer that knows it will draw a seed map calls
    /// this first, and the rest of its build (secondary method, primitives, BVH, tessellation)
    /// overlaps the start-up. A no-op (false) while one is under way or a context is pooled.
    static bool BeginStartup();
    /// Wall seconds of the last completed start-up's Create (context and program).
    static double StartupCreateSeconds();
    /// Waits for a start-up under way (its context stays pooled): before the process may exit.
    static void WaitForStartup();
    ~SeedRasterizer();
    SeedRasterizer(const SeedRasterizer&) = delete;
    SeedRasterizer& operator=(const SeedRasterizer&) = delete;

    /// Rasterises mesh into a width x height map. False (and *error) on GL failure or when the
    /// size exceeds the implementation's limits.
    bool Render(const SeedMesh& mesh, int width, int height, SeedMap* out, std::string* error) {
        return Render(mesh, width, height, PixelRect{0, 0, width, height}, out, error);
    }
    /// The same, holding only the pixels of `rect` (clamped to the image): the framebuffer,
    /// its clear, the read-back and the map are the rectangle's size, the projection is the
    /// whole image's (the viewport is offset), so each held pixel is the one a whole-image
    /// raster gives up to float rounding of window coordinates.
    bool Render(const SeedMesh& mesh, int width, int height, PixelRect rect, SeedMap* out,
                std::string* error);

    /// Seconds of the last Create (context + shaders; about 0 when it reused a pooled one) and
    /// Render (upload, draw, readback).
    double CreateSeconds() const { return createSeconds_; }
    double RenderSeconds() const { return renderSeconds_; }
    int MaxSize() const { return maxSize_; }
    /// Framebuffer bytes a band may use (0: the default, about 4 MB); the map is drawn in
    /// bands of whole rows that fit. For tests: a band of a few rows exercises the seams.
    void SetBandBytes(std::size_t bytes) { bandBytes_ = bytes; }
    /// Bands the last Render drew.
    int BandsLastRender() const { return bands_; }

  private:
    SeedRasterizer() = default;
    /// Create without waiting for a start-up (the start-up's own thread calls this).
    static std::unique_ptr<SeedRasterizer> CreateNow(std::string* error);
    struct Impl;
    struct Pool;  // contexts of destroyed rasterisers, for the next Create
    std::unique_ptr<Impl> impl_;
    double createSeconds_ = 0, renderSeconds_ = 0;
    int maxSize_ = 0;
    std::size_t bandBytes_ = 0;
    int bands_ = 0;
};

}  // namespace nsc::render
