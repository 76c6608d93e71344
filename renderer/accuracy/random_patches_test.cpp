#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "renderer/accuracy/random_patches.h"
#include "renderer/nurbs/surface.h"

using namespace nsc;
using namespace nsc::accuracy;

TEST_CASE("SeededRandom is SplitMix64, the same on every machine", "[accuracy][random]") {
    // The first outputs of SplitMix64 seeded with 0 (the published reference values).
    SeededRandom rng(0);
    CHECK(rng.Next() == 0xe220a8397b1dcdafULL);
    CHECK(rng.Next() == 0x6e789e6aa1b965f4ULL);
    SeededRandom a(7), b(7);
    for (int i = 0; i < 100; ++i) {
        const double u = a.Uniform();
        CHECK(u == b.Uniform());
        CHECK(u >= 0);
        CHECK(u < 1);
    }
    SeededRandom w(3);
    for (int i = 0; i < 1000; ++i) {
        const double x = w.LogUniform(0.1, 10);
        CHECK(x >= 0.1);
        CHECK(x <= 10);
        const int k = w.Int(5, 6);
        CHECK((k == 5 || k == 6));
    }
}

TEST_CASE("random rational cases are deterministic and as specified", "[accuracy][random]") {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const scene::Description a = RandomRationalCase(seed), b = RandomRationalCase(seed);
        REQUIRE(a.objects.size() == 2);
        double wMin = 1e9, wMax = 0;
        for (size_t i = 0; i < a.objects.size(); ++i) {
            const auto& p = std::get<scene::NurbsPatch>(a.objects[i].shape);
            const auto& q = std::get<scene::NurbsPatch>(b.objects[i].shape);
            CHECK(p.points == q.points);
            CHECK(p.knotsU == q.knotsU);
            CHECK(p.knotsV == q.knotsV);
            CHECK(a.objects[i].worldFromObject == b.objects[i].worldFromObject);
            CHECK(p.orderU - 1 >= 5);
            CHECK(p.orderV - 1 >= 5);
            // Valid for the kernel, several spans each way, interior knots not evenly spaced.
            const nurbs::Surface s(p);
            CHECK(s.BreaksU().size() >= 3);
            CHECK(s.BreaksV().size() >= 3);
            const std::vector<double> br = s.BreaksU();
            double gapMin = 1, gapMax = 0;
            for (size_t k = 1; k < br.size(); ++k)
                gapMin = std::min(gapMin, br[k] - br[k - 1]),
                gapMax = std::max(gapMax, br[k] - br[k - 1]);
            CHECK(gapMax - gapMin > 1e-3);
            for (const glm::dvec4& pt : p.points) {
                CHECK(pt.w >= 0.1);
                CHECK(pt.w <= 10);
                wMin = std::min(wMin, pt.w), wMax = std::max(wMax, pt.w);
            }
        }
        // Log-uniform over two decades: both ends are reached in every case.
        CHECK(wMin < 0.3);
        CHECK(wMax > 3);
        CHECK(a.camera.location == b.camera.location);
    }
    const scene::Description c1 = RandomRationalCase(1), c2 = RandomRationalCase(2);
    const auto& p1 = std::get<scene::NurbsPatch>(c1.objects[0].shape);
    const auto& p2 = std::get<scene::NurbsPatch>(c2.objects[0].shape);
    CHECK(p1.points != p2.points);
    CHECK(RandomCaseName(3) == "random_rational_3");
}
