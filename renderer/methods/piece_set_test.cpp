// PieceSet with split: the sub-pieces are the surface, exactly; the grid finds them; clipping
// over split pieces answers as over whole ones.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/method_test_support.h"
#include "renderer/methods/piece_set.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;
using nsc::render::testing::Instance;
using nsc::render::testing::RandomUnit;

namespace {

struct Named {
    std::string name;
    nurbs::Surface surface;
};

std::vector<Named> Surfaces(std::mt19937_64& rng) {
    std::vector<Named> out;
    out.push_back({"bump", nurbs::Surface(nurbs::testing::BumpPatch(0.0, 0.5))});
    out.push_back({"random rational 4x4 order 4x3",
                   nurbs::testing::RandomSurface(rng, 4, 3, 7, 5, true, 0.2, 5.0)});
    out.push_back(
        {"random unclamped", nurbs::testing::RandomSurface(rng, 3, 4, 6, 6, false, 0.5, 2.0)});
    out.push_back({"sphere", nurbs::MakeSphere(1.3)});
    out.push_back({"torus", nurbs::MakeTorus(2.0, 0.6)});
    nurbs::Surface ranged = nurbs::testing::RandomSurface(rng, 4, 4, 7, 7, true, 1, 1);
    const glm::dvec2 ud = ranged.UDomain(), vd = ranged.VDomain();
    ranged.SetRange({ud.x + 0.23 * (ud.y - ud.x), ud.x + 0.81 * (ud.y - ud.x)},
                    {vd.x + 0.07 * (vd.y - vd.x), vd.x + 0.66 * (vd.y - vd.x)});
    out.push_back({"range-restricted", std::move(ranged)});
    return out;
}

bool Contains(const nurbs::Bounds3& outer, const nurbs::Bounds3& inner, double eps) {
    for (int a = 0; a < 3; ++a)
        if (inner.lo[a] < outer.lo[a] - eps || inner.hi[a] > outer.hi[a] + eps) return false;
    return true;
}

// Bilinear 66 x 66 net far away: 4225 pieces, over ClipMethod::kSubPieceBudget / 4, so a
// Build() that also sees it does not split.
nurbs::Surface Ballast() {
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 66; ++j)
        for (int i = 0; i < 66; ++i) pts.emplace_back(100.0 + i, 100.0 + j, 100.0, 1.0);
    return nurbs::Surface(2, 2, 66, 66, {}, {}, pts);
}

}  // namespace

