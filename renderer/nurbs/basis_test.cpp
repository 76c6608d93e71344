#include "renderer/nurbs/basis.h"

#include <random>

#include <catch2/catch.hpp>

#include "renderer/nurbs/test_support.h"

using namespace nsc::nurbs;

TEST_CASE("nurbs.basis: partition of unity and non-negativity, orders 2..16", "[nurbs]") {
    for (int seed = 0; seed < 400; ++seed) {
        std::mt19937_64 rng(seed);
        const int order = 2 + seed % (kMaxOrder - 1);
        const int count = order + int(rng() % 9);
        const bool clamped = seed % 3 != 0;
        const auto U = testing::RandomKnots(rng, count, order, clamped, -2.0, 5.0);
        const int p = order - 1, n = count - 1;
        std::uniform_real_distribution<double> uni(U[p], U[n + 1]);
        for (int s = 0; s < 20; ++s) {
            const double u = s == 0 ? U[p] : s == 1 ? U[n + 1] : uni(rng);
            const int span = FindSpan(n, p, U.data(), u);
            INFO("seed " << seed << " order " << order << " u " << u << " span " << span);
            REQUIRE(span >= p);
            REQUIRE(span <= n);
            REQUIRE(U[span] <= u);
            REQUIRE(U[span] < U[span + 1]);
            REQUIRE(u <= U[span + 1]);
            double N[kMaxOrder];
            BasisFuns(span, u, p, U.data(), N);
            double sum = 0;
            for (int j = 0; j <= p; ++j) {
                REQUIRE(N[j] >= -1e-15);
                sum += N[j];
            }
            REQUIRE(std::abs(sum - 1.0) <= 1e-13);
            // The derivatives of a partition of unity sum to zero; value row equals BasisFuns.
            double D[3 * kMaxOrder];
            DersBasisFuns(span, u, p, 2, U.data(), D);
            double s1 = 0, s2 = 0, scale = 1e-300;
            for (int j = 0; j <= p; ++j) {
                REQUIRE(std::abs(D[j] - N[j]) <= 1e-14);
                s1 += D[(p + 1) + j];
                s2 += D[2 * (p + 1) + j];
                scale = std::max(scale, std::abs(D[2 * (p + 1) + j]));
            }
            REQUIRE(std::abs(s1) <= 1e-10 * std::max(1.0, scale));
            REQUIRE(std::abs(s2) <= 1e-10 * std::max(1.0, scale));
        }
    }
}

TEST_CASE("nurbs.basis: derivatives match central finite differences", "[nurbs]") {
    for (int seed = 0; seed < 200; ++seed) {
        std::mt19937_64 rng(1000 + seed);
        const int order = 2 + seed % 9;
        const int count = order + 1 + int(rng() % 6);
        const auto U = testing::RandomKnots(rng, count, order, true, 0.0, 1.0);
        const int p = order - 1, n = count - 1;
        std::uniform_real_distribution<double> uni(0, 1);
        for (int s = 0; s < 10; ++s) {
            double u = uni(rng);
            const int span = FindSpan(n, p, U.data(), u);
            const double h = 1e-6 * (U[span + 1] - U[span]);
            // Stay inside one span so the functions are polynomials there.
            u = std::clamp(u, U[span] + 2e-3 * (U[span + 1] - U[span]),
                           U[span + 1] - 2e-3 * (U[span + 1] - U[span]));
            const double h2 = 1e-4 * (U[span + 1] - U[span]);  // roundoff ~ eps/h2^2
            double D[3 * kMaxOrder], Np[kMaxOrder], Nm[kMaxOrder], N0[kMaxOrder];
            double Pp[kMaxOrder], Pm[kMaxOrder];
            DersBasisFuns(span, u, p, 2, U.data(), D);
            BasisFuns(span, u + h, p, U.data(), Np);
            BasisFuns(span, u - h, p, U.data(), Nm);
            BasisFuns(span, u, p, U.data(), N0);
            BasisFuns(span, u + h2, p, U.data(), Pp);
            BasisFuns(span, u - h2, p, U.data(), Pm);
            for (int j = 0; j <= p; ++j) {
                const double fd1 = (Np[j] - Nm[j]) / (2 * h);
                const double fd2 = (Pp[j] - 2 * N0[j] + Pm[j]) / (h2 * h2);
                const double w = U[span + 1] - U[span];
                INFO("seed " << seed << " j " << j << " d1 " << D[p + 1 + j] << " fd " << fd1);
                REQUIRE(std::abs(fd1 - D[p + 1 + j]) <= 1e-6 * std::max(1.0, std::abs(fd1)) / w);
                if (p >= 2)
                    REQUIRE(std::abs(fd2 - D[2 * (p + 1) + j]) <=
                            1e-4 * std::max(1.0, std::abs(fd2)));
            }
        }
    }
}

TEST_CASE("nurbs.basis: the one-pass first-derivative path matches A2.3", "[nurbs]") {
    for (int seed = 0; seed < 300; ++seed) {
        std::mt19937_64 rng(7000 + seed);
        const int order = 2 + seed % (kMaxOrder - 1);
        const int count = order + int(rng() % 7);
        const auto U = testing::RandomKnots(rng, count, order, seed % 2 == 0, -1.0, 4.0);
        const int p = order - 1, n = count - 1;
        std::uniform_real_distribution<double> uni(U[p], U[n + 1]);
        for (int s = 0; s < 10; ++s) {
            const double u = s == 0 ? U[n + 1] : uni(rng);
            const int span = FindSpan(n, p, U.data(), u);
            double D[2 * kMaxOrder], N[kMaxOrder], dN[kMaxOrder];
            DersBasisFuns(span, u, p, 1, U.data(), D);
            BasisFunsDers1(span, u, p, U.data(), N, dN);
            for (int j = 0; j <= p; ++j) {
                INFO("seed " << seed << " order " << order << " j " << j);
                REQUIRE(std::abs(N[j] - D[j]) <= 1e-14);
                REQUIRE(std::abs(dN[j] - D[p + 1 + j]) <=
                        1e-12 * std::max(1.0, std::abs(D[p + 1 + j])));
            }
        }
    }
}
