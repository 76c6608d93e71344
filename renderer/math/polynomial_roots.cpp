#include "renderer/math/polynomial_roots.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace nsc::math {

namespace {

using Real = long double;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Sturm bisection and root refinement stop after this many halvings: far more than the 64
// halvings from a Cauchy bound of 1e300 (split geometrically) down to one double's spacing.
constexpr int kMaxHalvings = 400;

template <typename T>
T Horner(const T* c, int degree, T t) {
    T v = c[degree];
    for (int i = degree - 1; i >= 0; --i) v = v * t + c[i];
    return v;
}

// |p(t)| may be this large at an exact root from rounding alone (Horner's error bound, with a
// margin for the rounding of the coefficients themselves).
double ResidualBound(const double* c, int degree, double t) {
    double sum = 0, power = 1;
    for (int i = 0; i <= degree; ++i, power *= std::abs(t)) sum += std::abs(c[i]) * power;
    return 8.0 * (2 * degree + 1) * kEps * sum;
}

// ---- Sturm sequences ----

class SturmSequence {
  public:
    // c: the polynomial (degree >= 1, c[degree] != 0), scaled so its largest coefficient is ~1.
    SturmSequence(const double* c, int degree) {
        count_ = 0;
        Push(c, degree);
        Real d[kMaxPolyDegree + 1];
        for (int i = 1; i <= degree; ++i) d[i - 1] = i * static_cast<Real>(c[i]);
        Push(d, degree - 1);
        while (degree_[count_ - 1] > 0) {
            // p_{k+1} = -(p_{k-1} mod p_k).
            const Real* u = poly_[count_ - 2];
            const Real* v = poly_[count_ - 1];
            const int du = degree_[count_ - 2], dv = degree_[count_ - 1];
            Real r[kMaxPolyDegree + 1];
            std::copy(u, u + du + 1, r);
            Real scale = 1;  // the size of the terms the remainder is a difference of
            for (int k = du - dv; k >= 0; --k) {
                const Real q = r[dv + k] / v[dv];
                scale = std::max(scale, std::abs(q));
                for (int j = 0; j <= dv; ++j) r[j + k] -= q * v[j];
                r[dv + k] = 0;
            }
            // What is left at rounding level is a zero remainder: the sequence ends at the
            // greatest common divisor (a multiple root).
            int dr = dv - 1;
            const Real tiny = 1e-14L * scale;
            while (dr >= 0 && std::abs(r[dr]) <= tiny) --dr;
            if (dr < 0) break;
            for (int j = 0; j <= dr; ++j) r[j] = -r[j];
            Push(r, dr);
        }
    }

    /// Sign changes of the sequence at t (zeros skipped).
    int Changes(Real t) const {
        int changes = 0;
        int last = 0;
        for (int k = 0; k < count_; ++k) {
            const Real v = Horner(poly_[k], degree_[k], t);
            const int s = v > 0 ? 1 : v < 0 ? -1 : 0;
            if (s == 0) continue;
            if (last != 0 && s != last) ++changes;
            last = s;
        }
        return changes;
    }

  private:
    template <typename T>
    void Push(const T* c, int degree) {
        Real largest = 0;
        for (int i = 0; i <= degree; ++i) largest = std::max(largest, std::abs(Real(c[i])));
        // Positive scaling keeps the signs and keeps the magnitudes near 1.
        for (int i = 0; i <= degree; ++i) poly_[count_][i] = Real(c[i]) / largest;
        degree_[count_] = degree;
        ++count_;
    }

    Real poly_[kMaxPolyDegree + 2][kMaxPolyDegree + 1];
    int degree_[kMaxPolyDegree + 2];
    int count_;
};

// A point strictly between a and b; geometric where the interval spans orders of magnitude on
// one side of zero, so that a Cauchy bound of 1e300 is split in a few dozen steps.
Real Split(Real a, Real b) {
    if (a < 0 && b > 0) return 0;
    if (a >= 0) {
        const Real base = std::max(a, Real(1));
        if (b > 16 * base) return base * std::sqrt(b / base);
    } else {
        const Real base = std::max(-b, Real(1));
        if (-a > 16 * base) return -base * std::sqrt(-a / base);
    }
    return 0.5L * (a + b);
}

bool Tight(Real a, Real b) {
    return b - a <= 4 * std::numeric_limits<double>::epsilon() *
                        std::max({std::abs(a), std::abs(b), Real(1e-300)});
}

class RootFinder {
  public:
    RootFinder(const double* c, int degree, const SturmSequence& sturm)
        : degree_(degree), sturm_(sturm) {
        for (int i = 0; i <= degree; ++i) c_[i] = c[i];
        for (int i = 1; i <= degree; ++i) dc_[i - 1] = i * c_[i];
    }

