// POV-Ray 3.7's finish and interior formulas beyond the classic highlights (shading.h): the
// reflected amount (reflection { min max fresnel falloff metallic }, exponent, conserve_energy),
// the backside diffuse, crand, iridescence, and the interior's fade and fake caustics. One
// function each, so the tests check them alone and the integrator only calls them.
//
// Design note. The formulas are POV-Ray's (source/backend/render/trace.cpp of 3.7:
// ComputeReflectivity, ComputeIridColour, ComputeDiffuseColour, ComputeShadowTexture and the
// fade of ComputeLightedTexture). What differs is stated where it does: crand is a hash of the
// point, not POV-Ray's per-thread random sequence, so a render does not depend on threads.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/render/shading.h"
#include "renderer/scene/description.h"

namespace nsc::render {

// ---- reflection (finish_reflection.cpp) ----

/// The ior across a surface over the ior before it, as POV-Ray's ComputeRelativeIOR for a ray
/// that enters from, or leaves into, the air.
double RelativeIor(const scene::Interior& interior, bool entering);

/// Fresnel reflectance of unpolarised light at incidence cosine `cosIncidence` into a medium of
/// relative ior `n`; 1 where POV-Ray 3.7 finds no real root (total reflection).
double FresnelReflectance(double cosIncidence, double n);

/// How much a surface reflects, per channel, and the factor of the reflected ray's weight.
struct ReflectionAmount {
    Rgb amount{0.0};
    double weight = 0.0;
};

/// POV-Ray's ComputeReflectivity followed by reflection's metallic: between reflection min
/// (facing) and max (grazing) by (1 - cos)^falloff or by the Fresnel term, tinted by the
/// surface colour for `metallic`.
ReflectionAmount Reflectivity(const scene::Finish& finish, double cosIncidence, double relativeIor,
                              const Rgb& surface);

/// The reflected light added: amount * traced^exponent (POV-Ray's Reflect_Exp, 1 / the
/// exponent the scene gives).
Rgb ReflectedLight(const Rgb& amount, const Rgb& traced, double exponent);

/// conserve_energy: the filter left for the transmitted light once `amount` is reflected.
Rgb ConserveEnergy(const Rgb& filter, const Rgb& amount);

/// POV-Ray's metallic tint factor: 1 + metallic (1 - F(angle)) (surface - 1), F its empirical
/// Fresnel curve of the angle whose cosine is `cosAngle`.
Rgb MetallicTint(const Rgb& surface, double metallic, double cosAngle);

// ---- diffuse and iridescence (finish_light.cpp) ----

/// The diffuse coefficient for a light in front of the surface, or behind it (`diffuse A, B`).
double DiffuseCoefficient(const scene::Finish& finish, bool backside);

/// crand's random number in [0, 1) at a point for a light: a hash of the point's coordinates
/// and the light's index (POV-Ray draws from a per-thread sequence instead).
double CrandValue(const glm::dvec3& p, int lightIndex);

/// The factor irid { } multiplies a light's contribution by (and a reflected ray's colour):
/// 1 + amount cos(2 pi t (|n.l| + |n.e|) / wavelength) per channel, t the film thickness,
/// scaled at `p` by 1 + turbulence (2 Turbulence(p) - 1) when turbulence is given.
Rgb IridescenceFactor(const scene::Finish& finish, const Rgb& wavelengths,
                      const glm::dvec3& toLight, const glm::dvec3& eyeDirection,
                      const glm::dvec3& n, const glm::dvec3& p, int noiseGenerator);

/// The surface a light falls on, for FinishLight.
struct LitSurface {
    glm::dvec3 p{0.0};               ///< the point (world)
    glm::dvec3 n{0.0, 0.0, 1.0};     ///< unit shading normal, facing the viewer
    glm::dvec3 view{0.0, 0.0, 1.0};  ///< unit viewing direction, towards the surface
    Rgb pigment{0.0};
    double opacity = 1.0;  ///< POV-Ray's att: diffuse is scaled by it, highlights are not
    Rgb iridWavelengths{0.70, 0.52, 0.48};
    int noiseGenerator = 2;
    bool doubleIlluminate = false;  ///< no backside: a light behind lights it as from the front
};

/// One light as it arrives at the surface, after shadows.
struct ArrivingLight {
    Rgb color{0.0};
    glm::dvec3 toLight{0.0, 0.0, 1.0};  ///< unit
    int index = 0;                      ///< the light's index (crand's hash)
    bool fill = false;                  ///< shadowless: a fill light, with no highlights
};

/// What one light adds through a finish, as POV-Ray's ComputeOneDiffuseLight: the diffuse
/// (the backside one for a light behind the surface, less crand), the highlights (not from
/// behind, not from fill lights), all of it times the iridescence.
Rgb FinishLight(const scene::Finish& finish, const LitSurface& at, const ArrivingLight& light);

// ---- interior (interior_light.cpp) ----

/// The fade of light that travelled `depth` inside an interior, for the rays POV-Ray's lighted
/// texture traces: fade_color + (1 - fade_color) / (1 + (depth / fade_distance)^fade_power),
/// exp(-(1 - fade_color) depth / fade_distance) for fade_power >= 1000; 1 without a distance.
Rgb InteriorFade(const scene::Interior& interior, double depth);

/// The same fade for shadow rays, which POV-Ray applies only when fade_power > 0.
Rgb ShadowFade(const scene::Interior& interior, double depth);

/// Fake caustics: a shadow ray through a transparent surface is brightened by
/// 1 + |cos|^caustics (`caustics` as stored: the scene's value times 45).
double CausticsFactor(double caustics, double cosAngle);

}  // namespace nsc::render
