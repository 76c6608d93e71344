// Secondary rays that leave a NURBS hit (start_root.h): the start hint and any-hit must not
// change the answer, a proved box must hold no root the ray may report, and the clip kernel's
// exclusion (ClipQuery) drops exactly the boxes inside it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "renderer/methods/bezier_clip.h"
#include "renderer/methods/clip_method.h"
#include "renderer/methods/method_test_support.h"
#include "renderer/methods/piece_set.h"
#include "renderer/methods/ray_planes.h"
#include "renderer/methods/start_root.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;
using nsc::render::testing::Instance;
using nsc::render::testing::RandomUnit;

namespace {

double Diagonal(const nurbs::Surface& s) {
    return glm::length(s.HullBounds().Diagonal());
}

// --- The surfaces -------------------------------------------------------------------------

nurbs::Surface Bump(double innerZ) {
    return nurbs::Surface(nurbs::testing::BumpPatch(0.0, innerZ));
}

// The bump with random weights in [wMin, wMax] (log-uniform): rational, still gentle.
nurbs::Surface RationalBump(std::mt19937_64& rng, double innerZ, double wMin, double wMax) {
    scene::NurbsPatch p = nurbs::testing::BumpPatch(0.0, innerZ);
    std::uniform_real_distribution<double> lw(std::log(wMin), std::log(wMax));
    for (auto& q : p.points) q.w = std::exp(lw(rng));
    return nurbs::Surface(p);
}

// A U-shaped cubic profile that crosses itself, extruded along y: a ray leaving one arm can
// meet the other arm (or the same arm again) close by (clip_method_test.cpp's fold).
nurbs::Surface Fold() {
    std::vector<glm::dvec4> pts;
    const glm::dvec2 profile[4] = {{0, 1}, {3, -1.5}, {-3, -1.5}, {0.5, 1}};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) pts.emplace_back(profile[i].x, double(j), profile[i].y, 1.0);
    return nurbs::Surface(4, 2, 4, 2, {}, {}, pts);
}

// A bicubic B-spline of 3 x 3 spans: a gentle wave over [-1.5, 1.5]^2.
nurbs::Surface Wave(double amplitude) {
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) {
            const double x = -1.5 + 0.6 * i, y = -1.5 + 0.6 * j;
            pts.emplace_back(x, y, amplitude * std::sin(1.7 * x + 0.4) * std::cos(1.3 * y), 1.0);
        }
    const std::vector<double> k = {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
    return nurbs::Surface(4, 4, 6, 6, k, k, pts);
}

// Bilinear 66 x 66 net: 4225 pieces, over ClipMethod::kSubPieceBudget / 4, so a Build() that
// also sees it cannot split (Split() == 1). Far away from everything the tests shoot at.
nurbs::Surface Ballast() {
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 66; ++j)
        for (int i = 0; i < 66; ++i) pts.emplace_back(100.0 + i, 100.0 + j, 100.0, 1.0);
    return nurbs::Surface(2, 2, 66, 66, {}, {}, pts);
}

// The stability suite's graded patch: flat, weights 10^(-3+2i) along u (clip_method_test.cpp).
nurbs::Surface Graded() {
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            pts.emplace_back(0.9 + 0.45 * i, 0.05 * j, -0.7 + 0.5 * j, std::pow(10.0, -3 + 2 * i));
    return nurbs::Surface(4, 4, 4, 4, {}, {}, pts);
}

// The bump far from the object-space origin (rounding in t grows with the coordinates).
nurbs::Surface FarBump() {
    scene::NurbsPatch p = nurbs::testing::BumpPatch(0.0, 0.5);
    for (auto& q : p.points) q += glm::dvec4(3e4, -2e4, 1e4, 0);
    return nurbs::Surface(p);
}

// Degree-1 directions: a bilinear saddle and a ruled (linear x quadratic) rational sheet.
nurbs::Surface Saddle() {
    const std::vector<glm::dvec4> pts = {
        {-1, -1, 0.6, 1}, {1, -1, -0.6, 1}, {-1, 1, -0.6, 1}, {1, 1, 0.6, 1}};
    return nurbs::Surface(2, 2, 2, 2, {}, {}, pts);
}

