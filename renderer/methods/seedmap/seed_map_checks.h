// Where the seed map cannot be trusted: instances clip must answer for, pixel by pixel.
//
// Design note. A seed is a rasterised guess. For some instances the guess is not even right
// about which surface is nearest: an instance smaller than a few pixels falls between the
// rasteriser's samples, a closed one (tube, sphere) thinner than a few pixels has its near and
// far sides within a seed's error, and a tessellation held to a per-span cap can stay far from
// an unevenly parametrised surface (weights of 1e-3..1e3). The seed map measures these on the
// tessellation it already made and lists, per pixel of the instance's screen box, the
// instances clip must also be asked about (stability suite: subpixel_slivers, extreme_weights).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/tessellate.h"

namespace nsc::render {

/// Largest distance (object space) between the surface and the grid's bilinear centre of each
/// cell, at the cell's parameter centre.
double SeedGridDeviation(const nurbs::Surface& surface, const nurbs::Tessellation& tess);

/// Per closed direction the largest extent of one parameter loop of the grid (a tube's
/// diameter, a sphere's equator); the smaller over the closed directions, HUGE_VAL if none.
double LoopThickness(const nurbs::Tessellation& tess, bool closedU, bool closedV);

/// \brief Per pixel, the instances to ask clip about; compressed rows, instance order kept.
class PixelInstanceLists {
  public:
    /// rects: (instance, {x0, y0, x1, y1}) in pixels, inclusive, clamped to the image.
    void Build(const std::vector<std::pair<int, std::array<int, 4>>>& rects, int width, int height);
    bool Empty() const { return start_.empty(); }
    /// The instances listed at pixel index p (y * width + x): [begin, end).
    const int* Begin(std::size_t p) const { return list_.data() + start_[p]; }
    const int* End(std::size_t p) const { return list_.data() + start_[p + 1]; }

  private:
    std::vector<std::size_t> start_;  ///< 64-bit: the lists' total grows with screen-box areas
    std::vector<int> list_;
};

}  // namespace nsc::render
