// The atmosphere's formulas, each against POV-Ray 3.7's (trace.cpp: ComputeSky,
// ComputeConstantFogColour, ComputeGroundFogColour, ComputeFog, ComputeRainbow).
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/atmosphere/atmosphere.h"
#include "renderer/atmosphere/fog.h"
#include "renderer/atmosphere/rainbow.h"
#include "renderer/atmosphere/sky_sphere.h"
#include "renderer/texture/noise.h"

using namespace nsc;
using namespace nsc::atmosphere;

namespace {

constexpr double kPi = 3.14159265358979323846;

scene::Fog ConstantFog(double distance, scene::Color color = {0.5, 0.6, 0.7}) {
    scene::Fog f;
    f.distance = distance;
    f.color = color;
    return f;
}

scene::Pigment GradientY() {
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::Pattern;
    p.pattern.kind = scene::Pattern::Kind::Gradient;
    p.pattern.gradient = {0, 1, 0};
    p.colorMap = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
    return p;
}

scene::Rainbow BowAlongZ() {
    scene::Rainbow r;
    r.antisolar = {0, 0, 1};
    r.up = {0, 1, 0};
    r.right = {1, 0, 0};
    r.angle = (40.0 - 2.0) * kPi / 180.0;  // angle 40, width 4, as the parser leaves them
    r.width = 4.0 * kPi / 180.0;
    r.distance = 100;
    r.colorMap = {{0.0, {1, 0, 0}}, {1.0, {0, 0, 1}}};
    return r;
}

// The unit direction at `degrees` from +z, turned towards +y.
glm::dvec3 AtAngle(double degrees) {
    const double a = degrees * kPi / 180.0;
    return {0, std::sin(a), std::cos(a)};
}

}  // namespace

TEST_CASE("constant fog: exp(-depth / distance)", "[atmosphere]") {
    const scene::Fog fog = ConstantFog(10);
    CHECK(ConstantFogAttenuation(fog, {0, 0, 0}, {0, 0, 1}, 0.0, 2) == 1.0);
    CHECK(ConstantFogAttenuation(fog, {0, 0, 0}, {0, 0, 1}, 10.0, 2) == Approx(std::exp(-1.0)));
    CHECK(ConstantFogAttenuation(fog, {0, 0, 0}, {0, 0, 1}, kMissDepth, 2) == 0.0);
}

TEST_CASE("constant fog: turbulence shortens the depth at the ray's middle", "[atmosphere]") {
    scene::Fog fog = ConstantFog(8);
    fog.turbulent = true;
    fog.turbulence = {0.5, 1.5, 2};
    fog.turbDepth = 0.7;
    fog.octaves = 4;
    fog.omega = 0.6;
    fog.lambda = 2.5;
    const glm::dvec3 o(1, 2, -3), d = glm::normalize(glm::dvec3(0.2, 0.1, 1));
    const double depth = 6;
    const glm::dvec3 middle = (o + d * 3.0) * fog.turbulence;
    const double t = texture::Turbulence(middle, 4, 2.5, 0.6, texture::NoiseGenerator::Original);
    const double k = std::exp(-depth / 8);
    const double expected = std::exp(-depth * (1 - k * std::min(1.0, t * 0.7)) / 8);
    CHECK(ConstantFogAttenuation(fog, o, d, depth, 1) == Approx(expected).epsilon(1e-14));
    CHECK(ConstantFogAttenuation(fog, o, d, depth, 1) > std::exp(-depth / 8));
}