nurbs::Surface Ruled() {
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 2; ++i)
            pts.emplace_back(-1 + 2.0 * i, -1 + j, j == 1 ? 1.2 : 0.0, j == 1 ? 0.7 : 1.0);
    return nurbs::Surface(2, 3, 2, 3, {}, {}, pts);
}

// A 150-degree circular arc of radius 1 (rational quadratic), extruded along z: a ray leaving
// its concave side at angle phi to the tangent meets the same piece again 2 phi further on.
nurbs::Surface Arc() {
    const double half = 75.0 * 3.141592653589793 / 180, w = std::cos(half);
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 2; ++j) {
        pts.emplace_back(std::cos(half), -std::sin(half), j, 1.0);
        pts.emplace_back(1 / w, 0.0, j, w);
        pts.emplace_back(std::cos(half), std::sin(half), j, 1.0);
    }
    return nurbs::Surface(3, 2, 3, 2, {}, {}, pts);
}

struct Named {
    std::string name;
    nurbs::Surface surface;
};

std::vector<Named> Surfaces(std::mt19937_64& rng) {
    std::vector<Named> out;
    out.push_back({"bump 0.4", Bump(0.4)});
    out.push_back({"bump -0.9", Bump(-0.9)});
    out.push_back({"rational bump", RationalBump(rng, 0.6, 0.2, 5.0)});
    out.push_back({"random rational bicubic",
                   nurbs::testing::RandomSurface(rng, 4, 4, 4, 4, true, 0.2, 5.0)});
    out.push_back({"random rational 3x3 spans",
                   nurbs::testing::RandomSurface(rng, 4, 3, 6, 5, true, 0.2, 5.0)});
    out.push_back({"sphere", nurbs::MakeSphere(1.3)});
    out.push_back({"torus", nurbs::MakeTorus(2.0, 0.6)});
    out.push_back({"fold", Fold()});
    out.push_back({"wave 3x3 spans", Wave(0.35)});
    out.push_back({"graded weights 1e-3..1e3", Graded()});
    out.push_back({"far bump", FarBump()});
    out.push_back({"bilinear saddle", Saddle()});
    out.push_back({"ruled rational", Ruled()});
    nurbs::Surface ranged = nurbs::testing::RandomSurface(rng, 4, 4, 6, 6, true, 0.5, 2.0);
    const glm::dvec2 ud = ranged.UDomain(), vd = ranged.VDomain();
    ranged.SetRange({ud.x + 0.23 * (ud.y - ud.x), ud.x + 0.81 * (ud.y - ud.x)},
                    {vd.x + 0.07 * (vd.y - vd.x), vd.x + 0.66 * (vd.y - vd.x)});
    out.push_back({"range-restricted rational", std::move(ranged)});
    return out;
}

// --- Rays leaving a surface point ---------------------------------------------------------

enum class Leaving { Any, Out, NearTangent, Tangent };

// A unit direction at a point with unit normal n.
glm::dvec3 Direction(std::mt19937_64& rng, const glm::dvec3& n, Leaving kind) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t1 = glm::normalize(glm::cross(n, a)), t2 = glm::cross(n, t1);
    const double phi = 6.283185307179586 * uni(rng);
    const glm::dvec3 tangent = std::cos(phi) * t1 + std::sin(phi) * t2;
    switch (kind) {
        case Leaving::Any:
            return RandomUnit(rng);
        case Leaving::Out: {
            const glm::dvec3 d = RandomUnit(rng);
            return glm::dot(d, n) < 0 ? d - 2 * glm::dot(d, n) * n : d;
        }
        case Leaving::NearTangent: {
            const double e = std::pow(10.0, -6 + 4 * uni(rng)) * (uni(rng) < 0.5 ? -1 : 1);
            return glm::normalize(tangent + e * n);
        }
        case Leaving::Tangent:
            return tangent;
    }
    return tangent;
}

// The renderer's OffsetOrigin: off the surface by `offset` along n, to the side d points to.
glm::dvec3 Offset(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& d, double offset) {
    return p + (glm::dot(n, d) >= 0 ? 1.0 : -1.0) * offset * n;
}

bool SameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

glm::dmat4 RandomAffine(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = (c == r ? 1.5 : 0.0) + 0.4 * uni(rng);
    m[3] = glm::dvec4(3 * uni(rng), 3 * uni(rng), 3 * uni(rng), 1.0);
    return m;
}

