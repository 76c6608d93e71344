// The light a finish takes from each light source beyond the highlights: the backside diffuse,
// crand's darkening, and the iridescence of a thin film (POV-Ray 3.7's ComputeDiffuseColour and
// ComputeIridColour).
#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "renderer/render/finish.h"
#include "renderer/texture/noise.h"

namespace nsc::render {

namespace {
std::uint64_t Mix(std::uint64_t x) {
    // splitmix64's finaliser: every input bit reaches every output bit.
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}
}  // namespace

double DiffuseCoefficient(const scene::Finish& finish, bool backside) {
    return backside ? finish.diffuseBack : finish.diffuse;
}

double CrandValue(const glm::dvec3& p, int lightIndex) {
    // +0.0 and -0.0 are one point.
    auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v); };
    std::uint64_t h = Mix(bits(p.x));
    h = Mix(h ^ bits(p.y));
    h = Mix(h ^ bits(p.z));
    h = Mix(h ^ static_cast<std::uint64_t>(lightIndex));
    return static_cast<double>(h >> 11) * 0x1.0p-53;
}

Rgb IridescenceFactor(const scene::Finish& finish, const Rgb& wavelengths,
                      const glm::dvec3& toLight, const glm::dvec3& eyeDirection,
                      const glm::dvec3& n, const glm::dvec3& p, int noiseGenerator) {
    double thickness = finish.iridThickness;
    if (finish.iridTurbulence != 0.0) {
        // POV-Ray's fixed turbulence for the film: 5 octaves, lambda 2, omega 0.5.
        const double t =
            texture::Turbulence(p, 5, 2.0, 0.5, texture::NoiseGeneratorFromNumber(noiseGenerator));
        thickness *= 1.0 + (2.0 * t - 1.0) * finish.iridTurbulence;
    }
    const double phase = 2.0 * M_PI * thickness *
                         (std::abs(glm::dot(n, toLight)) + std::abs(glm::dot(n, eyeDirection)));
    auto channel = [&](double wavelength) {
        return 1.0 + finish.irid * std::cos(phase / wavelength);
    };
    return {channel(wavelengths.x), channel(wavelengths.y), channel(wavelengths.z)};
}

Rgb FinishLight(const scene::Finish& finish, const LitSurface& at, const ArrivingLight& light) {
    constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
    const double cosNL = glm::dot(at.n, light.toLight);
    // POV-Ray's double_illuminate skips the backside test: the front diffuse, of |cos|.
    const bool backside = cosNL < kEpsilon && !at.doubleIlluminate;
    Rgb out(0.0);
    const double k = DiffuseCoefficient(finish, backside);
    if (k > 0.0) {
        double intensity = DiffuseIntensity(cosNL, finish.brilliance) * k * at.opacity;
        if (finish.crand > 0.0) intensity -= CrandValue(at.p, light.index) * finish.crand;
        out += intensity * at.pigment * light.color;
    }
    if (!light.fill && !backside) {
        const Rgb highlight = HighlightColor(light.color, at.pigment, finish.metallic, cosNL);
        if (finish.phong > 0.0)
            out += highlight *
                   PhongIntensity(at.view, at.n, light.toLight, finish.phong, finish.phongSize);
        if (finish.specular > 0.0)
            out += highlight * SpecularIntensity(at.view, at.n, light.toLight, finish.specular,
                                                 finish.roughness);
    }
    if (finish.irid > 0.0)
        out *= IridescenceFactor(finish, at.iridWavelengths, light.toLight, at.view, at.n, at.p,
                                 at.noiseGenerator);
    return out;
}

}  // namespace nsc::render