    // The distinct roots in (a, b], which holds va - vb of them.
    void Isolate(Real a, Real b, int va, int vb, int depth, double* roots, int& n) const {
        const int k = va - vb;
        if (k <= 0) return;
        if (k == 1) {
            roots[n++] = static_cast<double>(Refine(a, b, va, vb));
            return;
        }
        if (depth > kMaxHalvings || Tight(a, b)) {  // a cluster below one double's spacing
            roots[n++] = static_cast<double>(0.5L * (a + b));
            return;
        }
        const Real m = Split(a, b);
        const int vm = sturm_.Changes(m);
        Isolate(a, m, va, vm, depth + 1, roots, n);
        Isolate(m, b, vm, vb, depth + 1, roots, n);
    }

  private:
    Real P(Real t) const { return Horner(c_, degree_, t); }

    // The one distinct root in (a, b].
    Real Refine(Real a, Real b, int va, int vb) const {
        for (int it = 0; it < kMaxHalvings; ++it) {
            const Real fa = P(a), fb = P(b);
            if (fb == 0) return b;
            if (fa != 0 && (fa < 0) != (fb < 0)) return Bracketed(a, b, fa);
            // No sign change: a root of even multiplicity (a tangency), found by the counts.
            if (Tight(a, b)) break;
            const Real m = Split(a, b);
            const int vm = sturm_.Changes(m);
            if (va - vm >= 1)
                b = m, vb = vm;
            else
                a = m, va = vm;
        }
        return 0.5L * (a + b);
    }

    // Newton's method inside a sign-changing bracket, bisection where a step would leave it.
    Real Bracketed(Real lo, Real hi, Real flo) const {
        Real t = 0.5L * (lo + hi);
        for (int it = 0; it < kMaxHalvings; ++it) {
            const Real f = P(t);
            if (f == 0) return t;
            if ((f < 0) == (flo < 0))
                lo = t;
            else
                hi = t;
            const Real df = Horner(dc_, degree_ - 1, t);
            Real next = df != 0 ? t - f / df : Split(lo, hi);
            if (!(next > lo && next < hi)) next = Split(lo, hi);
            if (next == t || Tight(lo, hi)) return next;
            t = next;
        }
        return t;
    }

    Real c_[kMaxPolyDegree + 1];
    Real dc_[kMaxPolyDegree];
    int degree_;
    const SturmSequence& sturm_;
};

// The roots' Cauchy bound: every real root r has |r| < 1 + max |c_i / c_n|.
double CauchyBound(const double* c, int degree) {
    double m = 0;
    for (int i = 0; i < degree; ++i) m = std::max(m, std::abs(c[i] / c[degree]));
    return std::min(1.0 + m, std::numeric_limits<double>::max());
}

int SturmScaled(const double* c, int degree, double lo, double hi, double* roots) {
    const double bound = CauchyBound(c, degree);
    hi = std::min(hi, bound);
    lo = std::max(lo, -bound);
    if (!(lo < hi)) return 0;
    const SturmSequence sturm(c, degree);
    const RootFinder finder(c, degree, sturm);
    int n = 0;
    finder.Isolate(lo, hi, sturm.Changes(lo), sturm.Changes(hi), 0, roots, n);
    // (lo, hi] was counted; the interval asked for is open.
    int kept = 0;
    for (int i = 0; i < n; ++i)
        if (roots[i] > lo && roots[i] < hi && (kept == 0 || roots[i] != roots[kept - 1]))
            roots[kept++] = roots[i];
    return kept;
}

// Newton steps on the polynomial from a closed form's root (long double), keeping the best.
double Polish(const double* c, int degree, double t0) {
    Real c2[kMaxPolyDegree + 1], d[kMaxPolyDegree];
    for (int i = 0; i <= degree; ++i) c2[i] = c[i];
    for (int i = 1; i <= degree; ++i) d[i - 1] = i * c2[i];
    Real t = t0, best = t0, bestF = std::abs(Horner(c2, degree, t));
    for (int it = 0; it < 8 && bestF != 0; ++it) {
        const Real df = Horner(d, degree - 1, t);
        if (df == 0) break;
        t -= Horner(c2, degree, t) / df;
        const Real f = std::abs(Horner(c2, degree, t));
        if (!(f < bestF)) break;
        best = t;
        bestF = f;
    }
    return static_cast<double>(best);
}

int Quadratic(double a, double b, double c, double* roots) {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    if (disc == 0) {
        roots[0] = -0.5 * b / a;
        return 1;
    }
    // q has the sign of b: no root comes from subtracting nearly equal numbers.
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    roots[0] = q / a;
    if (q == 0) return 1;
    roots[1] = c / q;
    return 2;
}

// Keeps the roots in (lo, hi), ascending and distinct.
int InInterval(double* roots, int n, double lo, double hi) {
    for (int i = 1; i < n; ++i)  // at most four: insertion
        for (int j = i; j > 0 && roots[j] < roots[j - 1]; --j) std::swap(roots[j], roots[j - 1]);
    int kept = 0;
    for (int i = 0; i < n; ++i)
        if (roots[i] > lo && roots[i] < hi && (kept == 0 || roots[i] != roots[kept - 1]))
            roots[kept++] = roots[i];
    return kept;
}

}  // namespace