// A ClipMethod over one instance: split as Build() chooses (4 x 4 for one small surface), or,
// with ballast, unsplit (the budget is exceeded).
struct Clip {
    nurbs::Surface ballast;
    std::vector<NurbsInstance> instances;
    ClipMethod method;
    Clip(const NurbsInstance& inst, bool unsplit, ClipOptions options = {}) : method(options) {
        instances.push_back(inst);
        if (unsplit) {
            ballast = Ballast();
            instances.push_back(Instance(ballast));
            instances.back().instanceIndex = 1;
        }
        method.Build(instances);
    }
};

}  // namespace

TEST_CASE("start hint and any-hit give the same answers as Intersect",
          "[methods][clip][start_root]") {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    int rays = 0, found = 0, bitIdentical = 0, anyHitNotNearest = 0;
    std::uint64_t proved = 0;
    double worstRel = 0;
    for (const Named& named : Surfaces(rng)) {
        for (int variant = 0; variant < 2; ++variant) {
            const bool unsplit = variant == 1;
            const glm::dmat4 m = variant == 0 ? glm::dmat4(1.0) : RandomAffine(rng);
            const nurbs::Surface& s = named.surface;
            const NurbsInstance inst = Instance(s, 0, m);
            Clip clip(inst, unsplit);
            REQUIRE(clip.method.Split() == (unsplit ? 1 : 4));
            const double diag = Diagonal(s);
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            MethodCounters counters, secondaryCounters;
            const PieceSet grid(s, clip.method.Split());  // the grid clipping walks
            for (int i = 0; i < 200; ++i) {
                glm::dvec2 uv(ur.x + uni(rng) * (ur.y - ur.x), vr.x + uni(rng) * (vr.y - vr.x));
                // Some starts on a piece border (the start root may then lie on the piece
                // FindPiece does not pick) or a corner.
                const nurbs::BezierPatch& cell = grid.Piece(grid.FindPiece(uv.x, uv.y));
                if (i % 7 == 5) uv.x = uni(rng) < 0.5 ? cell.u0 : cell.u1;
                if (i % 11 == 6) uv.y = uni(rng) < 0.5 ? cell.v0 : cell.v1;
                const glm::dvec3 p = s.Evaluate(uv.x, uv.y), n = s.Normal(uv.x, uv.y);
                const Leaving kind = Leaving(i % 4);
                const glm::dvec3 d = Direction(rng, n, kind);
                // The renderer's bound (5e-7 of the diagonal), sometimes far less or more.
                const double offset = 5e-7 * diag * (i % 5 == 3 ? 1e-4 : i % 5 == 4 ? 100.0 : 1.0);
                const glm::dvec3 o = Offset(p, n, d, offset);
                // In the world (the affine map keeps the origin on d's side of the surface).
                const WorldRay ray{glm::dvec3(m * glm::dvec4(o, 1.0)),
                                   glm::dvec3(m * glm::dvec4(d, 0.0))};
                const double tMax = i % 3 == 2 ? (0.05 + 2 * uni(rng)) * diag : HUGE_VAL;
                INFO(named.name << (unsplit ? " unsplit" : " split") << " ray " << i << " uv "
                                << uv.x << " " << uv.y << " o " << o.x << " " << o.y << " " << o.z
                                << " d " << d.x << " " << d.y << " " << d.z << " tMax " << tMax);
                NurbsHit plain, hinted, any;
                const bool a = clip.method.Intersect(inst, ray, 0.0, tMax, &plain, counters);
                const bool b = clip.method.IntersectSecondary(inst, ray, 0.0, tMax, &uv, false,
                                                              &hinted, secondaryCounters);
                const bool c = clip.method.IntersectSecondary(inst, ray, 0.0, tMax, &uv, true, &any,
                                                              secondaryCounters);
                ++rays;
                REQUIRE(a == b);
                REQUIRE(a == c);
                if (!a) continue;
                ++found;
                const double rel =
                    std::abs(plain.t - hinted.t) / std::max(std::abs(plain.t), 1e-300);
                worstRel = std::max(worstRel, rel);
                CHECK(rel <= 1e-9);
                if (SameBits(plain.t, hinted.t) && SameBits(plain.uv.x, hinted.uv.x) &&
                    SameBits(plain.uv.y, hinted.uv.y))
                    ++bitIdentical;
                // Any-hit: a genuine root in range, never nearer than the nearest.
                CHECK(any.t > 0.0);
                CHECK(any.t < tMax);
                CHECK(any.t >= plain.t);
                if (any.t != plain.t) ++anyHitNotNearest;
                const glm::dvec3 onRay = o + any.t * d;  // t is the same in object space
                CHECK(glm::length(s.Evaluate(any.uv.x, any.uv.y) - onRay) <= 1e-8 * diag);
            }
            CHECK(counters["clip.start_roots_proved"] == 0);
            proved += secondaryCounters["clip.start_roots_proved"];
            // Fewer boxes per piece: never exhausted where the plain clip was not.
            CHECK(secondaryCounters["clip.exhausted"] <= 2 * counters["clip.exhausted"]);
        }
    }
    INFO("rays " << rays << " found " << found << " bit-identical " << bitIdentical << " worst rel "
                 << worstRel << " proved " << proved << " any-hit not nearest "
                 << anyHitNotNearest);
    // The hint changes which boxes are clipped, never the remaining ones: the same roots bit
    // for bit (a difference would come only from the de-duplication or the step budget).
    CHECK(bitIdentical == found);
    CHECK(found > rays / 4);
    CHECK(proved > std::uint64_t(rays) / 2);  // two hinted calls per ray
    CHECK(anyHitNotNearest > 0);              // the folds, torus and sphere have several roots
}

