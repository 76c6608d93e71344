// The seed map's trust measures on known shapes, and the per-pixel instance lists.
#include "renderer/methods/seedmap/seed_map_checks.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "renderer/nurbs/primitives.h"

namespace nsc::render {
namespace {

TEST_CASE("seed map checks: loop thickness is a tube's diameter, grid deviation falls with density",
          "[methods][seedmap]") {
    // Torus: the u loops are the tube (radius 0.1), the v loops the ring (outer radius 1.1).
    const nurbs::Surface torus = nurbs::MakeTorus(1.0, 0.1);
    const nurbs::Tessellation t = nurbs::Tessellate(torus, {8, 8});
    const double thick = LoopThickness(t, true, true);
    // A circle of diameter 0.2 has a box diagonal between 0.2 (inscribed polygon, worst) and
    // 0.2·√2; the ring's loops are ten times larger either way.
    CHECK(thick >= 0.2 * 0.9);
    CHECK(thick <= 0.2 * std::sqrt(2.0) * 1.0001);
    CHECK(LoopThickness(t, false, false) == HUGE_VAL);
    // The grid approaches the sphere: its deviation shrinks about 4x per doubling.
    const nurbs::Surface sphere = nurbs::MakeSphere(1.0);
    const double coarse = SeedGridDeviation(sphere, nurbs::Tessellate(sphere, {2, 2}));
    const double fine = SeedGridDeviation(sphere, nurbs::Tessellate(sphere, {8, 8}));
    CHECK(coarse > 1e-3);
    CHECK(fine < coarse / 8);
}

TEST_CASE("seed map checks: per-pixel lists hold each rectangle's instances in order, clamped",
          "[methods][seedmap]") {
    PixelInstanceLists lists;
    CHECK(lists.Empty());
    lists.Build({{3, {1, 1, 2, 2}}, {7, {2, 2, 10, 10}}, {9, {-5, -5, 0, 0}}}, 4, 3);
    REQUIRE_FALSE(lists.Empty());
    auto at = [&](int x, int y) {
        const std::size_t p = std::size_t(y) * 4 + x;
        return std::vector<int>(lists.Begin(p), lists.End(p));
    };
    CHECK(at(0, 0) == std::vector<int>{9});
    CHECK(at(1, 1) == std::vector<int>{3});
    CHECK(at(2, 2) == std::vector<int>{3, 7});
    CHECK(at(3, 2) == std::vector<int>{7});
    CHECK(at(3, 0).empty());
    lists.Build({}, 4, 3);
    CHECK(lists.Empty());
}

}  // namespace
}  // namespace nsc::render
