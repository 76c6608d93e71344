// Shadow-ray seed maps against clip: every answer the map gives must be clip's.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "renderer/methods/method_test_support.h"
#include "renderer/methods/seedmap/light_seed_map.h"
#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;

namespace {

struct Patches {
    std::vector<nurbs::Surface> surfaces;
    std::vector<NurbsInstance> instances;
    void Add(nurbs::Surface s) { surfaces.push_back(std::move(s)); }
    // Call after every Add: instances point into `surfaces`.
    void Place(int surface, glm::dvec3 at, double scale) {
        glm::dmat4 worldFromObject(scale);
        worldFromObject[3] = glm::dvec4(at, 1.0);
        instances.push_back(testing::Instance(surfaces[std::size_t(surface)], int(instances.size()),
                                              worldFromObject));
        instances.back().objectIndex = instances.back().instanceIndex;
    }
};

// Random bicubic patches of a few spans, weights 0.5-2.
Patches RandomPatches(std::mt19937_64& rng, int count, glm::dvec3 lo, glm::dvec3 hi) {
    Patches p;
    for (int i = 0; i < count; ++i)
        p.Add(nurbs::testing::RandomSurface(rng, 4, 4, 5, 5, true, 0.5, 2.0));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < count; ++i)
        p.Place(i, lo + glm::dvec3(u(rng), u(rng), u(rng)) * (hi - lo), 0.6 + 0.4 * u(rng));
    return p;
}

struct Tally {
    int blocked = 0, clearProved = 0, narrowed = 0, unknown = 0, occludedRef = 0, mismatches = 0;
};

// The shadow ray from `from` to the light, asked of the map and of clip (any-hit over every
// instance; the one it leaves with its startUv).
void Compare(const LightSeedMap& map, const SeedMapMethod& method, const Patches& patches,
             const glm::dvec3& from, const glm::dvec3& light, int startInstance, glm::dvec2 startUv,
             Tally* tally, MethodCounters& counters) {
    const glm::dvec3 toLight = light - from;
    const double tMax = glm::length(toLight);
    if (!(tMax > 0)) return;
    const WorldRay ray{from, toLight / tMax};
    // Clip any-hit over the instances `only` holds (null: all).
    auto clipOccluded = [&](const LightKeep* only) {
        for (const NurbsInstance& in : patches.instances) {
            if (only && !only->Holds(in.instanceIndex)) continue;
            NurbsHit h;
            const bool start = in.instanceIndex == startInstance;
            if (method.Clip().IntersectSecondary(in, ray, 0.0, tMax, start ? &startUv : nullptr,
                                                 true, &h, counters))
                return true;
        }
        return false;
    };
    const bool occluded = clipOccluded(nullptr);
    int instance = -1;
    NurbsHit hit;
    LightKeep keep;
    const LightAnswer a =
        map.Query(ray, 0.0, tMax, startInstance, &instance, &hit, &keep, counters);
    tally->occludedRef += occluded;
    switch (a) {
        case LightAnswer::Blocked:
            ++tally->blocked;
            tally->mismatches += !occluded;
            CHECK((hit.t > 0 && hit.t < tMax));
            break;
        case LightAnswer::Narrowed:
            if (keep.count == 0) {
                ++tally->clearProved;
                tally->mismatches += occluded;
            } else {
                ++tally->narrowed;
                tally->mismatches += clipOccluded(&keep) != occluded;
            }
            break;
        case LightAnswer::Unknown:
            ++tally->unknown;
            break;
    }
}

std::unique_ptr<SeedRasterizer> Rasterizer() {
    std::string error;
    auto r = SeedRasterizer::Create(&error);
    INFO(error);
    REQUIRE(r);
    return r;
}

}  // namespace

