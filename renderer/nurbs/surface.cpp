#include "renderer/nurbs/surface.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace nsc::nurbs {

namespace {

std::vector<double> ClampedUniform(int count, int order) {
    std::vector<double> k(count + order);
    const int spans = count - order + 1;
    for (int i = 0; i < count + order; ++i) {
        const int m = std::clamp(i - order + 1, 0, spans);
        k[i] = double(m) / double(spans);
    }
    return k;
}

std::string CheckKnots(const char* field, std::span<const double> knots, int count, int order) {
    std::ostringstream os;
    os.precision(17);
    if (int(knots.size()) != count + order) {
        os << field << ": expected " << count + order << " knots (size + order), got "
           << knots.size();
        return os.str();
    }
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i])) {
            os << field << ": knot " << i << " is not a finite number";
            return os.str();
        }
        if (i > 0 && knots[i] < knots[i - 1]) {
            os << field << ": knots must be non-decreasing, but knot " << i << " (" << knots[i]
               << ") < knot " << i - 1 << " (" << knots[i - 1] << ")";
            return os.str();
        }
    }
    // A value repeated more than `order` times only gives basis functions that vanish; every
    // algorithm here divides by knot differences that straddle a non-empty span, so it is safe.
    if (!(knots[order - 1] < knots[count])) {
        os << field << ": the domain [knot " << order - 1 << ", knot " << count
           << "] has zero width (expected knot " << order - 1 << " < knot " << count << ")";
        return os.str();
    }
    return {};
}

std::string CheckRange(const char* field, glm::dvec2 range, double lo, double hi) {
    std::ostringstream os;
    os.precision(17);
    if (!std::isfinite(range.x) || !std::isfinite(range.y)) {
        os << field << ": not a finite number";
        return os.str();
    }
    if (!(range.x < range.y)) {
        os << field << ": empty or inverted range <" << range.x << ", " << range.y
           << "> (expected lo < hi)";
        return os.str();
    }
    const double slack = 1e-12 * std::max(1.0, hi - lo);
    if (range.x < lo - slack || range.y > hi + slack) {
        os << field << ": <" << range.x << ", " << range.y << "> is outside the domain <" << lo
           << ", " << hi << ">";
        return os.str();
    }
    return {};
}

// The local Bézier points of one span of a curve by blossoming: point i is the blossom
// f(a^(p-i), b^i) of the span [a, b] = [t[p-1], t[p]], with t the 2p knots around the span
// (U[k-p+1..k+p]) and c the p+1 control points P[k-p..k] at stride `stride`.
void SpanToBezier(const glm::dvec4* c, int stride, int p, const double* t, glm::dvec4* out,
                  int outStride) {
    const double a = t[p - 1], b = t[p];
    glm::dvec4 d[kMaxOrder];
    for (int i = 0; i <= p; ++i) {
        for (int j = 0; j <= p; ++j) d[j] = c[j * stride];
        for (int r = 1; r <= p; ++r) {
            const double x = r <= i ? b : a;
            for (int j = p; j >= r; --j) {
                const double alpha = (x - t[j - 1]) / (t[j + p - r] - t[j - 1]);
                d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
            }
        }
        out[i * outStride] = d[p];
    }
}

// A5.1 on one curve (n+1 homogeneous points at `stride`), knot u inserted r times into span k
// where it has multiplicity s. Q receives n+r+1 points at `qStride`.
void CurveKnotIns(int n, int p, const double* UP, const glm::dvec4* P, int stride, double u, int k,
                  int s, int r, glm::dvec4* Q, int qStride) {
    glm::dvec4 R[kMaxOrder];
    for (int i = 0; i <= k - p; ++i) Q[i * qStride] = P[i * stride];
    for (int i = k - s; i <= n; ++i) Q[(i + r) * qStride] = P[i * stride];
    for (int i = 0; i <= p - s; ++i) R[i] = P[(k - p + i) * stride];
    int L = k - p;
    for (int j = 1; j <= r; ++j) {
        L = k - p + j;
        for (int i = 0; i <= p - j - s; ++i) {
            const double alpha = (u - UP[L + i]) / (UP[i + k + 1] - UP[L + i]);
            R[i] = alpha * R[i + 1] + (1.0 - alpha) * R[i];
        }
        Q[L * qStride] = R[0];
        Q[(k + r - j - s) * qStride] = R[p - j - s];
    }
    for (int i = L + 1; i < k - s; ++i) Q[i * qStride] = R[i - L];
}

