#include "renderer/render/shading.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

namespace nsc::render {

Rgb TransmittedColor(const scene::Color& c) {
    return Rgb(c.filter * c.r + c.transmit, c.filter * c.g + c.transmit,
               c.filter * c.b + c.transmit);
}

double Opacity(const scene::Color& c) {
    // POV-Ray 3.7's Colour::opacity() (measured: the 3.6 formula with filter*max(rgb) and
    // the greyscale variant both render filtered spheres of a 3.7 scene too bright).
    return 1.0 - (c.filter + c.transmit);
}

double LegacyOpacity(const scene::Color& c) {
    return 1.0 - (c.filter * std::max({c.r, c.g, c.b}) + c.transmit);
}

double DiffuseIntensity(double cosAngle, double brilliance) {
    double c = std::abs(cosAngle);
    return brilliance != 1.0 ? std::pow(c, brilliance) : c;
}

double PhongIntensity(const glm::dvec3& viewDir, const glm::dvec3& n, const glm::dvec3& l,
                      double phong, double phongSize) {
    glm::dvec3 r = viewDir - 2.0 * glm::dot(viewDir, n) * n;
    double c = glm::dot(r, l);
    if (c <= 0.0) return 0.0;
    // POV-Ray drops tiny highlights of large exponents (they only cost time).
    if (phongSize >= 60 && c <= 0.0008) return 0.0;
    return phong * std::pow(c, phongSize);
}

double SpecularIntensity(const glm::dvec3& viewDir, const glm::dvec3& n, const glm::dvec3& l,
                         double specular, double roughness) {
    glm::dvec3 h = 0.5 * (-viewDir + l);
    double len = glm::length(h);
    if (len <= 0.0) return 0.0;
    double c = glm::dot(h, n) / len;
    if (c <= 0.0) return 0.0;
    double exponent = roughness > 0 ? 1.0 / roughness : 1e9;
    return specular * std::pow(c, exponent);
}

Rgb HighlightColor(const Rgb& light, const Rgb& surface, double metallic, double cosNL) {
    if (metallic <= 0.0) return light;
    double x = std::abs(std::acos(std::clamp(cosNL, -1.0, 1.0))) / (M_PI / 2);
    double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    f = std::clamp(f, 0.0, 1.0);
    return light * (Rgb(1.0) + (metallic * (1.0 - f)) * (surface - Rgb(1.0)));
}

}  // namespace nsc::render