namespace {

// Roots of the ray on a piece with t >= tMin inside the piece-local box [s0,s1]x[r0,r1], found
// two ways: tight clipping without a query, and Newton from a grid of starts in the box.
struct Hidden {
    int clipRoots = 0, newtonRoots = 0;
    bool startRootInside = false;  ///< clip saw a root with t < tMin in the box (the start)
    double gap = HUGE_VAL;         ///< local distance from the box to the nearest such root outside
};

Hidden RootsInBox(const nurbs::BezierPatch& piece, const glm::dvec2* net, const RayPlanes& planes,
                  const ClipQuery& box, double tMin) {
    Hidden h;
    auto inside = [&](double s, double r) {
        return s >= box.exS0 && s <= box.exS1 && r >= box.exR0 && r <= box.exR1;
    };
    ClipOptions tight;
    tight.paramTolerance = 1e-11;
    tight.maxSteps = 20000;
    ClipRoot roots[32];
    ClipStats stats;
    const int n = ClipPieceRoots(piece, net, planes, tight, roots, 32, &stats);
    for (int k = 0; k < n; ++k) {
        const double s = (roots[k].u - piece.u0) / (piece.u1 - piece.u0);
        const double r = (roots[k].v - piece.v0) / (piece.v1 - piece.v0);
        if (!inside(s, r)) {
            if (roots[k].t >= tMin)
                h.gap = std::min(
                    h.gap, std::max({box.exS0 - s, s - box.exS1, box.exR0 - r, r - box.exR1}));
            continue;
        }
        if (roots[k].t >= tMin)
            ++h.clipRoots;
        else
            h.startRootInside = true;
    }
    double geomScale = 0;
    glm::dvec2 weightNet[nurbs::kMaxOrder * nurbs::kMaxOrder];
    for (std::size_t k = 0; k < piece.points.size(); ++k) {
        weightNet[k] = {piece.points[k].w, 0.0};
        geomScale = std::max(geomScale,
                             std::max(std::abs(net[k].x), std::abs(net[k].y)) / piece.points[k].w);
    }
    for (int a = 0; a < 7; ++a)
        for (int b = 0; b < 7; ++b) {
            double s = box.exS0 + (a + 0.5) / 7 * (box.exS1 - box.exS0);
            double r = box.exR0 + (b + 0.5) / 7 * (box.exR1 - box.exR0);
            int it = 0;
            if (!NewtonOnNet(net, piece.degreeU, piece.degreeV, &s, &r, 1e-12 * geomScale, 30, 0.0,
                             &it, weightNet) ||
                !inside(s, r))
                continue;
            const glm::dvec4 hp = piece.EvaluateHomogeneous(piece.u0 + s * (piece.u1 - piece.u0),
                                                            piece.v0 + r * (piece.v1 - piece.v0));
            if (planes.ParameterOf(glm::dvec3(hp) / hp.w) >= tMin) ++h.newtonRoots;
        }
    return h;
}

struct ProofCase {
    bool proved = false;
    bool forwardRootNear = false;  ///< a root with t >= tMin within 1/16 (local) of the start
    double gap = HUGE_VAL;         ///< proved: from the box to the nearest root with t >= tMin
};

// Shoots the ray from the surface point at uv on `set`'s piece and checks a proof's box.
ProofCase ProveAndVerify(const PieceSet& set, const glm::dvec2& uv, const glm::dvec3& o,
                         const glm::dvec3& d, double tMin) {
    ProofCase out;
    const int k = set.FindPiece(uv.x, uv.y);
    REQUIRE(k >= 0);
    const nurbs::BezierPatch& piece = set.Piece(k);
    const RayPlanes planes(o, d);
    glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
    ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
    const double s0 = (uv.x - piece.u0) / (piece.u1 - piece.u0),
                 r0 = (uv.y - piece.v0) / (piece.v1 - piece.v0);
    ClipQuery q;
    out.proved = ProveStartRoot(piece, net, planes, s0, r0, tMin, &q);
    // ProveStartRoot's smallest box reaches 1/16 from the start root on every side (less a
    // margin for the offset between the start and its root): a forward root there forbids a proof.
    constexpr double kNear = 0.99 / 16;
    ClipQuery near;
    near.exS0 = s0 - kNear, near.exS1 = s0 + kNear, near.exR0 = r0 - kNear, near.exR1 = r0 + kNear;
    const Hidden around = RootsInBox(piece, net, planes, near, tMin);
    out.forwardRootNear = around.clipRoots > 0 || around.newtonRoots > 0;
    if (!out.proved) {
        CHECK(q.exS0 > q.exS1);  // untouched
        return out;
    }
    CHECK(0.0 <= q.exS0);
    CHECK(q.exS0 < q.exS1);
    CHECK(q.exS1 <= 1.0);
    CHECK(0.0 <= q.exR0);
    CHECK(q.exR0 < q.exR1);
    CHECK(q.exR1 <= 1.0);
    const Hidden h = RootsInBox(piece, net, planes, q, tMin);
    INFO("box [" << q.exS0 << ", " << q.exS1 << "] x [" << q.exR0 << ", " << q.exR1 << "] start "
                 << s0 << " " << r0 << " piece " << k);
    CHECK(h.clipRoots == 0);
    CHECK(h.newtonRoots == 0);
    CHECK(h.startRootInside);
    out.gap = h.gap;
    return out;
}

}  // namespace