std::vector<double> Breaks(const std::vector<double>& U, int order, int count) {
    std::vector<double> b;
    for (int i = order - 1; i <= count; ++i)
        if (b.empty() || U[i] > b.back()) b.push_back(U[i]);
    return b;
}

}  // namespace

// ---- construction ----

std::string Surface::Check(int orderU, int orderV, int countU, int countV,
                           std::span<const double> knotsU, std::span<const double> knotsV,
                           std::span<const glm::dvec4> points, glm::dvec2 uRange,
                           glm::dvec2 vRange) {
    std::ostringstream os;
    os.precision(17);
    if (orderU < 2 || orderU > kMaxOrder || orderV < 2 || orderV > kMaxOrder) {
        os << "order: <" << orderU << ", " << orderV << "> out of range (each order must be 2.."
           << kMaxOrder << ")";
        return os.str();
    }
    if (countU < orderU || countV < orderV) {
        os << "size: <" << countU << ", " << countV << "> too small for order <" << orderU << ", "
           << orderV << "> (expected size >= order)";
        return os.str();
    }
    if (double(countU) * double(countV) > 1e8) {
        os << "size: <" << countU << ", " << countV << "> too many control points";
        return os.str();
    }
    std::vector<double> du, dv;
    if (knotsU.empty()) du = ClampedUniform(countU, orderU), knotsU = du;
    if (knotsV.empty()) dv = ClampedUniform(countV, orderV), knotsV = dv;
    if (auto e = CheckKnots("u_knots", knotsU, countU, orderU); !e.empty()) return e;
    if (auto e = CheckKnots("v_knots", knotsV, countV, orderV); !e.empty()) return e;
    if (points.size() != std::size_t(countU) * std::size_t(countV)) {
        os << "points: expected " << countU * countV << " points (size u * size v), got "
           << points.size();
        return os.str();
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
        const glm::dvec4& p = points[k];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
            !std::isfinite(p.w)) {
            os << "points: point " << k << " has a component that is not a finite number";
            return os.str();
        }
        if (!(p.w > 0)) {
            os << "points: point " << k << " has weight " << p.w << " (expected w > 0)";
            return os.str();
        }
    }
    if (uRange.x < uRange.y || uRange.x > uRange.y)  // given (lo == hi means "whole domain")
        if (auto e = CheckRange("u_range", uRange, knotsU[orderU - 1], knotsU[countU]); !e.empty())
            return e;
    if (vRange.x < vRange.y || vRange.x > vRange.y)
        if (auto e = CheckRange("v_range", vRange, knotsV[orderV - 1], knotsV[countV]); !e.empty())
            return e;
    return {};
}

Surface::Surface(const scene::NurbsPatch& patch) {
    // The scene description always carries an explicit range; an empty one is an error there.
    std::string e = Check(patch.orderU, patch.orderV, patch.countU, patch.countV, patch.knotsU,
                          patch.knotsV, patch.points, patch.uRange, patch.vRange);
    if (e.empty() && !(patch.uRange.x < patch.uRange.y))
        e = CheckRange("u_range", patch.uRange, 0, 0);
    if (e.empty() && !(patch.vRange.x < patch.vRange.y))
        e = CheckRange("v_range", patch.vRange, 0, 0);
    if (!e.empty()) throw std::invalid_argument(e);
    Init(patch.orderU, patch.orderV, patch.countU, patch.countV, patch.knotsU, patch.knotsV,
         patch.points, patch.uRange, patch.vRange);
    if (!patch.trimLoops.empty()) trim_ = std::make_shared<const Trim>(patch.trimLoops);
}

Surface::Surface(int orderU, int orderV, int countU, int countV, std::vector<double> knotsU,
                 std::vector<double> knotsV, std::span<const glm::dvec4> points, glm::dvec2 uRange,
                 glm::dvec2 vRange) {
    const std::string e =
        Check(orderU, orderV, countU, countV, knotsU, knotsV, points, uRange, vRange);
    if (!e.empty()) throw std::invalid_argument(e);
    Init(orderU, orderV, countU, countV, std::move(knotsU), std::move(knotsV), points, uRange,
         vRange);
}

