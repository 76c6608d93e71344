#include "renderer/validate/validate.h"

#include <random>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using nsc::validate::Eligibility;

namespace {

nurbs::Surface UniformSurface(std::mt19937_64& rng, int nu, int nv, double h = 0.37) {
    std::uniform_real_distribution<double> uni(-2.0, 2.0);
    std::vector<glm::dvec4> pts(std::size_t(nu) * nv);
    for (auto& p : pts) p = glm::dvec4(uni(rng), uni(rng), uni(rng), 1.0);
    std::vector<double> ku(nu + 4), kv(nv + 4);
    for (int i = 0; i < nu + 4; ++i) ku[i] = -1.0 + h * i;
    for (int i = 0; i < nv + 4; ++i) kv[i] = 2.0 + 0.5 * h * i;
    return nurbs::Surface(4, 4, nu, nv, ku, kv, pts);
}

// Several cubic Bézier patches in one surface: knots with multiplicity 3 inside.
nurbs::Surface BezierFormSurface(std::mt19937_64& rng, int pu, int pv) {
    std::uniform_real_distribution<double> uni(-2.0, 2.0);
    const int nu = 3 * pu + 1, nv = 3 * pv + 1;
    std::vector<glm::dvec4> pts(std::size_t(nu) * nv);
    for (auto& p : pts) p = glm::dvec4(uni(rng), uni(rng), uni(rng), 1.0);
    auto knots = [](int patches) {
        std::vector<double> k{0, 0, 0, 0};
        for (int a = 1; a < patches; ++a) k.insert(k.end(), {a * 0.7, a * 0.7, a * 0.7});
        k.insert(k.end(), 4, patches * 0.7);
        return k;
    };
    return nurbs::Surface(4, 4, nu, nv, knots(pu), knots(pv), pts);
}

void RequireValid(const nurbs::Surface& s, const char* what) {
    const auto r = validate::ValidateSurface(s, 3);
    INFO(what << ": " << validate::EligibilityName(r.eligibility) << " eval " << r.maxEvalDeviation
              << " mesh " << r.maxMeshDeviation << " samples " << r.samples);
    REQUIRE(r.eligible);
    REQUIRE(r.samples > 0);
    REQUIRE(!r.mesh.quads.empty());
    REQUIRE(r.maxEvalDeviation <= 1e-12);
    REQUIRE(r.maxMeshDeviation <= 1e-12);
    REQUIRE(r.passed);
}

}  // namespace

TEST_CASE("validate: teapot and teacup match OpenSubdiv's limit surface to 1e-12", "[validate]") {
    for (const char* file : {"teaset/teapot.txt", "teaset/teacup.txt"}) {
        const auto set = nurbs::testing::LoadTeaset(nurbs::testing::TestData(file));
        REQUIRE(set.size() >= 26);
        double worst = 0;
        for (const auto& patch : set) {
            const auto r = validate::ValidateSurface(patch, 2);
            REQUIRE(r.eligibility == Eligibility::BezierPatches);
            REQUIRE(r.nets == 1);
            worst = std::max({worst, r.maxEvalDeviation, r.maxMeshDeviation});
            RequireValid(patch, file);
        }
        INFO(file << " worst deviation " << worst);
        REQUIRE(worst <= 1e-12);
    }
}

TEST_CASE("validate: random uniform nets and multi-patch Bezier surfaces", "[validate]") {
    for (int seed = 0; seed < 20; ++seed) {
        std::mt19937_64 rng(seed);
        const nurbs::Surface u = UniformSurface(rng, 4 + seed % 5, 4 + (seed / 5) % 4);
        REQUIRE(validate::CheckEligibility(u) == Eligibility::UniformBSpline);
        RequireValid(u, "uniform");
        const nurbs::Surface b = BezierFormSurface(rng, 1 + seed % 3, 1 + (seed / 3) % 3);
        REQUIRE(validate::CheckEligibility(b) == Eligibility::BezierPatches);
        RequireValid(b, "bezier form");
    }
}

