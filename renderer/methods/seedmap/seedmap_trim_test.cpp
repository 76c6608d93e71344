// ctest-requires: gl
// Trimmed surfaces in the seed map: a seed whose root lies in a hole gives no hit, and the ray
// goes on to what the map does not show there (the far side, the surface behind).
#include <catch2/catch.hpp>

#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/methods/trim_test_support.h"

using namespace nsc;
using namespace nsc::render;
using namespace nsc::render::testing;

TEST_CASE("trimmed surfaces: the seed map sees through holes exactly", "[methods][seedmap][trim]") {
    TrimScene t;
    Build(&t);
    const scene::Camera cam = LookAt({0.3, 0.2, -6}, {0.4, 0, 0.5});
    const int W = 80, H = 60;
    const Image im = ReferenceImage(t, cam, W, H);
    SeedMapMethod seed;
    seed.Build(t.scene.instances);
    seed.BuildForCamera(cam, W, H);
    REQUIRE(seed.BuildStats().haveMap);
    const Tally s = Compare(im, [&](double x, double y, const WorldRay& ray, int* k, NurbsHit* h) {
        MethodCounters counters;
        return seed.IntersectCamera(x, y, ray, 1e-9, HUGE_VAL, k, h, counters);
    });
    INFO("seedmap compared " << s.compared << " wrong " << s.wrong);
    CHECK(s.wrong == 0);
}

TEST_CASE("trimmed surfaces: the seed map lets no ray through a seam between faces",
          "[methods][seedmap][trim]") {
    TrimScene t;
    BuildSeams(&t);
    const scene::Camera cam = LookAt({0.3, 0.2, -6}, {0.4, 0, 0.5});
    const int W = 120, H = 90;
    const Image im = ReferenceImage(t, cam, W, H);
    SeedMapMethod seed;
    seed.Build(t.scene.instances);
    seed.BuildForCamera(cam, W, H);
    REQUIRE(seed.BuildStats().haveMap);
    CHECK(Leaks(im, [&](double x, double y, const WorldRay& ray, int* k, NurbsHit* h) {
              MethodCounters counters;
              return seed.IntersectCamera(x, y, ray, 1e-9, HUGE_VAL, k, h, counters);
          }) == 0);
}