TEST_CASE("light seed map: cube faces and lookup", "[methods][seedmap][lightmap]") {
    CHECK(LightSeedMap::FaceOf({1, 0.2, -0.3}) == 0);
    CHECK(LightSeedMap::FaceOf({-1, 0.9, 0.9}) == 1);
    CHECK(LightSeedMap::FaceOf({0.1, 2, -1}) == 2);
    CHECK(LightSeedMap::FaceOf({0.1, -2, 1}) == 3);
    CHECK(LightSeedMap::FaceOf({0.5, 0.5, 3}) == 4);
    CHECK(LightSeedMap::FaceOf({0.5, 0.5, -3}) == 5);
    for (int f = 0; f < 6; ++f) {
        const auto& face = LightSeedMap::Faces()[std::size_t(f)];
        CHECK(LightSeedMap::FaceOf(face.axis) == f);
        // Right, up and axis are orthonormal.
        CHECK(std::abs(glm::dot(face.axis, face.right)) < 1e-12);
        CHECK(std::abs(glm::dot(face.axis, face.up)) < 1e-12);
        CHECK(std::abs(glm::dot(face.right, face.up)) < 1e-12);
    }

    // A map with no instance at all: every face is empty, every ray clear.
    Patches none;
    SeedMapMethod method;
    method.Build(none.instances);
    LightSeedMapOptions options;
    options.size = 64;
    auto r = Rasterizer();
    LightSeedMap map(method, none.instances, options);
    const glm::dvec3 light(0.5, -1.0, 2.0);
    std::string error;
    REQUIRE(map.Build(light, {0, 0, 1}, -2, *r, &error));
    CHECK(map.FacesDrawn() == 0);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g;
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 d(g(rng), g(rng), g(rng));
        const CubeLookup at = map.Lookup(light + 3.0 * d);
        REQUIRE(at.face == LightSeedMap::FaceOf(d));
        // The face's margin: a direction on its face is never within the ring of its border.
        CHECK(at.px >= LightSeedMap::kFaceMarginPixels - 1);
        CHECK(at.px <= 64 - LightSeedMap::kFaceMarginPixels);
        CHECK(at.py >= LightSeedMap::kFaceMarginPixels - 1);
        CHECK(at.py <= 64 - LightSeedMap::kFaceMarginPixels);
    }
    // The axis through the face's centre.
    for (int f = 0; f < 6; ++f) {
        const CubeLookup at = map.Lookup(light + LightSeedMap::Faces()[std::size_t(f)].axis);
        CHECK(at.face == f);
        CHECK(std::abs(at.x - 32) < 1e-9);
        CHECK(std::abs(at.y - 32) < 1e-9);
    }
    CHECK(map.Lookup(light).face == -1);
}

TEST_CASE("light seed map: shadow answers equal clip's below random patches",
          "[methods][seedmap][lightmap]") {
    std::mt19937_64 rng(91);
    const Patches patches = RandomPatches(rng, 12, {-2, 1.5, -2}, {2, 3, 2});
    SeedMapMethod method;
    method.Build(patches.instances);
    LightSeedMapOptions options;
    options.size = 256;
    auto r = Rasterizer();
    LightSeedMap map(method, patches.instances, options);
    const glm::dvec3 light(0.3, 7.0, -0.2);
    std::string error;
    REQUIRE(map.Build(light, {0, -1, 0}, -2, *r, &error));
    CHECK(map.FacesDrawn() == 1);  // everything lies below the light
    MethodCounters counters;
    Tally tally;
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (int i = 0; i < 8000; ++i)
        Compare(map, method, patches, {u(rng), 0.0, u(rng)}, light, -1, {}, &tally, counters);
    const Tally floor = tally;
    // Rays leaving a patch (self-shadowing between patches, and the patch left skipped).
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 3000; ++i) {
        const int k =
            int(unit(rng) * double(patches.instances.size())) % int(patches.instances.size());
        const NurbsInstance& in = patches.instances[std::size_t(k)];
        const glm::dvec2 ur = in.surface->URange(), vr = in.surface->VRange();
        const glm::dvec2 uv(ur.x + unit(rng) * (ur.y - ur.x), vr.x + unit(rng) * (vr.y - vr.x));
        const glm::dvec3 p =
            glm::dvec3(in.worldFromObject * glm::dvec4(in.surface->Evaluate(uv.x, uv.y), 1.0));
        Compare(map, method, patches, p, light, k, uv, &tally, counters);
    }
    INFO("floor: blocked " << floor.blocked << " clear proved " << floor.clearProved << " unknown "
                           << floor.unknown << " occluded (clip) " << floor.occludedRef);
    INFO("all: blocked " << tally.blocked << " clear proved " << tally.clearProved << " unknown "
                         << tally.unknown << " occluded (clip) " << tally.occludedRef
                         << " iterations " << counters["lightmap.iterations"]);
    CHECK(tally.mismatches == 0);
    // The map must answer most occluded floor rays itself, and prove the open floor clear.
    CHECK(floor.occludedRef > 1000);
    CHECK(floor.blocked > floor.occludedRef * 8 / 10);
    CHECK(tally.clearProved > 500);
    CHECK(counters["lightmap.rays"] == 11000);
    CHECK(counters["lightmap.hits"] == std::uint64_t(tally.blocked));
    CHECK(counters["lightmap.clear_proved"] == std::uint64_t(tally.clearProved));
    CHECK(counters["lightmap.fallbacks"] == std::uint64_t(tally.unknown + tally.narrowed));
    // Narrowed rays leaving a patch mostly keep only that patch.
    CHECK(counters["lightmap.start_only"] > 1000);
}

