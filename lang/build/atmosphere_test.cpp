// The atmosphere blocks read into the scene description: sky_sphere, fog, rainbow.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lang/lang.h"

using namespace nsc;

namespace {

constexpr double kPi = 3.14159265358979323846;

scene::Description Read(const std::string& text, std::string* errors = nullptr) {
    std::string errs;
    lang::Result r = lang::EvaluateString(text, "test.nsc", {}, [&](const lang::Diagnostic& d) {
        if (d.severity == lang::Diagnostic::Severity::Error) errs += d.text;
    });
    if (errors) *errors = errs;
    REQUIRE((errors || errs.empty()));
    return r.scene ? *r.scene : scene::Description{};
}

glm::dmat4 RotX(double deg) {
    return glm::rotate(glm::dmat4(1.0), deg * kPi / 180.0, glm::dvec3(1, 0, 0));
}
glm::dmat4 RotY(double deg) {
    return glm::rotate(glm::dmat4(1.0), deg * kPi / 180.0, glm::dvec3(0, 1, 0));
}

}  // namespace

TEST_CASE("sky_sphere: pigments in order, emission, transforms inverted", "[lang][atmosphere]") {
    const scene::Description d = Read(
        "#declare Sky = sky_sphere { pigment { gradient y } rotate x*10 translate y\n"
        "  pigment { rgbt <1, 0.5, 0, 0.25> } emission rgb <1, 2, 3> scale 2 }\n"
        "sky_sphere { Sky rotate y*30 }\n");
    REQUIRE(d.skySphere);
    const scene::SkySphere& s = *d.skySphere;
    REQUIRE(s.pigments.size() == 2);
    CHECK(s.pigments[0].kind == scene::Pigment::Kind::Pattern);
    CHECK(s.pigments[1].kind == scene::Pigment::Kind::Solid);
    CHECK(s.pigments[1].color1.transmit == Approx(0.25));
    CHECK(s.emission.b == 3);
    // Every transform applies to the whole sky, whatever its place among the pigments.
    const glm::dmat4 world = RotY(30) * glm::scale(glm::dmat4(1.0), glm::dvec3(2)) *
                             glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1, 0)) * RotX(10);
    const glm::dvec4 p(0.3, -0.4, 0.8, 1.0);
    const glm::dvec4 back = s.skyFromWorld * (world * p);
    CHECK(back.x == Approx(p.x).margin(1e-12));
    CHECK(back.y == Approx(p.y).margin(1e-12));
    CHECK(back.z == Approx(p.z).margin(1e-12));
}

TEST_CASE("sky_sphere: the last one is used", "[lang][atmosphere]") {
    const scene::Description d =
        Read("sky_sphere { pigment { rgb 1 } } sky_sphere { pigment { rgb 0.5 } }");
    REQUIRE(d.skySphere);
    CHECK(d.skySphere->pigments.at(0).color1.r == 0.5);
}

TEST_CASE("fog: defaults and every keyword", "[lang][atmosphere]") {
    const scene::Description d = Read(
        "fog { distance 50 }\n"
        "#declare F = fog { fog_type 2 distance 20 color rgbft <0.5, 0.4, 0.3, 0.1, 0.2>\n"
        "  fog_offset 1 fog_alt 2 up <0, 1, 0.1> rotate x*5 scale <1, 2, 1>\n"
        "  turbulence <1, 2, 3> turb_depth 0.3 octaves 40 omega 0.4 lambda 3 }\n"
        "fog { F }\n");
    REQUIRE(d.fogs.size() == 2);
    const scene::Fog& a = d.fogs[0];
    CHECK(a.type == 1);
    CHECK(a.distance == 50);
    CHECK(a.color.r == 0);
    CHECK_FALSE(a.turbulent);
    CHECK(a.turbDepth == 0.5);
    CHECK(a.octaves == 6);
    CHECK(a.omega == 0.5);
    CHECK(a.lambda == 2.0);
    CHECK(a.up == glm::dvec3(0, 1, 0));
    const scene::Fog& b = d.fogs[1];
    CHECK(b.type == 2);
    CHECK(b.color.filter == Approx(0.1));
    CHECK(b.color.transmit == Approx(0.2));
    CHECK(b.offset == 1);
    CHECK(b.altitude == 2);
    CHECK(b.turbulent);
    CHECK(b.turbulence == glm::dvec3(1, 2, 3));
    CHECK(b.turbDepth == 0.3);
    CHECK(b.octaves == 10);  // POV-Ray keeps 1 to 10
    CHECK(b.omega == 0.4);
    CHECK(b.lambda == 3);
    // The up vector turns as a direction and is normalized.
    const glm::dvec3 up = glm::normalize(glm::dvec3(
        glm::scale(glm::dmat4(1.0), glm::dvec3(1, 2, 1)) * RotX(5) * glm::dvec4(0, 1, 0.1, 0)));
    CHECK(b.up.x == Approx(up.x).margin(1e-12));
    CHECK(b.up.y == Approx(up.y).margin(1e-12));
    CHECK(b.up.z == Approx(up.z).margin(1e-12));
}

