// ctest: unit.render.normal. Properties of every normal perturbation (unit length, no tilt at
// amount 0, the same answer twice), and numbers worked out by hand from POV-Ray's formulas:
// the generic path on a gradient (a linear value tilts the normal by -5 * 0.02 * 4/3 times the
// amount, whatever the accuracy, since the tetrahedron's corners sum to zero and their outer
// products to 4/3 I), and the transforms' effect with and without no_bump_scale.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/texture/normal.h"

using nsc::scene::Normal;
using nsc::scene::Pattern;
using nsc::texture::PerturbNormal;
using nsc::texture::TexturePoint;

namespace {

using NK = Normal::Kind;
using PK = Pattern::Kind;

Normal Make(NK kind, PK pattern, double amount) {
    Normal n;
    n.kind = kind;
    n.pattern.kind = pattern;
    n.amount = amount;
    return n;
}

TexturePoint At(const glm::dvec3& p) {
    TexturePoint t;
    t.world = p;
    return t;
}

const glm::dvec3 kUp{0, 1, 0};

struct Case {
    const char* name;
    NK kind;
    PK pattern;
};
constexpr Case kCases[] = {
    {"bumps", NK::Bumps, PK::Bumps},          {"dents", NK::Dents, PK::Dents},
    {"ripples", NK::Ripples, PK::Ripples},    {"waves", NK::Waves, PK::Waves},
    {"wrinkles", NK::Wrinkles, PK::Wrinkles}, {"quilted", NK::Quilted, PK::Bozo},
    {"granite", NK::Pattern, PK::Granite},    {"gradient", NK::Pattern, PK::Gradient},
    {"marble", NK::Pattern, PK::Marble},      {"checker", NK::Pattern, PK::Checker},
};

const glm::dvec3 kPoints[] = {
    {0.3, 0.0, 0.7}, {-1.25, 0.5, 2.0}, {4.1, -3.3, 0.05}, {0.0, 0.0, 0.0}, {10.5, 2.25, -7.75},
};

}  // namespace

TEST_CASE("every normal keeps the normal unit, finite and repeatable", "[normal]") {
    for (const Case& c : kCases) {
        INFO(c.name);
        const Normal n = Make(c.kind, c.pattern, 0.8);
        bool anyTilt = false;
        for (const glm::dvec3& p : kPoints) {
            const glm::dvec3 a = PerturbNormal(n, At(p), kUp);
            const glm::dvec3 b = PerturbNormal(n, At(p), kUp);
            CHECK(std::isfinite(a.x));
            CHECK(glm::length(a) == Approx(1.0).epsilon(1e-12));
            CHECK(a == b);
            if (glm::length(a - kUp) > 1e-6) anyTilt = true;
        }
        if (c.pattern != PK::Checker) CHECK(anyTilt);  // checker tilts only at its edges
    }
}

TEST_CASE("facets snap the normal to the cell points around it", "[normal]") {
    // Without coords the facet depends on the normal alone, not on the point; it is unit and
    // tilted away from the normal by less than one cell (size 0.1 of a unit normal).
    Normal f = Make(NK::Facets, PK::Bozo, 0.5);
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 1.0, -0.2));
    const glm::dvec3 a = PerturbNormal(f, At({0.3, 0.0, 0.7}), n);
    for (const glm::dvec3& p : kPoints) CHECK(PerturbNormal(f, At(p), n) == a);
    CHECK(glm::length(a) == Approx(1.0).epsilon(1e-12));
    CHECK(glm::dot(a, n) > 0.95);
    // With coords the cells are laid in space: points far apart get different facets.
    f.facetsCoords = 0.5;
    CHECK(PerturbNormal(f, At({0.3, 0.0, 0.7}), n) != PerturbNormal(f, At({4.1, -3.3, 0.05}), n));
}

TEST_CASE("a normal of amount 0 leaves the normal alone", "[normal]") {
    for (const Case& c : kCases) {
        INFO(c.name);
        const Normal n = Make(c.kind, c.pattern, 0.0);
        for (const glm::dvec3& p : kPoints) {
            const glm::dvec3 a = PerturbNormal(n, At(p), glm::normalize(glm::dvec3(0.2, 1, -0.3)));
            CHECK(glm::length(a - glm::normalize(glm::dvec3(0.2, 1, -0.3))) < 1e-12);
        }
    }
}

