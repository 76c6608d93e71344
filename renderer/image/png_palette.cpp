#include "renderer/image/png_palette.h"

#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace nsc::image {

namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// The same ceiling as the image reader's (image_read.h): a header claiming more is refused
// before anything is allocated.
constexpr long long kMaxPixels = 64ll * 1024 * 1024;

std::uint32_t BigEndian32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
           std::uint32_t(p[3]);
}

struct Header {
    std::uint32_t width = 0, height = 0;
    int bitDepth = 0;
    bool interlaced = false;
};

// The Paeth predictor of the PNG specification (section 9.4).
unsigned char Paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return static_cast<unsigned char>(a);
    return static_cast<unsigned char>(pb <= pc ? b : c);
}

// Undoes the row filters of one (sub-)image of `rows` rows of `rowBytes` bytes, each preceded by
// its filter type, in place; palette pixels take one byte or less, so the left neighbour is the
// previous byte. False on an unknown filter type.
bool Unfilter(unsigned char* data, std::size_t rows, std::size_t rowBytes) {
    const unsigned char* previous = nullptr;
    for (std::size_t y = 0; y < rows; ++y) {
        unsigned char* row = data + y * (rowBytes + 1);
        const int type = row[0];
        unsigned char* px = row + 1;
        for (std::size_t i = 0; i < rowBytes; ++i) {
            const int a = i > 0 ? px[i - 1] : 0;
            const int b = previous ? previous[i] : 0;
            const int c = previous && i > 0 ? previous[i - 1] : 0;
            switch (type) {
                case 0:
                    break;
                case 1:
                    px[i] = static_cast<unsigned char>(px[i] + a);
                    break;
                case 2:
                    px[i] = static_cast<unsigned char>(px[i] + b);
                    break;
                case 3:
                    px[i] = static_cast<unsigned char>(px[i] + (a + b) / 2);
                    break;
                case 4:
                    px[i] = static_cast<unsigned char>(px[i] + Paeth(a, b, c));
                    break;
                default:
                    return false;
            }
        }
        previous = px;
    }
    return true;
}

// The index of pixel x of an unfiltered row of `bitDepth`-bit indices (most significant first).
unsigned char IndexAt(const unsigned char* row, std::size_t x, int bitDepth) {
    if (bitDepth == 8) return row[x];
    const std::size_t bit = x * static_cast<std::size_t>(bitDepth);
    const int shift = 8 - bitDepth - static_cast<int>(bit % 8);
    return static_cast<unsigned char>((row[bit / 8] >> shift) & ((1 << bitDepth) - 1));
}

std::size_t RowBytes(std::size_t width, int bitDepth) {
    return (width * static_cast<std::size_t>(bitDepth) + 7) / 8;
}

// One pass of the image: its pixels start at (x0, y0) and step by (dx, dy) (the whole image is
// the pass (0, 0, 1, 1); Adam7 has seven).
struct Pass {
    std::size_t x0, y0, dx, dy;
};
constexpr Pass kWhole[] = {{0, 0, 1, 1}};
constexpr Pass kAdam7[] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                           {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};

std::size_t PassSize(std::size_t size, std::size_t start, std::size_t step) {
    return size > start ? (size - start + step - 1) / step : 0;
}

}  // namespace

bool DecodePngPaletteIndices(const std::vector<unsigned char>& file, PaletteIndices* out) {
    if (file.size() < 8 || std::memcmp(file.data(), kSignature, 8) != 0) return false;
    Header header;
    bool haveHeader = false;
    int paletteSize = 0;
    std::vector<unsigned char> compressed;
    for (std::size_t at = 8; at + 12 <= file.size();) {
        const std::uint32_t length = BigEndian32(&file[at]);
        if (length > file.size() - at - 12) return false;
        const unsigned char* type = &file[at + 4];
        const unsigned char* data = &file[at + 8];
        if (std::memcmp(type, "IHDR", 4) == 0) {
            if (length != 13) return false;
            header.width = BigEndian32(data);
            header.height = BigEndian32(data + 4);
            header.bitDepth = data[8];
            const int colourType = data[9];
            if (colourType != 3 || data[10] != 0 || data[11] != 0 || data[12] > 1) return false;
            header.interlaced = data[12] == 1;
            haveHeader = true;
        } else if (std::memcmp(type, "PLTE", 4) == 0) {
            if (length % 3 != 0 || length == 0 || length > 256 * 3) return false;
            paletteSize = static_cast<int>(length / 3);
        } else if (std::memcmp(type, "IDAT", 4) == 0) {
            compressed.insert(compressed.end(), data, data + length);
        } else if (std::memcmp(type, "IEND", 4) == 0) {
            break;
        }
        at += 12 + std::size_t(length);
    }
    const int depth = header.bitDepth;
    if (!haveHeader || paletteSize == 0 || compressed.empty()) return false;
    if (depth != 1 && depth != 2 && depth != 4 && depth != 8) return false;
    if (header.width == 0 || header.height == 0 ||
        static_cast<long long>(header.width) * header.height > kMaxPixels)
        return false;

    const std::size_t width = header.width, height = header.height;
    const Pass* passes = header.interlaced ? kAdam7 : kWhole;
    const std::size_t passCount = header.interlaced ? 7 : 1;
    std::size_t expected = 0;
    for (std::size_t p = 0; p < passCount; ++p) {
        const std::size_t pw = PassSize(width, passes[p].x0, passes[p].dx);
        const std::size_t ph = PassSize(height, passes[p].y0, passes[p].dy);
        if (pw > 0 && ph > 0) expected += ph * (RowBytes(pw, depth) + 1);
    }
    std::vector<unsigned char> raw(expected);
    uLongf rawSize = static_cast<uLongf>(expected);
    if (uncompress(raw.data(), &rawSize, compressed.data(),
                   static_cast<uLong>(compressed.size())) != Z_OK ||
        rawSize != expected)
        return false;

    out->width = static_cast<int>(width);
    out->height = static_cast<int>(height);
    out->paletteSize = paletteSize;
    out->index.assign(width * height, 0);
    std::size_t offset = 0;
    for (std::size_t p = 0; p < passCount; ++p) {
        const Pass& pass = passes[p];
        const std::size_t pw = PassSize(width, pass.x0, pass.dx);
        const std::size_t ph = PassSize(height, pass.y0, pass.dy);
        if (pw == 0 || ph == 0) continue;
        const std::size_t rowBytes = RowBytes(pw, depth);
        unsigned char* data = raw.data() + offset;
        if (!Unfilter(data, ph, rowBytes)) return false;
        for (std::size_t y = 0; y < ph; ++y) {
            const unsigned char* row = data + y * (rowBytes + 1) + 1;
            for (std::size_t x = 0; x < pw; ++x)
                out->index[(pass.y0 + y * pass.dy) * width + pass.x0 + x * pass.dx] =
                    IndexAt(row, x, depth);
        }
        offset += ph * (rowBytes + 1);
    }
    return true;
}

bool ReadPngPaletteIndices(const std::string& path, PaletteIndices* out) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    std::vector<unsigned char> file;
    unsigned char buffer[65536];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
        file.insert(file.end(), buffer, buffer + n);
        // A palette image within the pixel ceiling compresses to far less than this.
        if (file.size() > (std::size_t(1) << 30)) break;
    }
    std::fclose(f);
    return DecodePngPaletteIndices(file, out);
}

}  // namespace nsc::image
