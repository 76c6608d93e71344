// HullZeroRange, the clip interval of one direction: against the all-pairs definition and
// against the geometry it stands for. ClipPieceRoots: bit for bit against the kernel as it was
// before its fixed-degree instantiations (ReferenceClipPieceRoots below).
#include "renderer/methods/bezier_clip.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

namespace nsc::render {
namespace {

// ---- The reference kernel ----
// ClipPieceRoots as it was before the optimisation (compile-time degrees with (x, y) pairs in
// registers, one-triangle halving, the first half kept without a stack round trip, the
// equal-weight setup, the fixed-degree final evaluation), kept verbatim to prove that the
// optimised kernel returns the same roots, distances and step counts bit for bit.
// It is test code only: do not "fix" it along with the kernel, change it only together with a
// deliberate change of the kernel's results. NewtonOnNet, unchanged, is shared.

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

thread_local Scratch tReferenceScratch;

// Keep the part [a, b] (0 <= a < b <= 1) of a polygon, exactly by de Casteljau: the right part
// at a (in place, the last point of each level), then the left part of that at (b-a)/(1-a).
void ReferenceRestrict(glm::dvec2* p, int degree, int stride, double a, double b) {
    glm::dvec2 q[nurbs::kMaxOrder];
    for (int i = 0; i <= degree; ++i) q[i] = p[i * stride];
    if (a > 0) {
        for (int k = 1; k <= degree; ++k)
            for (int i = 0; i <= degree - k; ++i) q[i] = (1 - a) * q[i] + a * q[i + 1];
    }
    if (b < 1) {
        const double t = a > 0 ? (b - a) / (1 - a) : b;
        for (int k = 1; k <= degree; ++k)
            for (int i = degree; i >= k; --i) q[i] = (1 - t) * q[i - 1] + t * q[i];
    }
    for (int i = 0; i <= degree; ++i) p[i * stride] = q[i];
}

bool ReferenceHullZeroRange(const double* dmin, const double* dmax, int n, double* lo, double* hi) {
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
        for (int i = 0; i < n; ++i) {
            const double x0 = dmin[i], x1 = dmax[i];
            if (!(x0 < 0) && !(x1 > 0)) continue;  // a zero point crosses nothing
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
        }
    }
    if (!(a <= b)) return false;
    *lo = std::clamp(a, 0.0, 1.0);
    *hi = std::clamp(b, 0.0, 1.0);
    return true;
}

// Clip direction: true for u (distances from a line parallel to the net's v-direction).
bool ReferenceClipDirection(const glm::dvec2* net, int degU, int degV, bool alongU, double* lo,
                            double* hi) {
    const int nu = degU + 1;
    auto P = [&](int i, int j) { return net[i + j * nu]; };
    const glm::dvec2 du = (P(degU, 0) - P(0, 0)) + (P(degU, degV) - P(0, degV));
    const glm::dvec2 dv = (P(0, degV) - P(0, 0)) + (P(degU, degV) - P(degU, 0));
    // The line through the origin: parallel to the other direction, or perpendicular to this one
    // when the other is degenerate (a collapsed edge), or an axis as a last resort.
    glm::dvec2 line = alongU ? dv : du;
    const glm::dvec2 own = alongU ? du : dv;
    const double scale = std::max(glm::length(du), glm::length(dv));
    if (glm::length(line) <= 1e-12 * scale) line = glm::dvec2(-own.y, own.x);
    double len = glm::length(line);
    if (!(len > 0)) line = alongU ? glm::dvec2(0, 1) : glm::dvec2(1, 0), len = 1;
    line /= len;
    const int n = alongU ? degU : degV, m = alongU ? degV : degU;
    double dmin[nurbs::kMaxOrder], dmax[nurbs::kMaxOrder];
    for (int i = 0; i <= n; ++i) {
        dmin[i] = HUGE_VAL;
        dmax[i] = -HUGE_VAL;
        for (int j = 0; j <= m; ++j) {
            const glm::dvec2 p = alongU ? P(i, j) : P(j, i);
            const double d = line.x * p.y - line.y * p.x;
            dmin[i] = std::min(dmin[i], d);
            dmax[i] = std::max(dmax[i], d);
        }
    }
    return ReferenceHullZeroRange(dmin, dmax, n, lo, hi);
}

int ReferenceClipPieceRoots(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
                            const RayPlanes& planes, const ClipOptions& options, ClipRoot* roots,
                            int maxRoots, ClipStats* stats) {
    const int degU = piece.degreeU, degV = piece.degreeV, nu = degU + 1, nv = degV + 1;
    const int count = nu * nv;
    // Tolerances are Euclidean. The net holds G = W·(distance from the ray's planes), so a
    // hull extent in G over the piece's smallest weight bounds the box's extent in space
    // (W >= min weight everywhere on the piece). geomScale, the control points' largest
    // distance from the ray, makes paramTolerance a fraction of the piece's size. With equal
    // weights this is the plain extent test; with weights of 1e-3..1e3 a test in G units
    // would stop on a box that is still 1e-2 of the piece wide where W is small (stability
    // suite, extreme_weights).
    double wMin = HUGE_VAL, wMax = 0, geomScale = 0;
    glm::dvec2 weightNet[nurbs::kMaxOrder * nurbs::kMaxOrder];
    for (int k = 0; k < count; ++k) {
        const double w = piece.points[k].w;
        wMin = std::min(wMin, w), wMax = std::max(wMax, w);
        weightNet[k] = glm::dvec2(w, 0.0);
        if (w > 0)
            geomScale = std::max(geomScale,
                                 std::max(std::abs(projected[k].x), std::abs(projected[k].y)) / w);
    }
    if (!(wMin > 0)) wMin = 1;  // the kernel rejects such weights; stay finite regardless
    if (!(geomScale > 0)) geomScale = 1;
    const bool rational = wMax > wMin;
    const double tol = std::max(options.paramTolerance, 1e-15);
    // Below this the box is a point in double precision: stop whatever the polish says.
    constexpr double kFloorTol = 1e-15;

    Scratch& sc = tReferenceScratch;
    sc.Reset(count);
    {
        const int slot = sc.Acquire();
        std::copy_n(projected, count, sc.Net(slot));
        sc.stack.push_back({0.0, 1.0, 0.0, 1.0, slot, tol});
    }
    int found = 0;
    int steps = 0;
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
        const glm::dvec4 h = piece.EvaluateHomogeneous(u, v);
        if (!(h.w > 0)) return true;
        const glm::dvec3 p = glm::dvec3(h) / h.w;
        const glm::dvec2 g = planes.Project(h) / h.w;
        if (found < maxRoots) roots[found++] = {u, v, planes.ParameterOf(p), glm::length(g)};
        return true;
    };

