#include "renderer/nurbs/trim.h"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "renderer/nurbs/basis.h"
#include "renderer/nurbs/surface.h"

using namespace nsc;
using TrimCurve = scene::NurbsPatch::TrimCurve;
using TrimLoop = scene::NurbsPatch::TrimLoop;

namespace {

// The curve's point at parameter t (direct evaluation: the reference, not the trim's code).
glm::dvec2 Evaluate(const TrimCurve& c, double t) {
    const int p = c.order - 1, n = int(c.points.size()) - 1;
    const int span = nurbs::FindSpan(n, p, c.knots.data(), t);
    double N[nurbs::kMaxOrder];
    nurbs::BasisFuns(span, t, p, c.knots.data(), N);
    glm::dvec3 h(0);
    for (int j = 0; j <= p; ++j) {
        const glm::dvec3& q = c.points[std::size_t(span - p + j)];
        h += N[j] * glm::dvec3(q.x * q.z, q.y * q.z, q.z);
    }
    return {h.x / h.z, h.y / h.z};
}

// Dense polyline of the loops and its even-odd test, with the distance to the nearest edge.
struct Reference {
    std::vector<std::vector<glm::dvec2>> polys;
    explicit Reference(const std::vector<TrimLoop>& loops, int perCurve = 4000) {
        for (const TrimLoop& l : loops) {
            std::vector<glm::dvec2> poly;
            for (const TrimCurve& c : l.curves) {
                const int p = c.order - 1, n = int(c.points.size()) - 1;
                const double a = c.knots[std::size_t(p)], b = c.knots[std::size_t(n + 1)];
                for (int i = 0; i < perCurve; ++i)
                    poly.push_back(Evaluate(c, a + (b - a) * i / perCurve));
            }
            polys.push_back(poly);
        }
    }
    bool Inside(glm::dvec2 q, double* distance) const {
        bool in = false;
        double d2 = HUGE_VAL;
        for (const auto& poly : polys)
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
                if ((a.y > q.y) != (b.y > q.y) &&
                    q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x))
                    in = !in;
                const glm::dvec2 ab = b - a;
                const double t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
                const glm::dvec2 e = q - (a + t * ab);
                d2 = std::min(d2, glm::dot(e, e));
            }
        *distance = std::sqrt(d2);
        return in;
    }
};

// A rational quadratic circle: 9 points, four quarter arcs.
TrimCurve Circle(glm::dvec2 c, double r) {
    TrimCurve k;
    k.order = 3;
    k.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    const double w = std::sqrt(0.5);
    const double px[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, py[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    for (int i = 0; i < 9; ++i)
        k.points.push_back({c.x + r * px[i], c.y + r * py[i], i % 2 ? w : 1});
    return k;
}

TrimCurve Polyline(std::vector<glm::dvec2> pts) {
    TrimCurve k;
    k.order = 2;
    const int n = int(pts.size());
    k.knots.push_back(0);
    for (int i = 0; i < n; ++i) k.knots.push_back(double(i) / (n - 1));
    k.knots.push_back(1);
    for (glm::dvec2 p : pts) k.points.push_back({p, 1});
    return k;
}

// A closed uniform (unclamped) B-spline of order k through wrapped random points around c.
TrimCurve Blob(std::mt19937_64& rng, glm::dvec2 c, double r, int order, int count) {
    std::uniform_real_distribution<double> radius(0.4 * r, r), weight(0.3, 3);
    std::vector<glm::dvec3> pts;
    for (int i = 0; i < count; ++i) {
        const double a = 2 * M_PI * i / count, s = radius(rng);
        pts.push_back({c.x + s * std::cos(a), c.y + s * std::sin(a), weight(rng)});
    }
    TrimCurve k;
    k.order = order;
    for (int i = 0; i < order - 1; ++i) pts.push_back(pts[std::size_t(i)]);
    k.points = pts;
    for (std::size_t i = 0; i < pts.size() + std::size_t(order); ++i) k.knots.push_back(double(i));
    return k;
}

int Disagreements(const std::vector<TrimLoop>& loops, std::mt19937_64& rng, int samples,
                  double margin, int* tested) {
    const nurbs::Trim trim(loops);
    const Reference ref(loops);
    std::uniform_real_distribution<double> uni(-0.1, 1.1);
    int bad = 0;
    *tested = 0;
    for (int i = 0; i < samples; ++i) {
        const glm::dvec2 q(uni(rng), uni(rng));
        double d;
        const bool want = ref.Inside(q, &d);
        if (d < margin) continue;  // within the reference polyline's own error
        ++*tested;
        if (trim.Inside(q.x, q.y) != want) ++bad;
    }
    return bad;
}

}  // namespace

TEST_CASE("nurbs.trim: a plate with a round and a square hole", "[nurbs][trim]") {
    std::vector<TrimLoop> loops(3);
    loops[0].curves.push_back(Polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}));
    loops[1].curves.push_back(Circle({0.3, 0.4}, 0.2));
    loops[2].curves.push_back(Polyline({{0.6, 0.6}, {0.6, 0.9}, {0.9, 0.9}}));
    loops[2].curves.push_back(Polyline({{0.9, 0.9}, {0.9, 0.6}, {0.6, 0.6}}));
    const nurbs::Trim trim(loops);
    CHECK(trim.Inside(0.05, 0.05));
    CHECK_FALSE(trim.Inside(0.3, 0.4));
    CHECK_FALSE(trim.Inside(0.3 + 0.199, 0.4));
    CHECK(trim.Inside(0.3 + 0.201, 0.4));
    CHECK_FALSE(trim.Inside(0.75, 0.75));
    CHECK(trim.Inside(0.95, 0.75));
    CHECK_FALSE(trim.Inside(1.01, 0.5));
    CHECK_FALSE(trim.Inside(-0.01, 0.5));
    // Through the circle's top and bottom extremes and a polygon vertex: counted once or twice.
    CHECK(trim.Inside(0.05, 0.6));
    CHECK(trim.Inside(0.05, 0.2));
    CHECK(trim.Inside(0.05, 0.9));
    std::mt19937_64 rng(77);
    int tested = 0;
    CHECK(Disagreements(loops, rng, 20000, 1e-6, &tested) == 0);
    CHECK(tested > 19000);
}

