#include "renderer/atmosphere/rainbow.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "renderer/texture/pattern.h"

namespace nsc::atmosphere {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// acos of a cosine that rounding may have pushed a little past +-1.
double SafeAcos(double c) {
    return std::acos(std::clamp(c, -1.0, 1.0));
}

// A number in [0, 1) from the direction's bits (splitmix64 finaliser): POV-Ray's jitter draws
// from a per-thread random stream instead, which no two renders share.
double HashOf(const glm::dvec3& d) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int i = 0; i < 3; ++i) {
        h ^= std::bit_cast<std::uint64_t>(d[i] + 0.0) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ull;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebull;
        h ^= h >> 31;
    }
    return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace

double RainbowArcAngle(const scene::Rainbow& rainbow, const glm::dvec3& direction) {
    const double x = glm::dot(direction, rainbow.right);
    double y = glm::dot(direction, rainbow.up);
    const double l = x * x + y * y;
    if (l > 0.0) y /= std::sqrt(l);
    return std::fabs(SafeAcos(y));
}

double RainbowIndex(const scene::Rainbow& rainbow, const glm::dvec3& direction) {
    const double cosine = glm::dot(direction, rainbow.antisolar);
    return (SafeAcos(cosine) - rainbow.angle) / rainbow.width;
}

RayColor ApplyRainbows(const std::vector<scene::Rainbow>& rainbows, const glm::dvec3& direction,
                       double depth, RayColor color) {
    glm::dvec3 sum(0.0);
    double transmit = 1.0;
    int crossed = 0;
    for (const scene::Rainbow& rb : rainbows) {
        if (rb.colorMap.empty() || rb.distance == 0.0 || rb.width == 0.0) continue;
        const double arc = RainbowArcAngle(rb, direction);
        if (!(arc <= rb.arcAngle)) continue;
        if (!(glm::dot(direction, rb.antisolar) >= 0.0)) continue;
        double index = RainbowIndex(rb, direction);
        if (rb.jitter > 0.0) index += (2.0 * HashOf(direction) - 1.0) * rb.jitter;
        if (!(index >= 0.0 && index <= 1.0 - kEpsilon)) continue;
        // POV-Ray's rainbow pigment is `gradient x` over the colour map, evaluated at
        // <index, 0, 0>: the map's colour at the index itself.
        const scene::Color c = texture::MapColor(rb.colorMap, index);
        double fade = 0.0;
        if (rb.falloffWidth > 0.0 && arc > rb.falloffAngle) {
            fade = (arc - rb.falloffAngle) / rb.falloffWidth;
            fade = (3.0 - 2.0 * fade) * fade * fade;
        }
        // The nearer the hit, the less rainbow is in front of it; a colour's transmit keeps
        // at least that much of the ray's own colour.
        double k = std::exp(-depth / rb.distance);
        k = std::max(k, fade * (1.0 - c.transmit) + c.transmit);
        const double ki = 1.0 - k;
        const double f = c.filter * ki;
        const glm::dvec3 rgb(c.r, c.g, c.b);
        sum += k * color.rgb * ((1.0 - f) + f * rgb) + ki * rgb;
        transmit *= k * c.transmit;
        ++crossed;
    }
    if (crossed > 0) {
        color.rgb = sum / static_cast<double>(crossed);
        color.transmit *= transmit;
    }
    return color;
}

}  // namespace nsc::atmosphere
