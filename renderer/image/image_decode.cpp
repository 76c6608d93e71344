#include "renderer/image/image_decode.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace nsc::image {

DecodeCurve CurveOf(const scene::ImageFile& file, const NscImageInfo& info) {
    using Gamma = scene::ImageGamma::Kind;
    switch (file.gamma.kind) {
        case Gamma::None:
            return {};
        case Gamma::Srgb:
            return {DecodeCurve::Kind::Srgb, 1.0};
        case Gamma::Power:
            return {DecodeCurve::Kind::Power, file.gamma.power};
        case Gamma::FileDefault:
            break;
    }
    // Float data is linear light whatever the format keyword says.
    if (info.isFloat || file.format == "exr" || file.format == "hdr") return {};
    if (file.format == "ppm" || file.format == "pgm") return {};
    if (file.format == "png" && info.fileGamma > 0.0 && !info.declaresSrgb)
        return {DecodeCurve::Kind::Power, info.fileGamma};
    return {DecodeCurve::Kind::Srgb, 1.0};
}

float Decode(const DecodeCurve& curve, float stored) {
    switch (curve.kind) {
        case DecodeCurve::Kind::Identity:
            return stored;
        case DecodeCurve::Kind::Power:
            return stored <= 0.0f ? 0.0f
                                  : static_cast<float>(std::pow(double(stored), curve.power));
        case DecodeCurve::Kind::Srgb: {
            const double v = stored;
            return static_cast<float>(v <= 0.04045 ? v / 12.92
                                                   : std::pow((v + 0.055) / 1.055, 2.4));
        }
    }
    return stored;
}

namespace {

// OpenImageIO decodes a Radiance RGBE pixel as mantissa * 2^(e - 136); POV-Ray, as Radiance's
// colr_color, as (mantissa + 0.5) * 2^(e - 136). The exponent is the one that puts the largest
// mantissa in [128, 256).
void RadianceRounding(float* rgb) {
    const float largest = std::max({rgb[0], rgb[1], rgb[2]});
    if (!(largest > 0.0f)) return;
    int e = 0;
    std::frexp(largest, &e);  // largest = f * 2^e, f in [0.5, 1): mantissa f * 256
    const float step = std::ldexp(1.0f, e - 8);
    for (int c = 0; c < 3; ++c) rgb[c] += 0.5f * step;
}

}  // namespace

scene::ImagePixels DecodePixels(const scene::ImageFile& file, const NscImageInfo& info,
                                const float* stored) {
    scene::ImagePixels out;
    out.width = info.width;
    out.height = info.height;
    out.hasAlpha = info.hasAlpha != 0;
    out.channels = info.channels;
    out.bitsPerSample = info.bitsPerSample;
    out.isFloat = info.isFloat != 0;
    const int channels = info.channels;
    const bool grey = channels <= 2;
    const bool hasAlpha = channels == 2 || channels == 4;
    const DecodeCurve curve = CurveOf(file, info);
    // POV-Ray keeps an 8-bit grey PNG as 8-bit linear values once decoded.
    const bool greyStorage = grey && file.format == "png" && info.bitsPerSample == 8 &&
                             !info.isFloat && curve.kind != DecodeCurve::Kind::Identity;
    const bool rgbe = file.format == "hdr" && channels == 3;
    const std::size_t count = static_cast<std::size_t>(info.width) * info.height;
    out.rgba.resize(count * 4);
    for (std::size_t i = 0; i < count; ++i) {
        const float* s = stored + i * channels;
        float* d = out.rgba.data() + i * 4;
        if (grey) {
            float v = Decode(curve, s[0]);
            if (greyStorage) v = std::floor(v * 255.0f) / 255.0f;
            d[0] = d[1] = d[2] = v;
        } else {
            for (int c = 0; c < 3; ++c) d[c] = Decode(curve, s[c]);
            if (rgbe) RadianceRounding(d);
        }
        d[3] = hasAlpha ? s[channels - 1] : 1.0f;
    }
    return out;
}

}  // namespace nsc::image
