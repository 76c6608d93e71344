#include "renderer/render/antialias.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "renderer/math/rng.h"

namespace nsc::render {

namespace {

// Salts that keep method 1's and method 2's jitter apart from each other and from --spp's.
constexpr std::uint64_t kJitterSaltM1 = 0xA11A5ED1ULL, kJitterSaltM2 = 0xA11A5ED2ULL;

// POV-Ray encodes colours with the anti-aliasing gamma before it compares them, so a
// difference in the shadows weighs as much as one in the highlights. Negative channels
// (a negative light) count as black.
double Encode(double v, double gamma) {
    if (gamma <= 0 || gamma == 1) return v;
    return v > 0 ? std::pow(v, 1.0 / gamma) : 0.0;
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
        const double t = o_.threshold, g = o_.gamma;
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

double AaColourDistance(const AaSample& a, const AaSample& b, double gamma) {
    return std::abs(Encode(a.color.x, gamma) - Encode(b.color.x, gamma)) +
           std::abs(Encode(a.color.y, gamma) - Encode(b.color.y, gamma)) +
           std::abs(Encode(a.color.z, gamma) - Encode(b.color.z, gamma)) +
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
      first_(std::size_t(x1 - x0 + 2) * std::size_t(y1 - y0 + 2)),
      sample_(sample),
      counters_(counters) {
    auto at = [&](int x, int y) -> AaSample& {
        return first_[std::size_t(y - (y0_ - 1)) * stride_ + (x - (x0_ - 1))];
    };
    if (options.method == 2) {
        // The corners of every pixel: (x, y) is pixel (x, y)'s upper-left corner.
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) at(x, y) = sample(x, y, 0);
        counters.samples += std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1);
        return;
    }
    // The centres of the rectangle and of the neighbours the decisions compare with: left and
    // above always (POV-Ray traces the row above the image and the column left of it), right
    // and below only inside the image.
    std::uint64_t traced = 0;
    auto centre = [&](int x, int y) {
        at(x, y) = sample(x + 0.5, y + 0.5, 0);
        ++traced;
    };
    for (int x = x0; x < x1; ++x) centre(x, y0 - 1);
    for (int y = y0; y < y1; ++y) {
        centre(x0 - 1, y);
        for (int x = x0; x < x1; ++x) centre(x, y);
        if (x1 < width) centre(x1, y);
    }
    if (y1 < height)
        for (int x = x0; x < x1; ++x) centre(x, y1);
    counters.samples += traced;
}

AntialiasedTile::~AntialiasedTile() = default;

const AaSample& AntialiasedTile::First(int x, int y) const {
    return first_[std::size_t(y - (y0_ - 1)) * stride_ + (x - (x0_ - 1))];
}

AaSample AntialiasedTile::Pixel(int x, int y) {
    return options_.method == 2 ? Method2(x, y) : Method1(x, y);
}

AaSample AntialiasedTile::Method1(int x, int y) {
    const AaSample& c = First(x, y);
    const double t = options_.threshold, g = options_.gamma;
    const bool differ = AaColourDistance(c, First(x - 1, y), g) >= t ||
                        AaColourDistance(c, First(x, y - 1), g) >= t ||
                        (x + 1 < width_ && AaColourDistance(c, First(x + 1, y), g) >= t) ||
                        (y + 1 < height_ && AaColourDistance(c, First(x, y + 1), g) >= t);
    if (!differ) return c;
    ++counters_.supersampledPixels;
    // A depth x depth grid of cells over the pixel, one sample in each, jittered within its
    // cell; the centre sample counts too, as in POV-Ray.
    const int n = std::max(1, options_.depth);
    const double step = 1.0 / n, jitterScale = options_.jitter / n;
    AaSample sum = c;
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

AaSample AntialiasedTile::Method2(int x, int y) {
    if (!lattice_) lattice_ = std::make_unique<AaLattice>(options_, sample_, counters_);
    return lattice_->Pixel(x, y, First(x, y), First(x + 1, y), First(x, y + 1),
                           First(x + 1, y + 1));
}

}  // namespace nsc::render
