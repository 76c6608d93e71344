// HullZeroRange, the clip interval of one direction: against the all-pairs definition and
// against the geometry it stands for.
#include "renderer/methods/bezier_clip.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

namespace nsc::render {
namespace {

// The definition: every point on d = 0 and every crossing of every segment between two of
// the 2(n+1) points (i/n, dmin_i), (i/n, dmax_i).
bool AllPairs(const double* dmin, const double* dmax, int n, double* lo, double* hi) {
    double a = HUGE_VAL, b = -HUGE_VAL;
    const double invN = n > 0 ? 1.0 / n : 0.0;
    for (int i = 0; i <= n; ++i)
        if (dmin[i] <= 0 && dmax[i] >= 0) {
            a = std::min(a, i * invN);
            b = std::max(b, i * invN);
        }
    for (int i = 0; i <= n; ++i)
        for (int k = i + 1; k <= n; ++k) {
            const double di[2] = {dmin[i], dmax[i]}, dk[2] = {dmin[k], dmax[k]};
            for (double x : di)
                for (double y : dk)
                    if ((x > 0 && y < 0) || (x < 0 && y > 0)) {
                        const double c = (i + (k - i) * x / (x - y)) * invN;
                        a = std::min(a, c);
                        b = std::max(b, c);
                    }
        }
    if (!(a <= b)) return false;
    *lo = std::clamp(a, 0.0, 1.0);
    *hi = std::clamp(b, 0.0, 1.0);
    return true;
}

TEST_CASE("HullZeroRange equals the all-pairs definition bit for bit", "[clip]") {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> normal(0.0, 1.0);
    int met = 0, missed = 0;
    for (int trial = 0; trial < 200000; ++trial) {
        const int n = 1 + trial % 6;
        double dmin[8], dmax[8];
        const double shift = 0.4 * ((trial % 9) - 4);
        for (int i = 0; i <= n; ++i) {
            double p = normal(rng) + shift, q = (trial % 3) * 0.2 * std::abs(normal(rng));
            if (trial % 7 == 0) p = 0;  // points on the line
            if (trial % 13 == 0) q = 0;
            dmin[i] = p - q;
            dmax[i] = p + (trial % 5 == 0 ? 0 : q);
        }
        double lo1 = -1, hi1 = -1, lo2 = -2, hi2 = -2;
        const bool r1 = AllPairs(dmin, dmax, n, &lo1, &hi1);
        const bool r2 = HullZeroRange(dmin, dmax, n, &lo2, &hi2);
        REQUIRE(r1 == r2);
        if (r1) {
            REQUIRE(lo1 == lo2);
            REQUIRE(hi1 == hi2);
            ++met;
        } else {
            ++missed;
        }
    }
    // Both outcomes occurred, so both paths were compared.
    CHECK(met > 1000);
    CHECK(missed > 1000);
}

TEST_CASE("HullZeroRange brackets the zero of a line", "[clip]") {
    // d_i = i/3 - 0.4 (a straight line through x = 0.4): the hull is the line itself.
    const double d[4] = {-0.4, 1.0 / 3 - 0.4, 2.0 / 3 - 0.4, 0.6};
    double lo = 0, hi = 0;
    REQUIRE(HullZeroRange(d, d, 3, &lo, &hi));
    CHECK(std::abs(lo - 0.4) < 1e-15);
    CHECK(std::abs(hi - 0.4) < 1e-15);
    // All positive: no zero, nothing kept.
    const double p[4] = {0.1, 0.2, 0.3, 0.4};
    CHECK_FALSE(HullZeroRange(p, p, 3, &lo, &hi));
    // One point on the line at an end: the interval is that end.
    const double e[4] = {0.0, 0.2, 0.3, 0.4};
    REQUIRE(HullZeroRange(e, e, 3, &lo, &hi));
    CHECK(lo == 0.0);
    CHECK(hi == 0.0);
}

}  // namespace
}  // namespace nsc::render