TEST_CASE("light seed map: a light inside the patches' bounding box",
          "[methods][seedmap][lightmap]") {
    // Patches on every side of the light: all six faces are drawn, boxes straddle face planes.
    std::mt19937_64 rng(7);
    Patches patches;
    const glm::dvec3 at[6] = {{3, 0, 0},    {-3, 0.5, 0}, {0, 3, 0.4},
                              {0.2, -3, 0}, {0, 0, 3},    {-0.5, 0, -3}};
    for (int i = 0; i < 7; ++i)
        patches.Add(nurbs::testing::RandomSurface(rng, 4, 4, 5, 5, true, 0.5, 2.0));
    for (int i = 0; i < 6; ++i) patches.Place(i, at[i], 1.2);
    patches.Place(6, {0.4, 0.3, 0.2}, 0.5);  // one around the light itself
    SeedMapMethod method;
    method.Build(patches.instances);
    LightSeedMapOptions options;
    options.size = 200;
    auto r = Rasterizer();
    LightSeedMap map(method, patches.instances, options);
    const glm::dvec3 light(0.1, 0.05, -0.1);
    std::string error;
    REQUIRE(map.Build(light, {0, 0, 1}, -2, *r, &error));
    CHECK(map.FacesDrawn() == 6);
    MethodCounters counters;
    Tally tally;
    std::normal_distribution<double> g;
    for (int i = 0; i < 8000; ++i) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
        Compare(map, method, patches, light + 6.0 * d, light, -1, {}, &tally, counters);
    }
    INFO("blocked " << tally.blocked << " clear proved " << tally.clearProved << " narrowed "
                    << tally.narrowed << " unknown " << tally.unknown << " occluded (clip) "
                    << tally.occludedRef);
    CHECK(tally.mismatches == 0);
    CHECK(tally.occludedRef > 1000);
    CHECK(tally.blocked > tally.occludedRef * 7 / 10);
}

TEST_CASE("light seed map: a spotlight draws only the faces its cone meets",
          "[methods][seedmap][lightmap]") {
    std::mt19937_64 rng(13);
    // Patches below and beside the light; the cone points down.
    Patches patches = RandomPatches(rng, 5, {-2, -3, -2}, {2, -1.5, 2});
    SeedMapMethod method;
    method.Build(patches.instances);
    LightSeedMapOptions options;
    options.size = 256;
    auto r = Rasterizer();
    LightSeedMap map(method, patches.instances, options);
    const glm::dvec3 light(0.0, 2.0, 0.0);
    std::string error;
    const double cone = std::cos(30.0 * M_PI / 180.0);
    REQUIRE(map.Build(light, {0, -1, 0}, cone, *r, &error));
    CHECK(map.FacesDrawn() == 1);
    MethodCounters counters;
    Tally tally;
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 6000; ++i)
        Compare(map, method, patches, {u(rng), -5.0, u(rng)}, light, -1, {}, &tally, counters);
    INFO("blocked " << tally.blocked << " clear proved " << tally.clearProved << " narrowed "
                    << tally.narrowed << " unknown " << tally.unknown << " occluded (clip) "
                    << tally.occludedRef);
    CHECK(tally.mismatches == 0);
    CHECK(tally.occludedRef > 1000);
    CHECK(tally.blocked > tally.occludedRef * 8 / 10);
}
