#include "renderer/render/camera_method_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/nurbs/surface.h"

namespace nsc::render {
namespace {

// Screen boxes are unioned on a grid of cells this many pixels wide: overlapping patches (a
// model's neighbouring patches share edges) are counted once, and the grid stays small.
constexpr int kCellPixels = 8;

// The world box of an instance: its control hull's box, transformed corner by corner.
bool WorldBox(const NurbsInstance& inst, glm::dvec3* lo, glm::dvec3* hi) {
    if (!inst.surface) return false;
    const nurbs::Bounds3 b = inst.surface->HullBounds();
    *lo = glm::dvec3(HUGE_VAL), *hi = glm::dvec3(-HUGE_VAL);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec4 p((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y,
                           (c & 4) ? b.hi.z : b.lo.z, 1.0);
        const glm::dvec4 w = inst.worldFromObject * p;
        *lo = glm::min(*lo, glm::dvec3(w)), *hi = glm::max(*hi, glm::dvec3(w));
    }
    return std::isfinite(lo->x + lo->y + lo->z + hi->x + hi->y + hi->z);
}

// Pixels of the width x height image that the instances' projected boxes cover.
double CoveredPixels(const scene::Camera& camera, std::span<const NurbsInstance> top, int width,
                     int height) {
    const double whole = double(width) * double(height);
    const CameraProjection projection(camera);
    if (!projection.Valid()) return whole;
    const int cellsX = (width + kCellPixels - 1) / kCellPixels;
    const int cellsY = (height + kCellPixels - 1) / kCellPixels;
    std::vector<std::uint8_t> cells(std::size_t(cellsX) * cellsY, 0);
    for (const NurbsInstance& inst : top) {
        glm::dvec3 lo, hi;
        if (!WorldBox(inst, &lo, &hi)) continue;
        double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 q = projection.ToCamera(
                {(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z});
            if (!projection.Orthographic() && !(q.z > 0)) return whole;
            const glm::dvec2 xy = projection.ImageOf(q, width, height);
            if (!std::isfinite(xy.x) || !std::isfinite(xy.y)) return whole;
            x0 = std::min(x0, xy.x), y0 = std::min(y0, xy.y);
            x1 = std::max(x1, xy.x), y1 = std::max(y1, xy.y);
        }
        if (x1 < 0 || y1 < 0 || x0 >= width || y0 >= height) continue;  // outside the view
        const int cx0 = int(std::max(0.0, x0) / kCellPixels);
        const int cy0 = int(std::max(0.0, y0) / kCellPixels);
        const int cx1 = std::min(cellsX - 1, int(std::min(x1, width - 1.0) / kCellPixels));
        const int cy1 = std::min(cellsY - 1, int(std::min(y1, height - 1.0) / kCellPixels));
        for (int cy = cy0; cy <= cy1; ++cy)
            std::fill(cells.begin() + std::ptrdiff_t(cy) * cellsX + cx0,
                      cells.begin() + std::ptrdiff_t(cy) * cellsX + cx1 + 1, std::uint8_t(1));
    }
    double covered = 0;
    for (int cy = 0; cy < cellsY; ++cy)
        for (int cx = 0; cx < cellsX; ++cx)
            if (cells[std::size_t(cy) * cellsX + cx])
                covered += double(std::min(kCellPixels, width - cx * kCellPixels)) *
                           double(std::min(kCellPixels, height - cy * kCellPixels));
    return covered;
}

}  // namespace

std::string CameraMethodChoice::Explain() const {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%s (auto: %.0f k covered pixels x %.3g samples: seedmap %.2f s, clip %.2f s)",
                  scene::NameOf(kind), coveredPixels / 1000.0, samplesPerPixel, seedmapSeconds,
                  clipSeconds);
    return text;
}

CameraMethodChoice ChooseCameraMethod(const scene::Camera& camera,
                                      std::span<const NurbsInstance> top, int width, int height,
                                      double samplesPerPixel, const CameraMethodCosts& costs) {
    CameraMethodChoice c;
    c.samplesPerPixel = std::max(1.0, samplesPerPixel);
    c.coveredPixels = width > 0 && height > 0 ? CoveredPixels(camera, top, width, height) : 0;
    const double samples = c.coveredPixels * c.samplesPerPixel;
    c.seedmapSeconds = costs.seedmapFixed + costs.seedmapPerSample * samples;
    c.clipSeconds = costs.clipPerSample * samples;
    c.kind =
        c.seedmapSeconds < c.clipSeconds ? scene::NurbsMethod::SeedMap : scene::NurbsMethod::Clip;
    return c;
}

}  // namespace nsc::render
