#include "renderer/methods/seedmap/seed_map_checks.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace nsc::render {

double SeedGridDeviation(const nurbs::Surface& surface, const nurbs::Tessellation& tess) {
    double dev = 0;
    const int nu = tess.verticesU, nv = tess.verticesV;
    for (int j = 0; j + 1 < nv; ++j)
        for (int i = 0; i + 1 < nu; ++i) {
            const int a = i + j * nu, b = a + 1, c = a + nu, e = c + 1;
            const glm::dvec2 uv = 0.25 * (tess.uv[a] + tess.uv[b] + tess.uv[c] + tess.uv[e]);
            const glm::dvec3 mid =
                0.25 * (tess.points[a] + tess.points[b] + tess.points[c] + tess.points[e]);
            dev = std::max(dev, glm::length(surface.Evaluate(uv.x, uv.y) - mid));
        }
    return dev;
}

double LoopThickness(const nurbs::Tessellation& tess, bool closedU, bool closedV) {
    const int nu = tess.verticesU, nv = tess.verticesV;
    auto widestLoop = [&](bool alongU) {
        double widest = 0;
        const int n = alongU ? nv : nu, m = alongU ? nu : nv;
        for (int a = 0; a < n; ++a) {
            nurbs::Bounds3 b;
            for (int i = 0; i < m; ++i) b.Extend(tess.points[alongU ? i + a * nu : a + i * nu]);
            widest = std::max(widest, glm::length(b.Diagonal()));
        }
        return widest;
    };
    double thickness = HUGE_VAL;
    if (closedU) thickness = std::min(thickness, widestLoop(true));
    if (closedV) thickness = std::min(thickness, widestLoop(false));
    return thickness;
}

void PixelInstanceLists::Build(const std::vector<std::pair<int, std::array<int, 4>>>& rects,
                               int width, int height) {
    start_.clear();
    list_.clear();
    if (rects.empty() || width <= 0 || height <= 0) return;
    const std::size_t n = std::size_t(width) * height;
    start_.assign(n + 1, 0u);
    // An instance is listed once per pixel: its rectangles come one after another (one per
    // triangle for a thin tube), so the last instance written to a pixel is enough to tell.
    std::vector<int> last;
    auto each = [&](auto&& f) {
        last.assign(n, -1);
        for (const auto& [k, r] : rects)
            for (int y = std::clamp(r[1], 0, height - 1); y <= std::clamp(r[3], 0, height - 1); ++y)
                for (int x = std::clamp(r[0], 0, width - 1); x <= std::clamp(r[2], 0, width - 1);
                     ++x) {
                    const std::size_t p = std::size_t(y) * width + x;
                    if (last[p] == k) continue;
                    last[p] = k;
                    f(p, k);
                }
    };
    each([&](std::size_t p, int) { ++start_[p + 1]; });
    for (std::size_t p = 0; p < n; ++p) start_[p + 1] += start_[p];
    list_.assign(start_.back(), 0);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    each([&](std::size_t p, int k) { list_[fill[p]++] = k; });
}

}  // namespace nsc::render