bool CubicClosedForm(const double c[3], double* roots, int* count) {
    // t^3 + a t^2 + b t + k; with t = x - a/3 it is x^3 - 3Q x + 2R.
    const double a = c[2], b = c[1], k = c[0];
    const double Q = (a * a - 3 * b) / 9;
    const double R = (2 * a * a * a - 9 * a * b + 27 * k) / 54;
    const double D = R * R - Q * Q * Q;
    // Each of Q and R is a difference of terms; their rounding bounds D's.
    const double errQ = 4 * kEps * (a * a + 3 * std::abs(b)) / 9;
    const double errR =
        6 * kEps * (2 * std::abs(a * a * a) + 9 * std::abs(a * b) + 27 * std::abs(k)) / 54;
    const double errD =
        2 * std::abs(R) * errR + 3 * Q * Q * errQ + 4 * kEps * (R * R + std::abs(Q * Q * Q));
    const double shift = a / 3;
    if (D < 0) {
        const double sq = std::sqrt(Q);
        const double theta = std::acos(std::clamp(R / (sq * sq * sq), -1.0, 1.0));
        for (int i = 0; i < 3; ++i)
            roots[i] = -2 * sq * std::cos((theta + 2 * M_PI * i) / 3) - shift;
        *count = 3;
    } else {
        const double A = -std::copysign(std::cbrt(std::abs(R) + std::sqrt(D)), R);
        const double B = A != 0 ? Q / A : 0;
        roots[0] = A + B - shift;
        *count = 1;
    }
    return std::abs(D) > 64 * errD;
}

bool QuarticClosedForm(const double c[4], double* roots, int* count) {
    // t^4 + a t^3 + b t^2 + k t + d; t = x - a/4 gives x^4 + p x^2 + q x + r.
    const double a = c[3], b = c[2], k = c[1], d = c[0];
    const double a2 = a * a;
    const double p = b - 0.375 * a2;
    const double q = k - 0.5 * a * b + 0.125 * a2 * a;
    const double r = d - 0.25 * a * k + 0.0625 * a2 * b - 0.01171875 * a2 * a2;
    const double errP = 4 * kEps * (std::abs(b) + 0.375 * a2);
    const double errQ = 4 * kEps * (std::abs(k) + 0.5 * std::abs(a * b) + 0.125 * std::abs(a2 * a));
    const double errR =
        4 * kEps *
        (std::abs(d) + 0.25 * std::abs(a * k) + 0.0625 * a2 * std::abs(b) + 0.01171875 * a2 * a2);
    const double shift = 0.25 * a;
    *count = 0;
    // x^4 + p x^2 + q x + r = (x^2 + m)^2 - ((2m - p) x^2 - q x + m^2 - r): the bracket is a
    // square when m is a root of the resolvent m^3 - p/2 m^2 - r m + (p r / 2 - q^2 / 8).
    if (std::abs(q) <= 64 * errQ) {
        // Biquadratic (within rounding): x^2 = y for the roots y of y^2 + p y + r. With q
        // within rounding of zero the roots are those of the biquadratic to first order.
        double y[2];
        const double disc = p * p - 4 * r;
        if (std::abs(disc) <= 64 * (2 * std::abs(p) * errP + 4 * errR + 4 * kEps * (p * p)))
            return false;
        const int ny = Quadratic(1, p, r, y);
        for (int i = 0; i < ny; ++i) {
            if (std::abs(y[i]) <= 64 * (errP + errR)) return false;  // a root near x = 0
            if (y[i] > 0) {
                const double s = std::sqrt(y[i]);
                roots[(*count)++] = s - shift;
                roots[(*count)++] = -s - shift;
            }
        }
        return true;
    }
    const double resolvent[3] = {0.5 * p * r - 0.125 * q * q, -r, -0.5 * p};
    double m3[3];
    int nm = 0;
    if (!CubicClosedForm(resolvent, m3, &nm)) return false;
    double m = m3[0];
    for (int i = 1; i < nm; ++i) m = std::max(m, m3[i]);
    m = Polish(std::array<double, 4>{resolvent[0], resolvent[1], resolvent[2], 1.0}.data(), 3, m);
    const double s2 = 2 * m - p;
    if (!(s2 > 64 * (errP + 2 * kEps * std::abs(m)))) return false;
    const double s = std::sqrt(s2);
    const double h = q / (2 * s);
    const double scale = s2 + 4 * std::abs(m) + 4 * std::abs(h);
    for (int sign = -1; sign <= 1; sign += 2) {
        // x^2 + sign s x + (m - sign h) = 0
        const double constant = m - sign * h;
        const double disc = s2 - 4 * constant;
        if (std::abs(disc) <= 1e-9 * scale) return false;  // a near-double root
        double x[2];
        const int nx = Quadratic(1, sign * s, constant, x);
        for (int i = 0; i < nx; ++i) roots[(*count)++] = x[i] - shift;
    }
    return true;
}