TEST_CASE("ProveStartRoot: a proved box holds no root the ray may report",
          "[methods][clip][start_root]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> uni(0.0, 1.0);

    SECTION("gently curved bicubic patches: proves most non-grazing starts") {
        int cases = 0, proved = 0;
        for (int trial = 0; trial < 8; ++trial) {
            const nurbs::Surface s = Bump((trial % 2 ? -1 : 1) * (0.1 + 0.3 * uni(rng)));
            const double diag = Diagonal(s);
            for (int split : {1, 4}) {
                const PieceSet set(s, split);
                for (int i = 0; i < 40; ++i) {
                    const glm::dvec2 uv(uni(rng), uni(rng));
                    const glm::dvec3 p = s.Evaluate(uv.x, uv.y), n = s.Normal(uv.x, uv.y);
                    glm::dvec3 d;
                    do d = Direction(rng, n, Leaving::Any);
                    while (std::abs(glm::dot(d, n)) < 0.3);
                    const glm::dvec3 o = Offset(p, n, d, 5e-7 * diag);
                    INFO("trial " << trial << " split " << split << " ray " << i << " uv " << uv.x
                                  << " " << uv.y << " d " << d.x << " " << d.y << " " << d.z);
                    const ProofCase c = ProveAndVerify(set, uv, o, d, 0.0);
                    ++cases;
                    proved += c.proved;
                }
            }
        }
        INFO("proved " << proved << " of " << cases);
        CHECK(proved > cases / 2);
    }

    SECTION("every surface and direction: sound, and false when a forward root is near") {
        int cases = 0, proved = 0, nearForward = 0;
        for (const Named& named : Surfaces(rng)) {
            const nurbs::Surface& s = named.surface;
            const double diag = Diagonal(s);
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            for (int split : {1, 2, 4}) {
                const PieceSet set(s, split);
                for (int i = 0; i < 40; ++i) {
                    const glm::dvec2 uv(ur.x + uni(rng) * (ur.y - ur.x),
                                        vr.x + uni(rng) * (vr.y - vr.x));
                    const glm::dvec3 p = s.Evaluate(uv.x, uv.y), n = s.Normal(uv.x, uv.y);
                    const glm::dvec3 d = Direction(rng, n, Leaving(i % 4));
                    const glm::dvec3 o = Offset(p, n, d, 5e-7 * diag);
                    // Mostly the renderer's tMin = 0; sometimes a later one (a shadow walk's).
                    const double tMin = i % 5 == 4 ? 0.01 * diag * uni(rng) : 0.0;
                    INFO(named.name << " split " << split << " ray " << i << " uv " << uv.x << " "
                                    << uv.y << " d " << d.x << " " << d.y << " " << d.z << " tMin "
                                    << tMin);
                    const ProofCase c = ProveAndVerify(set, uv, o, d, tMin);
                    ++cases;
                    proved += c.proved;
                    if (c.forwardRootNear) {
                        ++nearForward;
                        CHECK_FALSE(c.proved);
                    }
                }
            }
        }
        INFO("proved " << proved << " of " << cases << ", forward root near " << nearForward);
        CHECK(proved > cases / 8);  // curved and wild surfaces too: less often
        CHECK(nearForward > 10);
    }

    SECTION("concave arc: proofs close beside a forward root on the same piece") {
        // The box must stop short of the other crossing: count proofs that do so by little,
        // so a box drawn larger than proved would be caught.
        const nurbs::Surface s = Arc();
        const double diag = Diagonal(s);
        int close = 0, proved = 0;
        for (int split : {1, 2}) {
            const PieceSet set(s, split);
            for (int i = 0; i < 150; ++i) {
                const glm::dvec2 uv(uni(rng), 0.1 + 0.8 * uni(rng));
                const glm::dvec3 p = s.Evaluate(uv.x, uv.y), n = s.Normal(uv.x, uv.y);
                // Into the concave side (towards the axis) at 3..25 degrees to the surface.
                const glm::dvec3 inward = glm::dot(n, p) > 0 ? -n : n;
                const glm::dvec3 along = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), n));
                const double phi = (3 + 22 * uni(rng)) * 3.141592653589793 / 180;
                const glm::dvec3 d = glm::normalize(
                    std::sin(phi) * inward + std::cos(phi) * (uni(rng) < 0.5 ? 1.0 : -1.0) * along +
                    glm::dvec3(0, 0, 0.3 * (uni(rng) - 0.5)));
                const glm::dvec3 o = Offset(p, n, d, 5e-7 * diag);
                INFO("split " << split << " ray " << i << " uv " << uv.x << " " << uv.y << " d "
                              << d.x << " " << d.y << " " << d.z);
                const ProofCase c = ProveAndVerify(set, uv, o, d, 0.0);
                proved += c.proved;
                if (c.proved && c.gap < 0.15) ++close;
            }
        }
        INFO("proved " << proved << ", within 0.15 of a forward root " << close);
        CHECK(close > 5);
    }

    SECTION("grazing: a ray leaving tangentially where the surface bends towards it") {
        // A tangent ray offset to +n meets the surface again at t ~ +-sqrt(2 offset / k) where
        // the surface curves towards +n (a bump and a dip, so either sign of the normal): two
        // roots far closer than any box the proof tries, so it must fail.
        int concave = 0;
        for (double inner : {0.6, -0.6}) {
            const nurbs::Surface s = Bump(inner);
            const double diag = Diagonal(s);
            for (int split : {1, 4}) {
                const PieceSet set(s, split);
                for (int i = 0; i < 30; ++i) {
                    const glm::dvec2 uv(0.3 + 0.4 * uni(rng), 0.3 + 0.4 * uni(rng));
                    const glm::dvec3 p = s.Evaluate(uv.x, uv.y), n = s.Normal(uv.x, uv.y);
                    const glm::dvec3 d = Direction(rng, n, Leaving::Tangent);
                    const glm::dvec3 o = Offset(p, n, d, 5e-7 * diag);
                    INFO("inner " << inner << " split " << split << " ray " << i);
                    const ProofCase c = ProveAndVerify(set, uv, o, d, 0.0);
                    if (c.forwardRootNear) {
                        ++concave;
                        CHECK_FALSE(c.proved);
                    }
                }
            }
        }
        CHECK(concave > 20);
    }

    SECTION("origin on the wrong side: the start root is in range") {
        int cases = 0;
        for (const Named& named : Surfaces(rng)) {
            const nurbs::Surface& s = named.surface;
            const double diag = Diagonal(s);
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            const PieceSet set(s, 4);
            for (int i = 0; i < 20; ++i) {
                const glm::dvec2 uv(ur.x + uni(rng) * (ur.y - ur.x),
                                    vr.x + uni(rng) * (vr.y - vr.x));
                const glm::dvec3 p = s.Evaluate(uv.x, uv.y), n = s.Normal(uv.x, uv.y);
                glm::dvec3 d;
                do d = Direction(rng, n, Leaving::Any);
                while (std::abs(glm::dot(d, n)) < 0.2);
                const glm::dvec3 o = Offset(p, n, -d, 5e-7 * diag);  // behind the surface
                INFO(named.name << " ray " << i << " uv " << uv.x << " " << uv.y);
                const ProofCase c = ProveAndVerify(set, uv, o, d, 0.0);
                CHECK(c.forwardRootNear);
                CHECK_FALSE(c.proved);
                ++cases;
            }
        }
        CHECK(cases > 100);
    }

    SECTION("degenerate pieces are never proved") {
        const RayPlanes planes(glm::dvec3(0.2, 0.3, -2), glm::dvec3(0, 0, 1));
        auto tryPiece = [&](const nurbs::BezierPatch& piece) {
            glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
            ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
            ClipQuery q;
            return ProveStartRoot(piece, net, planes, 0.5, 0.5, 0.0, &q);
        };
        nurbs::BezierPatch point;  // every control point the same: no Jacobian at all
        point.points.assign(16, glm::dvec4(0.2, 0.3, -3, 1));
        CHECK_FALSE(tryPiece(point));
        nurbs::BezierPatch curve;  // every row the same: a curve through the ray
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) curve.points.emplace_back(-1 + 0.4 * i + 0.2, 0.3, -3, 1);
        CHECK_FALSE(tryPiece(curve));
        nurbs::BezierPatch flat;  // degree 0 in u
        flat.degreeU = 0;
        for (int j = 0; j < 4; ++j) flat.points.emplace_back(0.2, -1 + 0.4 * j + 0.3, -3, 1);
        CHECK_FALSE(tryPiece(flat));
        nurbs::BezierPatch badWeight;  // a plane at z = -3 (proved when healthy) with w = 0
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                badWeight.points.emplace_back(-1 + 2.0 * i / 3 + 0.2, -1 + 2.0 * j / 3 + 0.3, -3,
                                              1);
        CHECK(tryPiece(badWeight));
        badWeight.points[5] = glm::dvec4(0.0);
        CHECK_FALSE(tryPiece(badWeight));
    }
}