    while (!sc.stack.empty()) {
        BoxHeader box = sc.stack.back();
        sc.stack.pop_back();
        glm::dvec2* net = sc.Net(box.slot);
        bool keep = true;
        while (keep) {
            if (++steps > options.maxSteps) {
                if (stats) stats->exhausted = true;
                keep = false;
                break;
            }
            // Quick reject: the net's box must contain the origin.
            glm::dvec2 lo(HUGE_VAL), hi(-HUGE_VAL);
            for (int k = 0; k < count; ++k) {
                lo = glm::min(lo, net[k]);
                hi = glm::max(hi, net[k]);
            }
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
            if (!ReferenceClipDirection(net, degU, degV, true, &a, &b)) {
                keep = false;
                break;
            }
            constexpr double kWiden = 1e-7;
            a = std::max(0.0, a - kWiden), b = std::min(1.0, b + kWiden);
            if (a > 0 || b < 1) {
                for (int j = 0; j < nv; ++j) ReferenceRestrict(net + j * nu, degU, 1, a, b);
                const double ns0 = box.s0 + a * ws, ns1 = box.s0 + b * ws;
                box.s0 = ns0, box.s1 = ns1;
            }
            double c, d;
            if (!ReferenceClipDirection(net, degU, degV, false, &c, &d)) {
                keep = false;
                break;
            }
            c = std::max(0.0, c - kWiden), d = std::min(1.0, d + kWiden);
            if (c > 0 || d < 1) {
                for (int i = 0; i < nu; ++i) ReferenceRestrict(net + i, degV, nu, c, d);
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
                std::copy_n(net, count, netB);
                BoxHeader boxB = box;
                boxB.slot = other;
                if (poorU && (!poorV || nws >= nwr)) {
                    for (int j = 0; j < nv; ++j) {
                        ReferenceRestrict(net + j * nu, degU, 1, 0.0, 0.5);
                        ReferenceRestrict(netB + j * nu, degU, 1, 0.5, 1.0);
                    }
                    box.s1 = boxB.s0 = 0.5 * (box.s0 + box.s1);
                } else {
                    for (int i = 0; i < nu; ++i) {
                        ReferenceRestrict(net + i, degV, nu, 0.0, 0.5);
                        ReferenceRestrict(netB + i, degV, nu, 0.5, 1.0);
                    }
                    box.r1 = boxB.r0 = 0.5 * (box.r0 + box.r1);
                }
                sc.stack.push_back(boxB);
                sc.stack.push_back(box);
                keep = false;
                box.slot = -1;  // both halves are on the stack now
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

// ---- end of the reference kernel ----

// The definition: every point on d = 0 and every crossing of every segment between two of
// the 2(n+1) points (i/n, dmin_i), (i/n, dmax_i).
bool AllPairs(const double* dmin, const double* dmax, int n, double* lo, double* hi) {
    double a = HUGE_VAL, b = -HUGE_VAL;
    const double invN = n > 0 ? 1.0 / n : 0.0;
    for (int i = 0; i <= n; ++i)
        if (dmin[i] <= 0 && dmax[i] >= 0) {
            a = std::min(a, i * invN);
            b = std::max(b, i * invN);
        }
    for (int i = 0; i <= n; ++i)
        for (int k = i + 1; k <= n; ++k) {
            const double di[2] = {dmin[i], dmax[i]}, dk[2] = {dmin[k], dmax[k]};
            for (double x : di)
                for (double y : dk)
                    if ((x > 0 && y < 0) || (x < 0 && y > 0)) {
                        const double c = (i + (k - i) * x / (x - y)) * invN;
                        a = std::min(a, c);
                        b = std::max(b, c);
                    }
        }
    if (!(a <= b)) return false;
    *lo = std::clamp(a, 0.0, 1.0);
    *hi = std::clamp(b, 0.0, 1.0);
    return true;
}

TEST_CASE("HullZeroRange equals the all-pairs definition bit for bit", "[clip]") {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> normal(0.0, 1.0);
    int met = 0, missed = 0;
    for (int trial = 0; trial < 200000; ++trial) {
        const int n = 1 + trial % 6;
        double dmin[8], dmax[8];
        const double shift = 0.4 * ((trial % 9) - 4);
        for (int i = 0; i <= n; ++i) {
            double p = normal(rng) + shift, q = (trial % 3) * 0.2 * std::abs(normal(rng));
            if (trial % 7 == 0) p = 0;  // points on the line
            if (trial % 13 == 0) q = 0;
            dmin[i] = p - q;
            dmax[i] = p + (trial % 5 == 0 ? 0 : q);
        }
        double lo1 = -1, hi1 = -1, lo2 = -2, hi2 = -2;
        const bool r1 = AllPairs(dmin, dmax, n, &lo1, &hi1);
        const bool r2 = HullZeroRange(dmin, dmax, n, &lo2, &hi2);
        REQUIRE(r1 == r2);
        if (r1) {
            REQUIRE(lo1 == lo2);
            REQUIRE(hi1 == hi2);
            ++met;
        } else {
            ++missed;
        }
    }
    // Both outcomes occurred, so both paths were compared.
    CHECK(met > 1000);
    CHECK(missed > 1000);
}

TEST_CASE("HullZeroRange brackets the zero of a line", "[clip]") {
    // d_i = i/3 - 0.4 (a straight line through x = 0.4): the hull is the line itself.
    const double d[4] = {-0.4, 1.0 / 3 - 0.4, 2.0 / 3 - 0.4, 0.6};
    double lo = 0, hi = 0;
    REQUIRE(HullZeroRange(d, d, 3, &lo, &hi));
    CHECK(std::abs(lo - 0.4) < 1e-15);
    CHECK(std::abs(hi - 0.4) < 1e-15);
    // All positive: no zero, nothing kept.
    const double p[4] = {0.1, 0.2, 0.3, 0.4};
    CHECK_FALSE(HullZeroRange(p, p, 3, &lo, &hi));
    // One point on the line at an end: the interval is that end.
    const double e[4] = {0.0, 0.2, 0.3, 0.4};
    REQUIRE(HullZeroRange(e, e, 3, &lo, &hi));
    CHECK(lo == 0.0);
    CHECK(hi == 0.0);
}

// A piece of degree (degU, degV) over [u0,u1]x[v0,v1]: a bumpy sheet over the unit square
// (bump amplitude sets how many roots a ray meets), optionally with weights spread over
// 10^-spread..10^spread (all equal to weight when spread is 0) and a collapsed edge (a pole:
// the first row one point).
nurbs::BezierPatch RandomPiece(std::mt19937_64& rng, int degU, int degV, double bump, double spread,
                               double weight, bool pole) {
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    nurbs::BezierPatch p;
    p.degreeU = degU, p.degreeV = degV;
    p.u0 = 0.25 * uni(rng), p.u1 = p.u0 + 0.5 + 0.5 * (1 + uni(rng));
    p.v0 = 3 + uni(rng), p.v1 = p.v0 + 1e-3 + (1 + uni(rng));
    p.points.resize(std::size_t(degU + 1) * (degV + 1));
    for (int j = 0; j <= degV; ++j)
        for (int i = 0; i <= degU; ++i) {
            glm::dvec3 x(degU > 0 ? double(i) / degU : 0.5, degV > 0 ? double(j) / degV : 0.5,
                         bump * uni(rng));
            if (pole && j == 0) x = glm::dvec3(0.5, 0.0, 0.0);
            const double w = spread > 0 ? std::pow(10.0, spread * uni(rng)) : weight;
            p.At(i, j) = glm::dvec4(w * x, w);
        }
    return p;
}

struct ClipRun {
    std::vector<ClipRoot> roots;
    ClipStats stats;
};

// The kernel under test, without a ClipQuery (what the reference kernel knows).
int CurrentKernel(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
                  const RayPlanes& planes, const ClipOptions& options, ClipRoot* roots,
                  int maxRoots, ClipStats* stats) {
    return ClipPieceRoots(piece, projected, planes, options, roots, maxRoots, stats);
}

template <typename Kernel>
ClipRun Run(Kernel kernel, const nurbs::BezierPatch& piece, const glm::dvec2* net,
            const RayPlanes& planes, const ClipOptions& options) {
    ClipRun run;
    ClipRoot roots[32];
    const int n = kernel(piece, net, planes, options, roots, 32, &run.stats);
    run.roots.assign(roots, roots + n);
    return run;
}

// Compares with == on doubles: bit for bit (NaNs, which neither kernel returns, would fail).
bool SameRuns(const ClipRun& a, const ClipRun& b) {
    if (a.roots.size() != b.roots.size()) return false;
    if (a.stats.steps != b.stats.steps || a.stats.roots != b.stats.roots ||
        a.stats.exhausted != b.stats.exhausted)
        return false;
    for (std::size_t k = 0; k < a.roots.size(); ++k) {
        const ClipRoot &x = a.roots[k], &y = b.roots[k];
        if (!(x.u == y.u && x.v == y.v && x.t == y.t && x.distance == y.distance)) return false;
        // +0 and -0 compare equal: the sign bits must agree too.
        if (std::signbit(x.u) != std::signbit(y.u) || std::signbit(x.v) != std::signbit(y.v) ||
            std::signbit(x.t) != std::signbit(y.t))
            return false;
    }
    return true;
}

TEST_CASE("ClipPieceRoots returns the reference kernel's roots and steps bit for bit", "[clip]") {
    // Degrees through each fixed instantiation and the generic path (degree 1, 4, 5+).
    const int degrees[][2] = {{3, 3}, {2, 2}, {2, 3}, {3, 2}, {1, 1}, {1, 3},
                              {3, 1}, {4, 4}, {5, 5}, {6, 2}, {2, 7}, {3, 4}};
    std::mt19937_64 rng(20261217);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    int cases = 0, withRoots = 0, multiRoots = 0, exhausted = 0, totalSteps = 0;
    int kinds[4] = {0, 0, 0, 0};  // plain, rational, pole, rational pole
    for (int trial = 0; trial < 24000; ++trial) {
        const auto& deg = degrees[trial % 12];
        const int kind = (trial / 12) % 4;
        const double bump = (trial / 48) % 3 == 0 ? 0.05 : (trial / 48) % 3 == 1 ? 0.4 : 1.5;
        const double spread = (kind & 1) ? ((trial / 144) % 2 ? 3.0 : 0.5) : 0.0;
        // Equal weights other than 1 take the non-rational setup with a scale to divide by.
        const double weight = (trial / 144) % 3 == 2 ? std::pow(10.0, 2 * uni(rng) - 1) : 1.0;
        const nurbs::BezierPatch piece =
            RandomPiece(rng, deg[0], deg[1], bump, spread, weight, kind & 2);
        ++kinds[kind];
        // Rays at a point of the piece (a hit), near its edge, grazing (direction nearly in the
        // sheet), and at random; the direction's length varies.
        const double s = 1.2 * uni(rng) - 0.1, r = 1.2 * uni(rng) - 0.1;
        const glm::dvec4 h = piece.EvaluateHomogeneous(piece.u0 + s * (piece.u1 - piece.u0),
                                                       piece.v0 + r * (piece.v1 - piece.v0));
        const glm::dvec3 target = glm::dvec3(h) / h.w;
        glm::dvec3 dir(normal(rng), normal(rng), normal(rng));
        if (trial % 5 == 0) dir.z *= 1e-3;              // grazing
        if (trial % 7 == 0) dir = glm::dvec3(0, 0, 1);  // axis-aligned
        dir *= std::pow(10.0, 2 * uni(rng) - 1);
        glm::dvec3 origin = target - 3.0 * dir;
        if (trial % 3 == 2) origin += 0.3 * glm::dvec3(normal(rng), normal(rng), normal(rng));
        const RayPlanes planes(origin, dir);
        glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
        ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
        ClipOptions options;
        if (trial % 11 == 0) options.maxSteps = 1 + trial % 40;  // exhaustion mid-stack
        if (trial % 13 == 0) options.paramTolerance = 1e-3;
        if (trial % 17 == 0) options.paramTolerance = 1e-12;
        const ClipRun want = Run(ReferenceClipPieceRoots, piece, net, planes, options);
        const ClipRun got = Run(CurrentKernel, piece, net, planes, options);
        INFO("trial " << trial << " degrees " << deg[0] << "x" << deg[1] << " kind " << kind);
        REQUIRE(SameRuns(want, got));
        ++cases;
        withRoots += !want.roots.empty();
        multiRoots += want.roots.size() > 1;
        exhausted += want.stats.exhausted;
        totalSteps += want.stats.steps;
    }
    // The comparison met hits, several roots per piece, exhaustion and real subdivision.
    CHECK(withRoots > cases / 4);
    CHECK(multiRoots > 100);
    CHECK(exhausted > 100);
    CHECK(totalSteps > 5 * cases);
}

TEST_CASE("ClipPieceRoots equals the reference on degenerate nets", "[clip]") {
    // Flat, collapsed and zero nets drive ClipDirection onto its fallback lines and the kernel
    // onto its floor tolerance; both kernels must agree there too.
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    const int degrees[][2] = {{3, 3}, {2, 2}, {2, 3}, {3, 2}, {5, 5}};
    for (int trial = 0; trial < 3000; ++trial) {
        const auto& deg = degrees[trial % 5];
        nurbs::BezierPatch piece;
        piece.degreeU = deg[0], piece.degreeV = deg[1];
        piece.points.resize(std::size_t(deg[0] + 1) * (deg[1] + 1));
        const int mode = (trial / 5) % 6;
        for (int j = 0; j <= deg[1]; ++j)
            for (int i = 0; i <= deg[0]; ++i) {
                glm::dvec3 x(double(i) / deg[0], double(j) / deg[1], 0.0);
                if (mode == 0) x = glm::dvec3(0.5, 0.5, 0.0);                 // one point
                if (mode == 1) x = glm::dvec3(double(i) / deg[0], 0.5, 0.0);  // a segment in u
                if (mode == 2) x = glm::dvec3(0.5, double(j) / deg[1], 0.0);  // a segment in v
                if (mode == 3 && (i == 0 || j == deg[1]))
                    x = glm::dvec3(0.0, 1.0, 0.0);     // two poles
                if (mode == 4) x.z = 1e-9 * uni(rng);  // nearly flat
                if (mode == 5) x.z = 0.3 * x.x * x.y;  // ray in the sheet
                const double w = trial % 2 ? 1.0 : 0.5 + std::abs(uni(rng));
                piece.At(i, j) = glm::dvec4(w * x, w);
            }
        glm::dvec3 origin(0.5 + 0.01 * uni(rng), 0.5 + 0.01 * uni(rng), -2.0);
        glm::dvec3 dir(0.001 * uni(rng), 0.001 * uni(rng), 1.0);
        if (mode == 5)
            origin = glm::dvec3(-1, 0.5 + 0.1 * uni(rng), 0.0), dir = glm::dvec3(1, 0, 0);
        const RayPlanes planes(origin, dir);
        glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
        ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
        ClipOptions options;
        options.maxSteps = trial % 3 == 0 ? 300 : 4000;
        const ClipRun want = Run(ReferenceClipPieceRoots, piece, net, planes, options);
        const ClipRun got = Run(CurrentKernel, piece, net, planes, options);
        INFO("trial " << trial << " mode " << mode);
        REQUIRE(SameRuns(want, got));
    }
}

}  // namespace
}  // namespace nsc::render
