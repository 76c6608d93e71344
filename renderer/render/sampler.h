// Deterministic stratified sample positions inside a pixel.
//
// Design note. One sample is the pixel centre (what POV-Ray traces without anti-aliasing).
// A square count N = k*k is a jittered k x k grid; any other count is stratified in both axes
// at once (a Latin hypercube: every one of N columns and N rows holds one sample), with the
// jitter and the row permutation drawn from the pixel's own Rng.
#pragma once

#include <glm/vec2.hpp>

#include "renderer/math/rng.h"

namespace nsc::render {

/// \brief The samples of one pixel, drawn in order.
class PixelSampler {
  public:
    PixelSampler(int count, math::Rng& rng);
    /// Offset in [0,1)^2 of sample `index` (0 <= index < count).
    glm::dvec2 Offset(int index);

  private:
    int count_, side_;
    unsigned permutationSeed_ = 0;
    math::Rng& rng_;
};

}  // namespace nsc::render
