// Light inside an interior: the fade with distance travelled (fade_distance, fade_power,
// fade_color) and the fake caustics of shadow rays (POV-Ray 3.7's ComputeLightedTexture and
// ComputeShadowTexture).
#include <cmath>

#include "renderer/render/finish.h"

namespace nsc::render {

namespace {
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
}  // namespace

Rgb InteriorFade(const scene::Interior& interior, double depth) {
    if (!(std::abs(interior.fadeDistance) > kEpsilon)) return Rgb(1.0);
    const Rgb keep = ToRgb(interior.fadeColor);
    const double x = depth / interior.fadeDistance;
    if (interior.fadePower >= 1000) {
        const Rgb k = -(Rgb(1.0) - keep) * x;
        return {std::exp(k.x), std::exp(k.y), std::exp(k.z)};
    }
    // POV-Ray leaves fade_power 0 in: 0^0 is 1, so the light keeps fade_color + (1 - it) / 2.
    // (|x|: a negative fade_distance has no real power; POV-Ray would give NaN.)
    const double a = 1.0 + std::pow(std::abs(x), interior.fadePower);
    return keep + (Rgb(1.0) - keep) / a;
}

Rgb ShadowFade(const scene::Interior& interior, double depth) {
    if (!(interior.fadePower > 0.0)) return Rgb(1.0);
    return InteriorFade(interior, depth);
}

double CausticsFactor(double caustics, double cosAngle) {
    if (caustics == 0.0) return 1.0;
    return 1.0 + std::pow(std::abs(cosAngle), caustics);
}

}  // namespace nsc::render
