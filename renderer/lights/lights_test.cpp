#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"

using namespace nsc;
using lights::LightRay;
using lights::Rgb;

namespace {

glm::dvec3 DirAt(double degrees) {
    return glm::dvec3(std::sin(degrees * M_PI / 180), 0, std::cos(degrees * M_PI / 180));
}

scene::Light AreaLightOf(int n1, int n2) {
    scene::Light light;
    light.position = {0, 10, 0};
    scene::AreaLight area;
    area.axis1 = {4, 0, 0};
    area.axis2 = {0, 0, 4};
    area.size1 = n1;
    area.size2 = n2;
    light.area = area;
    return light;
}

}  // namespace

TEST_CASE("lights: the table has a row per kind", "[lights]") {
    REQUIRE(std::string(lights::KindOf(scene::Light::Kind::Point).name) == "point");
    REQUIRE(std::string(lights::KindOf(scene::Light::Kind::Spot).name) == "spotlight");
    REQUIRE(std::string(lights::KindOf(scene::Light::Kind::Cylinder).name) == "cylinder");
}

TEST_CASE("lights: fade_distance and fade_power", "[lights]") {
    scene::Light light;
    light.fadeDistance = 2;
    light.fadePower = 2;
    REQUIRE(lights::Fade(light, 2) == Approx(1.0));
    REQUIRE(lights::Fade(light, 4) == Approx(2.0 / 5.0));
    light.fadePower = 0;
    REQUIRE(lights::Fade(light, 4) == 1.0);
    // fade_power without fade_distance changes nothing (POV-Ray 3.7).
    light.fadePower = 2;
    light.fadeDistance = 0;
    REQUIRE(lights::Fade(light, 4) == 1.0);
}

TEST_CASE("lights: the spotlight cone", "[lights]") {
    scene::Light spot;
    spot.kind = scene::Light::Kind::Spot;
    spot.position = {0, 0, 0};
    spot.pointAt = {0, 0, 1};
    spot.radius = 10;
    spot.falloff = 30;
    auto at = [&](double degrees) {
        const glm::dvec3 p = DirAt(degrees) * 5.0;
        return lights::Attenuation(spot, lights::RayToLight(spot, p), p);
    };
    REQUIRE(at(5) == Approx(1.0));
    REQUIRE(at(40) == 0.0);
    const double c20 = std::cos(20 * M_PI / 180), c10 = std::cos(10 * M_PI / 180),
                 c30 = std::cos(30 * M_PI / 180);
    const double pos = (c20 - c30) / (c10 - c30);
    REQUIRE(at(20) == Approx((3 - 2 * pos) * pos * pos));
    spot.tightness = 10;
    REQUIRE(at(5) == Approx(std::pow(std::cos(5 * M_PI / 180), 10)));
    // Behind the light: nothing.
    REQUIRE(at(180) == 0.0);
}

TEST_CASE("lights: the cylinder light", "[lights]") {
    scene::Light cyl;
    cyl.kind = scene::Light::Kind::Cylinder;
    cyl.position = {0, 10, 0};
    cyl.pointAt = {0, 0, 0};
    cyl.radius = 1;
    cyl.falloff = 2;
    cyl.parallel = true;
    const glm::dvec3 p(0.5, 0, 0);
    const LightRay ray = lights::RayToLight(cyl, p);
    // Straight back along the axis, to the light's plane.
    REQUIRE(ray.direction.y == Approx(1.0));
    REQUIRE(ray.depth == Approx(10.0));
    REQUIRE(lights::Attenuation(cyl, ray, p) == Approx(1.0));
    const glm::dvec3 edge(1.5, 0, 0);
    const double dist = 1 - 1.5 / 2;
    REQUIRE(lights::Attenuation(cyl, lights::RayToLight(cyl, edge), edge) ==
            Approx(lights::CubicSpline(0, 0.5, dist)));
    const glm::dvec3 outside(2.5, 0, 0);
    REQUIRE(lights::Attenuation(cyl, lights::RayToLight(cyl, outside), outside) == 0.0);
    const glm::dvec3 behind(0, 12, 0);
    REQUIRE(lights::Attenuation(cyl, lights::RayToLight(cyl, behind), behind) == 0.0);
}

TEST_CASE("lights: a parallel light's rays share one direction", "[lights]") {
    scene::Light light;
    light.position = {0, 10, 0};
    light.pointAt = {0, 0, 0};
    light.parallel = true;
    for (const glm::dvec3 p : {glm::dvec3(5, 0, 3), glm::dvec3(-7, 2, 1)}) {
        const LightRay ray = lights::RayToLight(light, p);
        REQUIRE(ray.direction.y == Approx(1.0));
        REQUIRE(ray.depth == Approx(10.0 - p.y));
    }
}

