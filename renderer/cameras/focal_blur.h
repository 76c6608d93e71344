// Focal blur: POV-Ray 3.7's sample pattern on the lens, its confidence test, made
// deterministic.
//
// Design note. POV-Ray shoots up to blur_samples rays a pixel, each from a point of the
// aperture: the first from a fixed pattern (a 2x2 square below 7 samples, else the centre and
// rings of a hexagonal lattice, 7, 19 or 37 points, the largest that fits), the rest spread
// over the disc; each point is jittered by up to half the lattice spacing and each ray goes
// through a random point of the pixel. After each batch (the hexagon's first 7, then 6 at a
// time, then 4 at a time) it stops when the estimated variance of the pixel's mean, in every
// channel, is below a threshold that grows with the samples taken as the chi-square quantile
// of the `confidence` does, scaled so that at blur_samples it is `variance` (but never before
// blurSamplesMin samples). nsc takes the same pattern, batches and test; the jitter and the
// sub-pixel positions are a hash of the pixel, its sample and the sample's index (math::Rng),
// so a pixel's samples never depend on the thread or tile that traces it.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene/description.h"

namespace nsc::render {

/// The value x with P(X > x) = p for X chi-square distributed with `df` degrees of freedom
/// (the inverse of the complemented distribution; Cephes' chdtri, which POV-Ray calls).
/// df > 0, 0 < p < 1.
double InverseChiSquareComplement(double df, double p);

class FocalBlurPattern {
  public:
    explicit FocalBlurPattern(const scene::Camera& camera);

    int MaxSamples() const { return maxSamples_; }
    /// The sample count after which the `level`-th confidence test is made (increasing; the
    /// last equals MaxSamples()).
    const std::vector<int>& TestPoints() const { return testPoints_; }

    /// Sample `index` of the pixel sample (x, y, stream): the offset from the sample's image
    /// position in pixels (within +-0.5) and the lens point (within the disc of radius 0.5,
    /// give or take the jitter), both deterministic in their arguments.
    void Sample(int x, int y, int stream, int index, glm::dvec2* subPixel, glm::dvec2* lens) const;

    /// Whether n samples of sum s1 and squared sum s2 (per channel: red, green, blue, alpha)
    /// are enough.
    bool Enough(int n, const glm::dvec4& s1, const glm::dvec4& s2) const;

    /// The fixed lens points, for tests.
    const std::vector<glm::dvec2>& Grid() const { return grid_; }

  private:
    int maxSamples_ = 1, minSamples_ = 0;
    double maxJitter_ = 0.5;
    std::vector<glm::dvec2> grid_;
    std::vector<double> threshold_;  ///< by sample count - 1
    std::vector<int> testPoints_;
};

/// One pixel sample's colour (rgb, alpha) with focal blur: `trace(px, py, lens, &rgba)` traces
/// the ray through image position (px, py) from lens point `lens` and returns false when the
/// camera has no ray there (the sample then counts as transparent black, as in POV-Ray).
template <class Trace>
glm::dvec4 FocalBlurSample(const FocalBlurPattern& pattern, double px, double py, int pixelX,
                           int pixelY, int stream, Trace&& trace) {
    glm::dvec4 sum(0.0), s1(0.0), s2(0.0);
    int n = 0;
    for (int stop : pattern.TestPoints()) {
        for (; n < stop; ++n) {
            glm::dvec2 offset, lens;
            pattern.Sample(pixelX, pixelY, stream, n, &offset, &lens);
            glm::dvec4 c(0.0);
            if (trace(px + offset.x, py + offset.y, lens, &c)) sum += c;
            s1 += c;
            s2 += c * c;
        }
        if (pattern.Enough(n, s1, s2)) break;
    }
    return n > 0 ? sum / double(n) : sum;
}

}  // namespace nsc::render
