#include "renderer/methods/bezier_clip.h"

#include <algorithm>
#include <cmath>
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
        if (pool.size() < std::size_t(slotsUsed) * stride) pool.resize(std::size_t(slotsUsed) * stride * 2);
        return s;
    }
    void Release(int slot) { freeSlots.push_back(slot); }
    glm::dvec2* Net(int slot) { return &pool[std::size_t(slot) * stride]; }
    int slotsUsed = 0;
};

thread_local Scratch tScratch;

// Keep the part [a, b] (0 <= a < b <= 1) of a polygon, exactly by de Casteljau: the right part
// at a (in place, the last point of each level), then the left part of that at (b-a)/(1-a).
void Restrict(glm::dvec2* p, int degree, int stride, double a, double b) {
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

}  // namespace

bool HullZeroRange(const double* dmin, const double* dmax, int n, double* lo, double* hi) {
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

namespace {

// Clip direction: true for u (distances from a line parallel to the net's v-direction).
bool ClipDirection(const glm::dvec2* net, int degU, int degV, bool alongU, double* lo, double* hi) {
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
    return HullZeroRange(dmin, dmax, n, lo, hi);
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

int ClipPieceRoots(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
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
            geomScale = std::max(geomScale, std::max(std::abs(projected[k].x), std::abs(projected[k].y)) / w);
    }
    if (!(wMin > 0)) wMin = 1;  // the kernel rejects such weights; stay finite regardless
    if (!(geomScale > 0)) geomScale = 1;
    const bool rational = wMax > wMin;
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
        const bool polished =
            NewtonOnNet(projected, degU, degV, &ps, &pr, gTol, 8, 2 * box.tol, &iterations,
                        rational ? weightNet : nullptr) &&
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
            if (!ClipDirection(net, degU, degV, true, &a, &b)) { keep = false; break; }
            constexpr double kWiden = 1e-7;
            a = std::max(0.0, a - kWiden), b = std::min(1.0, b + kWiden);
            if (a > 0 || b < 1) {
                for (int j = 0; j < nv; ++j) Restrict(net + j * nu, degU, 1, a, b);
                const double ns0 = box.s0 + a * ws, ns1 = box.s0 + b * ws;
                box.s0 = ns0, box.s1 = ns1;
            }
            double c, d;
            if (!ClipDirection(net, degU, degV, false, &c, &d)) { keep = false; break; }
            c = std::max(0.0, c - kWiden), d = std::min(1.0, d + kWiden);
            if (c > 0 || d < 1) {
                for (int i = 0; i < nu; ++i) Restrict(net + i, degV, nu, c, d);
                const double nr0 = box.r0 + c * wr, nr1 = box.r0 + d * wr;
                box.r0 = nr0, box.r1 = nr1;
            }
            const double nws = box.s1 - box.s0, nwr = box.r1 - box.r0;
            // Poor progress in a direction not yet converged (several roots, a tangency): halve
            // it (the wider of the two when both are poor).
            const bool poorU = nws > box.tol && nws > 0.8 * ws, poorV = nwr > box.tol && nwr > 0.8 * wr;
            if (poorU || poorV) {
                const int other = sc.Acquire();
                net = sc.Net(box.slot);  // the pool may have moved
                glm::dvec2* netB = sc.Net(other);
                std::copy_n(net, count, netB);
                BoxHeader boxB = box;
                boxB.slot = other;
                if (poorU && (!poorV || nws >= nwr)) {
                    for (int j = 0; j < nv; ++j) {
                        Restrict(net + j * nu, degU, 1, 0.0, 0.5);
                        Restrict(netB + j * nu, degU, 1, 0.5, 1.0);
                    }
                    box.s1 = boxB.s0 = 0.5 * (box.s0 + box.s1);
                } else {
                    for (int i = 0; i < nu; ++i) {
                        Restrict(net + i, degV, nu, 0.0, 0.5);
                        Restrict(netB + i, degV, nu, 0.5, 1.0);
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

}  // namespace nsc::render
