#include "renderer/methods/start_root.h"

#include <algorithm>
#include <cmath>

namespace nsc::render {
namespace {

struct Interval {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    void Add(double x) { lo = std::min(lo, x), hi = std::max(hi, x); }
    double Mid() const { return 0.5 * (lo + hi); }
};

// Interval of a * [x.lo, x.hi].
Interval Scale(double a, const Interval& x) {
    Interval r;
    r.Add(a * x.lo);
    r.Add(a * x.hi);
    return r;
}

// kappa = ||I - A J||∞ over the box the net covers, J its interval Jacobian (d/ds, d/dr in the
// net's own local parameters), A the inverse of J's midpoint; HUGE_VAL when that is singular.
template <int kDU, int kDV>
double Contraction(const glm::dvec2* net, int degUArg, int degVArg, double A[2][2]) {
    const int degU = kDU > 0 ? kDU : degUArg, degV = kDV > 0 ? kDV : degVArg;
    if (degU == 0 || degV == 0) return HUGE_VAL;
    const int nu = degU + 1;
    // The ranges of the net's differences, scaled by the degree afterwards: the same doubles as
    // scaling each difference (rounding is monotone), in plain scalar loops (this runs for
    // every shadow ray leaving a NURBS surface).
    double lo[4] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL};
    double hi[4] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int j = 0; j <= degV; ++j)
        for (int i = 0; i < degU; ++i) {
            const glm::dvec2 &a = net[i + j * nu], &b = net[i + 1 + j * nu];
            const double dx = b.x - a.x, dy = b.y - a.y;
            lo[0] = std::min(lo[0], dx), hi[0] = std::max(hi[0], dx);
            lo[1] = std::min(lo[1], dy), hi[1] = std::max(hi[1], dy);
        }
    for (int j = 0; j < degV; ++j)
        for (int i = 0; i <= degU; ++i) {
            const glm::dvec2 &a = net[i + j * nu], &b = net[i + (j + 1) * nu];
            const double dx = b.x - a.x, dy = b.y - a.y;
            lo[2] = std::min(lo[2], dx), hi[2] = std::max(hi[2], dx);
            lo[3] = std::min(lo[3], dy), hi[3] = std::max(hi[3], dy);
        }
    Interval J[2][2];  // J[component][direction]
    const double fu = double(degU), fv = double(degV);
    J[0][0] = {fu * lo[0], fu * hi[0]}, J[1][0] = {fu * lo[1], fu * hi[1]};
    J[0][1] = {fv * lo[2], fv * hi[2]}, J[1][1] = {fv * lo[3], fv * hi[3]};
    const double m00 = J[0][0].Mid(), m01 = J[0][1].Mid(), m10 = J[1][0].Mid(), m11 = J[1][1].Mid();
    const double det = m00 * m11 - m01 * m10;
    const double scale = std::max({std::abs(m00), std::abs(m01), std::abs(m10), std::abs(m11)});
    if (!(std::abs(det) > 1e-12 * scale * scale) || !std::isfinite(det)) return HUGE_VAL;
    A[0][0] = m11 / det, A[0][1] = -m01 / det, A[1][0] = -m10 / det, A[1][1] = m00 / det;
    double kappa = 0;
    for (int i = 0; i < 2; ++i) {
        double row = 0;
        for (int k = 0; k < 2; ++k) {
            const Interval a = Scale(A[i][0], J[0][k]), b = Scale(A[i][1], J[1][k]);
            const double sumLo = a.lo + b.lo, sumHi = a.hi + b.hi, delta = i == k ? 1.0 : 0.0;
            row += std::max(std::abs(delta - sumLo), std::abs(delta - sumHi));
        }
        kappa = std::max(kappa, row);
    }
    return std::isfinite(kappa) ? kappa : HUGE_VAL;
}

