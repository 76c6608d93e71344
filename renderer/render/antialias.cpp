#include "renderer/render/antialias.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "renderer/math/rng.h"

namespace nsc::render {

namespace {

// Salts that keep method 1's and method 2's jitter apart from each other and from --spp's.
constexpr std::uint64_t kJitterSaltM1 = 0xA11A5ED1ULL, kJitterSaltM2 = 0xA11A5ED2ULL;

// POV-Ray decodes colours from the working gamma and encodes them with the anti-aliasing gamma
// before it compares them, so a difference in the shadows weighs as much as one in the
// highlights. Negative channels (a negative light) count as black.
double Encode(double v, double exponent) {
    if (exponent == 1) return v;
    return v > 0 ? std::pow(v, exponent) : 0.0;
}

// The exponent of Encode for the options.
double EncodingExponent(const AntialiasOptions& o) {
    const double working = o.workingGamma > 0 && std::isfinite(o.workingGamma) ? o.workingGamma : 1;
    return o.gamma > 0 ? working / o.gamma : working;
}

// The jitter of the sample at unjittered image position (x, y): each coordinate in
// [-0.5, 0.5), a hash of the position's bits, so a position shared by two pixels (method 2's
// edge midpoints) jitters alike in both.
glm::dvec2 Jitter(double x, double y, std::uint64_t salt) {
    math::Rng rng(
        math::Rng::Hash(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y), salt));
    const double jx = rng.Uniform() - 0.5;
    return {jx, rng.Uniform() - 0.5};
}

AaSample Mean(const AaSample& a, const AaSample& b, const AaSample& c, const AaSample& d) {
    return {(a.color + b.color + c.color + d.color) / 4.0,
            (a.alpha + b.alpha + c.alpha + d.alpha) / 4.0};
}

}  // namespace

// Method 2's subdivision of one pixel: a lattice of (n + 1) x (n + 1) sample positions,
// n = 2^(depth - 1), with a stamp per entry so no clearing is needed between pixels.
class AaLattice {
  public:
    AaLattice(const AntialiasOptions& o, const AaSampleFn& sample, AaCounters& counters)
        : o_(o),
          n_(1 << std::max(0, o.depth - 1)),
          jitterScale_(o.jitter / double((1 << o.depth) + 1)),
          samples_(std::size_t(n_ + 1) * (n_ + 1)),
          stamps_(samples_.size(), 0),
          sample_(sample),
          counters_(counters) {}

    AaSample Pixel(int x, int y, const AaSample& c00, const AaSample& c10, const AaSample& c01,
                   const AaSample& c11) {
        ++stamp_;
        Set(0, 0, c00), Set(n_, 0, c10), Set(0, n_, c01), Set(n_, n_, c11);
        stream_ = 1;
        supersampled_ = false;
        const AaSample s = Square(x + 0.5, y + 0.5, 0.5, 0, 0, n_, o_.depth - 1);
        if (supersampled_) ++counters_.supersampledPixels;
        return s;
    }

  private:
    void Set(int i, int j, const AaSample& s) {
        const std::size_t k = std::size_t(j) * (n_ + 1) + i;
        samples_[k] = s;
        stamps_[k] = stamp_;
    }
    const AaSample& At(int i, int j) const { return samples_[std::size_t(j) * (n_ + 1) + i]; }
    bool Has(int i, int j) const { return stamps_[std::size_t(j) * (n_ + 1) + i] == stamp_; }

    // Lattice entry (i, j) at image position (x, y), traced (jittered) unless it has been.
    void Ensure(int i, int j, double x, double y) {
        if (Has(i, j)) return;
        double px = x, py = y;
        if (jitterScale_ > 0) {
            const glm::dvec2 r = Jitter(x, y, kJitterSaltM2);
            px += r.x * jitterScale_, py += r.y * jitterScale_;
        }
        Set(i, j, sample_(px, py, stream_++));
        ++counters_.samples;
    }