void Surface::Init(int orderU, int orderV, int countU, int countV, std::vector<double> knotsU,
                   std::vector<double> knotsV, std::span<const glm::dvec4> euclidean,
                   glm::dvec2 uRange, glm::dvec2 vRange) {
    orderU_ = orderU;
    orderV_ = orderV;
    countU_ = countU;
    countV_ = countV;
    knotsU_ = knotsU.empty() ? ClampedUniform(countU, orderU) : std::move(knotsU);
    knotsV_ = knotsV.empty() ? ClampedUniform(countV, orderV) : std::move(knotsV);
    cw_.resize(euclidean.size());
    for (std::size_t k = 0; k < euclidean.size(); ++k) {
        const glm::dvec4& p = euclidean[k];
        cw_[k] = glm::dvec4(p.x * p.w, p.y * p.w, p.z * p.w, p.w);
    }
    uRange_ = uRange;
    vRange_ = vRange;
    if (!(uRange_.x < uRange_.y)) uRange_ = UDomain();
    if (!(vRange_.x < vRange_.y)) vRange_ = VDomain();
    SetRange(uRange_, vRange_);
    UpdateDerived();
}

void Surface::UpdateDerived() {
    rational_ = false;
    for (const auto& p : cw_)
        if (p.w != cw_[0].w) rational_ = true;
    const double diag = glm::length(HullBounds().Diagonal());
    hullDiagonal_ = diag > 0 && std::isfinite(diag) ? diag : 1.0;
}

Surface Surface::FromBezier(const BezierPatch& patch) {
    Surface s;
    const int p = patch.degreeU, q = patch.degreeV;
    s.orderU_ = p + 1;
    s.orderV_ = q + 1;
    s.countU_ = p + 1;
    s.countV_ = q + 1;
    s.knotsU_.assign(2 * (p + 1), patch.u0);
    std::fill(s.knotsU_.begin() + p + 1, s.knotsU_.end(), patch.u1);
    s.knotsV_.assign(2 * (q + 1), patch.v0);
    std::fill(s.knotsV_.begin() + q + 1, s.knotsV_.end(), patch.v1);
    s.cw_ = patch.points;
    s.uRange_ = {patch.u0, patch.u1};
    s.vRange_ = {patch.v0, patch.v1};
    s.UpdateDerived();
    return s;
}

void Surface::SetRange(glm::dvec2 uRange, glm::dvec2 vRange) {
    const glm::dvec2 ud = UDomain(), vd = VDomain();
    uRange_ = {std::clamp(uRange.x, ud.x, ud.y), std::clamp(uRange.y, ud.x, ud.y)};
    vRange_ = {std::clamp(vRange.x, vd.x, vd.y), std::clamp(vRange.y, vd.x, vd.y)};
    if (!(uRange_.x < uRange_.y)) uRange_ = ud;
    if (!(vRange_.x < vRange_.y)) vRange_ = vd;
}

glm::dvec3 Surface::ControlPoint(int i, int j) const {
    const glm::dvec4& p = cw_[i + j * countU_];
    return glm::dvec3(p) / p.w;
}

std::vector<double> Surface::BreaksU() const {
    return Breaks(knotsU_, orderU_, countU_);
}
std::vector<double> Surface::BreaksV() const {
    return Breaks(knotsV_, orderV_, countV_);
}

double Surface::ClampU(double u) const {
    const glm::dvec2 d = UDomain();
    return u > d.x ? (u < d.y ? u : d.y) : d.x;  // NaN -> lo
}
double Surface::ClampV(double v) const {
    const glm::dvec2 d = VDomain();
    return v > d.x ? (v < d.y ? v : d.y) : d.x;
}

int Surface::FindSpanU(double u) const {
    return FindSpan(countU_ - 1, orderU_ - 1, knotsU_.data(), u);
}
int Surface::FindSpanV(double v) const {
    return FindSpan(countV_ - 1, orderV_ - 1, knotsV_.data(), v);
}

// ---- evaluation ----

