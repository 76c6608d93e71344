// The finish and interior formulas of finish.h against values worked out by hand from POV-Ray
// 3.7's formulas.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/render/dispersion.h"
#include "renderer/render/finish.h"

using namespace nsc;
using namespace nsc::render;

namespace {
scene::Finish Reflecting(scene::Color min, scene::Color max) {
    scene::Finish f;
    f.reflectionMin = min;
    f.reflection = max;
    return f;
}
}  // namespace

TEST_CASE("Fresnel reflectance is POV-Ray's unpolarised formula", "[render][finish]") {
    // Normal incidence: ((n - 1) / (n + 1))^2, 0.04 for glass of 1.5.
    CHECK(FresnelReflectance(1.0, 1.5) == Approx(0.04));
    // No change of ior: nothing reflected.
    CHECK(FresnelReflectance(0.7, 1.0) == Approx(0.0).margin(1e-15));
    // Grazing: everything.
    CHECK(FresnelReflectance(0.0, 1.5) == Approx(1.0));
    // 60 degrees into glass, by the formula: g = sqrt(1.5^2 + 0.25 - 1) = sqrt(1.5).
    const double c = 0.5, g = std::sqrt(1.5);
    const double a = (g - c) / (g + c), b = (c * (g + c) - 1) / (c * (g - c) + 1);
    CHECK(FresnelReflectance(c, 1.5) == Approx(0.5 * a * a * (1 + b * b)));
    // Leaving glass beyond the critical angle: total reflection.
    CHECK(FresnelReflectance(0.3, 1.0 / 1.5) == 1.0);
}

TEST_CASE("RelativeIor is the ior across over the ior before", "[render][finish]") {
    scene::Interior glass;
    glass.ior = 1.5;
    CHECK(RelativeIor(glass, true) == 1.5);
    CHECK(RelativeIor(glass, false) == Approx(1 / 1.5));
}

TEST_CASE("Reflectivity goes from min to max by falloff or Fresnel", "[render][finish]") {
    scene::Finish f = Reflecting({0.1, 0.1, 0.1}, {0.9, 0.5, 0.3});
    SECTION("facing the viewer: the minimum; grazing: the maximum") {
        CHECK(Reflectivity(f, 1.0, 1.0, Rgb(1)).amount.x == Approx(0.1));
        CHECK(Reflectivity(f, 0.0, 1.0, Rgb(1)).amount.y == Approx(0.5));
    }
    SECTION("between them by (1 - cos)^falloff, the weight the larger maximum") {
        f.reflectionFalloff = 2.0;
        const ReflectionAmount r = Reflectivity(f, 0.5, 1.0, Rgb(1));
        CHECK(r.amount.x == Approx(0.25 * 0.9 + 0.75 * 0.1));
        CHECK(r.weight == Approx(0.9));
    }
    SECTION("fresnel: by the Fresnel term of the relative ior") {
        f.reflectionFresnel = true;
        const double fr = FresnelReflectance(0.5, 1.5);
        const ReflectionAmount r = Reflectivity(f, 0.5, 1.5, Rgb(1));
        CHECK(r.amount.z == Approx(fr * 0.3 + (1 - fr) * 0.1));
        CHECK(r.weight == Approx(fr * 0.9 + (1 - fr) * 0.1));
    }
    SECTION("metallic tints it by the surface colour, less at grazing angles") {
        f.reflectionMetallic = 1.0;
        // Facing: F(0) = 0.014567225 / 1.12^2 - 0.011612903, the tint nearly the surface.
        const double F = 0.014567225 / (1.12 * 1.12) - 0.011612903;
        const ReflectionAmount r = Reflectivity(f, 1.0, 1.0, Rgb(0.5, 1, 1));
        CHECK(r.amount.x == Approx(0.1 * (1 + (1 - F) * (0.5 - 1))));
        CHECK(r.amount.y == Approx(0.1));
    }
}