    // The square of half-size d centred on (x, y), lattice corner (i, j), lattice size step.
    AaSample Square(double x, double y, double d, int i, int j, int step, int level) {
        const AaSample &a = At(i, j), &b = At(i + step, j), &c = At(i, j + step),
                       &e = At(i + step, j + step);
        const double t = o_.threshold, g = EncodingExponent(o_);
        const bool differ =
            level > 0 && (AaColourDistance(a, b, g) >= t || AaColourDistance(a, c, g) >= t ||
                          AaColourDistance(a, e, g) >= t || AaColourDistance(b, c, g) >= t ||
                          AaColourDistance(b, e, g) >= t || AaColourDistance(c, e, g) >= t);
        if (!differ) return Mean(a, b, c, e);
        supersampled_ = true;
        const int h = step / 2;
        Ensure(i, j + h, x - d, y);
        Ensure(i + h, j, x, y - d);
        Ensure(i + step, j + h, x + d, y);
        Ensure(i + h, j + step, x, y + d);
        Ensure(i + h, j + h, x, y);
        const double q = d / 2;
        const AaSample s00 = Square(x - q, y - q, q, i, j, h, level - 1);
        const AaSample s01 = Square(x - q, y + q, q, i, j + h, h, level - 1);
        const AaSample s10 = Square(x + q, y - q, q, i + h, j, h, level - 1);
        const AaSample s11 = Square(x + q, y + q, q, i + h, j + h, h, level - 1);
        return Mean(s00, s01, s10, s11);
    }

    const AntialiasOptions& o_;
    int n_;
    double jitterScale_;
    std::vector<AaSample> samples_;
    std::vector<std::uint32_t> stamps_;
    std::uint32_t stamp_ = 0;
    int stream_ = 1;
    bool supersampled_ = false;
    const AaSampleFn& sample_;
    AaCounters& counters_;
};

double AaColourDistance(const AaSample& a, const AaSample& b, double exponent) {
    return std::abs(Encode(a.color.x, exponent) - Encode(b.color.x, exponent)) +
           std::abs(Encode(a.color.y, exponent) - Encode(b.color.y, exponent)) +
           std::abs(Encode(a.color.z, exponent) - Encode(b.color.z, exponent)) +
           std::abs(a.alpha - b.alpha);  // transmittance is 1 - alpha
}

AntialiasedTile::AntialiasedTile(const AntialiasOptions& options, int width, int height, int x0,
                                 int y0, int x1, int y1, const AaSampleFn& sample,
                                 AaCounters& counters)
    : options_(options),
      width_(width),
      height_(height),
      x0_(x0),
      y0_(y0),
      x1_(x1),
      y1_(y1),
      stride_(x1 - x0 + 2),
      sample_(sample),
      counters_(counters) {
    auto at = [&](int x, int y) -> AaSample& {
        return first_[std::size_t(y - (y0_ - 1)) * stride_ + (x - (x0_ - 1))];
    };
    if (options.method == 2) {
        first_.resize(std::size_t(x1 - x0 + 2) * std::size_t(y1 - y0 + 2));
        // The corners of every pixel: (x, y) is pixel (x, y)'s upper-left corner.
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) at(x, y) = sample(x, y, 0);
        counters.samples += std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1);
        return;
    }
    // Method 1: every POV-Ray block the rectangle meets, walked as POV-Ray walks it.
    pixels_.assign(std::size_t(x1 - x0) * std::size_t(y1 - y0), AaSample{});
    const int k = kBlockSize;
    for (int by = y0 / k * k; by < y1; by += k)
        for (int bx = x0 / k * k; bx < x1; bx += k)
            Method1Block(bx, by, std::min(width, bx + k), std::min(height, by + k));
}

AntialiasedTile::~AntialiasedTile() = default;

const AaSample& AntialiasedTile::First(int x, int y) const {
    return first_[std::size_t(y - (y0_ - 1)) * stride_ + (x - (x0_ - 1))];
}

