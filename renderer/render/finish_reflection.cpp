// The reflected amount: POV-Ray 3.7's ComputeReflectivity, its Fresnel term and reflection's
// metallic tint, the reflection exponent and conserve_energy.
#include <algorithm>
#include <cmath>

#include "renderer/render/finish.h"

namespace nsc::render {

namespace {
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

double MaxOf(const Rgb& c) {
    return std::max({c.x, c.y, c.z});
}
}  // namespace

double RelativeIor(const scene::Interior& interior, bool entering) {
    const double ior = interior.ior;
    if (!(ior > 0.0)) return 1.0;
    return entering ? ior : 1.0 / ior;
}

double FresnelReflectance(double cosIncidence, double n) {
    const double c = cosIncidence;
    const double g2 = n * n + c * c - 1.0;
    if (!(g2 > 0.0)) return 1.0;
    const double g = std::sqrt(g2);
    const double a = (g - c) / (g + c);
    const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

Rgb MetallicTint(const Rgb& surface, double metallic, double cosAngle) {
    if (metallic == 0.0) return Rgb(1.0);
    const double x = std::abs(std::acos(std::clamp(cosAngle, -1.0, 1.0))) / (M_PI / 2);
    const double f = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
    return Rgb(1.0) + (metallic * (1.0 - f)) * (surface - Rgb(1.0));
}

ReflectionAmount Reflectivity(const scene::Finish& finish, double cosIncidence, double relativeIor,
                              const Rgb& surface) {
    const Rgb rMax = ToRgb(finish.reflection);
    const Rgb rMin = ToRgb(finish.reflectionMin);
    ReflectionAmount out;
    if (finish.reflectionFresnel) {
        const double f = FresnelReflectance(cosIncidence, relativeIor);
        out.amount = f * rMax + (1.0 - f) * rMin;
        out.weight = MaxOf(out.amount);
    } else {
        out.weight = std::max(MaxOf(rMax), MaxOf(rMin));
        const double frac = std::abs(finish.reflectionFalloff - 1.0) > kEpsilon
                                ? std::pow(1.0 - cosIncidence, finish.reflectionFalloff)
                                : 1.0 - cosIncidence;
        if (std::abs(frac) < kEpsilon)
            out.amount = rMin;
        else if (std::abs(frac - 1.0) < kEpsilon)
            out.amount = rMax;
        else
            out.amount = frac * rMax + (1.0 - frac) * rMin;
    }
    out.amount *= MetallicTint(surface, finish.reflectionMetallic, cosIncidence);
    return out;
}

Rgb ReflectedLight(const Rgb& amount, const Rgb& traced, double exponent) {
    if (exponent == 1.0) return amount * traced;
    // A negative channel (crand can darken below black) has no real power: it reflects none.
    auto power = [exponent](double c) { return c > 0.0 ? std::pow(c, exponent) : 0.0; };
    return amount * Rgb(power(traced.x), power(traced.y), power(traced.z));
}

Rgb ConserveEnergy(const Rgb& filter, const Rgb& amount) {
    return filter * glm::min(Rgb(1.0), Rgb(1.0) - amount);
}

}  // namespace nsc::render