glm::dvec4 Surface::EvaluateHomogeneous(double u, double v) const {
    u = ClampU(u);
    v = ClampV(v);
    const int p = orderU_ - 1, q = orderV_ - 1;
    const int su = FindSpanU(u), sv = FindSpanV(v);
    double Nu[kMaxOrder], Nv[kMaxOrder];
    BasisFuns(su, u, p, knotsU_.data(), Nu);
    BasisFuns(sv, v, q, knotsV_.data(), Nv);
    glm::dvec4 s(0);
    for (int l = 0; l <= q; ++l) {
        const glm::dvec4* row = &cw_[(su - p) + (sv - q + l) * countU_];
        glm::dvec4 t(0);
        for (int k = 0; k <= p; ++k) t += Nu[k] * row[k];
        s += Nv[l] * t;
    }
    return s;
}

HomogeneousDerivs Surface::EvaluateHomogeneousDerivs(double u, double v, int order) const {
    u = ClampU(u);
    v = ClampV(v);
    order = std::clamp(order, 0, kMaxDerivative);
    const int p = orderU_ - 1, q = orderV_ - 1;
    const int su = FindSpanU(u), sv = FindSpanV(v);
    if (order == 1) {  // the Newton fast path
        double Nu[kMaxOrder], dNu[kMaxOrder], Nv[kMaxOrder], dNv[kMaxOrder];
        BasisFunsDers1(su, u, p, knotsU_.data(), Nu, dNu);
        BasisFunsDers1(sv, v, q, knotsV_.data(), Nv, dNv);
        HomogeneousDerivs d;
        for (int l = 0; l <= q; ++l) {
            const glm::dvec4* row = &cw_[(su - p) + (sv - q + l) * countU_];
            glm::dvec4 t0(0), t1(0);
            for (int k = 0; k <= p; ++k) {
                t0 += Nu[k] * row[k];
                t1 += dNu[k] * row[k];
            }
            d.S += Nv[l] * t0;
            d.Su += Nv[l] * t1;
            d.Sv += dNv[l] * t0;
        }
        return d;
    }
    double Nu[(kMaxDerivative + 1) * kMaxOrder], Nv[(kMaxDerivative + 1) * kMaxOrder];
    DersBasisFuns(su, u, p, order, knotsU_.data(), Nu);
    DersBasisFuns(sv, v, q, order, knotsV_.data(), Nv);
    // A3.6: skl[k][l] = d^(k+l) Sw / du^k dv^l for k + l <= order.
    glm::dvec4 skl[kMaxDerivative + 1][kMaxDerivative + 1] = {};
    glm::dvec4 temp[kMaxOrder];
    for (int k = 0; k <= order; ++k) {
        const double* nu = Nu + k * (p + 1);
        for (int s = 0; s <= q; ++s) {
            const glm::dvec4* row = &cw_[(su - p) + (sv - q + s) * countU_];
            glm::dvec4 t(0);
            for (int r = 0; r <= p; ++r) t += nu[r] * row[r];
            temp[s] = t;
        }
        for (int l = 0; l <= order - k; ++l) {
            const double* nv = Nv + l * (q + 1);
            glm::dvec4 t(0);
            for (int s = 0; s <= q; ++s) t += nv[s] * temp[s];
            skl[k][l] = t;
        }
    }
    HomogeneousDerivs d;
    d.S = skl[0][0];
    if (order >= 1) {
        d.Su = skl[1][0];
        d.Sv = skl[0][1];
    }
    if (order >= 2) {
        d.Suu = skl[2][0];
        d.Suv = skl[1][1];
        d.Svv = skl[0][2];
    }
    return d;
}

glm::dvec3 Surface::Evaluate(double u, double v) const {
    const glm::dvec4 h = EvaluateHomogeneous(u, v);
    return glm::dvec3(h) / h.w;
}

SurfaceDerivs Surface::EvaluateDerivs(double u, double v, int order) const {
    order = std::clamp(order, 0, kMaxDerivative);
    const HomogeneousDerivs h = EvaluateHomogeneousDerivs(u, v, order);
    // Eq. 4.20 (A4.4) written out for k + l <= 2.
    SurfaceDerivs d;
    const double w = h.S.w, iw = 1.0 / w;
    d.S = glm::dvec3(h.S) * iw;
    if (order >= 1) {
        d.Su = (glm::dvec3(h.Su) - h.Su.w * d.S) * iw;
        d.Sv = (glm::dvec3(h.Sv) - h.Sv.w * d.S) * iw;
    }
    if (order >= 2) {
        d.Suu = (glm::dvec3(h.Suu) - 2.0 * h.Su.w * d.Su - h.Suu.w * d.S) * iw;
        d.Svv = (glm::dvec3(h.Svv) - 2.0 * h.Sv.w * d.Sv - h.Svv.w * d.S) * iw;
        d.Suv = (glm::dvec3(h.Suv) - h.Sv.w * d.Su - h.Su.w * d.Sv - h.Suv.w * d.S) * iw;
    }
    return d;
}

