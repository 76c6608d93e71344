#include "renderer/image/image_data.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include <cmath>

#include "renderer/parallel/parallel.h"

namespace nsc::image {

unsigned char LinearToSrgb8Exact(float linear) {
    if (!(linear > 0.0f)) return 0;  // also catches NaN
    if (linear >= 1.0f) return 255;
    double c = linear;
    double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<unsigned char>(std::lround(s * 255.0));
}

namespace {

// The smallest float giving each code (LinearToSrgb8Exact is non-decreasing), found once by
// bisection over the ordered bit patterns of the positive floats below 1.
struct SrgbThresholds {
    float first[257];  // first[v]: smallest x with code >= v (first[0] unused, first[256] = inf)
    // The code of the smallest float of each 2^16-ulp bucket of [0, 1) (its top 16 bits): the
    // start of a search that then moves up by a step or two at most.
    static constexpr std::uint32_t kBuckets = 0x3F80;  // bits of 1.0f >> 16
    unsigned char bucket[kBuckets];
    SrgbThresholds() {
        const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
        first[0] = 0.0f;
        for (int v = 1; v < 256; ++v) {
            std::uint32_t lo = 0, hi = one;  // code(lo) < v <= code(hi)
            while (hi - lo > 1) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                (LinearToSrgb8Exact(std::bit_cast<float>(mid)) >= v ? hi : lo) = mid;
            }
            first[v] = std::bit_cast<float>(hi);
        }
        first[256] = HUGE_VALF;
        for (std::uint32_t b = 0; b < kBuckets; ++b) {
            const float x = std::bit_cast<float>(b << 16);
            bucket[b] =
                static_cast<unsigned char>(std::upper_bound(first + 1, first + 256, x) - first - 1);
        }
    }
};

const SrgbThresholds& Thresholds() {
    static const SrgbThresholds table;
    return table;
}

inline unsigned char Encode(const SrgbThresholds& table, float linear) {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    int code = table.bucket[std::bit_cast<std::uint32_t>(linear) >> 16];
    while (linear >= table.first[code + 1]) ++code;
    return static_cast<unsigned char>(code);
}

}  // namespace

unsigned char LinearToSrgb8(float linear) {
    // A pow per channel was 5.6 % of a 512x512 teapot render's instructions (callgrind); the
    // codes are the exact function's (checked over every float in (0, 1) when this was written).
    return Encode(Thresholds(), linear);
}

std::vector<unsigned char> EncodeSrgb8(const ImageView& view, int threads) {
    const Channel* r = view.Find("R");
    const Channel* g = view.Find("G");
    const Channel* b = view.Find("B");
    const size_t n = static_cast<size_t>(view.width) * view.height;
    std::vector<unsigned char> out(n * 3, 0);
    if (!r || !g || !b) return out;
    // The table once, the encoding inlined: a call per channel was most of this loop's cost.
    const SrgbThresholds& table = Thresholds();
    const float *pr = r->data, *pg = g->data, *pb = b->data;
    const size_t sr = size_t(r->stride), sg = size_t(g->stride), sb = size_t(b->stride);
    auto encode = [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            out[3 * i + 0] = Encode(table, pr[i * sr]);
            out[3 * i + 1] = Encode(table, pg[i * sg]);
            out[3 * i + 2] = Encode(table, pb[i * sb]);
        }
    };
    // Split only where it pays (about 2 ms a megapixel on one thread).
    const int parts =
        int(std::min<size_t>(size_t(std::max(threads, 1)), std::max<size_t>(1, n / 65536)));
    parallel::ParallelFor(parts, parts, [&](int p) {
        encode(n * size_t(p) / size_t(parts), n * size_t(p + 1) / size_t(parts));
    });
    return out;
}

}  // namespace nsc::image
