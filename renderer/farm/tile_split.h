// The split of an image into N tiles that `nsc render --tile I/N` and `nsc farm --tiles N` use.
//
// Design note. The tiles form a grid of C columns and R rows with C * R = N: of the divisor pairs
// of N, the one whose tiles are nearest to square (fewest edge pixels, so the least work is
// repeated per tile: parsing, the build, a seed map's border). Column c spans x from
// floor(c * W / C) to floor((c + 1) * W / C), rows likewise; tiles are numbered 1..N in raster
// order (left to right, then down). The split depends on W, H and N alone.
#pragma once

#include <optional>
#include <string>

namespace nsc::farm {

/// \brief Pixels x0 <= x < x1, y0 <= y < y1 of the whole image.
struct Region {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int Width() const { return x1 - x0; }
    int Height() const { return y1 - y0; }
    bool operator==(const Region&) const = default;
};

struct TileGrid {
    int columns = 1, rows = 1;
};

/// The grid of `count` tiles for a width x height image; empty when no grid of that many
/// tiles fits (a tile would have no pixels).
std::optional<TileGrid> GridOf(int width, int height, int count);

/// Tile `index` (1..count) of the grid.
Region TileRegion(int width, int height, const TileGrid& grid, int index);

/// "X0,Y0,X1,Y1" (end exclusive) as a region inside width x height; else empty and *error.
std::optional<Region> ParseRegion(const std::string& text, int width, int height,
                                  std::string* error);

/// "I/N" as (I, N) with 1 <= I <= N; else empty and *error.
std::optional<std::pair<int, int>> ParseTile(const std::string& text, std::string* error);

}  // namespace nsc::farm
