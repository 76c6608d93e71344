#include "renderer/image/png_writer.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

#include "renderer/parallel/parallel.h"

namespace nsc::image {
namespace {

// Speed over size: renders are written often, and level 6 costs several times level 1 for a
// few percent of file size on rendered images.
constexpr int kLevel = 3;
constexpr std::size_t kWindow = 32768;      // deflate's window: a strip is primed with this much
constexpr std::size_t kStripBytes = 65536;  // filtered bytes per strip, about

void PutU32(std::vector<unsigned char>& out, std::uint32_t v) {
    const unsigned char b[4] = {static_cast<unsigned char>(v >> 24),
                                static_cast<unsigned char>(v >> 16),
                                static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
    out.insert(out.end(), b, b + 4);
}

/// Appends one chunk: length, type, data, CRC of type and data.
void PutChunk(std::vector<unsigned char>& out, const char type[5], const unsigned char* data,
              std::size_t size) {
    PutU32(out, static_cast<std::uint32_t>(size));
    const std::size_t at = out.size();
    out.insert(out.end(), type, type + 4);
    if (size) out.insert(out.end(), data, data + size);
    uLong crc = crc32(0L, Z_NULL, 0);
    crc = crc32_z(crc, out.data() + at, 4 + size);
    PutU32(out, static_cast<std::uint32_t>(crc));
}

/// Raw deflate of `size` bytes at `data`, primed with the `dict` bytes before it; ends with a
/// sync flush (byte-aligned, not final) unless `last`, so strips concatenate into one stream.
bool DeflateStrip(const unsigned char* dict, std::size_t dictSize, const unsigned char* data,
                  std::size_t size, bool last, std::vector<unsigned char>* out) {
    if (size > UINT_MAX / 2) return false;  // one row of over 2 GB: beyond zlib's counters
    z_stream z{};
    if (deflateInit2(&z, kLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return false;
    bool ok = dictSize == 0 || deflateSetDictionary(&z, dict, static_cast<uInt>(dictSize)) == Z_OK;
    try {
        out->resize(deflateBound(&z, static_cast<uLong>(size)) + 16);
    } catch (const std::bad_alloc&) {
        deflateEnd(&z);
        return false;
    }
    z.next_in = const_cast<unsigned char*>(data);
    z.avail_in = static_cast<uInt>(size);
    z.next_out = out->data();
    z.avail_out = static_cast<uInt>(out->size());
    const int r = ok ? deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH) : Z_STREAM_ERROR;
    // All input taken and room left over: a full buffer could still hold back flushed bytes.
    ok = ok && (last ? r == Z_STREAM_END : r == Z_OK) && z.avail_in == 0 && z.avail_out > 0;
    out->resize(out->size() - z.avail_out);
    deflateEnd(&z);
    return ok;
}

}  // namespace

IoStatus WritePng8(const std::string& path, int width, int height, const unsigned char* rgb,
                   int threads) {
    // The container by hand (signature, IHDR, sRGB/gAMA/cHRM, IDAT, IEND), because its
    // stream is deflated in strips that threads compress side by side. The strips are a fixed
    // function of the width, never of the thread count, so neither are the file's bytes. Each
    // strip is primed with the 32 kB before it (what one stream's window would hold: the file
    // is within a fraction of a percent of a single stream's size) and ends in a sync flush, so
    // the strips concatenate into one zlib stream, as pigz does.
    const std::size_t rowBytes = 1 + 3 * static_cast<std::size_t>(std::max(width, 0));
    const std::size_t size = rowBytes * static_cast<std::size_t>(std::max(height, 0));
    if (width <= 0 || height <= 0)
        return IoStatus::Error("cannot write '" + path + "': image size " + std::to_string(width) +
                               "x" + std::to_string(height) + " has no pixels");
    // Filter Up on every row (row 0 against zeros): one subtraction per byte, and the best of
    // the five on smooth rendered images at this level.
    std::vector<unsigned char> raw(size);
    const int rowsPerBlock = 64;
    parallel::ParallelFor((height + rowsPerBlock - 1) / rowsPerBlock, threads, [&](int b) {
        for (int y = b * rowsPerBlock; y < std::min(height, (b + 1) * rowsPerBlock); ++y) {
            unsigned char* dst = raw.data() + std::size_t(y) * rowBytes;
            const unsigned char* cur = rgb + std::size_t(y) * (rowBytes - 1);
            dst[0] = 2;  // Up
            if (y == 0) {
                std::memcpy(dst + 1, cur, rowBytes - 1);
                continue;
            }
            const unsigned char* prev = cur - (rowBytes - 1);
            for (std::size_t i = 0; i + 1 < rowBytes; ++i)
                dst[1 + i] = static_cast<unsigned char>(cur[i] - prev[i]);
        }
    });
    const int rowsPerStrip = static_cast<int>(std::max<std::size_t>(1, kStripBytes / rowBytes));
    const int strips = (height + rowsPerStrip - 1) / rowsPerStrip;
    std::vector<std::vector<unsigned char>> packed(strips);
    std::vector<char> stripOk(strips, 0);
    parallel::ParallelFor(strips, threads, [&](int s) {
        const std::size_t begin = std::size_t(s) * rowsPerStrip * rowBytes;
        const std::size_t end = std::min(size, begin + std::size_t(rowsPerStrip) * rowBytes);
        const std::size_t dict = std::min(begin, kWindow);
        stripOk[s] = DeflateStrip(raw.data() + begin - dict, dict, raw.data() + begin, end - begin,
                                  s + 1 == strips, &packed[s]);
    });
    if (std::find(stripOk.begin(), stripOk.end(), 0) != stripOk.end())
        return IoStatus::Error("cannot write '" + path +
                               "': zlib could not compress the image (out of memory?)");

    std::vector<unsigned char> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> ihdr;
    PutU32(ihdr, static_cast<std::uint32_t>(width));
    PutU32(ihdr, static_cast<std::uint32_t>(height));
    ihdr.insert(ihdr.end(),
                {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive filters, no interlace
    PutChunk(file, "IHDR", ihdr.data(), ihdr.size());
    // sRGB (perceptual intent) with the gAMA and cHRM PNG 1.2 says go with it, for decoders
    // that know only those.
    const unsigned char intent = 0;
    PutChunk(file, "sRGB", &intent, 1);
    std::vector<unsigned char> gama;
    PutU32(gama, 45455);
    PutChunk(file, "gAMA", gama.data(), gama.size());
    std::vector<unsigned char> chrm;
    for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u})
        PutU32(chrm, v);
    PutChunk(file, "cHRM", chrm.data(), chrm.size());
    std::vector<unsigned char> idat = {0x78, 0x5e};  // zlib header: deflate, 32 kB window
    for (const auto& p : packed) idat.insert(idat.end(), p.begin(), p.end());
    PutU32(idat, static_cast<std::uint32_t>(adler32_z(adler32(0L, Z_NULL, 0), raw.data(), size)));
    // IDAT chunks of at most 1 MB (a chunk's length must stay below 2^31; decoders read the
    // stream across them).
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    for (std::size_t at = 0; at < idat.size(); at += kChunk)
        PutChunk(file, "IDAT", idat.data() + at, std::min(kChunk, idat.size() - at));
    PutChunk(file, "IEND", nullptr, 0);

    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return IoStatus::Error("cannot write '" + path + "': " + std::strerror(errno));
    const bool written = std::fwrite(file.data(), 1, file.size(), f) == file.size();
    if (!written || std::fflush(f) != 0 || std::ferror(f)) {
        const int e = errno;
        std::fclose(f);
        return IoStatus::Error("cannot write '" + path + "': " + std::strerror(e));
    }
    if (std::fclose(f) != 0)
        return IoStatus::Error("cannot write '" + path + "': " + std::strerror(errno));
    return IoStatus::Ok();
}

IoStatus WritePng(const std::string& path, const ImageView& view, int threads) {
    std::vector<unsigned char> rgb = EncodeSrgb8(view, threads);
    return WritePng8(path, view.width, view.height, rgb.data(), threads);
}

}  // namespace nsc::image
