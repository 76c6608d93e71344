#include "renderer/texture/image_map.h"
#include "renderer/scene/description.h"

#include <cmath>

namespace nsc::texture {

namespace {

// POV-Ray's EPSILON, added to the image coordinates so that a point on a texel's edge takes
// the texel after it.
constexpr double kEpsilon = 1.0e-10;
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kPi = 3.1415926535897932384626;

// POV-Ray's wrap(): `value` into [0, limit).
double Wrap(double value, double limit) {
    double r = std::fmod(value, limit);
    if (r < 0.0) r += limit;
    if (r >= limit) r = std::nextafter(limit, 0.0);
    return r;
}

// The angle of (x, z) from the +x axis, counter-clockwise towards +z, in [0, 2 pi); the
// arccosine form POV-Ray's mappings use (its values differ from atan2's in the last bits).
double AngleInXz(double x, double z, double len) {
    if (z == 0.0) return x > 0 ? 0.0 : kPi;
    const double theta = std::acos(x / len);
    return z < 0.0 ? kTwoPi - theta : theta;
}

struct Uv {
    double u = 0, v = 0;
};

// The four mappings give (u, v) in pixels of the repeated image (width and height scaled
// by `repeat`); false when the point has no place on the image.
bool Planar(const scene::ImageMap& m, double w, double h, const glm::dvec3& p, Uv* uv) {
    // POV-Ray's gradient <1, -1, 0>: x across, y up.
    if (m.once && (p.x < 0.0 || p.x > 1.0)) return false;
    uv->u = std::fmod(p.x * w, w);
    if (m.once && (p.y < 0.0 || p.y > 1.0)) return false;
    uv->v = std::fmod(p.y * h, h);
    return true;
}

bool Spherical(double w, double h, const glm::dvec3& point, Uv* uv) {
    double len = glm::length(point);
    if (len == 0.0) return false;
    const glm::dvec3 p = point / len;
    const double phi = 0.5 + std::asin(p.y) / kPi;
    len = std::sqrt(p.x * p.x + p.z * p.z);
    const double theta = len == 0.0 ? 0.0 : AngleInXz(p.x, p.z, len) / kTwoPi;
    uv->u = theta * w;
    uv->v = phi * h;
    return true;
}

bool Cylindrical(const scene::ImageMap& m, double w, double h, const glm::dvec3& point, Uv* uv) {
    if (m.once && (point.y < 0.0 || point.y > 1.0)) return false;
    uv->v = std::fmod(point.y * h, h);
    double len = glm::length(point);
    if (len == 0.0) return false;
    const double x = point.x / len, z = point.z / len;
    len = std::sqrt(x * x + z * z);
    if (len == 0.0) return false;
    uv->u = AngleInXz(x, z, len) / kTwoPi * w;
    return true;
}

bool Torus(double w, double h, const glm::dvec3& p, Uv* uv) {
    constexpr double kMajor = 1.0;  // POV-Ray's torus map has its major radius fixed at 1
    double len = std::sqrt(p.x * p.x + p.z * p.z);
    if (len == 0.0) return false;
    const double theta = -AngleInXz(p.x, p.z, len);
    const double x = len - kMajor;
    len = std::sqrt(x * x + p.y * p.y);
    double phi = std::acos(-x / len);
    if (p.y > 0.0) phi = kTwoPi - phi;
    uv->u = -(theta / kTwoPi) * w;
    uv->v = (phi / kTwoPi) * h;
    return true;
}

// One texel as POV-Ray's no_interpolation reads it: `once` clamps to the edge, else the
// image repeats.
int Texel(double c, int size, bool once) {
    if (once) {
        if (c < 0.0) return 0;
        if (c >= size) return size - 1;
        return static_cast<int>(c);
    }
    return static_cast<int>(Wrap(c, size));
}

// The five components of a texel: alpha becomes transmit; `filter all` and `transmit all`
// add to every texel.
struct Rgbft {
    double c[5] = {0, 0, 0, 0, 0};
};
Rgbft TexelColor(const scene::ImageMap& m, const scene::ImagePixels& img, double x, double y) {
    const float* px = img.At(Texel(x, img.width, m.once), Texel(y, img.height, m.once));
    Rgbft t;
    t.c[0] = px[0];
    t.c[1] = px[1];
    t.c[2] = px[2];
    t.c[3] = static_cast<float>(static_cast<float>(m.filterAll));
    t.c[4] = static_cast<float>((img.hasAlpha ? 1.0f - px[3] : 0.0f) +
                                static_cast<float>(m.transmitAll));
    return t;
}

scene::Color ToColor(const double c[5]) {
    auto f = [](double v) { return static_cast<double>(static_cast<float>(v)); };
    return {f(c[0]), f(c[1]), f(c[2]), f(c[3]), f(c[4])};
}

// POV-Ray's cubic weights of the four texels around a coordinate (interpolate 3).
void CubicWeights(double x, double w[4]) {
    const double p = x - static_cast<int>(x);
    const double q = 1 - p;
    w[0] = -0.5 * p * q * q;
    w[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    w[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    w[3] = -0.5 * q * p * p;
}

}  // namespace

std::size_t TexelOffset(const scene::ImageMap& map, const scene::ImagePixels& image,
                        const ImageCoordinates& at) {
    return static_cast<std::size_t>(Texel(at.y, image.height, map.once)) *
               static_cast<std::size_t>(image.width) +
           static_cast<std::size_t>(Texel(at.x, image.width, map.once));
}

bool MapToImage(const scene::ImageMap& map, int width, int height, const glm::dvec3& p,
                ImageCoordinates* at) {
    const double w = width * map.repeat.x, h = height * map.repeat.y;
    Uv uv;
    bool on = false;
    switch (map.mapType) {
        case 1:
            on = Spherical(w, h, p, &uv);
            break;
        case 2:
            on = Cylindrical(map, w, h, p, &uv);
            break;
        case 5:
            on = Torus(w, h, p, &uv);
            break;
        default:  // 0, and any other number, which POV-Ray's map_pos draws as planar
            on = Planar(map, w, h, p, &uv);
            break;
    }
    if (!on) return false;
    // offset <u, v> moves the image by that fraction of its size.
    double x = uv.u - map.offset.x * width + kEpsilon;
    double y = uv.v - map.offset.y * height + kEpsilon;
    if (map.once && (x >= width || y >= height || x < 0.0 || y < 0.0)) return false;
    at->x = Wrap(x, width);
    at->y = Wrap(-y, height);  // image rows run downwards
    return true;
}

scene::Color ImageColorAt(const scene::ImageMap& map, const scene::ImagePixels& image,
                          const ImageCoordinates& at) {
    if (map.interpolate != 2 && map.interpolate != 3 && map.interpolate != 4)
        return ToColor(TexelColor(map, image, at.x, at.y).c);
    // Texel centres sit at half-integers: shifted by half a texel, texel i spans [i, i + 1).
    const double x = at.x + 0.5, y = at.y + 0.5;
    const int ix = static_cast<int>(x), iy = static_cast<int>(y);
    double sum[5] = {0, 0, 0, 0, 0};
    auto add = [&sum](const Rgbft& t, double weight) {
        for (int c = 0; c < 5; ++c) sum[c] += t.c[c] * weight;
    };
    if (map.interpolate == 3) {
        double wx[4], wy[4];
        CubicWeights(x, wx);
        CubicWeights(y, wy);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                add(TexelColor(map, image, ix + i - 2, iy + j - 2), wx[i] * wy[j]);
        return ToColor(sum);
    }
    // The four texels around the point: (ix, iy), (ix-1, iy), (ix, iy-1), (ix-1, iy-1).
    const double p = x - ix, q = y - iy;
    double weight[4];
    if (map.interpolate == 2) {
        weight[0] = p * q;
        weight[1] = (1 - p) * q;
        weight[2] = p * (1 - q);
        weight[3] = (1 - p) * (1 - q);
    } else {
        // Normalized distance: each texel by the inverse square of its distance. On a texel
        // centre (where POV-Ray divides by zero) that texel alone.
        const double d[4] = {(1 - p) * (1 - p) + (1 - q) * (1 - q), p * p + (1 - q) * (1 - q),
                             (1 - p) * (1 - p) + q * q, p * p + q * q};
        double total = 0.0;
        int exact = -1;
        for (int i = 0; i < 4; ++i) {
            if (d[i] == 0.0) exact = i;
            weight[i] = d[i] == 0.0 ? 0.0 : 1.0 / d[i];
            total += weight[i];
        }
        for (int i = 0; i < 4; ++i)
            weight[i] = exact >= 0 ? (i == exact ? 1.0 : 0.0) : weight[i] / total;
    }
    add(TexelColor(map, image, ix, iy), weight[0]);
    add(TexelColor(map, image, ix - 1, iy), weight[1]);
    add(TexelColor(map, image, ix, iy - 1), weight[2]);
    add(TexelColor(map, image, ix - 1, iy - 1), weight[3]);
    return ToColor(sum);
}

scene::Color ImageMapColor(const scene::ImageMap& map, const glm::dvec3& p) {
    const scene::ImagePixels* image = map.file ? map.file->pixels.get() : nullptr;
    ImageCoordinates at;
    if (!image || image->width <= 0 || !MapToImage(map, image->width, image->height, p, &at))
        return {1, 1, 1, 0, 1};
    return ImageColorAt(map, *image, at);
}

double ImagePatternValue(const scene::ImageMap& map, const glm::dvec3& p) {
    const scene::ImagePixels* image = map.file ? map.file->pixels.get() : nullptr;
    ImageCoordinates at;
    if (!image || image->width <= 0 || !MapToImage(map, image->width, image->height, p, &at))
        return 0.0;
    const scene::Color c = ImageColorAt(map, *image, at);
    double value = 0.0;
    if (map.use == scene::ImageMap::Use::Alpha)
        value = image->hasAlpha ? c.transmit : c.r;
    else
        value = scene::GreyscaleSingle(c);
    return value < 0.0 ? 0.0 : value > 1.0 ? 1.0 : value;
}

}  // namespace nsc::texture
