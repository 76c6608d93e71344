// The palette indices of a palette PNG (colour type 3), which OpenImageIO expands to colours.
//
// Design note. POV-Ray keeps a palette image's indices: `material_map` picks its texture by a
// pixel's index, `image_pattern { use_index }` and `bump_map { use_index }` read it, and
// `filter I, F` / `transmit I, T` change one palette entry. OpenImageIO hands nsc colours only,
// so this reads the indices itself: the chunks, zlib's inflate (already linked for the PNG
// writer) and the five row filters. It reads nothing else (the colours still come through
// OpenImageIO) and trusts nothing: every length is checked against the header before use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nsc::image {

/// \brief One index a pixel, row 0 at the top, and the number of palette entries.
struct PaletteIndices {
    int width = 0, height = 0;
    int paletteSize = 0;
    std::vector<std::uint8_t> index;
};

/// The indices of the PNG file at `path` when it is a palette image (colour type 3, bit depth
/// 1, 2, 4 or 8, interlaced or not); false for any other file, a PNG of another colour type or a
/// damaged one (the caller then has the colours alone, as before).
bool ReadPngPaletteIndices(const std::string& path, PaletteIndices* out);

/// The same from the bytes of a file in memory.
bool DecodePngPaletteIndices(const std::vector<unsigned char>& file, PaletteIndices* out);

}  // namespace nsc::image