TEST_CASE("rainbow: resolved as POV-Ray's parser leaves it", "[lang][atmosphere]") {
    const scene::Description d = Read(
        "rainbow { angle 42.5 width 5 distance 1e3 jitter 0.01 direction <-0.2, -0.2, 1>\n"
        "  up y arc_angle 100 falloff_angle 40\n"
        "  color_map { [0 rgbt <1, 0, 0, 0.5>] [1 rgbt <0, 0, 1, 0.5>] } }\n"
        "rainbow { angle 40 width 2 direction z arc_angle 90 color_map { [0 rgb 1] } }\n");
    REQUIRE(d.rainbows.size() == 2);
    const scene::Rainbow& r = d.rainbows[0];
    CHECK(r.angle == Approx(40.0 * kPi / 180.0));
    CHECK(r.width == Approx(5.0 * kPi / 180.0));
    CHECK(r.distance == 1e3);
    CHECK(r.jitter == 0.01);
    CHECK(r.arcAngle == Approx(50.0 * kPi / 180.0));
    CHECK(r.falloffAngle == Approx(20.0 * kPi / 180.0));
    CHECK(r.falloffWidth == Approx(30.0 * kPi / 180.0));
    REQUIRE(r.colorMap.size() == 2);
    const glm::dvec3 anti = glm::normalize(glm::dvec3(-0.2, -0.2, 1));
    CHECK(r.antisolar.x == Approx(anti.x));
    CHECK(glm::dot(r.up, r.antisolar) == Approx(0).margin(1e-12));
    CHECK(glm::dot(r.right, r.antisolar) == Approx(0).margin(1e-12));
    CHECK(glm::length(r.up) == Approx(1));
    CHECK(r.up.y > 0.9);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), anti));
    CHECK(r.right.x == Approx(right.x));
    // arc_angle alone: the falloff starts at the arc's end (no fading).
    const scene::Rainbow& q = d.rainbows[1];
    CHECK(q.falloffAngle == Approx(q.arcAngle));
    CHECK(q.falloffWidth == 0);
    // Without arc_angle: POV-Ray's 180, taken as radians (a full circle).
    const scene::Description e = Read("rainbow { direction z width 1 }");
    CHECK(e.rainbows.at(0).arcAngle == 180.0);
    CHECK(e.rainbows.at(0).distance == 1e7);
    CHECK(e.rainbows.at(0).colorMap.empty());
}

TEST_CASE("sky_sphere: the scene's last #version picks the composition", "[lang][atmosphere]") {
    CHECK_FALSE(Read("#version 3.7; sky_sphere { pigment { rgb 1 } }").skySphere->legacyLayers);
    CHECK(Read("#version 3.6; sky_sphere { pigment { rgb 1 } }").skySphere->legacyLayers);
    CHECK(Read("#version 3.7; sky_sphere { pigment { rgb 1 } } #version 3.5;")
              .skySphere->legacyLayers);
    // Without any #version POV-Ray assumes 3.62.
    CHECK(Read("sky_sphere { pigment { rgb 1 } }").skySphere->legacyLayers);
}
