#include "renderer/cameras/focal_blur.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/rng.h"

namespace nsc::render {

namespace {

// ---- the chi-square quantile ----

// ln Γ(a) for a > 0 (std::lgamma is not thread-safe where it sets signgam; this is pure).
double LogGamma(double a) {
    // Lanczos approximation (g = 7, 9 terms), accurate to ~1e-15 for a > 0.5; reflection below.
    static constexpr double kCoef[9] = {
        0.99999999999980993,  676.5203681218851,     -1259.1392167224028,
        771.32342877765313,   -176.61502916214059,   12.507343278686905,
        -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7};
    if (a < 0.5) return std::log(M_PI / std::fabs(std::sin(M_PI * a))) - LogGamma(1 - a);
    a -= 1;
    double x = kCoef[0];
    for (int i = 1; i < 9; ++i) x += kCoef[i] / (a + i);
    const double t = a + 7.5;
    return 0.5 * std::log(2 * M_PI) + (a + 0.5) * std::log(t) - t + std::log(x);
}

// The regularised upper incomplete gamma function Q(a, x) = Γ(a, x) / Γ(a).
double UpperGammaQ(double a, double x) {
    if (x <= 0) return 1.0;
    const double logPrefix = a * std::log(x) - x - LogGamma(a);
    if (x < a + 1) {
        // P(a, x) by its power series, Q = 1 - P.
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 1000; ++n) {
            term *= x / (a + n);
            sum += term;
            if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
        }
        return std::clamp(1.0 - sum * std::exp(logPrefix), 0.0, 1.0);
    }
    // Q(a, x) by its continued fraction (modified Lentz).
    constexpr double kTiny = 1e-300;
    double b = x + 1 - a, c = 1 / kTiny, d = 1 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        const double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::fabs(d) < kTiny) d = kTiny;
        c = b + an / c;
        if (std::fabs(c) < kTiny) c = kTiny;
        d = 1 / d;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1) < 1e-16) break;
    }
    return std::clamp(std::exp(logPrefix) * h, 0.0, 1.0);
}

// ---- the lens pattern ----

// The centre and the first `rings` rings of a hexagonal lattice of spacing `s`, neighbours
// along x, ring by ring, each ring by angle.
std::vector<glm::dvec2> HexLattice(int rings, double s) {
    std::vector<glm::dvec2> out{{0, 0}};
    const double h = std::sqrt(3.0) / 2.0;
    for (int k = 1; k <= rings; ++k) {
        std::vector<glm::dvec2> ring;
        for (int q = -k; q <= k; ++q)
            for (int r = -k; r <= k; ++r) {
                const int d = std::max({std::abs(q), std::abs(r), std::abs(q + r)});
                if (d == k) ring.push_back({s * (q + r * 0.5), s * r * h});
            }
        std::sort(ring.begin(), ring.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
            return std::atan2(a.y, a.x) < std::atan2(b.y, b.x);
        });
        out.insert(out.end(), ring.begin(), ring.end());
    }
    return out;
}

}  // namespace

double InverseChiSquareComplement(double df, double p) {
    if (!(df > 0) || !(p > 0) || !(p < 1)) return 0.0;
    const double a = df / 2;
    // Q(a, x/2) falls from 1 to 0 as x grows: bracket the root, then bisect.
    double lo = 0, hi = std::max(1.0, df);
    while (UpperGammaQ(a, hi / 2) > p && hi < 1e300) hi *= 2;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (UpperGammaQ(a, mid / 2) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

FocalBlurPattern::FocalBlurPattern(const scene::Camera& camera) {
    maxSamples_ = std::max(1, camera.blurSamples);
    minSamples_ = std::clamp(camera.blurSamplesMin, 0, maxSamples_);
    const int n = maxSamples_;
    // The fixed pattern: the largest hexagon that fits, else the 2x2 square.
    int hexRings = n >= 37 ? 3 : n >= 19 ? 2 : n >= 7 ? 1 : 0;
    if (hexRings > 0)
        grid_ = HexLattice(hexRings, 1.0 / ((hexRings + 1) * std::sqrt(3.0)));
    else
        grid_ = {{-0.25, 0.25}, {0.25, 0.25}, {-0.25, -0.25}, {0.25, -0.25}};
    const int hexCount = 1 + 3 * hexRings * (hexRings + 1);
    // Jitter of half the spacing when the hexagon is the whole pattern, else of half the
    // spacing of n points spread evenly over the unit square.
    maxJitter_ = hexRings > 0 && n == hexCount ? 0.5 / ((hexRings + 1) * std::sqrt(3.0))
                                               : 0.5 / std::sqrt(double(n));
    if (int(grid_.size()) > n) grid_.resize(std::size_t(n));
    // The rest evenly over the disc of radius 0.5 (a sunflower spiral).
    const int fixed = int(grid_.size()), rest = n - fixed;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int j = 0; j < rest; ++j) {
        const double r = 0.5 * std::sqrt((j + 0.5) / rest), a = j * golden;
        grid_.push_back({r * std::cos(a), r * std::sin(a)});
    }
    // The thresholds of the confidence test, by samples taken.
    threshold_.assign(std::size_t(n), 0.0);
    if (n > 1) {
        const double scale = camera.variance / InverseChiSquareComplement(n - 1, camera.confidence);
        for (int i = 0; i < n; ++i)
            threshold_[std::size_t(i)] =
                scale * InverseChiSquareComplement(i + 1, camera.confidence);
    }
    // The batches: the hexagon's first 7, 6 at a time through the rest of it, then 4.
    int at = 0;
    if (hexRings > 0) {
        at = std::min(7, n);
        testPoints_.push_back(at);
        while (at < std::min(hexCount, n)) testPoints_.push_back(at = std::min(at + 6, n));
    }
    while (at < n) testPoints_.push_back(at = std::min(at + 4, n));
}

void FocalBlurPattern::Sample(int x, int y, int stream, int index, glm::dvec2* subPixel,
                              glm::dvec2* lens) const {
    math::Rng rng(math::Rng::Hash(
        static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(y),
        (static_cast<std::uint64_t>(stream) << 32) | static_cast<std::uint32_t>(index)));
    subPixel->x = rng.Uniform() - 0.5;
    subPixel->y = rng.Uniform() - 0.5;
    const glm::dvec2 g = grid_[std::size_t(index) % grid_.size()];
    lens->x = g.x + (rng.Uniform() - 0.5) * 2 * maxJitter_;
    lens->y = g.y + (rng.Uniform() - 0.5) * 2 * maxJitter_;
}

bool FocalBlurPattern::Enough(int n, const glm::dvec4& s1, const glm::dvec4& s2) const {
    if (n <= 0) return false;
    if (n >= maxSamples_) return true;
    if (n < minSamples_) return false;
    const double t = threshold_[std::size_t(n - 1)];
    for (int c = 0; c < 4; ++c) {
        const double mean = s1[c] / n;
        const double varianceOfMean = (s2[c] / n - mean * mean) / n;
        if (!(std::fabs(varianceOfMean) < t)) return false;
    }
    return true;
}

}  // namespace nsc::render
