// The palette PNG reader against files written here: every bit depth, every row filter, Adam7,
// and damaged or foreign files it must refuse.
#include "renderer/image/png_palette.h"

#include <zlib.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using nsc::image::DecodePngPaletteIndices;
using nsc::image::PaletteIndices;
using Bytes = std::vector<unsigned char>;

void Put32(Bytes& b, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<unsigned char>(v >> s));
}

void Chunk(Bytes& png, const char* type, const Bytes& data) {
    Put32(png, static_cast<std::uint32_t>(data.size()));
    Bytes body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    png.insert(png.end(), body.begin(), body.end());
    Put32(png, static_cast<std::uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
}

// Packs one row of indices at `depth` bits, most significant first.
Bytes PackRow(const std::vector<int>& row, int depth) {
    Bytes out((row.size() * depth + 7) / 8, 0);
    for (std::size_t x = 0; x < row.size(); ++x) {
        const std::size_t bit = x * depth;
        out[bit / 8] |= static_cast<unsigned char>(row[x] << (8 - depth - bit % 8));
    }
    return out;
}

// Applies PNG filter `type` to `row` given the previous (unfiltered) row.
Bytes FilterRow(const Bytes& row, const Bytes& prev, int type) {
    Bytes out(row.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
        const int a = i ? row[i - 1] : 0, b = prev.empty() ? 0 : prev[i];
        const int c = (i && !prev.empty()) ? prev[i - 1] : 0;
        int pred = 0;
        if (type == 1) pred = a;
        if (type == 2) pred = b;
        if (type == 3) pred = (a + b) / 2;
        if (type == 4) {
            const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b),
                      pc = std::abs(p - c);
            pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
        }
        out[i] = static_cast<unsigned char>(row[i] - pred);
    }
    return out;
}

// The filtered scanlines of an image (rows of indices), row y filtered with type y % 5.
Bytes Scanlines(const std::vector<std::vector<int>>& rows, int depth) {
    Bytes raw, prev;
    for (std::size_t y = 0; y < rows.size(); ++y) {
        const Bytes packed = PackRow(rows[y], depth);
        const int type = static_cast<int>(y % 5);
        raw.push_back(static_cast<unsigned char>(type));
        const Bytes f = FilterRow(packed, prev, type);
        raw.insert(raw.end(), f.begin(), f.end());
        prev = packed;
    }
    return raw;
}

Bytes Png(int width, int height, int depth, int colourType, int interlace, const Bytes& raw,
          int paletteSize = 16) {
    Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes ihdr;
    Put32(ihdr, static_cast<std::uint32_t>(width));
    Put32(ihdr, static_cast<std::uint32_t>(height));
    ihdr.insert(ihdr.end(),
                {static_cast<unsigned char>(depth), static_cast<unsigned char>(colourType), 0, 0,
                 static_cast<unsigned char>(interlace)});
    Chunk(png, "IHDR", ihdr);
    Chunk(png, "PLTE", Bytes(static_cast<std::size_t>(paletteSize) * 3, 7));
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    Bytes z(size);
    compress(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()));
    z.resize(size);
    Chunk(png, "IDAT", z);
    Chunk(png, "IEND", {});
    return png;
}

std::vector<std::vector<int>> Pattern(int width, int height, int depth) {
    std::vector<std::vector<int>> rows(height, std::vector<int>(width));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) rows[y][x] = (x * 7 + y * 13 + x * y) % (1 << depth);
    return rows;
}

void RequireIndices(const PaletteIndices& got, const std::vector<std::vector<int>>& rows) {
    REQUIRE(got.height == static_cast<int>(rows.size()));
    REQUIRE(got.width == static_cast<int>(rows[0].size()));
    for (std::size_t y = 0; y < rows.size(); ++y)
        for (std::size_t x = 0; x < rows[y].size(); ++x)
            REQUIRE(int(got.index[y * rows[y].size() + x]) == rows[y][x]);
}

}  // namespace

TEST_CASE("Palette PNG indices at every bit depth and row filter", "[image]") {
    for (int depth : {1, 2, 4, 8}) {
        const auto rows = Pattern(13, 7, depth);
        PaletteIndices got;
        REQUIRE(DecodePngPaletteIndices(Png(13, 7, depth, 3, 0, Scanlines(rows, depth)), &got));
        CHECK(got.paletteSize == 16);
        RequireIndices(got, rows);
    }
}

TEST_CASE("Palette PNG indices of an Adam7-interlaced image", "[image]") {
    const int width = 11, height = 9, depth = 4;
    const auto rows = Pattern(width, height, depth);
    const int pass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                            {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
    Bytes raw;
    for (const auto& p : pass) {
        std::vector<std::vector<int>> sub;
        for (int y = p[1]; y < height; y += p[3]) {
            std::vector<int> row;
            for (int x = p[0]; x < width; x += p[2]) row.push_back(rows[y][x]);
            if (!row.empty()) sub.push_back(row);
        }
        if (sub.empty()) continue;
        const Bytes s = Scanlines(sub, depth);
        raw.insert(raw.end(), s.begin(), s.end());
    }
    PaletteIndices got;
    REQUIRE(DecodePngPaletteIndices(Png(width, height, depth, 3, 1, raw), &got));
    RequireIndices(got, rows);
}

TEST_CASE("The palette reader refuses what is not an intact palette PNG", "[image]") {
    const auto rows = Pattern(5, 4, 8);
    const Bytes good = Png(5, 4, 8, 3, 0, Scanlines(rows, 8));
    PaletteIndices got;
    REQUIRE(DecodePngPaletteIndices(good, &got));
    // An RGB image (colour type 2) keeps its colours only.
    CHECK_FALSE(DecodePngPaletteIndices(Png(5, 4, 8, 2, 0, Scanlines(rows, 8)), &got));
    // Every truncation inside the image data is refused, never read past its end (the IEND
    // chunk, the last 12 bytes, is not needed).
    for (std::size_t n = 0; n + 12 < good.size(); ++n)
        CHECK_FALSE(DecodePngPaletteIndices(Bytes(good.begin(), good.begin() + n), &got));
    // A header claiming more pixels than the data holds, or than nsc reads at all.
    CHECK_FALSE(DecodePngPaletteIndices(Png(5, 40, 8, 3, 0, Scanlines(rows, 8)), &got));
    CHECK_FALSE(DecodePngPaletteIndices(Png(100000, 100000, 8, 3, 0, Scanlines(rows, 8)), &got));
    // An unknown row filter, a bit depth palettes do not have.
    Bytes badFilter = Scanlines(rows, 8);
    badFilter[0] = 9;
    CHECK_FALSE(DecodePngPaletteIndices(Png(5, 4, 8, 3, 0, badFilter), &got));
    CHECK_FALSE(DecodePngPaletteIndices(Png(5, 4, 16, 3, 0, Scanlines(rows, 8)), &got));
}
