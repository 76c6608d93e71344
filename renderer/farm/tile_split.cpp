#include "renderer/farm/tile_split.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace nsc::farm {

std::optional<TileGrid> GridOf(int width, int height, int count) {
    if (width <= 0 || height <= 0 || count <= 0) return std::nullopt;
    std::optional<TileGrid> best;
    double bestScore = 0;
    for (int columns = 1; columns <= count; ++columns) {
        if (count % columns != 0) continue;
        const int rows = count / columns;
        if (columns > width || rows > height) continue;
        // How far the tiles are from square, as a ratio (1: square).
        const double aspect = (double(width) / columns) / (double(height) / rows);
        const double score = std::abs(std::log(aspect));
        if (!best || score < bestScore - 1e-12) {
            best = TileGrid{columns, rows};
            bestScore = score;
        }
    }
    return best;
}

Region TileRegion(int width, int height, const TileGrid& grid, int index) {
    const int i = index - 1, c = i % grid.columns, r = i / grid.columns;
    auto edge = [](int size, int parts, int k) {
        return static_cast<int>(static_cast<long long>(k) * size / parts);
    };
    return {edge(width, grid.columns, c), edge(height, grid.rows, r),
            edge(width, grid.columns, c + 1), edge(height, grid.rows, r + 1)};
}

namespace {

// Whole numbers separated by `separator`, nothing else.
std::optional<std::vector<long long>> Numbers(const std::string& text, char separator) {
    std::vector<long long> out;
    size_t at = 0;
    for (;;) {
        const size_t end = text.find(separator, at);
        const std::string word = text.substr(at, end == std::string::npos ? end : end - at);
        if (word.empty() || word.size() > 9) return std::nullopt;
        for (char c : word)
            if (c < '0' || c > '9') return std::nullopt;
        out.push_back(std::atoll(word.c_str()));
        if (end == std::string::npos) return out;
        at = end + 1;
    }
}

}  // namespace

std::optional<Region> ParseRegion(const std::string& text, int width, int height,
                                  std::string* error) {
    const auto n = Numbers(text, ',');
    if (!n || n->size() != 4) {
        *error =
            "option --region needs X0,Y0,X1,Y1 (whole pixels, end exclusive), not '" + text + "'";
        return std::nullopt;
    }
    const Region r{int((*n)[0]), int((*n)[1]), int((*n)[2]), int((*n)[3])};
    if (r.x0 >= r.x1 || r.y0 >= r.y1 || r.x1 > width || r.y1 > height) {
        *error = "option --region " + text + " is no part of the " + std::to_string(width) + "x" +
                 std::to_string(height) + " image (it needs X0 < X1 <= " + std::to_string(width) +
                 " and Y0 < Y1 <= " + std::to_string(height) + ")";
        return std::nullopt;
    }
    return r;
}

std::optional<std::pair<int, int>> ParseTile(const std::string& text, std::string* error) {
    const auto n = Numbers(text, '/');
    if (!n || n->size() != 2 || (*n)[1] < 1 || (*n)[0] < 1 || (*n)[0] > (*n)[1]) {
        *error = "option --tile needs I/N with 1 <= I <= N, not '" + text + "'";
        return std::nullopt;
    }
    return std::pair<int, int>{int((*n)[0]), int((*n)[1])};
}

}  // namespace nsc::farm