TEST_CASE("clip kernel: the exclusion box drops exactly the boxes inside it",
          "[methods][clip][start_root]") {
    std::mt19937_64 rng(5150);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    int withRoots = 0, partialChecked = 0;
    for (int trial = 0; trial < 30; ++trial) {
        const nurbs::Surface s =
            trial % 3 == 0   ? Fold()
            : trial % 3 == 1 ? nurbs::testing::RandomSurface(rng, 4, 4, 4, 4, true, 0.2, 5.0)
                             : nurbs::testing::RandomSurface(rng, 3, 4, 3, 4, true, 1, 1);
        const PieceSet set(s);
        const nurbs::BezierPatch& piece = set.Piece(0);
        for (int i = 0; i < 10; ++i) {
            // Through a surface point, so there is at least one root.
            const double u = piece.u0 + uni(rng) * (piece.u1 - piece.u0);
            const double v = piece.v0 + uni(rng) * (piece.v1 - piece.v0);
            const glm::dvec3 target = s.Evaluate(u, v), o = target + 4.0 * RandomUnit(rng);
            const RayPlanes planes(o, target - o);
            glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
            ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
            const ClipOptions options;
            ClipRoot plain[32], with[32];
            ClipStats plainStats, withStats;
            const int n = ClipPieceRoots(piece, net, planes, options, plain, 32, &plainStats);
            REQUIRE(n >= 1);
            ++withRoots;
            INFO("trial " << trial << " ray " << i);

            ClipQuery all;
            all.exS0 = 0, all.exS1 = 1, all.exR0 = 0, all.exR1 = 1;
            ClipStats allStats;
            CHECK(ClipPieceRoots(piece, net, planes, options, with, 32, &allStats, &all) == 0);
            CHECK(allStats.steps == 0);
            CHECK(allStats.roots == 0);

            const ClipQuery none;  // exS0 > exS1: empty
            REQUIRE(none.exS0 > none.exS1);
            const int m = ClipPieceRoots(piece, net, planes, options, with, 32, &withStats, &none);
            REQUIRE(m == n);
            CHECK(withStats.steps == plainStats.steps);
            CHECK(withStats.exhausted == plainStats.exhausted);
            for (int k = 0; k < n; ++k) {
                CHECK(SameBits(with[k].u, plain[k].u));
                CHECK(SameBits(with[k].v, plain[k].v));
                CHECK(SameBits(with[k].t, plain[k].t));
                CHECK(SameBits(with[k].distance, plain[k].distance));
            }

            // A random box: roots well outside it are found as before (bit for bit), none
            // reported lies strictly inside it, and it never costs steps.
            ClipQuery box;
            box.exS0 = 0.6 * uni(rng), box.exS1 = box.exS0 + 0.4 * uni(rng);
            box.exR0 = 0.6 * uni(rng), box.exR1 = box.exR0 + 0.4 * uni(rng);
            ClipStats boxStats;
            const int b = ClipPieceRoots(piece, net, planes, options, with, 32, &boxStats, &box);
            CHECK(boxStats.steps <= plainStats.steps);
            auto local = [&](const ClipRoot& r) {
                return glm::dvec2((r.u - piece.u0) / (piece.u1 - piece.u0),
                                  (r.v - piece.v0) / (piece.v1 - piece.v0));
            };
            const double margin = 1e-5;
            for (int k = 0; k < n; ++k) {
                const glm::dvec2 l = local(plain[k]);
                const bool wellOutside = l.x < box.exS0 - margin || l.x > box.exS1 + margin ||
                                         l.y < box.exR0 - margin || l.y > box.exR1 + margin;
                if (!wellOutside) continue;
                ++partialChecked;
                bool seen = false;
                for (int j = 0; j < b; ++j)
                    seen = seen ||
                           (SameBits(with[j].u, plain[k].u) && SameBits(with[j].v, plain[k].v) &&
                            SameBits(with[j].t, plain[k].t));
                CHECK(seen);
            }
            for (int j = 0; j < b; ++j) {
                const glm::dvec2 l = local(with[j]);
                CHECK_FALSE((l.x > box.exS0 + margin && l.x < box.exS1 - margin &&
                             l.y > box.exR0 + margin && l.y < box.exR1 - margin));
            }

            // Any-hit: stops at the first root in (tMin, tMax), after the same roots as before.
            ClipQuery first;
            first.stopAtFirst = true;
            first.tMin = 0, first.tMax = HUGE_VAL;
            ClipStats firstStats;
            const int f =
                ClipPieceRoots(piece, net, planes, options, with, 32, &firstStats, &first);
            bool anyInRange = false;
            for (int k = 0; k < n; ++k) anyInRange = anyInRange || (plain[k].t > 0);
            if (anyInRange) {
                REQUIRE(f >= 1);
                CHECK(with[f - 1].t > 0);
                for (int k = 0; k + 1 < f; ++k) CHECK_FALSE(with[k].t > 0);
                for (int k = 0; k < f; ++k) CHECK(SameBits(with[k].t, plain[k].t));
                CHECK(firstStats.steps <= plainStats.steps);
            } else {
                CHECK(f == n);
            }
        }
    }
    CHECK(withRoots == 300);
    CHECK(partialChecked > 50);
}
