#include "renderer/methods/bezier_clip.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace nsc::render {
namespace {

struct BoxHeader {
    double s0, s1, r0, r1;  ///< piece-local parameter box
    int slot;               ///< index of its net in the scratch pool
    /// Stopping tolerance of this box: the options' one, finer after a failed polish.
    double tol;
};

struct Scratch {
    std::vector<glm::dvec2> pool;
    std::vector<int> freeSlots;
    std::vector<BoxHeader> stack;
    int stride = 0;
    void Reset(int points) {
        stride = points;
        stack.clear();
        freeSlots.clear();
        slotsUsed = 0;
    }
    int Acquire() {
        if (!freeSlots.empty()) {
            int s = freeSlots.back();
            freeSlots.pop_back();
            return s;
        }
        int s = slotsUsed++;
        if (pool.size() < std::size_t(slotsUsed) * stride)
            pool.resize(std::size_t(slotsUsed) * stride * 2);
        return s;
    }
    void Release(int slot) { freeSlots.push_back(slot); }
    glm::dvec2* Net(int slot) { return &pool[std::size_t(slot) * stride]; }
    int slotsUsed = 0;
};

thread_local Scratch tScratch;

// The kernel is written once over its degrees: a template argument kDegree > 0 (kDU, kDV,
// kN) fixes a degree at compile time so the loops over control points unroll (bicubic and
// biquadratic pieces are nearly all of them); 0 takes it from the run-time argument instead.
// Both instantiations run the same floating-point operations in the same order, so the fixed
// degrees return the generic path's roots bit for bit (bezier_clip_test.cpp checks this).

// Splits a polygon at 1/2: left gets [0, 1/2] in place, right gets [1/2, 1]. One de Casteljau
// triangle gives both: Restrict(.., 0, 1/2) keeps its left edge and Restrict(.., 1/2, 1) its
// right edge, each point being 0.5 * (lower neighbour) + 0.5 * (upper neighbour) in both, so
// the halves equal those two calls bit for bit at half the work.
template <int kDegree>
[[gnu::always_inline]] inline void Halve(glm::dvec2* left, glm::dvec2* right, int degreeRun,
                                         int stride) {
    const int degree = kDegree > 0 ? kDegree : degreeRun;
    glm::dvec2 q[kDegree > 0 ? kDegree + 1 : nurbs::kMaxOrder];
    for (int i = 0; i <= degree; ++i) q[i] = left[i * stride];
    for (int k = 1; k <= degree; ++k) {
        for (int i = 0; i <= degree - k; ++i) q[i] = 0.5 * q[i] + 0.5 * q[i + 1];
        left[k * stride] = q[0];
    }
    for (int i = 0; i <= degree; ++i) right[i * stride] = q[i];
}

// The fixed-degree paths keep a control point's (x, y) in one SSE register (GCC/Clang vector
// extension): every operation is still the same IEEE operation per component, in the same
// order, only two at a time (x86-64 has no FMA by default, and nothing here asks for one).
typedef double Pair __attribute__((vector_size(16)));
[[gnu::always_inline]] inline Pair Load(const glm::dvec2& p) {
    Pair v;
    std::memcpy(&v, &p, sizeof v);
    return v;
}
[[gnu::always_inline]] inline void Store(glm::dvec2& p, Pair v) {
    std::memcpy(&p, &v, sizeof v);
}

// Restrict on every row (kAlongU, to [a, b] in u) or every column of a fixed-degree net, each
// polygon held in registers.
template <int kDU, int kDV, bool kAlongU>
[[gnu::always_inline]] inline void RestrictNet(glm::dvec2* net, double a, double b) {
    constexpr int kDegree = kAlongU ? kDU : kDV, kLines = kAlongU ? kDV + 1 : kDU + 1;
    constexpr int kStep = kAlongU ? 1 : kDU + 1, kLineStep = kAlongU ? kDU + 1 : 1;
    const double t = a > 0 ? (b - a) / (1 - a) : b;
    for (int l = 0; l < kLines; ++l) {
        glm::dvec2* p = net + l * kLineStep;
        Pair q[kDegree + 1];
        for (int i = 0; i <= kDegree; ++i) q[i] = Load(p[i * kStep]);
        if (a > 0) {
            for (int k = 1; k <= kDegree; ++k)
                for (int i = 0; i <= kDegree - k; ++i) q[i] = (1 - a) * q[i] + a * q[i + 1];
        }
        if (b < 1) {
            for (int k = 1; k <= kDegree; ++k)
                for (int i = kDegree; i >= k; --i) q[i] = (1 - t) * q[i - 1] + t * q[i];
        }
        for (int i = 0; i <= kDegree; ++i) Store(p[i * kStep], q[i]);
    }
}

// Halve on every row or column of a fixed-degree net (see Halve).
template <int kDU, int kDV, bool kAlongU>
[[gnu::always_inline]] inline void HalveNet(glm::dvec2* left, glm::dvec2* right) {
    constexpr int kDegree = kAlongU ? kDU : kDV, kLines = kAlongU ? kDV + 1 : kDU + 1;
    constexpr int kStep = kAlongU ? 1 : kDU + 1, kLineStep = kAlongU ? kDU + 1 : 1;
    for (int l = 0; l < kLines; ++l) {
        glm::dvec2* pl = left + l * kLineStep;
        glm::dvec2* pr = right + l * kLineStep;
        Pair q[kDegree + 1];
        for (int i = 0; i <= kDegree; ++i) q[i] = Load(pl[i * kStep]);
        for (int k = 1; k <= kDegree; ++k) {
            for (int i = 0; i <= kDegree - k; ++i) q[i] = 0.5 * q[i] + 0.5 * q[i + 1];
            Store(pl[k * kStep], q[0]);
        }
        for (int i = 0; i <= kDegree; ++i) Store(pr[i * kStep], q[i]);
    }
}

// BezierPatch::EvaluateHomogeneous for fixed degrees: the same de Casteljau (each row at the
// local u, then the column of results at the local v, each level s * left + t * right with
// s = 1 - t), on (x, y) and (z, w) pairs. A reported root is evaluated here once per hit, where
// the generic loops cost about as much as several clip steps.
template <int kDU, int kDV>
glm::dvec4 EvaluateHomogeneousFixed(const nurbs::BezierPatch& piece, double u, double v) {
    auto local = [](double x, double a, double b) { return b > a ? (x - a) / (b - a) : 0.0; };
    const double tu = local(u, piece.u0, piece.u1), tv = local(v, piece.v0, piece.v1);
    const double su = 1.0 - tu, sv = 1.0 - tv;
    const glm::dvec4* pts = piece.points.data();
    Pair colXY[kDV + 1], colZW[kDV + 1];
    for (int j = 0; j <= kDV; ++j) {
        Pair xy[kDU + 1], zw[kDU + 1];
        for (int i = 0; i <= kDU; ++i) {
            const glm::dvec4& q = pts[i + j * (kDU + 1)];
            xy[i] = Pair{q.x, q.y}, zw[i] = Pair{q.z, q.w};
        }
        for (int k = 1; k <= kDU; ++k)
            for (int i = 0; i <= kDU - k; ++i) {
                xy[i] = su * xy[i] + tu * xy[i + 1];
                zw[i] = su * zw[i] + tu * zw[i + 1];
            }
        colXY[j] = xy[0], colZW[j] = zw[0];
    }
    for (int k = 1; k <= kDV; ++k)
        for (int j = 0; j <= kDV - k; ++j) {
            colXY[j] = sv * colXY[j] + tv * colXY[j + 1];
            colZW[j] = sv * colZW[j] + tv * colZW[j + 1];
        }
    return {colXY[0][0], colXY[0][1], colZW[0][0], colZW[0][1]};
}

template <int kN>
[[gnu::always_inline]] inline bool HullZeroRangeImpl(const double* dmin, const double* dmax,
                                                     int nRun, double* lo, double* hi) {
    const int n = kN > 0 ? kN : nRun;
    // The hull meets d = 0 at points (i/n with 0 in [dmin_i, dmax_i]) and at crossings of the
    // segments between points of opposite sign; its extent is the min and max of those. Pairs
    // that cannot cross are skipped before any arithmetic (this was 11 % of a teapot render's
    // instructions): the same candidates in the same order give the same result, bit for bit.
    double a = HUGE_VAL, b = -HUGE_VAL;
    const double invN = n > 0 ? 1.0 / n : 0.0;
    bool anyNeg = false, anyPos = false;
    for (int i = 0; i <= n; ++i) {
        anyNeg = anyNeg || dmin[i] < 0;
        anyPos = anyPos || dmax[i] > 0;
        if (dmin[i] <= 0 && dmax[i] >= 0) {
            a = std::min(a, i * invN);
            b = std::max(b, i * invN);
        }
    }
    if (anyNeg && anyPos) {
        auto cross = [&](int i, int k, double x, double y) {
            const double c = (i + (k - i) * x / (x - y)) * invN;
            a = std::min(a, c);
            b = std::max(b, c);
        };
        auto fromPoint = [&](int i) {
            const double x0 = dmin[i], x1 = dmax[i];
            if (!(x0 < 0) && !(x1 > 0)) return;  // a zero point crosses nothing
            for (int k = i + 1; k <= n; ++k) {
                const double y0 = dmin[k], y1 = dmax[k];
                for (double x : {x0, x1}) {
                    if (x < 0) {
                        if (y0 > 0) cross(i, k, x, y0);
                        if (y1 > 0) cross(i, k, x, y1);
                    } else if (x > 0) {
                        if (y0 < 0) cross(i, k, x, y0);
                        if (y1 < 0) cross(i, k, x, y1);
                    }
                }
            }
        };
        if constexpr (kN > 0) {
            // i = 0, 1, ..., kN - 1 in order, unrolled: i and k are constants in each crossing.
            [&]<int... I>(std::integer_sequence<int, I...>) {
                (fromPoint(I), ...);
            }
            (std::make_integer_sequence<int, kN>{});
        } else {
            for (int i = 0; i < n; ++i) fromPoint(i);
        }
    }
    if (!(a <= b)) return false;
    *lo = std::clamp(a, 0.0, 1.0);
    *hi = std::clamp(b, 0.0, 1.0);
    return true;
}

}  // namespace

