// Real roots of polynomials up to degree 7 in an interval, for POV-Ray's poly, cubic and
// quartic objects.
//
// Design note. The cubic and quartic closed forms (Cardano, Ferrari) are fast but lose roots
// where a discriminant is near zero (a ray grazing the surface: a near-double root), where the
// coefficients span many orders of magnitude, and at roots near zero after cancellation. So they
// are used only where they are stable: each closed form reports when one of its discriminants is
// within rounding of zero, the coefficients' range is checked first, and every root it returns is
// polished by Newton's method and must then have a residual within the polynomial's rounding
// error. Otherwise (and always for `sturm`, and for degrees 5 to 7) a Sturm sequence, built in
// long double, counts the distinct roots in the interval; bisection on those counts isolates
// each, and safeguarded Newton-bisection on the polynomial itself finds it to full precision.
// Bisection on the counts alone finds roots of even multiplicity (exact tangencies), which no
// sign change shows.
#pragma once

#include <span>

namespace nsc::math {

/// The highest degree PolynomialRoots solves (POV-Ray 3.7's poly order limit).
inline constexpr int kMaxPolyDegree = 7;

enum class RootMethod {
    Auto,   ///< closed forms where stable (degrees 1 to 4), Sturm sequences otherwise
    Sturm,  ///< Sturm sequences for every degree above 2 (POV-Ray's `sturm`)
};

/// The distinct real roots in the open interval (lo, hi) (lo finite; hi may be infinite: the
/// roots' Cauchy bound stands for it) of sum coeffs[i] * t^i, degree <= kMaxPolyDegree after
/// its vanishing leading coefficients are dropped; ascending. Returns their count (at most the
/// degree); 0 for a constant, a degree above the limit, or a non-finite coefficient.
int PolynomialRoots(std::span<const double> coeffs, double lo, double hi, double* roots,
                    RootMethod method = RootMethod::Auto);

/// Sturm sequences and bisection alone (the fallback and the `sturm` path).
int SturmRoots(std::span<const double> coeffs, double lo, double hi, double* roots);

/// The closed forms alone, every real root (not limited to an interval), unpolished; false when
/// the closed form is ill-conditioned here (a discriminant within rounding of zero), in which
/// case the roots written are not to be trusted. Monic: c[3] (c[4]) is 1.
bool CubicClosedForm(const double c[3], double* roots, int* count);
bool QuarticClosedForm(const double c[4], double* roots, int* count);

}  // namespace nsc::math
