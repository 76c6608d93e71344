// A scene of trimmed surfaces and its reference image for the methods' trim tests: every root
// of the untrimmed surfaces (clip's AllRoots), kept when an analytic test of its (u, v) says it
// is inside the region, so the reference does not depend on the trim code.
#pragma once

#include <algorithm>
#include <functional>

#include "renderer/methods/baseline_test_support.h"

namespace nsc::render::testing {

using TrimCurve = scene::NurbsPatch::TrimCurve;
using TrimLoop = scene::NurbsPatch::TrimLoop;

inline scene::NurbsPatch PatchOf(const nurbs::Surface& s) {
    scene::NurbsPatch p;
    p.orderU = s.OrderU(), p.orderV = s.OrderV();
    p.countU = s.CountU(), p.countV = s.CountV();
    p.knotsU = s.KnotsU(), p.knotsV = s.KnotsV();
    for (int j = 0; j < s.CountV(); ++j)
        for (int i = 0; i < s.CountU(); ++i)
            p.points.push_back({s.ControlPoint(i, j), s.Weight(i, j)});
    p.uRange = s.URange(), p.vRange = s.VRange();
    return p;
}

inline TrimLoop Rect(double u0, double v0, double u1, double v1) {
    TrimCurve c;
    c.order = 2;
    c.knots = {0, 0, 0.25, 0.5, 0.75, 1, 1};
    c.points = {{u0, v0, 1}, {u1, v0, 1}, {u1, v1, 1}, {u0, v1, 1}, {u0, v0, 1}};
    return {{c}};
}

inline TrimLoop Circle(double cu, double cv, double r) {
    TrimCurve c;
    c.order = 3;
    c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    const double w = std::sqrt(0.5);
    const double px[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, py[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    for (int i = 0; i < 9; ++i) c.points.push_back({cu + r * px[i], cv + r * py[i], i % 2 ? w : 1});
    return {{c}};
}

struct TrimScene {
    Scene scene;
    std::vector<nurbs::Surface> whole;  // the same surfaces untrimmed, for the reference
    std::vector<std::function<bool(double, double)>> inside;
};

// A plate with a round hole and a hole at its corner in front of a wall, and a sphere with
// rectangular windows, seen through which is its own far side.
inline void Build(TrimScene* t) {
    scene::NurbsPatch plate;
    plate.orderU = plate.orderV = 2;
    plate.countU = plate.countV = 2;
    plate.knotsU = plate.knotsV = {0, 0, 1, 1};
    plate.points = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {1, 1, 0, 1}};
    t->whole.push_back(nurbs::Surface(plate));
    plate.trimLoops = {Rect(0, 0, 1, 1), Circle(0.45, 0.5, 0.25), Circle(0.85, 0.15, 0.15)};
    t->scene.Add(nurbs::Surface(plate));
    t->inside.push_back([](double u, double v) {
        auto out = [&](double cu, double cv, double r) {
            return (u - cu) * (u - cu) + (v - cv) * (v - cv) < r * r;
        };
        return !out(0.45, 0.5, 0.25) && !out(0.85, 0.15, 0.15);
    });
    const nurbs::Surface sphere = nurbs::MakeSphere(0.7);
    scene::NurbsPatch sp = PatchOf(sphere);
    t->whole.push_back(sphere);
    const glm::dvec2 ur = sphere.URange(), vr = sphere.VRange();
    auto U = [&](double f) { return ur.x + f * (ur.y - ur.x); };
    auto V = [&](double f) { return vr.x + f * (vr.y - vr.x); };
    sp.trimLoops = {Rect(U(0), V(0), U(1), V(1))};
    for (double f : {0.05, 0.3, 0.55, 0.8})
        sp.trimLoops.push_back(Rect(U(f), V(0.3), U(f + 0.12), V(0.7)));
    t->scene.Add(nurbs::Surface(sp));
    t->inside.push_back([ur, vr](double u, double v) {
        const double fu = (u - ur.x) / (ur.y - ur.x), fv = (v - vr.x) / (vr.y - vr.x);
        if (!(fv > 0.3 && fv < 0.7)) return true;
        for (double f : {0.05, 0.3, 0.55, 0.8})
            if (fu > f && fu < f + 0.12) return false;
        return true;
    });
    plate.trimLoops.clear();
    plate.points = {{-4, -4, 0, 1}, {4, -4, 0, 1}, {-4, 4, 0, 1}, {4, 4, 0, 1}};
    t->whole.push_back(nurbs::Surface(plate));
    t->scene.Add(nurbs::Surface(plate));
    t->inside.push_back([](double, double) { return true; });
    t->scene.Place(0, glm::dmat4(1.0));
    t->scene.Place(1, Translate({1.6, 0.1, 0.6}));
    t->scene.Place(2, Translate({0, 0, 3}));
}

// Two faces of one solid meeting at a trim edge: a plate cut along a circle into a disk and a
// plate with a hole, and a sphere cut along a rectangle in (u, v) into a window and the rest,
// in front of a wall. No ray may pass between two faces.
inline void BuildSeams(TrimScene* t) {
    scene::NurbsPatch plate;
    plate.orderU = plate.orderV = 2;
    plate.countU = plate.countV = 2;
    plate.knotsU = plate.knotsV = {0, 0, 1, 1};
    plate.points = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {1, 1, 0, 1}};
    auto inDisk = [](double u, double v) {
        return (u - 0.45) * (u - 0.45) + (v - 0.5) * (v - 0.5) < 0.3 * 0.3;
    };
    for (int face = 0; face < 2; ++face) {
        scene::NurbsPatch p = plate;
        t->whole.push_back(nurbs::Surface(p));
        if (face == 0)
            p.trimLoops = {Circle(0.45, 0.5, 0.3)};
        else
            p.trimLoops = {Rect(0, 0, 1, 1), Circle(0.45, 0.5, 0.3)};
        t->scene.Add(nurbs::Surface(p));
        t->inside.push_back(
            [inDisk, face](double u, double v) { return inDisk(u, v) == (face == 0); });
    }
    const nurbs::Surface sphere = nurbs::MakeSphere(0.7);
    const glm::dvec2 ur = sphere.URange(), vr = sphere.VRange();
    auto U = [&](double f) { return ur.x + f * (ur.y - ur.x); };
    auto V = [&](double f) { return vr.x + f * (vr.y - vr.x); };
    auto inWindow = [ur, vr](double u, double v) {
        const double fu = (u - ur.x) / (ur.y - ur.x), fv = (v - vr.x) / (vr.y - vr.x);
        return fu > 0.55 && fu < 0.95 && fv > 0.2 && fv < 0.8;
    };
    for (int face = 0; face < 2; ++face) {
        scene::NurbsPatch p = PatchOf(sphere);
        t->whole.push_back(sphere);
        if (face == 0)
            p.trimLoops = {Rect(U(0.55), V(0.2), U(0.95), V(0.8))};
        else
            p.trimLoops = {Rect(U(0), V(0), U(1), V(1)), Rect(U(0.55), V(0.2), U(0.95), V(0.8))};
        t->scene.Add(nurbs::Surface(p));
        t->inside.push_back(
            [inWindow, face](double u, double v) { return inWindow(u, v) == (face == 0); });
    }
    plate.points = {{-4, -4, 0, 1}, {4, -4, 0, 1}, {-4, 4, 0, 1}, {4, 4, 0, 1}};
    t->whole.push_back(nurbs::Surface(plate));
    t->scene.Add(nurbs::Surface(plate));
    t->inside.push_back([](double, double) { return true; });
    for (int k = 0; k < 2; ++k) t->scene.Place(k, glm::dmat4(1.0));
    for (int k = 2; k < 4; ++k) t->scene.Place(k, Translate({1.6, 0.1, 0.6}));
    t->scene.Place(4, Translate({0, 0, 3}));
}

struct Expected {
    bool hit = false;
    int instance = -1;
    double t = 0;
    bool near = false;     // a root in front of the answer, or the answer, is near a trim edge
    bool skipped = false;  // a root in front of the answer lies in a hole
};

inline Expected Reference(const TrimScene& t, const ClipMethod& clip,
                          const std::vector<NurbsInstance>& whole, const WorldRay& ray) {
    std::vector<std::pair<ClipRoot, int>> roots;
    for (std::size_t k = 0; k < whole.size(); ++k)
        for (const ClipRoot& r : clip.AllRoots(whole[k], ray, 1e-9, HUGE_VAL))
            roots.push_back({r, int(k)});
    std::sort(roots.begin(), roots.end(),
              [](const auto& a, const auto& b) { return a.first.t < b.first.t; });
    Expected e;
    for (const auto& [r, k] : roots) {
        const bool in = t.inside[std::size_t(k)](r.u, r.v);
        // Roots within 1e-4 in (u, v) of a trim edge are left out of the comparison.
        for (double du : {-1e-4, 1e-4})
            for (double dv : {-1e-4, 1e-4})
                e.near = e.near || t.inside[std::size_t(k)](r.u + du, r.v + dv) != in;
        if (!in) {
            e.skipped = true;
            continue;
        }
        e.hit = true, e.instance = k, e.t = r.t;
        break;
    }
    return e;
}

struct Tally {
    int compared = 0, wrong = 0, throughHoles = 0;
};

struct Image {
    std::vector<WorldRay> rays;
    std::vector<Expected> expected;
    int W = 0, H = 0;
};

inline Image ReferenceImage(const TrimScene& t, const scene::Camera& cam, int W, int H) {
    ClipOptions tight;
    tight.paramTolerance = 1e-11;
    ClipMethod clip(tight);
    std::vector<NurbsInstance> whole;
    for (std::size_t k = 0; k < t.whole.size(); ++k) {
        NurbsInstance in = t.scene.instances[k];
        in.surface = &t.whole[k];
        whole.push_back(in);
    }
    clip.Build(whole);
    const CameraProjection proj(cam);
    Image im;
    im.W = W, im.H = H;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            im.rays.push_back(proj.RayThrough(x + 0.5, y + 0.5, W, H));
            im.expected.push_back(Reference(t, clip, whole, im.rays.back()));
        }
    return im;
}

