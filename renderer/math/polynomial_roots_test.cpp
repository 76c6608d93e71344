#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "renderer/math/polynomial_roots.h"
#include "renderer/math/rng.h"

using namespace nsc::math;

namespace {

constexpr RootMethod kMethods[] = {RootMethod::Auto, RootMethod::Sturm};

// The coefficients (lowest first) of lead * prod (t - r_i) * prod (t^2 + b_j t + c_j).
std::vector<double> FromRoots(const std::vector<double>& roots,
                              const std::vector<std::pair<double, double>>& quadratics = {},
                              double lead = 1) {
    std::vector<long double> p{static_cast<long double>(lead)};
    auto times = [&](const std::vector<long double>& f) {
        std::vector<long double> q(p.size() + f.size() - 1, 0.0L);
        for (std::size_t i = 0; i < p.size(); ++i)
            for (std::size_t j = 0; j < f.size(); ++j) q[i + j] += p[i] * f[j];
        p = q;
    };
    for (double r : roots) times({-static_cast<long double>(r), 1.0L});
    for (auto [b, c] : quadratics) times({c, b, 1.0L});
    return std::vector<double>(p.begin(), p.end());
}

long double EvalLong(const std::vector<double>& c, long double t) {
    long double v = 0;
    for (std::size_t i = c.size(); i-- > 0;) v = v * t + c[i];
    return v;
}

// |p(t)| within a small multiple of what rounding allows at a root.
void CheckResidual(const std::vector<double>& c, double t) {
    long double sum = 0, power = 1;
    for (double ci : c) {
        sum += std::abs(ci) * power;
        power *= std::abs(t);
    }
    INFO("root " << t);
    REQUIRE(std::abs(EvalLong(c, t)) <= 1e-12L * sum);
}

std::vector<double> Solve(const std::vector<double>& c, double lo, double hi, RootMethod m) {
    double roots[kMaxPolyDegree];
    const int n = PolynomialRoots(c, lo, hi, roots, m);
    REQUIRE(n >= 0);
    REQUIRE(n <= static_cast<int>(c.size()) - 1);
    std::vector<double> out(roots, roots + n);
    REQUIRE(std::is_sorted(out.begin(), out.end()));
    for (double r : out) {
        REQUIRE(r > lo);
        REQUIRE(r < hi);
    }
    return out;
}

}  // namespace

TEST_CASE("Polynomial roots: random polynomials with known, separated real roots", "[math]") {
    int tested = 0;
    for (int seed = 0; seed < 3000; ++seed) {
        Rng rng(seed);
        const int degree = 2 + seed % 6;  // 2 .. 7
        const int pairs = static_cast<int>(rng.Uniform() * (degree / 2 + 1));
        std::vector<double> real;
        std::vector<std::pair<double, double>> complex;
        for (int i = 0; i < pairs; ++i) {
            const double re = rng.Uniform() * 10 - 5, im = 0.1 + rng.Uniform() * 3;
            complex.push_back({-2 * re, re * re + im * im});
        }
        for (int i = 0; i < degree - 2 * pairs; ++i) real.push_back(rng.Uniform() * 10 - 5);
        std::sort(real.begin(), real.end());
        bool separated = true;
        for (std::size_t i = 1; i < real.size(); ++i) separated &= real[i] - real[i - 1] > 1e-2;
        if (!separated) continue;
        const std::vector<double> c = FromRoots(real, complex, 0.1 + rng.Uniform() * 100);
        const double lo = rng.Uniform() * 8 - 6, hi = lo + 1 + rng.Uniform() * 10;
        std::vector<double> expected;
        for (double r : real)
            if (r > lo + 1e-6 && r < hi - 1e-6) expected.push_back(r);
        for (RootMethod m : kMethods) {
            INFO("seed " << seed << " degree " << degree << " sturm " << (m == RootMethod::Sturm));
            const std::vector<double> got = Solve(c, lo, hi, m);
            for (double r : got) CheckResidual(c, r);
            // No root missed, none invented (up to the ones at the interval's ends).
            for (double r : expected) {
                const bool found = std::any_of(got.begin(), got.end(), [&](double g) {
                    return std::abs(g - r) <= 1e-7 * (1 + std::abs(r));
                });
                INFO("expected root " << r);
                REQUIRE(found);
            }
            REQUIRE(got.size() >= expected.size());
            REQUIRE(got.size() <= expected.size() + 2);
        }
        ++tested;
    }
    REQUIRE(tested > 1000);
}