TEST_CASE("nurbs.trim: random rational loops of every order agree with a dense polyline",
          "[nurbs][trim]") {
    for (int seed = 0; seed < 24; ++seed) {
        std::mt19937_64 rng(9100 + seed);
        const int order = 2 + seed % 6;
        std::vector<TrimLoop> loops(2);
        loops[0].curves.push_back(Blob(rng, {0.5, 0.5}, 0.5, order, 7 + seed % 5));
        loops[1].curves.push_back(Blob(rng, {0.45, 0.55}, 0.15, order, 5));
        int tested = 0;
        INFO("seed " << seed << " order " << order);
        CHECK(Disagreements(loops, rng, 3000, 1e-4, &tested) == 0);
        CHECK(tested > 2500);
    }
}

TEST_CASE("nurbs.trim: gaps between curves are bridged and loops close", "[nurbs][trim]") {
    std::vector<TrimLoop> loops(1);
    // Three sides; the fourth is the bridge the trim adds from the last point to the first.
    loops[0].curves.push_back(Polyline({{0.2, 0.2}, {0.8, 0.2}}));
    loops[0].curves.push_back(Polyline({{0.8, 0.2 + 1e-9}, {0.8, 0.8}, {0.2, 0.8}}));
    const nurbs::Trim trim(loops);
    CHECK(trim.Inside(0.5, 0.5));
    CHECK(trim.Inside(0.21, 0.5));
    CHECK_FALSE(trim.Inside(0.19, 0.5));
    CHECK_FALSE(trim.Inside(0.5, 0.85));
}

TEST_CASE("nurbs.trim: a surface from a trimmed patch carries its region", "[nurbs][trim]") {
    scene::NurbsPatch p;
    p.orderU = p.orderV = 2;
    p.countU = p.countV = 2;
    p.knotsU = p.knotsV = {0, 0, 1, 1};
    p.points = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {1, 1, 0, 1}};
    const nurbs::Surface whole(p);
    CHECK(whole.TrimRegion() == nullptr);
    CHECK(whole.InTrim(0.5, 0.5));
    p.trimLoops.resize(1);
    p.trimLoops[0].curves.push_back(Circle({0.5, 0.5}, 0.25));
    const nurbs::Surface s(p);
    REQUIRE(s.TrimRegion() != nullptr);
    CHECK(s.InTrim(0.5, 0.5));
    CHECK_FALSE(s.InTrim(0.1, 0.1));
    CHECK_FALSE(s.InsertKnotU(0.3).InTrim(0.1, 0.1));  // same parameters, same region
}

TEST_CASE("nurbs.trim: a box said to be outside holds no point of the region", "[nurbs][trim]") {
    std::vector<TrimLoop> loops(3);
    loops[0].curves.push_back(Polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}));
    loops[1].curves.push_back(Circle({0.3, 0.4}, 0.2));
    loops[2].curves.push_back(
        Polyline({{0.6, 0.6}, {0.9, 0.6}, {0.9, 0.9}, {0.6, 0.9}, {0.6, 0.6}}));
    const nurbs::Trim trim(loops);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uni(-0.1, 1.1), size(0.001, 0.2);
    int outside = 0;
    for (int i = 0; i < 3000; ++i) {
        const glm::dvec2 lo(uni(rng), uni(rng)), hi = lo + glm::dvec2(size(rng), size(rng));
        if (!trim.BoxOutside(lo, hi)) continue;
        ++outside;
        for (int y = 0; y <= 8; ++y)
            for (int x = 0; x <= 8; ++x) {
                const glm::dvec2 q = lo + (hi - lo) * glm::dvec2(x / 8.0, y / 8.0);
                INFO("box " << lo.x << ", " << lo.y << " to " << hi.x << ", " << hi.y);
                REQUIRE_FALSE(trim.Inside(q.x, q.y));
            }
    }
    CHECK(outside > 200);
    // A box across the square hole's top edge (horizontal: crossed by no ray) is not outside.
    CHECK_FALSE(trim.BoxOutside({0.7, 0.85}, {0.8, 0.95}));
    CHECK(trim.BoxOutside({0.7, 0.7}, {0.8, 0.8}));
    CHECK(trim.BoxOutside({0.25, 0.35}, {0.35, 0.45}));
    CHECK_FALSE(trim.BoxOutside({0.05, 0.05}, {0.1, 0.1}));
}
