// Real roots of low-degree polynomials, robust enough for ray tracing.
//
// Design note. Quadrics use the cancellation-free quadratic formula. Higher degrees (the torus
// quartic, the lathe's sextic) use root isolation instead of Ferrari's closed form: the real roots
// of the derivative split [lo, hi] into monotone pieces, and each piece with a sign change holds
// exactly one root, found by safeguarded Newton-bisection to full double precision. This never
// misses a simple root inside the interval, which closed forms do near double roots.
#pragma once

#include <span>

namespace nsc::math {

/// Real roots of a*t^2 + b*t + c = 0, ascending. Returns their count (0..2).
int SolveQuadratic(double a, double b, double c, double* t0, double* t1);

/// The highest degree SolvePolynomial solves (the cubic lathe's is 6).
inline constexpr int kMaxPolynomialDegree = 8;

/// Real roots in [lo, hi] (finite) of the polynomial sum coeffs[i] * t^i (degree <=
/// kMaxPolynomialDegree), ascending; returns the count (at most the degree). Roots of even
/// multiplicity (tangencies) may be missed.
int SolvePolynomial(std::span<const double> coeffs, double lo, double hi, double* roots);

/// Evaluates sum coeffs[i] * t^i by Horner's rule.
double EvaluatePolynomial(std::span<const double> coeffs, double t);

}  // namespace nsc::math