TEST_CASE("Reflected light, exponent and conserve_energy", "[render][finish]") {
    CHECK(ReflectedLight(Rgb(0.5), Rgb(0.25), 1.0).x == Approx(0.125));
    // reflection exponent 2 is stored as 0.5: the traced light's square root.
    CHECK(ReflectedLight(Rgb(0.5), Rgb(0.25), 0.5).x == Approx(0.25));
    CHECK(ReflectedLight(Rgb(0.5), Rgb(-0.25), 0.5).x == 0.0);
    const Rgb kept = ConserveEnergy(Rgb(0.8, 0.8, 0.8), Rgb(0.25, -0.5, 1.5));
    CHECK(kept.x == Approx(0.6));
    CHECK(kept.y == Approx(0.8));  // never more than the filter
    CHECK(kept.z == Approx(-0.4));
}

TEST_CASE("Diffuse backside and crand", "[render][finish]") {
    scene::Finish f;
    f.diffuse = 0.6;
    f.diffuseBack = 0.2;
    CHECK(DiffuseCoefficient(f, false) == 0.6);
    CHECK(DiffuseCoefficient(f, true) == 0.2);
    // crand's number: in [0, 1), the same for the same point and light, else different.
    const glm::dvec3 p(0.25, -1.5, 3.0);
    const double v = CrandValue(p, 0);
    CHECK(v >= 0.0);
    CHECK(v < 1.0);
    CHECK(CrandValue(p, 0) == v);
    CHECK(CrandValue(p, 1) != v);
    CHECK(CrandValue(p + glm::dvec3(1e-12, 0, 0), 0) != v);
    // Uniform: the mean of many points is near 1/2.
    double sum = 0;
    for (int i = 0; i < 10000; ++i) sum += CrandValue(glm::dvec3(i * 0.01, 0.5, 0), 0);
    CHECK(sum / 10000 == Approx(0.5).margin(0.02));
}

TEST_CASE("Iridescence is POV-Ray's thin-film cosine", "[render][finish]") {
    scene::Finish f;
    f.irid = 0.5;
    f.iridThickness = 0.25;
    const Rgb wl(0.70, 0.52, 0.48);
    const glm::dvec3 n(0, 1, 0), l = glm::normalize(glm::dvec3(1, 1, 0)), e(0, -1, 0);
    const Rgb k = IridescenceFactor(f, wl, l, e, n, glm::dvec3(0), 2);
    const double phase = 2 * M_PI * 0.25 * (std::sqrt(0.5) + 1.0);
    CHECK(k.x == Approx(1 + 0.5 * std::cos(phase / 0.70)));
    CHECK(k.z == Approx(1 + 0.5 * std::cos(phase / 0.48)));
    // Turbulence changes the thickness, point by point.
    f.iridTurbulence = 0.5;
    const Rgb a = IridescenceFactor(f, wl, l, e, n, glm::dvec3(0.3, 0.1, 0.7), 2);
    const Rgb b = IridescenceFactor(f, wl, l, e, n, glm::dvec3(2.3, 1.1, 0.2), 2);
    CHECK(a.x != Approx(b.x));
}

TEST_CASE("Interior fade and caustics", "[render][finish]") {
    scene::Interior in;
    CHECK(InteriorFade(in, 5.0).x == 1.0);  // no fade_distance: no fade
    in.fadeDistance = 2.0;
    in.fadePower = 2.0;
    in.fadeColor = {0.5, 0, 0};
    // At the fade distance: fade_color + (1 - fade_color) / 2.
    CHECK(InteriorFade(in, 2.0).x == Approx(0.75));
    CHECK(InteriorFade(in, 4.0).y == Approx(1.0 / 5.0));
    CHECK(ShadowFade(in, 4.0).y == Approx(1.0 / 5.0));
    // fade_power 1000 and more: exponential in the distance.
    in.fadePower = 1000;
    CHECK(InteriorFade(in, 3.0).x == Approx(std::exp(-0.5 * 1.5)));
    // fade_power 0: POV-Ray halves the lighted ray's remaining light, not the shadow ray's.
    in.fadePower = 0;
    CHECK(InteriorFade(in, 3.0).y == Approx(0.5));
    CHECK(ShadowFade(in, 3.0).y == 1.0);
    CHECK(CausticsFactor(0.0, 0.3) == 1.0);
    CHECK(CausticsFactor(45.0, -1.0) == 2.0);
    CHECK(CausticsFactor(45.0, 0.9) == Approx(1 + std::pow(0.9, 45)));
}

