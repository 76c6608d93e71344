#include "renderer/render/image_light.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/exponential.hpp>

namespace nsc::render {

namespace {

// The sRGB curve's decoding, the inverse of the PNG writer's encoding.
double SrgbToLinear(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

}  // namespace

Rgb ImageLight(const Rgb& computed, const scene::Settings& settings) {
    if (settings.legacyGamma) {
        const Rgb c = glm::max(computed, Rgb(0.0));
        return {SrgbToLinear(c.x), SrgbToLinear(c.y), SrgbToLinear(c.z)};
    }
    // POV-Ray works in the scene's assumed gamma: a computed value v is light v^gamma
    // (measured: assumed_gamma 2.2, rgb 0.5 -> 128/255).
    const double gamma = settings.assumedGamma;
    if (gamma > 0 && gamma != 1.0 && std::isfinite(gamma))
        return glm::pow(glm::max(computed, Rgb(0.0)), Rgb(gamma));
    return computed;
}

}  // namespace nsc::render