bool HullZeroRange(const double* dmin, const double* dmax, int n, double* lo, double* hi) {
    // The kernel's fixed degrees too, so the all-pairs test covers those instantiations.
    if (n == 3) return HullZeroRangeImpl<3>(dmin, dmax, n, lo, hi);
    if (n == 2) return HullZeroRangeImpl<2>(dmin, dmax, n, lo, hi);
    return HullZeroRangeImpl<0>(dmin, dmax, n, lo, hi);
}

namespace {

// Clip direction: kAlongU for u (distances from a line parallel to the net's v-direction).
template <int kDU, int kDV, bool kAlongU>
[[gnu::always_inline]] inline bool ClipDirection(const glm::dvec2* net, int degURun, int degVRun,
                                                 double* lo, double* hi) {
    const int degU = kDU > 0 ? kDU : degURun, degV = kDV > 0 ? kDV : degVRun;
    const int nu = degU + 1;
    auto P = [&](int i, int j) { return net[i + j * nu]; };
    const glm::dvec2 du = (P(degU, 0) - P(0, 0)) + (P(degU, degV) - P(0, degV));
    const glm::dvec2 dv = (P(0, degV) - P(0, 0)) + (P(degU, degV) - P(degU, 0));
    // The line through the origin: parallel to the other direction, or perpendicular to this one
    // when the other is degenerate (a collapsed edge), or an axis as a last resort. The lengths
    // of du and dv serve both the scale and the line's own length (one square root fewer).
    glm::dvec2 line = kAlongU ? dv : du;
    const glm::dvec2 own = kAlongU ? du : dv;
    const double lengthU = glm::length(du), lengthV = glm::length(dv);
    const double scale = std::max(lengthU, lengthV);
    double len = kAlongU ? lengthV : lengthU;
    if (len <= 1e-12 * scale) {
        line = glm::dvec2(-own.y, own.x);
        len = glm::length(line);
    }
    if (!(len > 0)) line = kAlongU ? glm::dvec2(0, 1) : glm::dvec2(1, 0), len = 1;
    line /= len;
    const int n = kAlongU ? degU : degV, m = kAlongU ? degV : degU;
    constexpr int kN = kAlongU ? kDU : kDV;
    double dmin[kN > 0 ? kN + 1 : nurbs::kMaxOrder], dmax[kN > 0 ? kN + 1 : nurbs::kMaxOrder];
    if constexpr (kDU > 0 && kDV > 0) {
        // Two neighbouring i at once, each seeing its j in the same order; an odd last one alone.
        constexpr int kM = kAlongU ? kDV : kDU;
        auto at = [&](int i, int j) -> const glm::dvec2& {
            return kAlongU ? net[i + j * nu] : net[j + i * nu];
        };
        for (int i = 0; i + 1 <= kN; i += 2) {
            Pair mn = {HUGE_VAL, HUGE_VAL}, mx = {-HUGE_VAL, -HUGE_VAL};
            for (int j = 0; j <= kM; ++j) {
                const glm::dvec2 &p0 = at(i, j), &p1 = at(i + 1, j);
                const Pair x = {p0.x, p1.x}, y = {p0.y, p1.y};
                const Pair dd = line.x * y - line.y * x;
                mn = dd < mn ? dd : mn;
                mx = mx < dd ? dd : mx;
            }
            dmin[i] = mn[0], dmin[i + 1] = mn[1];
            dmax[i] = mx[0], dmax[i + 1] = mx[1];
        }
        if constexpr (kN % 2 == 0) {
            dmin[kN] = HUGE_VAL;
            dmax[kN] = -HUGE_VAL;
            for (int j = 0; j <= kM; ++j) {
                const glm::dvec2& p = at(kN, j);
                const double dd = line.x * p.y - line.y * p.x;
                dmin[kN] = std::min(dmin[kN], dd);
                dmax[kN] = std::max(dmax[kN], dd);
            }
        }
    } else {
        for (int i = 0; i <= n; ++i) {
            dmin[i] = HUGE_VAL;
            dmax[i] = -HUGE_VAL;
            for (int j = 0; j <= m; ++j) {
                const glm::dvec2 p = kAlongU ? P(i, j) : P(j, i);
                const double d = line.x * p.y - line.y * p.x;
                dmin[i] = std::min(dmin[i], d);
                dmax[i] = std::max(dmax[i], d);
            }
        }
    }
    return HullZeroRangeImpl<kN>(dmin, dmax, n, lo, hi);
}

}  // namespace