TEST_CASE("the generic normal of a linear value tilts by -5 * 0.02 * 4/3 * amount", "[normal]") {
    Normal n = Make(NK::Pattern, PK::Gradient, 0.6);
    n.pattern.gradient = {1, 0, 0};
    for (double accuracy : {0.02, 0.005, 0.1}) {
        n.accuracy = accuracy;
        const glm::dvec3 got = PerturbNormal(n, At({0.4, 0.0, 0.3}), kUp);
        const double tilt = static_cast<float>(0.6) * -5.0 * 0.02 * 4.0 / 3.0;
        const glm::dvec3 want = glm::normalize(glm::dvec3(tilt, 1.0, 0.0));
        CHECK(got.x == Approx(want.x).epsilon(1e-6));
        CHECK(got.y == Approx(want.y).epsilon(1e-6));
        CHECK(got.z == Approx(0.0).margin(1e-6));
    }
}

TEST_CASE("a slope_map reshapes the generic normal", "[normal]") {
    // A slope_map from height 0 to height 2 with slopes 2 at both ends is the line 2v: twice
    // the tilt of the value itself.
    Normal plain = Make(NK::Pattern, PK::Gradient, 0.5);
    Normal mapped = plain;
    mapped.slopeMap = {{0.0, 0.0, 2.0}, {1.0, 2.0, 2.0}};
    const glm::dvec3 a = PerturbNormal(plain, At({0.4, 0.0, 0.3}), kUp);
    const glm::dvec3 b = PerturbNormal(mapped, At({0.4, 0.0, 0.3}), kUp);
    CHECK(b.x / b.y == Approx(2.0 * a.x / a.y).epsilon(1e-6));
    // A flat map (height 0.5, slope 0 everywhere) tilts nothing (but for POV-Ray's corners,
    // given to nine decimals, which sum to zero only as closely).
    mapped.slopeMap = {{0.0, 0.5, 0.0}, {1.0, 0.5, 0.0}};
    const glm::dvec3 c = PerturbNormal(mapped, At({0.4, 0.0, 0.3}), kUp);
    CHECK(glm::length(c - kUp) < 1e-8);
}

TEST_CASE("a normal_map blends its entries by the pattern's value", "[normal]") {
    // gradient x at x = 0.25 sits a quarter of the way from the entry at 0 (no tilt) to the
    // one at 1 (bumps): the normal is the blend of the two, weighted 3:1.
    Normal map = Make(NK::Pattern, PK::Gradient, 0.5);
    auto flat = std::make_shared<Normal>(Make(NK::Bumps, PK::Bumps, 0.0));
    auto bumps = std::make_shared<Normal>(Make(NK::Bumps, PK::Bumps, 1.0));
    map.normalMap = {{0.0, flat}, {1.0, bumps}};
    const glm::dvec3 p{0.25, 0.1, 0.7};
    const glm::dvec3 full = PerturbNormal(*bumps, At(p), kUp);
    const glm::dvec3 got = PerturbNormal(map, At(p), kUp);
    const glm::dvec3 want = glm::normalize(0.75 * kUp + 0.25 * full);
    CHECK(glm::length(got - want) < 1e-7);
}

TEST_CASE("bumps scale with the texture unless no_bump_scale", "[normal]") {
    // Scaling the texture by 10 scales the bumps' width and height alike: the tilt is that of
    // the unscaled bumps at the unscaled point. With no_bump_scale the height stays, so the
    // tilt shrinks tenfold.
    Normal unit = Make(NK::Bumps, PK::Bumps, 1.0);
    Normal scaled = unit;
    scaled.patternFromWorld = glm::scale(glm::dmat4(1.0), glm::dvec3(0.1));
    const glm::dvec3 p{3.0, 0.0, 7.0};
    const glm::dvec3 a = PerturbNormal(unit, At(p * 0.1), kUp);
    const glm::dvec3 b = PerturbNormal(scaled, At(p), kUp);
    CHECK(glm::length(a - b) < 1e-12);
    // With no_bump_scale the normal, 10 long in pattern space, takes the same push: the
    // bumps of a tenth of the amount.
    scaled.noBumpScale = true;
    const glm::dvec3 c = PerturbNormal(scaled, At(p), kUp);
    Normal tenth = unit;
    tenth.amount = 0.1;
    const glm::dvec3 want = PerturbNormal(tenth, At(p * 0.1), kUp);
    CHECK(glm::length(c - want) < 1e-7);
    CHECK(glm::length(c - kUp) > 1e-3);
}

