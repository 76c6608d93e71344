// B-spline basis functions: span search and basis values with derivatives.
//
// Design note. These are the hot inner loops of every NURBS method, so they take raw pointers,
// write into caller-provided fixed-size arrays and never allocate. Degrees up to kMaxDegree are
// supported (The NURBS Book, 2nd ed., A2.1-A2.3). Knot vectors are clamped or unclamped,
// non-decreasing, with count + order entries; `n` below is count - 1 as in the book.
#pragma once

#include "renderer/scene/description.h"

namespace nsc::nurbs {

/// Highest supported degree (order kMaxDegree + 1); stack arrays are sized by it.
inline constexpr int kMaxDegree = 15;
inline constexpr int kMaxOrder = kMaxDegree + 1;
static_assert(kMaxOrder == scene::NurbsPatch::kMaxOrder,
              "the kernel must evaluate every order the scene description allows");
/// Highest derivative order the kernel computes (surface second derivatives).
inline constexpr int kMaxDerivative = 2;

/// \brief A2.1: the knot span index i with U[i] <= u < U[i+1], p <= i <= n.
///
/// u is clamped to [U[p], U[n+1]]; u == U[n+1] returns the last non-empty span, so the end of
/// the domain evaluates from the left. Non-finite u gives span p.
int FindSpan(int n, int p, const double* U, double u);

/// \brief A2.2: the p+1 non-vanishing basis functions N[0..p] = N_{span-p..span, p}(u).
void BasisFuns(int span, double u, int p, const double* U, double* N);

/// \brief Basis values N[0..p] and first derivatives dN[0..p] in one pass (the last step of
/// A2.2 also yields N' = p (N_{i,p-1}/(U[i+p]-U[i]) - N_{i+1,p-1}/(U[i+p+1]-U[i+1]))): the
/// Newton iterations' fast path, about the cost of BasisFuns.
void BasisFunsDers1(int span, double u, int p, const double* U, double* N, double* dN);

/// \brief A2.3: ders[k*(p+1) + j] = k-th derivative of N_{span-p+j, p} at u, k = 0..nd.
///
/// nd may exceed p (higher derivatives are zero). nd <= kMaxDerivative is enough for surfaces,
/// but any nd <= kMaxDegree works. ders must hold (nd+1)*(p+1) doubles.
void DersBasisFuns(int span, double u, int p, int nd, const double* U, double* ders);

}  // namespace nsc::nurbs