TEST_CASE("FinishLight: backside diffuse only, fill lights without highlights",
          "[render][finish]") {
    scene::Finish f;
    f.diffuse = 0.5;
    f.diffuseBack = 0.25;
    f.phong = 1.0;
    LitSurface at;
    at.n = glm::dvec3(0, 0, -1);
    at.view = glm::dvec3(0, 0, 1);
    at.pigment = Rgb(1, 0.5, 0.25);
    ArrivingLight light;
    light.color = Rgb(1);
    SECTION("a light in front: diffuse and the phong highlight") {
        light.toLight = glm::dvec3(0, 0, -1);
        const Rgb c = FinishLight(f, at, light);
        CHECK(c.y == Approx(0.5 * 0.5 + 1.0));
        light.fill = true;
        CHECK(FinishLight(f, at, light).y == Approx(0.25));
    }
    SECTION("a light behind: the backside diffuse alone") {
        light.toLight = glm::dvec3(0, 0, 1);
        CHECK(FinishLight(f, at, light).x == Approx(0.25));
        f.diffuseBack = 0;
        CHECK(FinishLight(f, at, light).x == 0.0);
    }
    SECTION("crand takes up to its value from the diffuse intensity") {
        light.toLight = glm::dvec3(0, 0, -1);
        f.phong = 0;
        f.crand = 0.1;
        const double c = FinishLight(f, at, light).x;
        CHECK(c <= 0.5);
        CHECK(c >= 0.4);
        CHECK(c == Approx(0.5 - 0.1 * CrandValue(at.p, 0)));
    }
}

TEST_CASE("Dispersion bands: POV-Ray's wavelengths, iors and hues", "[render][finish]") {
    const SpectralBand first = BandOf(0, 7), last = BandOf(6, 7);
    CHECK(first.wavelength == Approx(380 + 350 * 0.5 / 7));
    CHECK(last.wavelength == Approx(380 + 350 * 6.5 / 7));
    CHECK(first.bandwidth == Approx(50));
    // The centre band (555 nm) keeps the ior; violet bends more for dispersion > 1.
    CHECK(DispersedRatio(1 / 1.5, 1 / 1.1, BandOf(3, 7)) == Approx(1 / 1.5));
    CHECK(DispersedRatio(1 / 1.5, 1 / 1.1, first) ==
          Approx(1 / 1.5 * std::pow(1 / 1.1, -(first.wavelength - 555) / 350)));
    CHECK(DispersedRatio(1 / 1.5, 1 / 1.1, first) < 1 / 1.5);
    // The hues of a split average to white, for any number of bands, less the curve's thin
    // tails outside 380-730 nm (POV-Ray's table loses them too).
    for (int n : {2, 7, 12}) {
        Rgb sum(0.0);
        for (int i = 0; i < n; ++i) sum += BandHue(BandOf(i, n));
        CHECK(sum.x / n == Approx(1.0).margin(0.005));
        CHECK(sum.y / n == Approx(1.0).margin(0.005));
        CHECK(sum.z / n == Approx(1.0).margin(0.005));
    }
    // Violet is blue with a little red, red is red.
    const Rgb violet = BandHue(first), red = BandHue(last);
    CHECK(violet.z > violet.x);
    CHECK(violet.y == 0.0);
    CHECK(red.x > red.z);
}
