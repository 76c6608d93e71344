#include "tests/cad/trim_eval.h"

#include <algorithm>
#include <cmath>

namespace nsc::cad::test {

std::array<double, 2> CurveDomain(const TrimCurve& c) {
    return {c.knots[c.order - 1], c.knots[c.points.size()]};
}

std::array<double, 2> EvaluateCurve(const TrimCurve& c, double t) {
    const int p = c.order - 1;
    const int n = static_cast<int>(c.points.size());
    const auto [lo, hi] = CurveDomain(c);
    t = std::clamp(t, lo, hi);
    int span = p;
    while (span < n - 1 && t >= c.knots[span + 1]) ++span;
    std::vector<std::array<double, 3>> d(p + 1);
    for (int j = 0; j <= p; ++j) {
        const auto& q = c.points[span - p + j];
        d[j] = {q[0] * q[2], q[1] * q[2], q[2]};
    }
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const int i = span - p + j;
            const double den = c.knots[i + p - r + 1] - c.knots[i];
            const double a = den > 0 ? (t - c.knots[i]) / den : 0;
            for (int k = 0; k < 3; ++k) d[j][k] = (1 - a) * d[j - 1][k] + a * d[j][k];
        }
    return {d[p][0] / d[p][2], d[p][1] / d[p][2]};
}

std::vector<std::vector<std::array<double, 2>>> Flatten(const std::vector<TrimLoop>& loops,
                                                        int perCurve) {
    std::vector<std::vector<std::array<double, 2>>> out;
    for (const TrimLoop& loop : loops) {
        std::vector<std::array<double, 2>> line;
        for (const TrimCurve& c : loop.curves) {
            const auto [lo, hi] = CurveDomain(c);
            for (int s = 0; s < perCurve; ++s)
                line.push_back(EvaluateCurve(c, lo + (hi - lo) * s / perCurve));
        }
        out.push_back(std::move(line));
    }
    return out;
}

bool InsideEvenOdd(const std::vector<std::vector<std::array<double, 2>>>& polylines, double u,
                   double v) {
    bool inside = false;
    for (const auto& line : polylines)
        for (size_t i = 0, n = line.size(); i < n; ++i) {
            const auto& a = line[i];
            const auto& b = line[(i + 1) % n];
            if ((a[1] > v) != (b[1] > v)) {
                const double x = a[0] + (v - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                if (x > u) inside = !inside;
            }
        }
    return inside;
}

double DistanceToPolylines(const std::vector<std::vector<std::array<double, 2>>>& polylines,
                           double u, double v) {
    double best = INFINITY;
    for (const auto& line : polylines)
        for (size_t i = 0, n = line.size(); i < n; ++i) {
            const auto& a = line[i];
            const auto& b = line[(i + 1) % n];
            const double dx = b[0] - a[0], dy = b[1] - a[1];
            const double len2 = dx * dx + dy * dy;
            const double t =
                len2 > 0 ? std::clamp(((u - a[0]) * dx + (v - a[1]) * dy) / len2, 0.0, 1.0) : 0;
            best = std::min(best, std::hypot(u - a[0] - t * dx, v - a[1] - t * dy));
        }
    return best;
}

}  // namespace nsc::cad::test