template <int kDU, int kDV>
bool Prove(const nurbs::BezierPatch& piece, const glm::dvec2* net, const RayPlanes& planes,
           double s0, double r0, double tMin, ClipQuery* query) {
    const int degU = kDU > 0 ? kDU : piece.degreeU, degV = kDV > 0 ? kDV : piece.degreeV;
    const int nu = degU + 1, count = nu * (degV + 1);
    if (degU < 1 || degV < 1 || count > nurbs::kMaxOrder * nurbs::kMaxOrder) return false;
    // Weights and the net's scale (for Newton's tolerance).
    double wMin = HUGE_VAL, wMax = 0, geomScale = 0;
    for (int k = 0; k < count; ++k) {
        const double w = piece.points[k].w;
        if (!(w > 0)) return false;
        wMin = std::min(wMin, w), wMax = std::max(wMax, w);
        geomScale = std::max(geomScale, std::max(std::abs(net[k].x), std::abs(net[k].y)) / w);
    }
    if (!(geomScale > 0)) return false;
    const bool rational = wMax > wMin;
    glm::dvec2 weightNet[nurbs::kMaxOrder * nurbs::kMaxOrder];
    if (rational)
        for (int k = 0; k < count; ++k) weightNet[k] = {piece.points[k].w, 0.0};

    // The root near the start, by Newton on the whole piece.
    double s = std::clamp(s0, 0.0, 1.0), r = std::clamp(r0, 0.0, 1.0);
    int iterations = 0;
    if (!NewtonOnNet(net, degU, degV, &s, &r, 1e-13 * geomScale, 6, 0.0, &iterations,
                     rational ? weightNet : nullptr))
        return false;
    s = std::clamp(s, 0.0, 1.0), r = std::clamp(r, 0.0, 1.0);

    // Bounds on |dt/ds| and |dt/dr| over the piece, once a box is proved injective: t = T / W
    // with T the net of w * t of the control points, so dt = (dT - t dW) / W, |t| <= tAbs
    // (convex hull) and W >= wMin.
    auto rootBehind = [&](double rho, double widthS, double widthR) {
        double tHom[nurbs::kMaxOrder * nurbs::kMaxOrder], tAbs = 0;
        for (int k = 0; k < count; ++k) {
            const glm::dvec4& P = piece.points[k];
            tHom[k] = glm::dot(glm::dvec3(P) - P.w * planes.origin, planes.direction) *
                      planes.invDirLength2;
            tAbs = std::max(tAbs, std::abs(tHom[k] / P.w));
        }
        double dT[2] = {0, 0}, dW[2] = {0, 0};
        for (int j = 0; j <= degV; ++j)
            for (int i = 0; i <= degU; ++i) {
                const int k = i + j * nu;
                if (i < degU) {
                    dT[0] = std::max(dT[0], degU * std::abs(tHom[k + 1] - tHom[k]));
                    dW[0] =
                        std::max(dW[0], degU * std::abs(piece.points[k + 1].w - piece.points[k].w));
                }
                if (j < degV) {
                    dT[1] = std::max(dT[1], degV * std::abs(tHom[k + nu] - tHom[k]));
                    dW[1] = std::max(dW[1],
                                     degV * std::abs(piece.points[k + nu].w - piece.points[k].w));
                }
            }
        const double Ls = (dT[0] + tAbs * dW[0]) / wMin, Lr = (dT[1] + tAbs * dW[1]) / wMin;
        // Rounding in t itself: relative to the control points' t and the origin's size.
        const double guard =
            1e-12 * (tAbs + glm::length(planes.origin) * std::sqrt(planes.invDirLength2));
        const glm::dvec4 h = EvaluatePieceHomogeneous(piece, piece.u0 + s * (piece.u1 - piece.u0),
                                                      piece.v0 + r * (piece.v1 - piece.v0));
        if (!(h.w > 0) || !std::isfinite(tAbs)) return false;
        const double tAt = planes.ParameterOf(glm::dvec3(h) / h.w);
        return tAt + rho * (Ls * widthS + Lr * widthR) + guard < tMin;
    };
    const glm::dvec2 gAt = EvaluateNetAny(net, degU, degV, s, r).g;

    glm::dvec2 sub[nurbs::kMaxOrder * nurbs::kMaxOrder];
    // The whole piece first (often provable on gently curved pieces: nothing to clip at all),
    // then boxes around the root, each a quarter of the last.
    for (double half : {1.0, 0.25, 1.0 / 16}) {
        const double a = std::max(0.0, s - half), b = std::min(1.0, s + half);
        const double c = std::max(0.0, r - half), d = std::min(1.0, r + half);
        const glm::dvec2* box = net;
        if (a > 0 || b < 1 || c > 0 || d < 1) {
            std::copy_n(net, count, sub);
            if (a > 0 || b < 1)
                for (int j = 0; j <= degV; ++j) Restrict<kDU>(sub + j * nu, degU, 1, a, b);
            if (c > 0 || d < 1)
                for (int i = 0; i <= degU; ++i) Restrict<kDV>(sub + i, degV, nu, c, d);
            box = sub;
        }
        double A[2][2];
        const double kappa = Contraction<kDU, kDV>(box, degU, degV, A);
        if (!(kappa <= 0.75)) continue;  // not proved injective here: a smaller box
        // The box's root is within rho (box-local units) of (s, r); its t within dt of tAt.
        const double rho = std::max(std::abs(A[0][0] * gAt.x + A[0][1] * gAt.y),
                                    std::abs(A[1][0] * gAt.x + A[1][1] * gAt.y)) /
                           (1 - kappa);
        if (!rootBehind(rho, b - a, d - c)) return false;  // a root the ray may report: clip it
        query->exS0 = a, query->exS1 = b, query->exR0 = c, query->exR1 = d;
        return true;
    }
    return false;
}

}  // namespace

bool ProveStartRoot(const nurbs::BezierPatch& piece, const glm::dvec2* net, const RayPlanes& planes,
                    double s0, double r0, double tMin, ClipQuery* query) {
    const int du = piece.degreeU, dv = piece.degreeV;
    if (du == 3 && dv == 3) return Prove<3, 3>(piece, net, planes, s0, r0, tMin, query);
    if (du == 2 && dv == 2) return Prove<2, 2>(piece, net, planes, s0, r0, tMin, query);
    if (du == 2 && dv == 3) return Prove<2, 3>(piece, net, planes, s0, r0, tMin, query);
    if (du == 3 && dv == 2) return Prove<3, 2>(piece, net, planes, s0, r0, tMin, query);
    return Prove<0, 0>(piece, net, planes, s0, r0, tMin, query);
}

}  // namespace nsc::render
