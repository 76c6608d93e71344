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
    const int nu = degU + 1;
    Interval J[2][2];  // J[component][direction]
    for (int j = 0; j <= degV; ++j)
        for (int i = 0; i < degU; ++i) {
            const glm::dvec2 d = double(degU) * (net[i + 1 + j * nu] - net[i + j * nu]);
            J[0][0].Add(d.x), J[1][0].Add(d.y);
        }
    for (int j = 0; j < degV; ++j)
        for (int i = 0; i <= degU; ++i) {
            const glm::dvec2 d = double(degV) * (net[i + (j + 1) * nu] - net[i + j * nu]);
            J[0][1].Add(d.x), J[1][1].Add(d.y);
        }
    if (degU == 0 || degV == 0) return HUGE_VAL;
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
            const double lo = a.lo + b.lo, hi = a.hi + b.hi, delta = i == k ? 1.0 : 0.0;
            row += std::max(std::abs(delta - lo), std::abs(delta - hi));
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
    glm::dvec2 weightNet[nurbs::kMaxOrder * nurbs::kMaxOrder];
    for (int k = 0; k < count; ++k) {
        const double w = piece.points[k].w;
        if (!(w > 0)) return false;
        wMin = std::min(wMin, w), wMax = std::max(wMax, w);
        weightNet[k] = {w, 0.0};
        geomScale = std::max(geomScale, std::max(std::abs(net[k].x), std::abs(net[k].y)) / w);
    }
    if (!(geomScale > 0)) return false;
    const bool rational = wMax > wMin;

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
            tHom[k] = glm::dot(glm::dvec3(P) - P.w * planes.origin, planes.direction) * planes.invDirLength2;
            tAbs = std::max(tAbs, std::abs(tHom[k] / P.w));
        }
        double dT[2] = {0, 0}, dW[2] = {0, 0};
        for (int j = 0; j <= degV; ++j)
            for (int i = 0; i <= degU; ++i) {
                const int k = i + j * nu;
                if (i < degU) {
                    dT[0] = std::max(dT[0], degU * std::abs(tHom[k + 1] - tHom[k]));
                    dW[0] = std::max(dW[0], degU * std::abs(piece.points[k + 1].w - piece.points[k].w));
                }
                if (j < degV) {
                    dT[1] = std::max(dT[1], degV * std::abs(tHom[k + nu] - tHom[k]));
                    dW[1] = std::max(dW[1], degV * std::abs(piece.points[k + nu].w - piece.points[k].w));
                }
            }
        const double Ls = (dT[0] + tAbs * dW[0]) / wMin, Lr = (dT[1] + tAbs * dW[1]) / wMin;
        // Rounding in t itself: relative to the control points' t and the origin's size.
        const double guard =
            1e-12 * (tAbs + glm::length(planes.origin) * std::sqrt(planes.invDirLength2));
        const glm::dvec4 h = EvaluatePieceHomogeneous(
            piece, piece.u0 + s * (piece.u1 - piece.u0), piece.v0 + r * (piece.v1 - piece.v0));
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
                                    std::abs(A[1][0] * gAt.x + A[1][1] * gAt.y)) / (1 - kappa);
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