TEST_CASE("a normal's warp moves the centre point only, as POV-Ray's Perturb_Normal", "[normal]") {
    // The samples around the warped centre are not warped again: a linear value keeps its
    // exact tilt under a turbulence warp (warping each sample would bend it).
    Normal n = Make(NK::Pattern, PK::Gradient, 0.6);
    n.pattern.gradient = {1, 0, 0};
    n.patternFromWorld = glm::scale(glm::dmat4(1.0), glm::dvec3(0.01));
    nsc::scene::Warp turbulence;
    turbulence.kind = nsc::scene::Warp::Kind::Turbulence;
    turbulence.turbulence = {0.1, 0.1, 0.1};
    n.pattern.warps.push_back(turbulence);
    for (const glm::dvec3& p :
         {glm::dvec3(30, 0, 2), glm::dvec3(45.5, 1, -3), glm::dvec3(60, 0, 0)}) {
        Normal unwarped = n;
        unwarped.pattern.warps.clear();
        const glm::dvec3 got = PerturbNormal(n, At(p), kUp);
        const glm::dvec3 want = PerturbNormal(unwarped, At(p), kUp);
        CHECK(got.x == Approx(want.x).epsilon(1e-7));
        CHECK(got.y == Approx(want.y).epsilon(1e-7));
        CHECK(got.z == Approx(want.z).margin(1e-7));
        CHECK(got.x < -0.01);  // and it does tilt
    }
}

TEST_CASE("a special normal takes its warps (bumps through a repeat warp)", "[normal]") {
    Normal n = Make(NK::Bumps, PK::Bumps, 1.0);
    nsc::scene::Warp repeat;
    repeat.kind = nsc::scene::Warp::Kind::Repeat;
    repeat.axis = 0;
    repeat.width = 1.0;
    n.pattern.warps.push_back(repeat);
    // Two points one repeat apart see the same bumps.
    const glm::dvec3 a = PerturbNormal(n, At({0.3, 0.2, 0.7}), kUp);
    const glm::dvec3 b = PerturbNormal(n, At({2.3, 0.2, 0.7}), kUp);
    CHECK(a.x == Approx(b.x).epsilon(1e-12));
    CHECK(a.z == Approx(b.z).epsilon(1e-12));
    Normal free = n;
    free.pattern.warps.clear();
    CHECK(PerturbNormal(free, At({2.3, 0.2, 0.7}), kUp).x != Approx(b.x).epsilon(1e-6));
}

namespace {

// A 4 x 4 grey ramp: texel x has the grey x / 4 in every row.
Normal BumpMapOfRamp(double amount) {
    auto px = std::make_shared<nsc::scene::ImagePixels>();
    px->width = px->height = 4;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            px->rgba.insert(px->rgba.end(), {x / 4.0f, x / 4.0f, x / 4.0f, 1});
    auto file = std::make_shared<nsc::scene::ImageFile>();
    file->pixels = px;
    Normal n;
    n.kind = NK::BumpMap;
    n.image.file = file;
    n.amount = amount;
    return n;
}

}  // namespace

TEST_CASE("bump_map: the triangle through three texels' heights tilts the normal downhill",
          "[normal]") {
    // Facing -z at texel 1 (grey 0.25): the texels left and right, a row down, have 0 and 0.5,
    // so with bump_size 2 the heights are 0, 0.5, 1 along x: the triangle's normal is
    // (-1, 2, 0) unit, in the frame whose y is the surface normal and x is n × y.
    const glm::dvec3 facing{0, 0, -1};
    const glm::dvec3 p{1.5 / 4, 0.5, 0};
    const glm::dvec3 got = PerturbNormal(BumpMapOfRamp(2.0), At(p), facing);
    const glm::dvec3 want = glm::normalize(glm::dvec3(-1, 0, -2));
    CHECK(glm::length(got - want) < 1e-6);
    // Amount 0, or a flat image, leaves the normal.
    CHECK(glm::length(PerturbNormal(BumpMapOfRamp(0.0), At(p), facing) - facing) < 1e-12);
    // Off the image (`once`) the normal stays.
    Normal once = BumpMapOfRamp(2.0);
    once.image.once = true;
    CHECK(PerturbNormal(once, At({1.5, 0.5, 0}), facing) == facing);
    // Before the image is loaded, too.
    Normal unloaded = BumpMapOfRamp(2.0);
    unloaded.image.file = std::make_shared<nsc::scene::ImageFile>();
    CHECK(PerturbNormal(unloaded, At(p), facing) == facing);
}
