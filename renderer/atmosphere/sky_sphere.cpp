#include "renderer/atmosphere/sky_sphere.h"

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

#include "renderer/scene/description.h"
#include "renderer/texture/pattern.h"

namespace nsc::atmosphere {

namespace {

glm::dvec3 Rgb(const scene::Color& c) {
    return {c.r, c.g, c.b};
}

}  // namespace

RayColor LegacySkyColor(const scene::SkySphere& sky, const scene::Color& background,
                        const glm::dvec3& direction, int noiseGenerator) {
    const glm::dvec3 p = SkyPoint(sky, direction);
    RayColor out;
    // The product of the layers' five components so far, and its filter + transmit: the
    // part of a layer that shows (POV-Ray 3.6 scales by this sum, not by the filtered colour).
    glm::dvec3 productRgb(1.0);
    double productFilter = 1.0, productTransmit = 1.0, shows = 1.0;
    for (auto it = sky.pigments.rbegin(); it != sky.pigments.rend(); ++it) {
        const scene::Color c = texture::EvaluatePigment(*it, p, noiseGenerator);
        out.rgb += Rgb(c) * (shows * (1.0 - c.filter - c.transmit));
        productRgb *= Rgb(c);
        productFilter *= c.filter;
        productTransmit *= c.transmit;
        shows = std::fabs(productFilter) + std::fabs(productTransmit);
    }
    out.rgb *= Rgb(sky.emission);
    const glm::dvec3 through = productRgb * productFilter + glm::dvec3(productTransmit);
    out.rgb += Rgb(background) * through;
    out.transmit = std::min(1.0, std::fabs(scene::Greyscale(through.x, through.y, through.z)));
    return out;
}

glm::dvec3 SkyPoint(const scene::SkySphere& sky, const glm::dvec3& direction) {
    return glm::dvec3(sky.skyFromWorld * glm::dvec4(direction, 1.0));
}

RayColor SkyColor(const scene::SkySphere* sky, const scene::Color& background,
                  const glm::dvec3& direction, int noiseGenerator) {
    RayColor out;
    // The background alone is all see-through (exactly: the greyscale weights of white add
    // up to 1 only within rounding).
    if (!sky) return {Rgb(background), 1.0};
    if (sky->legacyLayers) return LegacySkyColor(*sky, background, direction, noiseGenerator);
    glm::dvec3 through(1.0);  // what the layers so far let pass, per channel
    {
        const glm::dvec3 p = SkyPoint(*sky, direction);
        const glm::dvec3 emission = Rgb(sky->emission);
        for (auto it = sky->pigments.rbegin(); it != sky->pigments.rend(); ++it) {
            const scene::Color c = texture::EvaluatePigment(*it, p, noiseGenerator);
            const double opacity = 1.0 - c.filter - c.transmit;
            out.rgb += Rgb(c) * opacity * through * emission;
            through *= Rgb(c) * c.filter + glm::dvec3(c.transmit);
        }
    }
    out.rgb += Rgb(background) * through;
    out.transmit = std::min(1.0, std::fabs(scene::Greyscale(through.x, through.y, through.z)));
    return out;
}

}  // namespace nsc::atmosphere
