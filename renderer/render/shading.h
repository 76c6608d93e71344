// POV-Ray 3.7's finish formulas, one function each, so tests can check them alone.
//
// Design note. These mirror POV-Ray's own lighting code for the supported subset: diffuse with
// brilliance, phong (reflected view direction against the light), specular (half vector with
// exponent 1/roughness), the metallic tint of highlights (POV-Ray's empirical Fresnel curve).
// The lights' cones and fade are renderer/lights'; pigments are renderer/texture's.
// Shadowless lights are fill lights: diffuse only, no highlights (handled by the integrator).
// Colours are linear RGB in glm::dvec3.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::render {

using Rgb = glm::dvec3;

inline Rgb ToRgb(const scene::Color& c) {
    return {c.r, c.g, c.b};
}

/// POV-Ray's greyscale weights (colour.h): 0.297 R + 0.589 G + 0.114 B.
inline double Greyscale(const Rgb& c) {
    return scene::Greyscale(c.x, c.y, c.z);
}

/// The light a surface colour lets through: filter * colour + transmit, per channel.
Rgb TransmittedColor(const scene::Color& c);
/// How much a layer reflects and emits itself: 1 - (filter + transmit), as POV-Ray 3.7.
double Opacity(const scene::Color& c);
/// POV-Ray 3.6's opacity, 1 - (filter * max(r, g, b) + transmit), which 3.7 keeps for scenes of
/// an earlier #version (Settings::legacyOpacity).
double LegacyOpacity(const scene::Color& c);

/// |cos|^brilliance (POV-Ray takes the absolute cosine).
double DiffuseIntensity(double cosAngle, double brilliance);
/// phong * (R·L)^phong_size with R the view direction mirrored about n; 0 when R·L <= 0.
/// `viewDir` is the incoming ray direction (unit), `n` faces the viewer, `l` points to the light.
double PhongIntensity(const glm::dvec3& viewDir, const glm::dvec3& n, const glm::dvec3& l,
                      double phong, double phongSize);
/// specular * (N·H)^(1/roughness), H halfway between the direction to the viewer and l.
double SpecularIntensity(const glm::dvec3& viewDir, const glm::dvec3& n, const glm::dvec3& l,
                         double specular, double roughness);
/// Highlight colour: the light tinted toward the surface colour by `metallic`.
Rgb HighlightColor(const Rgb& light, const Rgb& surface, double metallic, double cosNL);

}  // namespace nsc::render
