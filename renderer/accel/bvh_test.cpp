#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "renderer/accel/bvh.h"
#include "renderer/math/rng.h"
#include "renderer/shapes/box.h"
#include "renderer/shapes/cone.h"
#include "renderer/shapes/plane.h"
#include "renderer/shapes/sphere.h"
#include "renderer/shapes/torus.h"

using namespace nsc;

TEST_CASE("BVH nearest hit equals brute force on random sphere scenes", "[bvh]") {
    static const shapes::Material material;
    for (int scene = 0; scene < 20; ++scene) {
        math::Rng rng(1000 + scene);
        int count = 1 + static_cast<int>(rng.Uniform() * 400);
        std::vector<std::unique_ptr<shapes::Primitive>> prims;
        std::vector<math::Bounds3> bounds;
        for (int i = 0; i < count; ++i) {
            glm::dvec3 c(rng.Uniform() * 20 - 10, rng.Uniform() * 20 - 10, rng.Uniform() * 20 - 10);
            // Sizes over four orders of magnitude stress the SAH bins.
            double r = 0.001 * std::pow(10.0, 3 * rng.Uniform());
            prims.push_back(std::make_unique<shapes::TransformedPrimitive>(
                std::make_unique<shapes::SphereShape>(c, r), math::Transform(), &material, i,
                false));
            bounds.push_back(prims.back()->WorldBounds());
        }
        accel::Bvh bvh;
        bvh.Build(bounds, 2);
        REQUIRE(bvh.Items().size() == static_cast<size_t>(count));
        for (int k = 0; k < 500; ++k) {
            math::Ray ray{
                {rng.Uniform() * 30 - 15, rng.Uniform() * 30 - 15, rng.Uniform() * 30 - 15},
                {rng.Uniform() - 0.5, rng.Uniform() - 0.5, rng.Uniform() - 0.5}};
            double bruteT = math::kInfinity;
            int bruteId = -1;
            for (int i = 0; i < count; ++i) {
                shapes::SurfaceHit h;
                if (prims[i]->Intersect(ray, 0, bruteT, &h)) {
                    bruteT = h.t;
                    bruteId = i;
                }
            }
            double tMax = math::kInfinity;
            int bvhId = -1;
            bvh.Traverse(ray, 0.0, tMax, [&](std::uint32_t i, double& tFar) {
                shapes::SurfaceHit h;
                if (!prims[i]->Intersect(ray, 0, tFar, &h)) return false;
                tFar = h.t;
                bvhId = static_cast<int>(i);
                return true;
            });
            REQUIRE(bvhId == bruteId);
            if (bruteId >= 0) REQUIRE(tMax == bruteT);
        }
    }
}

TEST_CASE("BVH handles degenerate inputs", "[bvh]") {
    accel::Bvh empty;
    empty.Build({}, 4);
    double tMax = math::kInfinity;
    REQUIRE_FALSE(
        empty.Traverse(math::Ray{}, 0, tMax, [](std::uint32_t, double&) { return true; }));
    // Many identical boxes (all centroids equal) still build and are all reachable.
    std::vector<math::Bounds3> same(1000, math::Bounds3(glm::dvec3(0), glm::dvec3(1)));
    accel::Bvh bvh;
    bvh.Build(same, 4);
    int visited = 0;
    tMax = math::kInfinity;
    bvh.Traverse(math::Ray{{0.5, 0.5, -1}, {0, 0, 1}}, 0, tMax, [&](std::uint32_t, double&) {
        ++visited;
        return false;
    });
    REQUIRE(visited == 1000);
    // Flat boxes (triangles in a plane) are hit by rays in any direction.
    std::vector<math::Bounds3> flat{math::Bounds3(glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 0))};
    bvh.Build(flat, 4);
    tMax = math::kInfinity;
    REQUIRE(bvh.Traverse(math::Ray{{0.5, 0.5, -1}, {0, 0, 1}}, 0, tMax,
                         [](std::uint32_t, double&) { return true; }));
}