TEST_CASE("PieceSet split: sub-pieces are the surface, found by parameter", "[methods][pieces]") {
    std::mt19937_64 rng(404);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (const Named& named : Surfaces(rng)) {
        const nurbs::Surface& s = named.surface;
        const PieceSet whole(s);
        REQUIRE(whole.PieceCount() > 0);
        if (named.name == "sphere" || named.name == "torus") CHECK(whole.ClosedU());  // not vacuous
        if (named.name == "torus") CHECK(whole.ClosedV());
        const double diag = glm::length(s.HullBounds().Diagonal());
        for (int split = 1; split <= 4; ++split) {
            INFO(named.name << " split " << split);
            const PieceSet set(s, split);
            REQUIRE(set.PieceCount() == split * split * whole.PieceCount());
            CHECK(set.PiecesU() == split * whole.PiecesU());
            CHECK(set.PiecesV() == split * whole.PiecesV());
            CHECK(set.ClosedU() == whole.ClosedU());
            CHECK(set.ClosedV() == whole.ClosedV());
            // Sub-hulls lie in their parents' hulls: the bounds shrink or stay, and still hold
            // the surface (checked below point by point).
            CHECK(Contains(whole.Bounds(), set.Bounds(), 1e-12 * (1 + diag)));
            CHECK(set.Diagonal() <= whole.Diagonal() * (1 + 1e-12));
            if (split == 1) {
                CHECK(set.Bounds().lo == whole.Bounds().lo);
                CHECK(set.Bounds().hi == whole.Bounds().hi);
            }
            // Grid order and tiling: piece (iu, iv) at iu + iv * PiecesU(), neighbours share edges.
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            for (int iv = 0; iv < set.PiecesV(); ++iv)
                for (int iu = 0; iu < set.PiecesU(); ++iu) {
                    const nurbs::BezierPatch& p = set.Piece(iu + iv * set.PiecesU());
                    CHECK(p.u0 < p.u1);
                    CHECK(p.v0 < p.v1);
                    if (iu == 0) CHECK(p.u0 == ur.x);
                    if (iv == 0) CHECK(p.v0 == vr.x);
                    if (iu + 1 == set.PiecesU()) CHECK(p.u1 == ur.y);
                    if (iv + 1 == set.PiecesV()) CHECK(p.v1 == vr.y);
                    if (iu > 0) CHECK(set.Piece(iu - 1 + iv * set.PiecesU()).u1 == p.u0);
                    if (iv > 0) CHECK(set.Piece(iu + (iv - 1) * set.PiecesU()).v1 == p.v0);
                    CHECK(p.degreeU == s.DegreeU());
                    CHECK(p.degreeV == s.DegreeV());
                    double wMin = HUGE_VAL;
                    for (const auto& q : p.points) wMin = std::min(wMin, q.w);
                    CHECK(set.MinWeight(iu + iv * set.PiecesU()) == wMin);
                    CHECK(wMin > 0);
                }
            // Every sub-piece at random local (s, r) is the surface at the mapped parameters.
            for (int k = 0; k < set.PieceCount(); ++k) {
                const nurbs::BezierPatch& p = set.Piece(k);
                for (int i = 0; i < 4; ++i) {
                    const double u = p.u0 + uni(rng) * (p.u1 - p.u0),
                                 v = p.v0 + uni(rng) * (p.v1 - p.v0);
                    const glm::dvec3 a = p.Evaluate(u, v), b = s.Evaluate(u, v);
                    CHECK(glm::length(a - b) <= 1e-12 * (1 + glm::length(b) + diag));
                    CHECK(Contains(set.Bounds(), nurbs::Bounds3{b, b}, 1e-12 * (1 + diag)));
                }
            }
            // FindPiece: a piece whose closed intervals hold (u, v); the range ends and the
            // breaks themselves included.
            for (int i = 0; i < 300; ++i) {
                double u = ur.x + uni(rng) * (ur.y - ur.x), v = vr.x + uni(rng) * (vr.y - vr.x);
                if (i % 10 == 0) u = ur.y;
                if (i % 10 == 1) v = vr.x;
                if (i % 10 == 2) u = set.Piece(int(uni(rng) * set.PieceCount())).u0;
                if (i % 10 == 3) v = set.Piece(int(uni(rng) * set.PieceCount())).v1;
                const int k = set.FindPiece(u, v);
                INFO("u v " << u << " " << v);
                REQUIRE(k >= 0);
                REQUIRE(k < set.PieceCount());
                const nurbs::BezierPatch& p = set.Piece(k);
                CHECK(u >= p.u0);
                CHECK(u <= p.u1);
                CHECK(v >= p.v0);
                CHECK(v <= p.v1);
                // The split grid refines the whole one: the same point's whole piece holds it.
                const nurbs::BezierPatch& parent = whole.Piece(whole.FindPiece(u, v));
                CHECK(parent.u0 <= p.u0);
                CHECK(p.u1 <= parent.u1);
            }
            CHECK(set.FindPiece(ur.x - 1e-9 * (1 + std::abs(ur.x)), vr.x) == -1);
            CHECK(set.FindPiece(ur.x, vr.y + 1e-9 * (1 + std::abs(vr.y))) == -1);
        }
    }
}

