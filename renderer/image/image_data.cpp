#include "renderer/image/image_data.h"

#include <cmath>

namespace nsc::image {

unsigned char LinearToSrgb8(float linear) {
    if (!(linear > 0.0f)) return 0;  // also catches NaN
    if (linear >= 1.0f) return 255;
    double c = linear;
    double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<unsigned char>(std::lround(s * 255.0));
}

std::vector<unsigned char> EncodeSrgb8(const ImageView& view) {
    const float* r = view.Find("R");
    const float* g = view.Find("G");
    const float* b = view.Find("B");
    const size_t n = static_cast<size_t>(view.width) * view.height;
    std::vector<unsigned char> out(n * 3, 0);
    if (!r || !g || !b) return out;
    for (size_t i = 0; i < n; ++i) {
        out[3 * i + 0] = LinearToSrgb8(r[i]);
        out[3 * i + 1] = LinearToSrgb8(g[i]);
        out[3 * i + 2] = LinearToSrgb8(b[i]);
    }
    return out;
}

}  // namespace nsc::image