TEST_CASE("validate: reference mesh covers the domain with limit points", "[validate]") {
    std::mt19937_64 rng(99);
    const nurbs::Surface s = UniformSurface(rng, 7, 7);
    for (int level : {0, 1, 4}) {
        const auto r = validate::ValidateSurface(s, level);
        // 4 x 4 spans, each refined into 4^level quads; a shared (2^level*4+1)^2 vertex grid.
        const std::size_t side = (std::size_t(1) << level) * 4;
        REQUIRE(r.mesh.quads.size() == side * side);
        REQUIRE(r.mesh.vertices.size() == (side + 1) * (side + 1));
        glm::dvec2 lo(1e9), hi(-1e9);
        for (const auto& uv : r.mesh.uv) lo = glm::min(lo, uv), hi = glm::max(hi, uv);
        REQUIRE(std::abs(lo.x - s.UDomain().x) <= 1e-12);
        REQUIRE(std::abs(hi.y - s.VDomain().y) <= 1e-12);
        REQUIRE(r.maxMeshDeviation <= 1e-12);
    }
    // The render range trims the reference mesh.
    nurbs::Surface part = s;
    part.SetRange({s.UDomain().x, 0.5 * (s.UDomain().x + s.UDomain().y)}, s.VDomain());
    const auto half = validate::ValidateSurface(part, 2);
    REQUIRE(half.mesh.quads.size() == 8u * 16u / 2u * 2u);
}

TEST_CASE("validate: ineligible surfaces are listed with the reason", "[validate]") {
    std::string why;
    REQUIRE(validate::CheckEligibility(nurbs::MakeSphere(1.0), &why) == Eligibility::NotBicubic);
    std::mt19937_64 rng(5);
    const nurbs::Surface rational = nurbs::testing::RandomSurface(rng, 4, 4, 6, 6, true);
    REQUIRE(validate::CheckEligibility(rational, &why) == Eligibility::Rational);
    REQUIRE_THAT(why, Catch::Contains("rational"));
    const nurbs::Surface quad = nurbs::testing::RandomSurface(rng, 3, 4, 5, 5, true, 1, 1);
    REQUIRE(validate::CheckEligibility(quad, &why) == Eligibility::NotBicubic);
    REQUIRE_THAT(why, Catch::Contains("order"));
    // Default (clamped uniform) knots on a 7 x 7 net are not uniform B-spline spans.
    std::vector<glm::dvec4> pts(49, glm::dvec4(0, 0, 0, 1));
    const nurbs::Surface clamped(4, 4, 7, 7, {}, {}, pts);
    REQUIRE(validate::CheckEligibility(clamped, &why) == Eligibility::NonUniform);
    const auto r = validate::ValidateSurface(clamped, 2);
    REQUIRE(!r.eligible);
    REQUIRE(!r.passed);
    REQUIRE(r.mesh.quads.empty());
}

TEST_CASE("validate: a perturbed net is detected (the comparison can fail)", "[validate]") {
    std::mt19937_64 rng(17);
    const nurbs::Surface s = UniformSurface(rng, 6, 6);
    const validate::OsdNet osd(validate::ToUniformNets(s).at(0));
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) pts.push_back(glm::dvec4(s.ControlPoint(i, j), 1.0));
    pts[2 + 2 * 6].x += 1e-6;
    const nurbs::Surface moved(4, 4, 6, 6, s.KnotsU(), s.KnotsV(), pts);
    const double u = s.KnotsU()[4], v = s.KnotsV()[4];
    REQUIRE(glm::length(s.Evaluate(u, v) - osd.EvaluateLimit(u, v)) <= 1e-12);
    REQUIRE(glm::length(moved.Evaluate(u, v) - osd.EvaluateLimit(u, v)) > 1e-8);
}
