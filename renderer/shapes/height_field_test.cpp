// height_field: POV-Ray's triangles (each crossing on the plane of the triangle the point
// lies over), the grid walk against testing every triangle, inside, water_level, the image
// heights.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/math/rng.h"
#include "renderer/shapes/height_field.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

// The surface height (unit units) over (x, z) of a grid, by POV-Ray's split of each cell.
double SurfaceY(const std::vector<std::uint16_t>& h, int w, int d, double x, double z) {
    const double gx = x * (w - 1), gz = z * (d - 1);
    const int px = std::min(static_cast<int>(gx), w - 2),
              pz = std::min(static_cast<int>(gz), d - 2);
    const double fx = gx - px, fz = gz - pz;
    auto H = [&](int i, int k) { return static_cast<double>(h[k * w + i]); };
    double y;
    if (fx + fz <= 1)
        y = H(px, pz) + fx * (H(px + 1, pz) - H(px, pz)) + fz * (H(px, pz + 1) - H(px, pz));
    else
        y = H(px + 1, pz + 1) + (1 - fx) * (H(px, pz + 1) - H(px + 1, pz + 1)) +
            (1 - fz) * (H(px + 1, pz) - H(px + 1, pz + 1));
    return y / 65536.0;
}

// How far the height of a crossing may be from the surface: POV-Ray's triangles reach 1e-4 of
// a cell beyond their edges, where a neighbour's plane may be met first.
double Margin(int w, int d, double x, double z) {
    const double fx = x * (w - 1) - std::floor(x * (w - 1)),
                 fz = z * (d - 1) - std::floor(z * (d - 1));
    const double edge = std::min({fx, 1 - fx, fz, 1 - fz, std::fabs(fx + fz - 1)});
    return edge > 3e-4 ? 1e-9 : 1e-3;
}

std::vector<std::uint16_t> RandomGrid(math::Rng& rng, int w, int d) {
    std::vector<std::uint16_t> h(static_cast<std::size_t>(w) * d);
    for (auto& v : h) v = static_cast<std::uint16_t>(10000 + 40000 * rng.Uniform());
    return h;
}

}  // namespace

TEST_CASE("HeightField: crossings lie on POV-Ray's triangles", "[shapes][height_field]") {
    math::Rng rng(3);
    const int w = 37, d = 23;
    const auto h = RandomGrid(rng, w, d);
    const HeightFieldShape hf(w, d, h, 0, false);
    int hitCount = 0;
    for (int i = 0; i < 3000; ++i) {
        const glm::dvec3 target(0.02 + 0.96 * rng.Uniform(), 0, 0.02 + 0.96 * rng.Uniform());
        const glm::dvec3 p(target.x, SurfaceY(h, w, d, target.x, target.z), target.z);
        // From above, at a random slant (steep enough to meet the point first).
        glm::dvec3 dir(rng.Uniform() - 0.5, -1 - rng.Uniform(), rng.Uniform() - 0.5);
        const Ray ray{p - 2.0 * dir, dir};
        LocalHit hit;
        REQUIRE(hf.Nearest(ray, 0, 1e30, &hit));
        const glm::dvec3 q = ray.At(hit.t);
        INFO("sample " << i);
        // The nearest crossing is on the surface, and no farther than the sampled point.
        CHECK(q.y == Approx(SurfaceY(h, w, d, q.x, q.z)).margin(Margin(w, d, q.x, q.z)));
        CHECK(hit.t <= 2.0 + 1e-9);
        CHECK(hit.n.y > 0);
        // Every crossing Hits reports is on the surface too, and the nearest is among them.
        LocalHit all[Shape::kMaxHits];
        const int n = hf.Hits(ray, 0, 1e30, all, Shape::kMaxHits);
        REQUIRE(n >= 1);
        double best = 1e30;
        for (int k = 0; k < n; ++k) {
            const glm::dvec3 r = ray.At(all[k].t);
            CHECK(r.y == Approx(SurfaceY(h, w, d, r.x, r.z)).margin(Margin(w, d, r.x, r.z)));
            best = std::min(best, all[k].t);
        }
        CHECK(best == Approx(hit.t).epsilon(1e-12));
        ++hitCount;
    }
    CHECK(hitCount == 3000);
}