bool NewtonOnNet(const glm::dvec2* net, int degU, int degV, double* s, double* r, double tolerance,
                 int maxIterations, double slack, int* iterations, const glm::dvec2* weightNet) {
    // With a weight net the test is |G| <= tolerance * W(s, r): a Euclidean distance bound.
    auto within = [&](const ProjectedEval& e, double cs, double cr) {
        const double g = std::max(std::abs(e.g.x), std::abs(e.g.y));
        const double w = weightNet ? EvaluateNetAny(weightNet, degU, degV, cs, cr).g.x : 1.0;
        return g <= tolerance * w;
    };
    double cs = *s, cr = *r;
    for (int it = 0; it < maxIterations; ++it) {
        const ProjectedEval e = EvaluateNetAny(net, degU, degV, cs, cr);
        if (within(e, cs, cr)) {
            *s = cs, *r = cr;
            return true;
        }
        const double det = e.gs.x * e.gr.y - e.gr.x * e.gs.y;
        if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
        ++*iterations;
        cs += (e.g.y * e.gr.x - e.g.x * e.gr.y) / det;
        cr += (e.g.x * e.gs.y - e.g.y * e.gs.x) / det;
        if (!(cs >= -slack && cs <= 1 + slack && cr >= -slack && cr <= 1 + slack)) return false;
    }
    if (within(EvaluateNetAny(net, degU, degV, cs, cr), cs, cr)) {
        *s = cs, *r = cr;
        return true;
    }
    return false;
}

