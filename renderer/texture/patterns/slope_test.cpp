// ctest: unit.render.slope. POV-Ray's slope pattern worked out by hand from its
// SlopePattern::EvaluateRaw: the slope alone, the altitude weighted by the vectors' lengths,
// each range, point_at, and the wrap into [0, 1).
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/texture/patterns/slope.h"

using nsc::scene::Pattern;
using nsc::texture::SlopeValue;

namespace {

Pattern Slope() {
    Pattern p;
    p.kind = Pattern::Kind::Slope;
    return p;
}

const glm::dvec3 kUp{0, 1, 0};
const glm::dvec3 kSide{1, 0, 0};

}  // namespace

TEST_CASE("slope alone: asin(n . dir) / pi + 0.5, 1 kept just below 1", "[slope]") {
    const Pattern p = Slope();
    CHECK(SlopeValue(p, kSide, {}, {}) == Approx(0.5));
    CHECK(SlopeValue(p, -kUp, {}, {}) == Approx(0.0).margin(1e-15));
    CHECK(SlopeValue(p, kUp, {}, {}) == 1.0 - 1e-10);
}

TEST_CASE("slope with altitude: the weighted sum of the slope and the height", "[slope]") {
    // slope { y, 0, 1 altitude y, 0, 2 }: weights 1/2 and 1/2.
    Pattern p = Slope();
    p.altitudeDirection = {0, 1, 0};
    p.altitudeLow = 0.0;
    p.altitudeWidth = 2.0;
    p.slopeWeight = 0.5;
    p.altitudeWeight = 0.5;
    // A vertical wall (slope 0.5) at height 1 (0.5): 0.5.
    CHECK(SlopeValue(p, kSide, {0, 1, 0}, {}) == Approx(0.5));
    // At height 1.6: 0.25 + 0.4.
    CHECK(SlopeValue(p, kSide, {0, 1.6, 0}, {}) == Approx(0.65));
    // Above 1 it wraps: at height 3, 0.25 + 0.75 = 1 is kept below 1; at height 3.4, 0.1.
    CHECK(SlopeValue(p, kSide, {0, 3.4, 0}, {}) == Approx(0.1));
    CHECK(SlopeValue(p, kSide, {0, -0.4, 0}, {}) == Approx(0.15));
}

TEST_CASE("slope point_at: the normal against the unit vector toward the point", "[slope]") {
    Pattern p = Slope();
    p.slopePointAt = true;
    p.slopeDirection = {2, 3, 0};
    // At (2, 0, 0) the point is straight up: normal +y gives 1 (kept below 1), +x gives 0.5.
    CHECK(SlopeValue(p, kUp, {}, {2, 0, 0}) == 1.0 - 1e-10);
    CHECK(SlopeValue(p, kSide, {}, {2, 0, 0}) == Approx(0.5));
}