TEST_CASE("ClipMethod: split pieces answer like whole ones", "[methods][pieces][clip]") {
    std::mt19937_64 rng(808);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const nurbs::Surface ballast = Ballast();

    SECTION("split 4 against unsplit (the budget exceeded) on random rays") {
        int hits = 0, rays = 0;
        for (const Named& named : Surfaces(rng)) {
            const nurbs::Surface& s = named.surface;
            const NurbsInstance inst = Instance(s), far = Instance(ballast, 1);
            ClipMethod split, whole;
            split.Build({&inst, 1});
            const NurbsInstance both[2] = {inst, far};
            whole.Build(both);
            REQUIRE(split.Split() == 4);
            REQUIRE(whole.Split() == 1);
            const double diag = glm::length(s.HullBounds().Diagonal());
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            MethodCounters c;
            for (int i = 0; i < 120; ++i) {
                const glm::dvec3 target =
                    s.Evaluate(ur.x + uni(rng) * (ur.y - ur.x), vr.x + uni(rng) * (vr.y - vr.x)) +
                    (i % 3 == 0 ? 0.2 * diag * RandomUnit(rng) : glm::dvec3(0));
                const glm::dvec3 o = target + 2.0 * diag * RandomUnit(rng);
                const WorldRay ray{o, target - o};
                NurbsHit a, b;
                INFO(named.name << " ray " << i);
                const bool fa = split.Intersect(inst, ray, 1e-9, HUGE_VAL, &a, c);
                const bool fb = whole.Intersect(inst, ray, 1e-9, HUGE_VAL, &b, c);
                ++rays;
                REQUIRE(fa == fb);
                if (!fa) continue;
                ++hits;
                CHECK(std::abs(a.t - b.t) <= 1e-9 * std::max(1.0, b.t));
                const glm::dvec3 p = o + a.t * ray.direction;
                CHECK(glm::length(s.Evaluate(a.uv.x, a.uv.y) - p) <= 1e-8 * diag);
            }
            CHECK(c["clip.exhausted"] == 0);
        }
        CHECK(hits > rays / 2);
    }

    SECTION("analytic: a NURBS sphere and a plane patch") {
        const double R = 1.3;
        const nurbs::Surface sphere = nurbs::MakeSphere(R);
        std::vector<glm::dvec4> pts;  // a bicubic plane z = 0.5 over [-1, 1]^2, uneven in u
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                pts.emplace_back(-1 + 2.0 * std::pow(i / 3.0, 1.4), -1 + 2.0 * j / 3, 0.5, 1.0);
        const nurbs::Surface plane(4, 4, 4, 4, {}, {}, pts);
        const NurbsInstance si = Instance(sphere), pi = Instance(plane, 1);
        const NurbsInstance both[2] = {si, pi};
        ClipMethod clip;
        clip.Build(both);
        REQUIRE(clip.Split() == 4);
        MethodCounters c;
        int sphereHits = 0, planeHits = 0;
        for (int i = 0; i < 300; ++i) {
            const glm::dvec3 o = 4.0 * RandomUnit(rng);
            const glm::dvec3 d = 1.4 * R * RandomUnit(rng) * uni(rng) - o;
            INFO("ray " << i);
            // Sphere: the nearest root of |o + t d| = R with t > 0.
            const double A = glm::dot(d, d), B = glm::dot(o, d), C = glm::dot(o, o) - R * R;
            const double disc = B * B - A * C;
            NurbsHit h;
            const bool got = clip.Intersect(si, {o, d}, 1e-9, HUGE_VAL, &h, c);
            const double closest = std::sqrt(std::max(0.0, glm::dot(o, o) - B * B / A)) - R;
            if (std::abs(closest) > 1e-6) {
                REQUIRE(got == (disc > 0 && (-B + std::sqrt(disc)) / A > 1e-9));
                if (got) {
                    ++sphereHits;
                    const double t0 = (-B - std::sqrt(disc)) / A, t1 = (-B + std::sqrt(disc)) / A;
                    CHECK(h.t == Approx(t0 > 1e-9 ? t0 : t1).epsilon(1e-9));
                    CHECK(std::abs(glm::length(o + h.t * d) - R) < 1e-9);
                }
            }
            // Plane z = 0.5, |x|, |y| <= 1.
            NurbsHit q;
            const bool gotPlane = clip.Intersect(pi, {o, d}, 1e-9, HUGE_VAL, &q, c);
            const double tp = (0.5 - o.z) / d.z;
            const glm::dvec3 at = o + tp * d;
            const double edge = std::max(std::abs(at.x), std::abs(at.y));
            if (std::abs(edge - 1) > 1e-6) {
                REQUIRE(gotPlane == (tp > 1e-9 && edge < 1));
                if (gotPlane) {
                    ++planeHits;
                    CHECK(q.t == Approx(tp).epsilon(1e-9));
                }
            }
        }
        CHECK(sphereHits > 100);
        CHECK(planeHits > 20);
        CHECK(c["clip.exhausted"] == 0);
    }
}
