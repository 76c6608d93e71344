#include "renderer/math/roots.h"

#include <algorithm>
#include <cmath>

namespace nsc::math {

int SolveQuadratic(double a, double b, double c, double* t0, double* t1) {
    if (a == 0.0) {
        if (b == 0.0) return 0;
        *t0 = *t1 = -c / b;
        return 1;
    }
    double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    double root = std::sqrt(disc);
    // q has the sign of b, so no root is computed by subtracting nearly equal numbers.
    double q = (b < 0.0) ? -0.5 * (b - root) : -0.5 * (b + root);
    double r0 = q / a;
    double r1 = (q != 0.0) ? c / q : r0;
    if (r0 > r1) std::swap(r0, r1);
    *t0 = r0;
    *t1 = r1;
    return 2;
}

double EvaluatePolynomial(std::span<const double> coeffs, double t) {
    double v = 0.0;
    for (size_t i = coeffs.size(); i-- > 0;) v = v * t + coeffs[i];
    return v;
}

namespace {

// One root of a polynomial in [lo, hi] given f(lo), f(hi) of opposite signs.
double RefineRoot(std::span<const double> c, std::span<const double> dc, double lo, double hi,
                  double flo) {
    double t = 0.5 * (lo + hi);
    for (int it = 0; it < 100; ++it) {
        double f = EvaluatePolynomial(c, t);
        if (f == 0.0) return t;
        if ((f < 0.0) == (flo < 0.0))
            lo = t;
        else
            hi = t;
        double df = EvaluatePolynomial(dc, t);
        double next = (df != 0.0) ? t - f / df : 0.5 * (lo + hi);
        // Newton when it stays inside the bracket, bisection otherwise.
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == t || hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() *
                                        std::max(std::abs(lo), std::abs(hi)))
            return next;
        t = next;
    }
    return t;
}

}  // namespace

int SolvePolynomial(std::span<const double> coeffsIn, double lo, double hi, double* roots) {
    // Trim vanishing leading coefficients so the degree is the true one.
    size_t n = coeffsIn.size();
    while (n > 0 && coeffsIn[n - 1] == 0.0) --n;
    if (n <= 1 || !(lo <= hi)) return 0;
    std::span<const double> c = coeffsIn.first(n);
    int degree = static_cast<int>(n) - 1;
    if (degree == 1) {
        double t = -c[0] / c[1];
        if (t >= lo && t <= hi) {
            roots[0] = t;
            return 1;
        }
        return 0;
    }
    if (degree == 2) {
        double t0, t1;
        int k = SolveQuadratic(c[2], c[1], c[0], &t0, &t1);
        int count = 0;
        if (k >= 1 && t0 >= lo && t0 <= hi) roots[count++] = t0;
        if (k == 2 && t1 >= lo && t1 <= hi && (count == 0 || t1 != roots[0])) roots[count++] = t1;
        return count;
    }
    if (degree > kMaxPolynomialDegree) return 0;
    double dc[kMaxPolynomialDegree];
    for (int i = 1; i <= degree; ++i) dc[i - 1] = i * c[i];
    std::span<const double> dspan(dc, degree);
    double crit[kMaxPolynomialDegree];
    int nc = SolvePolynomial(dspan, lo, hi, crit);
    // Monotone pieces between lo, the critical points and hi.
    double edges[kMaxPolynomialDegree + 2];
    int ne = 0;
    edges[ne++] = lo;
    for (int i = 0; i < nc; ++i) edges[ne++] = crit[i];
    edges[ne++] = hi;
    int count = 0;
    for (int i = 0; i + 1 < ne; ++i) {
        double a = edges[i], b = edges[i + 1];
        double fa = EvaluatePolynomial(c, a), fb = EvaluatePolynomial(c, b);
        double r;
        if (fa == 0.0)
            r = a;
        else if (fb == 0.0)
            r = b;
        else if ((fa < 0.0) != (fb < 0.0))
            r = RefineRoot(c, dspan, a, b, fa);
        else
            continue;
        if (count == 0 || r != roots[count - 1]) roots[count++] = r;
    }
    return count;
}

}  // namespace nsc::math