TEST_CASE("Polynomial roots: no sign change of a long double scan is missed", "[math]") {
    for (int seed = 0; seed < 400; ++seed) {
        Rng rng(1000 + seed);
        const int degree = 3 + seed % 5;  // 3 .. 7
        std::vector<double> c(degree + 1);
        // Coefficients over many orders of magnitude.
        for (double& x : c) x = (rng.Uniform() * 2 - 1) * std::pow(10.0, rng.Uniform() * 6 - 3);
        const double lo = -4, hi = 4;
        constexpr int kCells = 8000;
        for (RootMethod m : kMethods) {
            const std::vector<double> got = Solve(c, lo, hi, m);
            for (double r : got) CheckResidual(c, r);
            long double prev = EvalLong(c, lo);
            for (int i = 1; i <= kCells; ++i) {
                const long double a = lo + (hi - lo) * (i - 1) / static_cast<long double>(kCells);
                const long double b = lo + (hi - lo) * i / static_cast<long double>(kCells);
                const long double fb = EvalLong(c, b);
                if ((prev < 0) != (fb < 0) && prev != 0 && fb != 0 && i < kCells) {
                    const bool found = std::any_of(got.begin(), got.end(), [&](double g) {
                        return g >= a - 1e-9 && g <= b + 1e-9;
                    });
                    INFO("seed " << seed << " sign change in [" << static_cast<double>(a) << ", "
                                 << static_cast<double>(b) << "]");
                    REQUIRE(found);
                }
                prev = fb;
            }
        }
    }
}

TEST_CASE("Polynomial roots: near-double roots are both found", "[math]") {
    for (double delta : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
        const std::vector<double> c = FromRoots({-2, 1, 1 + delta, 3});
        for (RootMethod m : kMethods) {
            INFO("delta " << delta);
            const std::vector<double> got = Solve(c, -10, 10, m);
            REQUIRE(got.size() == 4);
            REQUIRE(got[1] == Approx(1).margin(delta / 4));
            REQUIRE(got[2] == Approx(1 + delta).margin(delta / 4));
        }
    }
    // Two close roots and a complex pair nearly touching the axis (a grazing ray).
    const std::vector<double> c = FromRoots({0.5, 0.5 + 1e-5}, {{-4, 4 + 1e-12}});
    for (RootMethod m : kMethods) REQUIRE(Solve(c, 0, 10, m).size() >= 2);
}

TEST_CASE("Polynomial roots: a double root (a tangency) is found once", "[math]") {
    const std::vector<double> c = FromRoots({-2, 1, 1, 3});
    for (RootMethod m : kMethods) {
        const std::vector<double> got = Solve(c, -10, 10, m);
        REQUIRE(got.size() == 3);
        REQUIRE(got[0] == Approx(-2));
        REQUIRE(got[1] == Approx(1).margin(1e-7));
        REQUIRE(got[2] == Approx(3));
    }
    const std::vector<double> sextic = FromRoots({-1, -1, 2, 2, 4, 5});
    const std::vector<double> got = Solve(sextic, -10, 10, RootMethod::Sturm);
    REQUIRE(got.size() == 4);
    REQUIRE(got[0] == Approx(-1).margin(1e-7));
    REQUIRE(got[1] == Approx(2).margin(1e-7));
}