TEST_CASE("HeightField: rays along the grid lines, vertical and grazing",
          "[shapes][height_field]") {
    const int w = 5, d = 4;
    std::vector<std::uint16_t> h(w * d, 32768);
    h[2 + 1 * w] = 60000;  // a peak
    const HeightFieldShape hf(w, d, h, 0, false);
    LocalHit hit;
    // Straight down onto a vertex, a grid line, a cell's diagonal.
    for (const glm::dvec2 xz : {glm::dvec2(0.5, 1.0 / 3), glm::dvec2(0.25, 0.6),
                                glm::dvec2(0.125, 1.0 / 6), glm::dvec2(0.75, 0.5)}) {
        REQUIRE(hf.Nearest(Ray{{xz.x, 2, xz.y}, {0, -1, 0}}, 0, 1e30, &hit));
        CHECK(2 - hit.t == Approx(SurfaceY(h, w, d, xz.x, xz.y)).margin(1e-12));
    }
    // Along the grid line z = 1/3 through the peak, from the side.
    REQUIRE(hf.Nearest(Ray{{-1, 0.6, 1.0 / 3}, {1, 0, 0}}, 0, 1e30, &hit));
    const double x = -1 + hit.t;
    CHECK(0.6 == Approx(SurfaceY(h, w, d, x, 1.0 / 3)).margin(1e-9));
    // Above the peak: nothing. Outside the square: nothing (no sides).
    CHECK_FALSE(hf.Nearest(Ray{{-1, 0.95, 1.0 / 3}, {1, 0, 0}}, 0, 1e30, &hit));
    CHECK_FALSE(hf.Nearest(Ray{{1.5, 2, 0.5}, {0, -1, 0}}, 0, 1e30, &hit));
    // tMax before the surface.
    CHECK_FALSE(hf.Nearest(Ray{{0.5, 2, 0.5}, {0, -1, 0}}, 0, 1.0, &hit));
}

TEST_CASE("HeightField: inside is below the surface, water_level cuts", "[shapes][height_field]") {
    math::Rng rng(5);
    const int w = 9, d = 7;
    const auto h = RandomGrid(rng, w, d);
    const HeightFieldShape hf(w, d, h, 0, false);
    for (int i = 0; i < 500; ++i) {
        const double x = 0.01 + 0.98 * rng.Uniform(), z = 0.01 + 0.98 * rng.Uniform();
        const double y = SurfaceY(h, w, d, x, z);
        CHECK(hf.Inside({x, y - 1e-6, z}));
        CHECK_FALSE(hf.Inside({x, y + 1e-6, z}));
    }
    CHECK_FALSE(hf.Inside({-0.1, 0.1, 0.5}));
    CHECK_FALSE(hf.Inside({0.5, 0.1, 1.1}));
    // water_level 0.8: above every height, the box bottom is at 0.8 and nothing is hit from
    // above the grid's own heights down to it.
    const HeightFieldShape flooded(w, d, h, 0.8, false);
    LocalHit hit;
    CHECK_FALSE(flooded.Nearest(Ray{{0.5, 2, 0.5}, {0, -1, 0}}, 0, 1e30, &hit));
    CHECK(flooded.Inside({0.5, 0.1, 0.5}));
}

TEST_CASE("HeightField: a big grid is walked, not searched", "[shapes][height_field]") {
    math::Rng rng(11);
    const int w = 600, d = 500;
    const auto h = RandomGrid(rng, w, d);
    const HeightFieldShape hf(w, d, h, 0, true);
    for (int i = 0; i < 200; ++i) {
        const glm::dvec3 o(rng.Uniform(), 1.2, -0.5);
        const glm::dvec3 dir(rng.Uniform() - 0.5, -0.5 - rng.Uniform(), 1);
        LocalHit hit;
        if (!hf.Nearest(Ray{o, dir}, 0, 1e30, &hit)) continue;
        const glm::dvec3 q = o + hit.t * dir;
        CHECK(q.y == Approx(SurfaceY(h, w, d, q.x, q.z)).margin(Margin(w, d, q.x, q.z)));
        CHECK(hit.ns.y > 0);  // smooth: a shading normal, up from the surface
    }
}

TEST_CASE("HeightField: image heights as POV-Ray reads them", "[shapes][height_field]") {
    scene::ImagePixels grey;
    grey.width = 2;
    grey.height = 2;
    grey.channels = 1;
    grey.rgba = {0, 0, 0, 1, 1, 1, 1, 1, 128 / 255.0f, 0, 0, 1, 0.5f, 0.5f, 0.5f, 1};
    auto h = HeightsOfImage(grey);
    // Row 0 of the image is the far row (z = 1).
    CHECK(h[0 + 1 * 2] == 0);
    CHECK(h[1 + 1 * 2] == 65535);
    CHECK(h[0] == static_cast<std::uint16_t>(128 / 255.0f * 65535.0f));
    // From a PNG, POV-Ray's reader lowers some 8-bit grey codes by one (3 among them, not 4).
    scene::ImagePixels png = grey;
    png.bitsPerSample = 8;
    png.rgba[0] = 3 / 255.0f;
    png.rgba[4] = 4 / 255.0f;
    h = HeightsOfImage(png, true);
    CHECK(h[0 + 1 * 2] == 2 * 257);
    CHECK(h[1 + 1 * 2] == 4 * 257);
    CHECK(HeightsOfImage(png, false)[0 + 1 * 2] == 3 * 257);
    scene::ImagePixels rgb = grey;
    rgb.channels = 3;
    rgb.rgba = {1, 0, 0, 1, 0, 1, 0, 1, 10 / 255.0f, 20 / 255.0f, 0, 1, 0, 0, 0, 1};
    h = HeightsOfImage(rgb);
    CHECK(h[0] == 10 * 256 + 20);  // red the high byte, green the low one
    CHECK(h[0 + 1 * 2] == 65280);
    rgb.bitsPerSample = 16;
    h = HeightsOfImage(rgb);
    CHECK(h[0 + 1 * 2] == static_cast<std::uint16_t>(static_cast<float>(0.297) * 65535.0f));
}