TEST_CASE("lights: area light grid offsets", "[lights]") {
    const scene::Light light = AreaLightOf(3, 5);
    glm::dvec3 a1, a2;
    lights::GridAxes(light, {0, 0, 0}, a1, a2);
    REQUIRE(a1 == light.area->axis1);
    // Corners at half the axes, the middle at the centre.
    REQUIRE(glm::length(lights::GridOffset(*light.area, a1, a2, 0, 0, 0) - glm::dvec3(-2, 0, -2)) <
            1e-12);
    REQUIRE(glm::length(lights::GridOffset(*light.area, a1, a2, 1, 2, 0)) < 1e-12);
    REQUIRE(glm::length(lights::GridOffset(*light.area, a1, a2, 2, 4, 0) - glm::dvec3(2, 0, 2)) <
            1e-12);
    // Circular: every point within the disc of the axes.
    scene::AreaLight disc = *light.area;
    disc.circular = true;
    for (int u = 0; u < 3; ++u)
        for (int v = 0; v < 5; ++v)
            REQUIRE(glm::length(lights::GridOffset(disc, a1, a2, u, v, 0)) <= 2.01);
    // Jitter: within half a cell, the same for the same seed, another for another seed.
    scene::AreaLight jittered = *light.area;
    jittered.jitter = true;
    std::set<double> seen;
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
        const glm::dvec3 o = lights::GridOffset(jittered, a1, a2, 1, 2, seed);
        REQUIRE(std::abs(o.x) <= 1.0);
        REQUIRE(std::abs(o.z) <= 0.5);
        REQUIRE(o == lights::GridOffset(jittered, a1, a2, 1, 2, seed));
        seen.insert(o.x);
    }
    REQUIRE(seen.size() == 50);
}

TEST_CASE("lights: orient turns the grid across the way to the light", "[lights]") {
    scene::Light light = AreaLightOf(3, 3);
    light.area->orient = true;
    const glm::dvec3 p(6, 0, 2);
    glm::dvec3 a1, a2;
    lights::GridAxes(light, p, a1, a2);
    const glm::dvec3 d = glm::normalize(light.position - p);
    REQUIRE(std::abs(glm::dot(a1, d)) < 1e-12);
    REQUIRE(std::abs(glm::dot(a2, d)) < 1e-12);
    REQUIRE(glm::length(a1) == Approx(4.0));
    REQUIRE(glm::length(a2) == Approx(4.0));
}

TEST_CASE("lights: area shadows average the grid as POV-Ray subdivides it", "[lights]") {
    scene::Light light = AreaLightOf(5, 5);
    int traced = 0;
    // A wall blocking the half of the light with x < 0 (seen from the origin).
    auto half = [&](const LightRay& ray, const Rgb& c) {
        ++traced;
        return ray.direction.x < -1e-9 ? Rgb(0.0) : c;
    };
    // adaptive 100 (the default): every point traced. Columns 0, 1 dark, 2, 3, 4 lit: not
    // 3/5, but the average of averages: the left quarters (columns 0..2) hold a dark cell
    // (0) and a half-lit one (0.5), the right ones are lit: (0.25 + 1) / 2.
    Rgb c = lights::AreaShadow(light, {0, 0, 0}, Rgb(1.0), 7, half);
    REQUIRE(traced == 25);
    REQUIRE(c.x == Approx(0.625));
    // adaptive 0: a uniformly lit light is not subdivided (its four corners agree).
    light.area->adaptive = 0;
    traced = 0;
    auto lit = [&](const LightRay&, const Rgb& col) {
        ++traced;
        return col;
    };
    c = lights::AreaShadow(light, {0, 0, 0}, Rgb(1.0), 7, lit);
    REQUIRE(traced == 4);
    REQUIRE(c.x == Approx(1.0));
    // ... but a half-shadowed one is, where its corners differ.
    traced = 0;
    c = lights::AreaShadow(light, {0, 0, 0}, Rgb(1.0), 7, half);
    REQUIRE(traced > 4);
    REQUIRE(traced < 25);
    REQUIRE(c.x == Approx(0.625));
    // A 1 x 1 grid is a point light.
    scene::Light single = AreaLightOf(1, 1);
    traced = 0;
    c = lights::AreaShadow(single, {0, 0, 0}, Rgb(0.5), 7, lit);
    REQUIRE(traced == 1);
    REQUIRE(c.x == Approx(0.5));
}

TEST_CASE("lights: jitter seeds are hashes of the point", "[lights]") {
    const glm::dvec3 p(1.25, -3.5, 7);
    REQUIRE(lights::JitterSeed(p, 0) == lights::JitterSeed(p, 0));
    REQUIRE(lights::JitterSeed(p, 0) != lights::JitterSeed(p, 1));
    REQUIRE(lights::JitterSeed(p, 0) != lights::JitterSeed(glm::dvec3(1.25, -3.5, 7.0000001), 0));
}