int SturmRoots(std::span<const double> coeffs, double lo, double hi, double* roots) {
    int degree = static_cast<int>(coeffs.size()) - 1;
    while (degree >= 0 && coeffs[degree] == 0) --degree;
    if (degree < 1 || degree > kMaxPolyDegree || !(lo < hi) || std::isnan(lo)) return 0;
    double c[kMaxPolyDegree + 1];
    double largest = 0;
    for (int i = 0; i <= degree; ++i) {
        if (!std::isfinite(coeffs[i])) return 0;
        largest = std::max(largest, std::abs(coeffs[i]));
    }
    // An exact power-of-two scale: the roots are unchanged, the magnitudes near 1.
    const int e = std::ilogb(largest);
    for (int i = 0; i <= degree; ++i) c[i] = std::scalbn(coeffs[i], -e);
    return SturmScaled(c, degree, lo, hi, roots);
}

int PolynomialRoots(std::span<const double> coeffs, double lo, double hi, double* roots,
                    RootMethod method) {
    int degree = static_cast<int>(coeffs.size()) - 1;
    while (degree >= 0 && coeffs[degree] == 0) --degree;
    if (degree < 1 || degree > kMaxPolyDegree || !(lo < hi) || std::isnan(lo)) return 0;
    double c[kMaxPolyDegree + 1];
    double largest = 0;
    for (int i = 0; i <= degree; ++i) {
        if (!std::isfinite(coeffs[i])) return 0;
        largest = std::max(largest, std::abs(coeffs[i]));
    }
    const int e = std::ilogb(largest);
    for (int i = 0; i <= degree; ++i) c[i] = std::scalbn(coeffs[i], -e);

    if (degree == 1) {
        roots[0] = -c[0] / c[1];
        return InInterval(roots, 1, lo, hi);
    }
    if (degree == 2) return InInterval(roots, Quadratic(c[2], c[1], c[0], roots), lo, hi);
    if (method == RootMethod::Sturm || degree > 4) return SturmScaled(c, degree, lo, hi, roots);

    // A leading coefficient many orders below the others puts roots far out, where the closed
    // forms' division by it loses them.
    const double bound = CauchyBound(c, degree);
    if (bound > 1e10) return SturmScaled(c, degree, lo, hi, roots);
    double monic[4];
    for (int i = 0; i < degree; ++i) monic[i] = c[i] / c[degree];
    double found[4];
    int count = 0;
    const bool stable = degree == 3 ? CubicClosedForm(monic, found, &count)
                                    : QuarticClosedForm(monic, found, &count);
    if (!stable) return SturmScaled(c, degree, lo, hi, roots);
    for (int i = 0; i < count; ++i) {
        found[i] = Polish(c, degree, found[i]);
        if (!(std::abs(Horner(c, degree, found[i])) <= ResidualBound(c, degree, found[i])))
            return SturmScaled(c, degree, lo, hi, roots);
    }
    const int n = InInterval(found, count, lo, hi);
    // The closed form's count in the interval must be the Sturm sequence's: a root it lost to
    // rounding (or a spurious one) sends the ray to the Sturm solver.
    const double top = std::min(hi, bound), bottom = std::max(lo, -bound);
    if (bottom < top) {
        const SturmSequence sturm(c, degree);
        if (sturm.Changes(bottom) - sturm.Changes(top) != n)
            return SturmScaled(c, degree, lo, hi, roots);
    } else if (n != 0) {
        return SturmScaled(c, degree, lo, hi, roots);
    }
    std::copy(found, found + n, roots);
    return n;
}

}  // namespace nsc::math