namespace {

// The bounding box of a projected net: glm::min and glm::max, (p < lo ? p : lo) and
// (hi < p ? p : hi), on both components at once for fixed degrees.
template <int kDU, int kDV>
[[gnu::always_inline]] inline void NetBox(const glm::dvec2* net, int count, glm::dvec2* lo,
                                          glm::dvec2* hi) {
    if constexpr (kDU > 0 && kDV > 0) {
        Pair vlo = {HUGE_VAL, HUGE_VAL}, vhi = {-HUGE_VAL, -HUGE_VAL};
        for (int k = 0; k < count; ++k) {
            const Pair q = Load(net[k]);
            vlo = q < vlo ? q : vlo;
            vhi = vhi < q ? q : vhi;
        }
        *lo = glm::dvec2(vlo[0], vlo[1]), *hi = glm::dvec2(vhi[0], vhi[1]);
    } else {
        glm::dvec2 l(HUGE_VAL), h(-HUGE_VAL);
        for (int k = 0; k < count; ++k) l = glm::min(l, net[k]), h = glm::max(h, net[k]);
        *lo = l, *hi = h;
    }
}

// A documented hot kernel, kept whole (about 200 lines): the subdivision loop keeps its stack of
// sub-rectangles, the two clipped nets and the loop state in registers and on one frame, and
// its profile is read line by line (docs/profile.md); split into calls, the per-iteration state
// would cross function boundaries on the path that takes most of clip's time.
template <int kDU, int kDV>
int ClipPieceRootsImpl(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
                       const RayPlanes& planes, const ClipOptions& options, ClipRoot* roots,
                       int maxRoots, ClipStats* stats, const ClipQuery* query) {
    const int degU = kDU > 0 ? kDU : piece.degreeU, degV = kDV > 0 ? kDV : piece.degreeV;
    const int nu = degU + 1, nv = degV + 1;
    const int count = nu * nv;
    const bool excluding = query && query->exS0 <= query->exS1;
    // The first step's quick reject (below), before any set-up: most pieces a secondary ray's
    // walk reaches are rejected by it (teapot with shadows: most of the calls). Same test,
    // same count of one step, same answer as the loop would give.
    if (options.maxSteps >= 1 && !(excluding && query->exS0 <= 0 && query->exS1 >= 1 &&
                                   query->exR0 <= 0 && query->exR1 >= 1)) {
        glm::dvec2 lo, hi;
        NetBox<kDU, kDV>(projected, count, &lo, &hi);
        if (lo.x > 0 || hi.x < 0 || lo.y > 0 || hi.y < 0) {
            if (stats) stats->steps += 1;
            return 0;
        }
    }
    // Tolerances are Euclidean. The net holds G = W·(distance from the ray's planes), so a
    // hull extent in G over the piece's smallest weight bounds the box's extent in space
    // (W >= min weight everywhere on the piece). geomScale, the control points' largest
    // distance from the ray, makes paramTolerance a fraction of the piece's size. With equal
    // weights this is the plain extent test; with weights of 1e-3..1e3 a test in G units
    // would stop on a box that is still 1e-2 of the piece wide where W is small (stability
    // suite, extreme_weights).
    //
    // With one weight w0 > 0 throughout (the non-rational pieces), the largest of |g| / w0 is
    // the largest |g| divided once by w0: correctly rounded division is monotone, so this is
    // the same double as the per-point quotients' maximum (a NaN is skipped by both).
    double wMin = HUGE_VAL, wMax = 0, geomScale = 0;
    const double w0 = piece.points[0].w;
    bool sameWeight = w0 > 0;
    for (int k = 0; k < count; ++k) {
        const double w = piece.points[k].w;
        wMin = std::min(wMin, w), wMax = std::max(wMax, w);
        sameWeight = sameWeight && w == w0;
    }
    if (sameWeight) {
        double gMax = 0;
        for (int k = 0; k < count; ++k)
            gMax = std::max(gMax, std::max(std::abs(projected[k].x), std::abs(projected[k].y)));
        geomScale = gMax / w0;
    } else {
        for (int k = 0; k < count; ++k) {
            const double w = piece.points[k].w;
            if (w > 0)
                geomScale = std::max(
                    geomScale, std::max(std::abs(projected[k].x), std::abs(projected[k].y)) / w);
        }
    }
    if (!(wMin > 0)) wMin = 1;  // the kernel rejects such weights; stay finite regardless
    if (!(geomScale > 0)) geomScale = 1;
    const bool rational = wMax > wMin;
    glm::dvec2
        weightNet[kDU > 0 && kDV > 0 ? (kDU + 1) * (kDV + 1) : nurbs::kMaxOrder * nurbs::kMaxOrder];
    if (rational)
        for (int k = 0; k < count; ++k) weightNet[k] = glm::dvec2(piece.points[k].w, 0.0);
    const double tol = std::max(options.paramTolerance, 1e-15);
    // Below this the box is a point in double precision: stop whatever the polish says.
    constexpr double kFloorTol = 1e-15;

    Scratch& sc = tScratch;
    sc.Reset(count);
    {
        const int slot = sc.Acquire();
        std::copy_n(projected, count, sc.Net(slot));
        sc.stack.push_back({0.0, 1.0, 0.0, 1.0, slot, tol});
    }
    int found = 0;
    int steps = 0;
    bool done = false;
    // Polishes the box centre by Newton on the whole piece and records the root. False when the
    // polish did not converge near the box and the box may still shrink: clipping goes on with
    // a finer tolerance instead of reporting the centre, which can lie far from the ray where
    // the parametrisation is very uneven.
    auto emitCandidate = [&](const BoxHeader& box) {
        double s = 0.5 * (box.s0 + box.s1), r = 0.5 * (box.r0 + box.r1);
        int iterations = 0;
        double ps = s, pr = r;
        const double gTol = 1e-14 * geomScale;
        const double window = 100 * box.tol + 1e-9;
        const bool polished = NewtonOnNet(projected, degU, degV, &ps, &pr, gTol, 8, 2 * box.tol,
                                          &iterations, rational ? weightNet : nullptr) &&
                              std::abs(ps - s) <= window && std::abs(pr - r) <= window;
        if (polished) {
            s = std::clamp(ps, 0.0, 1.0);
            r = std::clamp(pr, 0.0, 1.0);
        } else if (box.tol > kFloorTol) {
            return false;
        }
        const double u = piece.u0 + s * (piece.u1 - piece.u0);
        const double v = piece.v0 + r * (piece.v1 - piece.v0);
        for (int k = 0; k < found; ++k) {
            const double su = std::abs(roots[k].u - u) / std::max(piece.u1 - piece.u0, 1e-300);
            const double sv = std::abs(roots[k].v - v) / std::max(piece.v1 - piece.v0, 1e-300);
            if (su <= 10 * tol && sv <= 10 * tol) return true;
        }
        glm::dvec4 h;
        if constexpr (kDU > 0 && kDV > 0)
            h = EvaluateHomogeneousFixed<kDU, kDV>(piece, u, v);
        else
            h = piece.EvaluateHomogeneous(u, v);
        if (!(h.w > 0)) return true;
        const glm::dvec3 p = glm::dvec3(h) / h.w;
        const glm::dvec2 g = planes.Project(h) / h.w;
        if (found < maxRoots) roots[found++] = {u, v, planes.ParameterOf(p), glm::length(g)};
        if (query && query->stopAtFirst && found > 0 && roots[found - 1].t > query->tMin &&
            roots[found - 1].t < query->tMax)
            done = true;  // any-hit: answered
        return true;
    };

    while (!sc.stack.empty() && !done) {
        BoxHeader box = sc.stack.back();
        sc.stack.pop_back();
        glm::dvec2* net = sc.Net(box.slot);
        bool keep = true;
        while (keep && !done) {
            // Inside the box the caller proved holds no root it wants (ClipQuery).
            if (excluding && box.s0 >= query->exS0 && box.s1 <= query->exS1 &&
                box.r0 >= query->exR0 && box.r1 <= query->exR1)
                break;
            if (++steps > options.maxSteps) {
                if (stats) stats->exhausted = true;
                keep = false;
                break;
            }
            // Quick reject: the net's box must contain the origin.
            glm::dvec2 lo, hi;
            NetBox<kDU, kDV>(net, count, &lo, &hi);
            if (lo.x > 0 || hi.x < 0 || lo.y > 0 || hi.y < 0) {
                keep = false;
                break;
            }
            const double ws = box.s1 - box.s0, wr = box.r1 - box.r0;
            const double extent = std::max(hi.x - lo.x, hi.y - lo.y) / wMin;
            if ((ws <= box.tol && wr <= box.tol) || extent <= box.tol * geomScale) {
                if (emitCandidate(box)) {
                    keep = false;
                    break;
                }
                box.tol = std::max(box.tol * 1e-3, kFloorTol);
            }
            // Clip in u, then in v; widen each cut so round-off cannot remove a root.
            double a, b;
            if (!ClipDirection<kDU, kDV, true>(net, degU, degV, &a, &b)) {
                keep = false;
                break;
            }
            constexpr double kWiden = 1e-7;
            a = std::max(0.0, a - kWiden), b = std::min(1.0, b + kWiden);
            if (a > 0 || b < 1) {
                if constexpr (kDU > 0 && kDV > 0)
                    RestrictNet<kDU, kDV, true>(net, a, b);
                else
                    for (int j = 0; j < nv; ++j) Restrict<kDU>(net + j * nu, degU, 1, a, b);
                const double ns0 = box.s0 + a * ws, ns1 = box.s0 + b * ws;
                box.s0 = ns0, box.s1 = ns1;
            }
            double c, d;
            if (!ClipDirection<kDU, kDV, false>(net, degU, degV, &c, &d)) {
                keep = false;
                break;
            }
            c = std::max(0.0, c - kWiden), d = std::min(1.0, d + kWiden);
            if (c > 0 || d < 1) {
                if constexpr (kDU > 0 && kDV > 0)
                    RestrictNet<kDU, kDV, false>(net, c, d);
                else
                    for (int i = 0; i < nu; ++i) Restrict<kDV>(net + i, degV, nu, c, d);
                const double nr0 = box.r0 + c * wr, nr1 = box.r0 + d * wr;
                box.r0 = nr0, box.r1 = nr1;
            }
            const double nws = box.s1 - box.s0, nwr = box.r1 - box.r0;
            // Poor progress in a direction not yet converged (several roots, a tangency): halve
            // it (the wider of the two when both are poor).
            const bool poorU = nws > box.tol && nws > 0.8 * ws,
                       poorV = nwr > box.tol && nwr > 0.8 * wr;
            if (poorU || poorV) {
                const int other = sc.Acquire();
                net = sc.Net(box.slot);  // the pool may have moved
                glm::dvec2* netB = sc.Net(other);
                BoxHeader boxB = box;
                boxB.slot = other;
                if (poorU && (!poorV || nws >= nwr)) {
                    if constexpr (kDU > 0 && kDV > 0)
                        HalveNet<kDU, kDV, true>(net, netB);
                    else
                        for (int j = 0; j < nv; ++j)
                            Halve<kDU>(net + j * nu, netB + j * nu, degU, 1);
                    box.s1 = boxB.s0 = 0.5 * (box.s0 + box.s1);
                } else {
                    if constexpr (kDU > 0 && kDV > 0)
                        HalveNet<kDU, kDV, false>(net, netB);
                    else
                        for (int i = 0; i < nu; ++i) Halve<kDV>(net + i, netB + i, degV, nu);
                    box.r1 = boxB.r0 = 0.5 * (box.r0 + box.r1);
                }
                // Go on with the first half at once: the same order as pushing both and popping
                // it next, without the round trip through the stack.
                sc.stack.push_back(boxB);
            }
        }
        if (box.slot >= 0) sc.Release(box.slot);
    }
    if (stats) {
        stats->steps += steps;
        stats->roots += found;
    }
    return found;
}

}  // namespace

int ClipPieceRoots(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
                   const RayPlanes& planes, const ClipOptions& options, ClipRoot* roots,
                   int maxRoots, ClipStats* stats, const ClipQuery* query) {
    const int du = piece.degreeU, dv = piece.degreeV;
    if (du == 3 && dv == 3)
        return ClipPieceRootsImpl<3, 3>(piece, projected, planes, options, roots, maxRoots, stats,
                                        query);
    if (du == 2 && dv == 2)
        return ClipPieceRootsImpl<2, 2>(piece, projected, planes, options, roots, maxRoots, stats,
                                        query);
    if (du == 2 && dv == 3)
        return ClipPieceRootsImpl<2, 3>(piece, projected, planes, options, roots, maxRoots, stats,
                                        query);
    if (du == 3 && dv == 2)
        return ClipPieceRootsImpl<3, 2>(piece, projected, planes, options, roots, maxRoots, stats,
                                        query);
    return ClipPieceRootsImpl<0, 0>(piece, projected, planes, options, roots, maxRoots, stats,
                                    query);
}

}  // namespace nsc::render