AaSample AntialiasedTile::Pixel(int x, int y) {
    if (options_.method == 2) return Method2(x, y);
    return pixels_[std::size_t(y - y0_) * (x1_ - x0_) + (x - x0_)];
}

// A pixel's supersampled colour: its first sample `first` and a depth x depth grid of cells over
// the pixel, one sample in each, jittered within its cell (N² + 1 samples, as in POV-Ray).
AaSample AntialiasedTile::Supersample(int x, int y, const AaSample& first) {
    ++counters_.supersampledPixels;
    const int n = std::max(1, options_.depth);
    const double step = 1.0 / n, jitterScale = options_.jitter / n;
    AaSample sum = first;
    int stream = 1;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            double px = x + (i + 0.5) * step, py = y + (j + 0.5) * step;
            if (jitterScale > 0) {
                const glm::dvec2 r = Jitter(px, py, kJitterSaltM1);
                px += r.x * jitterScale, py += r.y * jitterScale;
            }
            const AaSample s = sample_(px, py, stream++);
            sum.color += s.color;
            sum.alpha += s.alpha;
        }
    counters_.samples += std::uint64_t(n) * n;
    const double count = double(n) * n + 1;
    return {sum.color / count, sum.alpha / count};
}

// POV-Ray's walk of one render block [bx0, bx1) x [by0, by1), in raster order. The row above
// and the column left of the block are traced (first samples only) and count as done. Each
// pixel's first sample is compared with the colours its left and upper neighbours have by then
// (supersampled, where they were): where one differs, that neighbour (unless done) and the
// pixel are supersampled. Every input is a function of image coordinates and the block grid
// is fixed to the image, so the outcome does not depend on nsc's tiles or threads.
void AntialiasedTile::Method1Block(int bx0, int by0, int bx1, int by1) {
    const int stride = bx1 - bx0 + 1;
    std::vector<AaSample> colour(std::size_t(stride) * (by1 - by0 + 1));
    std::vector<std::uint8_t> done(colour.size(), 0);
    auto at = [&](int x, int y) { return std::size_t(y - (by0 - 1)) * stride + (x - (bx0 - 1)); };
    auto first = [&](int x, int y) {
        ++counters_.samples;
        return sample_(x + 0.5, y + 0.5, 0);
    };
    for (int x = bx0; x < bx1; ++x)
        colour[at(x, by0 - 1)] = first(x, by0 - 1), done[at(x, by0 - 1)] = 1;
    const double t = options_.threshold, g = EncodingExponent(options_);
    for (int y = by0; y < by1; ++y) {
        colour[at(bx0 - 1, y)] = first(bx0 - 1, y), done[at(bx0 - 1, y)] = 1;
        for (int x = bx0; x < bx1; ++x) {
            const std::size_t p = at(x, y), l = at(x - 1, y), u = at(x, y - 1);
            colour[p] = first(x, y);
            const bool left = AaColourDistance(colour[l], colour[p], g) >= t;
            const bool up = AaColourDistance(colour[u], colour[p], g) >= t;
            if (left && !done[l]) colour[l] = Supersample(x - 1, y, colour[l]), done[l] = 1;
            if (up && !done[u]) colour[u] = Supersample(x, y - 1, colour[u]), done[u] = 1;
            if (left || up) colour[p] = Supersample(x, y, colour[p]), done[p] = 1;
        }
    }
    for (int y = std::max(by0, y0_); y < std::min(by1, y1_); ++y)
        for (int x = std::max(bx0, x0_); x < std::min(bx1, x1_); ++x)
            pixels_[std::size_t(y - y0_) * (x1_ - x0_) + (x - x0_)] = colour[at(x, y)];
}

AaSample AntialiasedTile::Method2(int x, int y) {
    if (!lattice_) lattice_ = std::make_unique<AaLattice>(options_, sample_, counters_);
    return lattice_->Pixel(x, y, First(x, y), First(x + 1, y), First(x, y + 1),
                           First(x + 1, y + 1));
}

}  // namespace nsc::render