TEST_CASE("ground fog: dense below the offset, 1 / (1 + h^2) above", "[atmosphere]") {
    scene::Fog fog = ConstantFog(5);
    fog.type = 2;
    fog.offset = 1;
    fog.altitude = 2;
    // Wholly below the offset: as constant fog.
    CHECK(GroundFogAttenuation(fog, {0, 0, 0}, {1, 0, 0}, 4, 2) == Approx(std::exp(-4.0 / 5)));
    // Level at height h = 2 over the offset (3 in world units... (3 - 1) / 2 = 1).
    CHECK(GroundFogAttenuation(fog, {0, 3, 0}, {1, 0, 0}, 4, 2) ==
          Approx(std::exp(-4.0 * (1.0 / (1.0 + 1.0)) / 5)));
    // Upwards from the offset to h = 3 (y = 7): the mean density atan(3) / 3.
    CHECK(GroundFogAttenuation(fog, {0, 1, 0}, {0, 1, 0}, 6, 2) ==
          Approx(std::exp(-6.0 * (std::atan(3.0) / 3.0) / 5)));
    // From below the offset (h = -1) to above it (h = 2): (atan(2) - (-1)) / 3.
    CHECK(GroundFogAttenuation(fog, {0, -1, 0}, {0, 1, 0}, 6, 2) ==
          Approx(std::exp(-6.0 * ((std::atan(2.0) + 1.0) / 3.0) / 5)));
    // A ray up to POV-Ray's infinite depth leaves a finite fog: the sky stays clear.
    const double up = GroundFogAttenuation(fog, {0, 1, 0}, {0, 1, 0}, kMissDepth, 2);
    CHECK(up == Approx(std::exp(-2.0 * (kPi / 2) / 5)).epsilon(1e-6));
    // The up vector decides the heights.
    fog.up = {1, 0, 0};
    CHECK(GroundFogAttenuation(fog, {3, 0, 0}, {0, 0, 1}, 4, 2) ==
          Approx(std::exp(-4.0 * 0.5 / 5)));
}

TEST_CASE("fogs: filter tints, transmit is the least left, colours add", "[atmosphere]") {
    const glm::dvec3 o(0), d(0, 0, 1);
    RayColor c{{0.2, 0.4, 0.8}, 0.5};
    // One plain fog: a mix of the ray's colour and the fog's.
    const scene::Fog plain = ConstantFog(10, {0.5, 0.6, 0.7});
    const double a = std::exp(-1.0);
    RayColor r = ApplyFogs({plain}, o, d, 10, c, 2);
    CHECK(r.rgb.x == Approx(0.2 * a + 0.5 * (1 - a)));
    CHECK(r.rgb.z == Approx(0.8 * a + 0.7 * (1 - a)));
    CHECK(r.transmit == Approx(0.5 * a));
    // Transmit: at least that much of the ray's colour is left, however far.
    const scene::Fog thin = ConstantFog(1, {0.5, 0.6, 0.7, 0, 0.3});
    r = ApplyFogs({thin}, o, d, kMissDepth, c, 2);
    CHECK(r.rgb.y == Approx(0.4 * 0.3 + 0.6 * 0.7));
    // Filter: what passes is tinted by the fog's colour.
    const scene::Fog tint = ConstantFog(10, {1, 0.5, 0, 0.8, 0});
    r = ApplyFogs({tint}, o, d, 10, c, 2);
    CHECK(r.rgb.y == Approx(0.4 * a * (0.2 + 0.8 * 0.5) + 0.5 * (1 - a)));
    CHECK(r.rgb.z == Approx(0.8 * a * 0.2));
    // Two fogs in either order; a fog of distance 0 is none.
    const RayColor ab = ApplyFogs({plain, tint}, o, d, 7, c, 2);
    const RayColor ba = ApplyFogs({tint, plain, ConstantFog(0)}, o, d, 7, c, 2);
    CHECK(ab.rgb.x == Approx(ba.rgb.x));
    CHECK(ab.rgb.y == Approx(ba.rgb.y));
    CHECK(ab.transmit == Approx(ba.transmit));
}