TEST_CASE("Polynomial roots: roots near zero and the interval's open end", "[math]") {
    const std::vector<double> c = FromRoots({1e-9, 1, 2, 3});
    for (RootMethod m : kMethods) {
        std::vector<double> got = Solve(c, 1e-12, 10, m);
        REQUIRE(got.size() == 4);
        REQUIRE(got[0] == Approx(1e-9).epsilon(1e-6));
        // The ray-start tolerance leaves the root the ray starts on out.
        got = Solve(c, 1e-4, 10, m);
        REQUIRE(got.size() == 3);
        REQUIRE(got[0] == Approx(1));
    }
    // A root exactly at zero (no constant term).
    const std::vector<double> z = FromRoots({0, -1, 1, 2, 3});
    for (RootMethod m : kMethods) REQUIRE(Solve(z, -0.5, 10, m).size() == 4);
}

TEST_CASE("Polynomial roots: coefficients over many orders of magnitude", "[math]") {
    const std::vector<double> c = FromRoots({1e-4, 1, 1e4, 1e6});
    for (RootMethod m : kMethods) {
        const std::vector<double> got = Solve(c, 0, INFINITY, m);
        REQUIRE(got.size() == 4);
        REQUIRE(got[0] == Approx(1e-4).epsilon(1e-9));
        REQUIRE(got[1] == Approx(1).epsilon(1e-9));
        REQUIRE(got[2] == Approx(1e4).epsilon(1e-9));
        REQUIRE(got[3] == Approx(1e6).epsilon(1e-9));
    }
    // A tiny leading coefficient: one root very far out.
    const std::vector<double> far = {-2, 1, 1e-14};  // roots near 2 and -1e14
    for (RootMethod m : kMethods) {
        const std::vector<double> got = Solve(far, -INFINITY, INFINITY, m);
        REQUIRE(got.size() == 2);
        REQUIRE(got[1] == Approx(2));
    }
    const std::vector<double> farQuartic = {-2, 1, 0, 0, 1e-13};
    for (RootMethod m : kMethods) {
        const std::vector<double> got = Solve(farQuartic, 0, 100, m);
        REQUIRE(got.size() == 1);
        REQUIRE(got[0] == Approx(2).epsilon(1e-9));
    }
}

TEST_CASE("Polynomial roots: degenerate input", "[math]") {
    double roots[kMaxPolyDegree];
    const std::vector<double> constant = {3, 0, 0};
    REQUIRE(PolynomialRoots(constant, -1, 1, roots) == 0);
    const std::vector<double> linear = {-1, 2, 0, 0, 0};  // leading zeros are dropped
    REQUIRE(PolynomialRoots(linear, 0, 1, roots) == 1);
    REQUIRE(roots[0] == 0.5);
    const std::vector<double> nan = {NAN, 1, 1, 1};
    REQUIRE(PolynomialRoots(nan, -1, 1, roots) == 0);
    const std::vector<double> degree8(9, 1.0);
    REQUIRE(PolynomialRoots(degree8, -1, 1, roots) == 0);
    REQUIRE(PolynomialRoots(FromRoots({0.5, 0.7, 0.9}), 1, 0, roots) == 0);  // empty interval
}

TEST_CASE("Polynomial roots: the closed forms report where they are ill-conditioned", "[math]") {
    double roots[4];
    int n = 0;
    const std::vector<double> three = FromRoots({1, 2, 3});
    REQUIRE(CubicClosedForm(three.data(), roots, &n));
    REQUIRE(n == 3);
    const std::vector<double> triple = FromRoots({1, 1, 1});
    REQUIRE_FALSE(CubicClosedForm(triple.data(), roots, &n));
    const std::vector<double> four = FromRoots({-3, -1, 2, 5});
    REQUIRE(QuarticClosedForm(four.data(), roots, &n));
    REQUIRE(n == 4);
    const std::vector<double> twice = FromRoots({-3, 2, 2, 5});
    REQUIRE_FALSE(QuarticClosedForm(twice.data(), roots, &n));
}
