// POV-Ray 3.7's adaptive anti-aliasing (+A +AM1 / +AM2 +R +J), deterministic.
//
// Design note. POV-Ray decides per render block of 32 x 32 pixels, in the order it traces
// them, whether a pixel is supersampled. Its blocks are fixed to the image, and a block reads
// nothing of another: the row above it and the column left of it are traced again. So nsc
// walks the same blocks the same way, and a pixel's colour is a function of its block alone:
// an AntialiasedTile walks every block its rectangle meets (the renderer's tiles are those
// blocks, so none is walked twice), whatever the thread count or the split of the image into
// tiles or regions. Method 2 needs no blocks: its decisions read only corner samples, which a
// tile traces for its ring too. Jitter is a hash of the sample's unjittered image position.
//
// Method 1 (non-recursive): the first sample is the pixel centre. In each block, in raster
// order, a pixel's first sample is compared with the colours its left and upper neighbours
// have by then (supersampled where they were); where one differs by the threshold or more,
// that neighbour (unless it was supersampled or lies outside the block) and the pixel are
// supersampled: a jittered depth x depth grid, the pixel the mean of the grid and the centre.
// Method 2 (recursive): the first samples are the pixel corners, shared between pixels. Where any
// two corners of a square differ by the threshold or more, the square's edge midpoints and centre
// are traced (jittered) and its four quarters are examined in turn, down to depth - 1 levels; a
// square's colour is the mean of its quarters, an undivided square's the mean of its corners.
// Colours are compared as POV-Ray does: the sum of the absolute differences of red, green, blue
// (decoded from the scene's working gamma, encoded with the anti-aliasing gamma) and
// transmittance.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "renderer/render/shading.h"

namespace nsc::render {

/// \brief The anti-aliasing the user asked for (`--aa`, POV-Ray's +A).
struct AntialiasOptions {
    int method = 0;          ///< 0: off (one sample per pixel, or --spp); 1 or 2
    double threshold = 0.3;  ///< colour distance that triggers supersampling, 0 to 1
    int depth = 3;           ///< method 1: depth x depth grid; method 2: subdivision levels + 1
    double jitter = 1.0;     ///< 0 to 1, in units of the grid spacing; 0: no jitter
    double gamma = 2.5;      ///< the gamma colours are encoded with before they are compared
    /// The scene's working gamma (assumed_gamma; 1 without gamma handling): a sample's value v
    /// is light v^workingGamma, which the comparison encodes with `gamma`, as POV-Ray does.
    double workingGamma = 1.0;
    bool Enabled() const { return method == 1 || method == 2; }
};

/// \brief One traced sample: linear colour and alpha (0 where the ray missed everything).
struct AaSample {
    Rgb color{0.0};
    double alpha = 0.0;
};

/// Traces the camera ray through image position (x, y) in pixels ((x + 0.5, y + 0.5) is the
/// centre of pixel (x, y)); `stream` tells apart the samples of one pixel (focal blur seeds its
/// lens samples with it).
using AaSampleFn = std::function<AaSample(double x, double y, int stream)>;

/// \brief What anti-aliasing did, summed over the pixels (for --stats).
struct AaCounters {
    std::uint64_t supersampledPixels = 0, samples = 0;
};

/// POV-Ray's distance between two samples: RGB encoded as v^exponent (the working gamma over
/// the anti-aliasing gamma), plus the difference of transmittance.
double AaColourDistance(const AaSample& a, const AaSample& b, double exponent);

class AaLattice;  // method 2's subdivision buffer (antialias.cpp)

/// \brief The anti-aliased pixels of one rectangle [x0, x1) x [y0, y1) of a width x height
/// image: traces the first samples of the rectangle and of its ring on construction.
class AntialiasedTile {
  public:
    /// POV-Ray's render block (its default Render_Block_Size): method 1's unit of decisions.
    static constexpr int kBlockSize = 32;

    AntialiasedTile(const AntialiasOptions& options, int width, int height, int x0, int y0, int x1,
                    int y1, const AaSampleFn& sample, AaCounters& counters);
    ~AntialiasedTile();
    /// The pixel's colour and alpha (the mean of its samples); (x, y) inside the rectangle.
    AaSample Pixel(int x, int y);

  private:
    const AaSample& First(int x, int y) const;
    void Method1Block(int bx0, int by0, int bx1, int by1);
    AaSample Supersample(int x, int y, const AaSample& first);
    AaSample Method2(int x, int y);

    const AntialiasOptions& options_;
    int width_, height_, x0_, y0_, x1_, y1_;
    int stride_;                    ///< columns of first_
    std::vector<AaSample> first_;   ///< method 2: corner samples from (x0 - 1, y0 - 1) on
    std::vector<AaSample> pixels_;  ///< method 1: the rectangle's colours
    const AaSampleFn& sample_;
    AaCounters& counters_;
    std::unique_ptr<AaLattice> lattice_;
};

}  // namespace nsc::render