TEST_CASE("sky sphere: the direction is the point, through the inverse transform", "[atmosphere]") {
    scene::SkySphere sky;
    sky.pigments = {GradientY()};
    const scene::Color bg{0.3, 0.3, 0.3};
    // gradient y: the colour is the direction's y (fractional part, as POV-Ray's gradient).
    RayColor c = SkyColor(&sky, bg, glm::normalize(glm::dvec3(0, 0.25, 1)), 2);
    CHECK(c.rgb.x == Approx(0.25 / std::sqrt(1.0625)));
    CHECK(c.transmit == 0);
    // Rotated 90 degrees about z, up points along -x: the sky looks at the direction turned
    // back, so +x now finds y = 1 ... of the frac, the map's top colour at 0.999.
    sky.skyFromWorld = glm::inverse(glm::rotate(glm::dmat4(1.0), kPi / 2, glm::dvec3(0, 0, 1)));
    CHECK(SkyPoint(sky, {0, 1, 0}).x == Approx(1));
    CHECK(SkyPoint(sky, {-1, 0, 0}).y == Approx(1));
    // A translation moves the point too (POV-Ray maps the direction as a point).
    sky.skyFromWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(0, -0.5, 0));
    CHECK(SkyPoint(sky, {0, 0.75, 0}).y == Approx(0.25));
    // Without a sky sphere: the background, fully see-through to the image's transparency.
    c = SkyColor(nullptr, bg, {0, 0, 1}, 2);
    CHECK(c.rgb.x == 0.3);
    CHECK(c.transmit == 1);
}

TEST_CASE("sky sphere: layers from the last, emission, the background through them",
          "[atmosphere]") {
    scene::SkySphere sky;
    scene::Pigment under;  // first: seen through the second
    under.color1 = {0.2, 0.4, 0.6};
    scene::Pigment over;  // last: outermost
    over.color1 = {1, 0.5, 0.0, 0.5, 0.25};
    sky.pigments = {under, over};
    sky.emission = {2, 1, 1};
    const scene::Color bg{0.9, 0.9, 0.9};
    RayColor c = SkyColor(&sky, bg, {0, 0, 1}, 2);
    // over: opacity 0.25, lets through filter*colour + transmit = (0.75, 0.5, 0.25).
    CHECK(c.rgb.x == Approx(1 * 0.25 * 2 + 0.2 * 1 * 0.75 * 2));
    CHECK(c.rgb.y == Approx(0.5 * 0.25 + 0.4 * 0.5));
    CHECK(c.rgb.z == Approx(0.0 + 0.6 * 0.25));
    CHECK(c.transmit == 0);
    // A see-through top layer alone: the background shows through what it passes.
    sky.pigments = {over};
    c = SkyColor(&sky, bg, {0, 0, 1}, 2);
    CHECK(c.rgb.y == Approx(0.5 * 0.25 + 0.9 * 0.5));
    CHECK(c.transmit == Approx(0.297 * 0.75 + 0.589 * 0.5 + 0.114 * 0.25));
}

TEST_CASE("rainbow: the band's index and arc angle", "[atmosphere]") {
    const scene::Rainbow r = BowAlongZ();
    CHECK(RainbowIndex(r, AtAngle(38)) == Approx(0).margin(1e-12));
    CHECK(RainbowIndex(r, AtAngle(40)) == Approx(0.5));
    CHECK(RainbowIndex(r, AtAngle(42)) == Approx(1));
    CHECK(RainbowArcAngle(r, AtAngle(40)) == Approx(0).margin(1e-12));
    const glm::dvec3 side(std::sin(40 * kPi / 180), 0, std::cos(40 * kPi / 180));
    CHECK(RainbowArcAngle(r, side) == Approx(kPi / 2));
}