glm::dvec3 Surface::Normal(double u, double v) const {
    return NormalFromDerivs(EvaluateDerivs(u, v, 1), u, v);
}

glm::dvec3 Surface::NormalFromDerivs(const SurfaceDerivs& d, double u, double v) const {
    const glm::dvec2 ud = UDomain(), vd = VDomain();
    // Typical |Su| ~ hull / u-width; call a derivative "vanished" far below that.
    const double su = hullDiagonal_ / (ud.y - ud.x), sv = hullDiagonal_ / (vd.y - vd.x);
    const double lenU = glm::length(d.Su), lenV = glm::length(d.Sv);
    const bool zeroU = !(lenU > 1e-9 * su);
    const bool zeroV = !(lenV > 1e-9 * sv);
    const glm::dvec3 n = glm::cross(d.Su, d.Sv);
    const double ln = glm::length(n);
    if (!zeroU && !zeroV && ln > 1e-9 * lenU * lenV && std::isfinite(ln)) return n / ln;
    // The limit needs the mixed derivative; callers on the fast path pass first order only.
    if (d.Suv == glm::dvec3(0) && d.Suu == glm::dvec3(0) && d.Svv == glm::dvec3(0)) {
        const SurfaceDerivs d2 = EvaluateDerivs(u, v, 2);
        if (d2.Suv != glm::dvec3(0)) return NormalFromDerivs(d2, u, v);
    }

    // Limit from inside the domain. On an edge v = v0 where Su vanishes, Su(u, v0+h) ~ h*Suv,
    // so N ~ sign(h) * Suv x Sv with h pointing into the domain (h < 0 on the upper edge).
    const double umid = 0.5 * (ud.x + ud.y), vmid = 0.5 * (vd.x + vd.y);
    if (zeroU && !zeroV) {
        const glm::dvec3 m = (v > vmid ? -1.0 : 1.0) * glm::cross(d.Suv, d.Sv);
        const double lm = glm::length(m);
        if (lm > 1e-9 * glm::length(d.Suv) * lenV && lm > 0 && std::isfinite(lm)) return m / lm;
    }
    if (zeroV && !zeroU) {
        const glm::dvec3 m = (u > umid ? -1.0 : 1.0) * glm::cross(d.Su, d.Suv);
        const double lm = glm::length(m);
        if (lm > 1e-9 * glm::length(d.Suv) * lenU && lm > 0 && std::isfinite(lm)) return m / lm;
    }
    // Otherwise (corners, cusps, parallel partials): evaluate a little way into the domain.
    const double dirU = u > umid ? -1.0 : 1.0, dirV = v > vmid ? -1.0 : 1.0;
    for (double f = 1e-7; f < 0.2; f *= 10) {
        const double uu = ClampU(u + dirU * f * (ud.y - ud.x));
        const double vv = ClampV(v + dirV * f * (vd.y - vd.x));
        const SurfaceDerivs e = EvaluateDerivs(uu, vv, 1);
        const glm::dvec3 m = glm::cross(e.Su, e.Sv);
        const double lm = glm::length(m);
        if (lm > 1e-9 * glm::length(e.Su) * glm::length(e.Sv) && lm > 0 && std::isfinite(lm))
            return m / lm;
    }
    return glm::dvec3(0, 0, 1);  // a flat point net collapsed to a curve: any unit vector
}

Bounds3 Surface::HullBounds() const {
    Bounds3 b;
    for (const auto& p : cw_) b.Extend(glm::dvec3(p) / p.w);
    return b;
}

// ---- knot operations ----