template <typename Answer>
Tally Compare(const Image& im, Answer&& answer, double depthTolerance = 1e-6) {
    Tally out;
    for (int y = 0; y < im.H; ++y)
        for (int x = 0; x < im.W; ++x) {
            const Expected& e = im.expected[std::size_t(x + y * im.W)];
            if (e.near) continue;
            ++out.compared;
            int instance = -1;
            NurbsHit h;
            const bool hit =
                answer(x + 0.5, y + 0.5, im.rays[std::size_t(x + y * im.W)], &instance, &h);
            if (hit != e.hit || (hit && (instance != e.instance ||
                                         std::abs(h.t - e.t) > depthTolerance * (1 + e.t))))
                ++out.wrong;
            if (e.skipped) ++out.throughHoles;
        }
    return out;
}

// Pixels whose answer lies behind the reference's nearest root (or is a miss where it hits):
// rays through a seam between faces. Near trim edges too: that is where seams leak.
template <typename Answer>
int Leaks(const Image& im, Answer&& answer) {
    int leaks = 0;
    for (int y = 0; y < im.H; ++y)
        for (int x = 0; x < im.W; ++x) {
            const Expected& e = im.expected[std::size_t(x + y * im.W)];
            if (!e.hit) continue;
            int instance = -1;
            NurbsHit h;
            const bool hit =
                answer(x + 0.5, y + 0.5, im.rays[std::size_t(x + y * im.W)], &instance, &h);
            if (!hit || h.t > e.t + 1e-6 * (1 + e.t)) ++leaks;
        }
    return leaks;
}

// Nearest hit of a per-instance method over the scene.
template <typename Method>
auto ByInstance(const TrimScene& t, const Method& m, bool secondary = false) {
    return [&t, &m, secondary](double, double, const WorldRay& ray, int* instance, NurbsHit* hit) {
        double best = HUGE_VAL;
        bool found = false;
        MethodCounters c;
        for (const NurbsInstance& in : t.scene.instances) {
            NurbsHit h;
            const bool ok = secondary
                                ? m.IntersectSecondary(in, ray, 1e-9, best, nullptr, false, &h, c)
                                : m.Intersect(in, ray, 1e-9, best, &h, c);
            if (ok && h.t < best) best = h.t, *hit = h, *instance = in.instanceIndex, found = true;
        }
        return found;
    };
}

}  // namespace nsc::render::testing