TEST_CASE("rainbow: mixes its colour by distance, fades, averages", "[atmosphere]") {
    scene::Rainbow r = BowAlongZ();
    const RayColor behind{{0.1, 0.1, 0.1}, 1.0};
    // In the band's middle, the map's middle colour, by 1 - exp(-depth / distance).
    RayColor c = ApplyRainbows({r}, AtAngle(40), kMissDepth, behind);
    CHECK(c.rgb.x == Approx(0.5));
    CHECK(c.rgb.z == Approx(0.5));
    CHECK(c.transmit == 0);
    c = ApplyRainbows({r}, AtAngle(40), 100, behind);
    const double k = std::exp(-1.0);
    CHECK(c.rgb.x == Approx(k * 0.1 + (1 - k) * 0.5));
    // Outside the band, or towards the sun: unchanged.
    CHECK(ApplyRainbows({r}, AtAngle(43), kMissDepth, behind).rgb.x == 0.1);
    CHECK(ApplyRainbows({r}, -AtAngle(40), kMissDepth, behind).rgb.x == 0.1);
    // The arc: beyond arc_angle / 2 from up no rainbow; between the falloff and it, a fade.
    r.arcAngle = 60 * kPi / 180;
    r.falloffAngle = 30 * kPi / 180;
    r.falloffWidth = 30 * kPi / 180;
    const double a = 40 * kPi / 180;
    auto around = [&](double deg) {  // on the band, `deg` from up towards right
        const double t = deg * kPi / 180;
        return glm::dvec3(std::sin(a) * std::sin(t), std::sin(a) * std::cos(t), std::cos(a));
    };
    CHECK(ApplyRainbows({r}, around(20), kMissDepth, behind).rgb.x == Approx(0.5));
    CHECK(ApplyRainbows({r}, around(70), kMissDepth, behind).rgb.x == 0.1);
    const double f = 0.5 * 0.5 * (3 - 2 * 0.5);  // smoothstep at half the falloff
    CHECK(ApplyRainbows({r}, around(45), kMissDepth, behind).rgb.x ==
          Approx(f * 0.1 + (1 - f) * 0.5));
    // Two rainbows over the same direction average.
    scene::Rainbow green = BowAlongZ();
    green.colorMap = {{0.0, {0, 1, 0}}};
    c = ApplyRainbows({BowAlongZ(), green}, AtAngle(40), kMissDepth, behind);
    CHECK(c.rgb.x == Approx(0.25));
    CHECK(c.rgb.y == Approx(0.5));
}

TEST_CASE("rainbow: jitter is a function of the direction", "[atmosphere]") {
    scene::Rainbow r = BowAlongZ();
    r.jitter = 0.3;
    const RayColor behind{{0.1, 0.1, 0.1}, 1.0};
    const RayColor a = ApplyRainbows({r}, AtAngle(40), kMissDepth, behind);
    const RayColor b = ApplyRainbows({r}, AtAngle(40), kMissDepth, behind);
    CHECK(a.rgb.x == b.rgb.x);
    CHECK(a.rgb.x != Approx(0.5));  // moved off the middle
}

TEST_CASE("sky sphere: POV-Ray 3.6's composition for older scenes", "[atmosphere]") {
    scene::SkySphere sky;
    scene::Pigment under;
    under.color1 = {0.2, 0.4, 0.6};
    scene::Pigment over;
    over.color1 = {1, 0.5, 0.0, 0.5, 0.25};
    sky.pigments = {under, over};
    sky.emission = {2, 1, 1};
    sky.legacyLayers = true;
    const scene::Color bg{0.9, 0.9, 0.9};
    const RayColor c = SkyColor(&sky, bg, {0, 0, 1}, 2);
    // over: opacity 0.25; then the opaque one, scaled by over's filter + transmit (0.75), not
    // by its filtered colour; the background through the product (filter and transmit 0).
    CHECK(c.rgb.x == Approx((1 * 0.25 + 0.2 * 0.75) * 2));
    CHECK(c.rgb.y == Approx(0.5 * 0.25 + 0.4 * 0.75));
    CHECK(c.rgb.z == Approx(0.6 * 0.75));
    // A see-through layer alone: the background through filter * colour + transmit.
    sky.pigments = {over};
    const RayColor d = SkyColor(&sky, bg, {0, 0, 1}, 2);
    CHECK(d.rgb.y == Approx(0.5 * 0.25 + 0.9 * (0.5 * 0.5 + 0.25)));
}