Surface Surface::InsertKnotU(double u, int times) const {
    const int p = orderU_ - 1;
    const glm::dvec2 d = UDomain();
    if (!(u >= d.x && u <= d.y) || times <= 0) return *this;
    const int k = FindSpanU(u);
    int s = 0;
    for (int i = 0; i < int(knotsU_.size()); ++i)
        if (knotsU_[i] == u) ++s;
    const int r = std::min(times, p - s);
    if (r <= 0 || u == d.y) return *this;
    Surface out = *this;
    out.countU_ = countU_ + r;
    out.knotsU_.resize(knotsU_.size() + r);
    for (int i = 0; i <= k; ++i) out.knotsU_[i] = knotsU_[i];
    for (int i = 1; i <= r; ++i) out.knotsU_[k + i] = u;
    for (int i = k + 1; i < int(knotsU_.size()); ++i) out.knotsU_[i + r] = knotsU_[i];
    out.cw_.assign(std::size_t(out.countU_) * countV_, glm::dvec4(0));
    for (int j = 0; j < countV_; ++j)
        CurveKnotIns(countU_ - 1, p, knotsU_.data(), &cw_[j * countU_], 1, u, k, s, r,
                     &out.cw_[j * out.countU_], 1);
    return out;
}

Surface Surface::InsertKnotV(double v, int times) const {
    const int q = orderV_ - 1;
    const glm::dvec2 d = VDomain();
    if (!(v >= d.x && v <= d.y) || times <= 0) return *this;
    const int k = FindSpanV(v);
    int s = 0;
    for (int i = 0; i < int(knotsV_.size()); ++i)
        if (knotsV_[i] == v) ++s;
    const int r = std::min(times, q - s);
    if (r <= 0 || v == d.y) return *this;
    Surface out = *this;
    out.countV_ = countV_ + r;
    out.knotsV_.resize(knotsV_.size() + r);
    for (int i = 0; i <= k; ++i) out.knotsV_[i] = knotsV_[i];
    for (int i = 1; i <= r; ++i) out.knotsV_[k + i] = v;
    for (int i = k + 1; i < int(knotsV_.size()); ++i) out.knotsV_[i + r] = knotsV_[i];
    out.cw_.assign(std::size_t(countU_) * out.countV_, glm::dvec4(0));
    for (int i = 0; i < countU_; ++i)
        CurveKnotIns(countV_ - 1, q, knotsV_.data(), &cw_[i], countU_, v, k, s, r, &out.cw_[i],
                     countU_);
    return out;
}

Surface Surface::RefineKnotsU(std::span<const double> X) const {
    // Repeated single insertion: the same net as A5.4, simpler to keep exact and capped.
    Surface s = *this;
    for (double x : X) s = s.InsertKnotU(x, 1);
    return s;
}

Surface Surface::RefineKnotsV(std::span<const double> X) const {
    Surface s = *this;
    for (double x : X) s = s.InsertKnotV(x, 1);
    return s;
}

std::vector<BezierPatch> Surface::DecomposeBezier() const {
    const int p = orderU_ - 1, q = orderV_ - 1;
    const std::vector<double> bu = BreaksU(), bv = BreaksV();
    const int nsu = int(bu.size()) - 1, nsv = int(bv.size()) - 1;
    // u-direction first: for each u span, the whole v extent of Bézier-in-u rows.
    std::vector<std::vector<glm::dvec4>> strips(nsu);
    for (int a = 0; a < nsu; ++a) {
        const int k = FindSpanU(0.5 * (bu[a] + bu[a + 1]));
        auto& strip = strips[a];
        strip.resize(std::size_t(p + 1) * countV_);
        for (int j = 0; j < countV_; ++j)
            SpanToBezier(&cw_[(k - p) + j * countU_], 1, p, &knotsU_[k - p + 1],
                         &strip[j * (p + 1)], 1);
    }
    std::vector<BezierPatch> out(std::size_t(nsu) * nsv);
    for (int b = 0; b < nsv; ++b) {
        const int k = FindSpanV(0.5 * (bv[b] + bv[b + 1]));
        for (int a = 0; a < nsu; ++a) {
            BezierPatch& bp = out[a + b * nsu];
            bp.degreeU = p;
            bp.degreeV = q;
            bp.u0 = bu[a];
            bp.u1 = bu[a + 1];
            bp.v0 = bv[b];
            bp.v1 = bv[b + 1];
            bp.spanU = a;
            bp.spanV = b;
            bp.points.resize(std::size_t(p + 1) * (q + 1));
            for (int i = 0; i <= p; ++i)
                SpanToBezier(&strips[a][i + (k - q) * (p + 1)], p + 1, q, &knotsV_[k - q + 1],
                             &bp.points[i], p + 1);
        }
    }
    return out;
}

}  // namespace nsc::nurbs
