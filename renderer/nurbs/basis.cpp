#include "renderer/nurbs/basis.h"

#include <cmath>

namespace nsc::nurbs {

int FindSpan(int n, int p, const double* U, double u) {
    if (!(u > U[p])) {  // also catches NaN: the first non-empty span
        int first = p;
        while (first < n && U[first + 1] <= U[p]) ++first;
        return first;
    }
    // The last non-empty span: skip repeated end knots so u == U[n+1] evaluates from the left.
    if (u >= U[n + 1]) {
        int last = n;
        while (last > p && U[last] >= U[n + 1]) --last;
        return last;
    }
    int low = p, high = n + 1;
    int mid = (low + high) / 2;
    while (u < U[mid] || u >= U[mid + 1]) {
        if (u < U[mid])
            high = mid;
        else
            low = mid;
        mid = (low + high) / 2;
    }
    return mid;
}

void BasisFuns(int span, double u, int p, const double* U, double* N) {
    double left[kMaxOrder], right[kMaxOrder];
    N[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - U[span + 1 - j];
        right[j] = U[span + j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            double temp = N[r] / (right[r + 1] + left[j - r]);
            N[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        N[j] = saved;
    }
}

void BasisFunsDers1(int span, double u, int p, const double* U, double* N, double* dN) {
    double left[kMaxOrder], right[kMaxOrder];
    N[0] = 1.0;
    for (int j = 1; j < p; ++j) {
        left[j] = u - U[span + 1 - j];
        right[j] = U[span + j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            double temp = N[r] / (right[r + 1] + left[j - r]);
            N[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        N[j] = saved;
    }
    // Last step (j = p): temp_r = N_{r,p-1} / (U[span+r+1] - U[span+r+1-p]) serves both the
    // values and the derivatives, dN[r] = p (temp_{r-1} - temp_r).
    left[p] = u - U[span + 1 - p];
    right[p] = U[span + p] - u;
    double saved = 0.0, prevTemp = 0.0;
    for (int r = 0; r < p; ++r) {
        const double temp = N[r] / (right[r + 1] + left[p - r]);
        N[r] = saved + right[r + 1] * temp;
        saved = left[p - r] * temp;
        dN[r] = p * (prevTemp - temp);
        prevTemp = temp;
    }
    N[p] = saved;
    dN[p] = p * prevTemp;
}

void DersBasisFuns(int span, double u, int p, int nd, const double* U, double* ders) {
    double ndu[kMaxOrder][kMaxOrder];
    double left[kMaxOrder], right[kMaxOrder];
    double a[2][kMaxOrder];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - U[span + 1 - j];
        right[j] = U[span + j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;  // upper triangle: basis functions
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    const int stride = p + 1;
    for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
    const int n = nd < p ? nd : p;
    for (int k = n + 1; k <= nd; ++k)
        for (int j = 0; j <= p; ++j) ders[k * stride + j] = 0.0;
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= n; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[k * stride + r] = d;
            const int t = s1;
            s1 = s2;
            s2 = t;
        }
    }
    double factor = p;
    for (int k = 1; k <= n; ++k) {
        for (int j = 0; j <= p; ++j) ders[k * stride + j] *= factor;
        factor *= (p - k);
    }
}

}  // namespace nsc::nurbs
