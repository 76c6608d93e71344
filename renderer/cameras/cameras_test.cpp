#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/cameras/camera.h"
#include "renderer/cameras/focal_blur.h"
#include "renderer/render/scene_geometry.h"

using namespace nsc;
using namespace nsc::render;
using Kind = scene::Camera::Kind;

namespace {

scene::Camera Frame(Kind kind) {
    scene::Camera cam;
    cam.kind = kind;
    cam.location = {1, 2, 3};
    cam.direction = {0, 0, 2};
    cam.right = {1.5, 0, 0};
    cam.up = {0, 1, 0};
    return cam;
}

bool Near(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-12) {
    return glm::length(a - b) < eps;
}

// The ray at normalised image position (sx, sy) of a 100 x 100 image.
bool RayAt(const scene::Camera& cam, double sx, double sy, math::Ray* ray) {
    return CameraRays(cam, 100, 100).Ray(sx * 100, sy * 100, ray);
}

}  // namespace

TEST_CASE("Camera rays follow the description's convention", "[render][camera]") {
    scene::Camera cam = Frame(Kind::Perspective);
    // The centre of the image looks along direction; the top-left corner is up and left.
    math::Ray c = GenerateCameraRay(cam, 4, 2, 2, 1);
    REQUIRE(c.origin == cam.location);
    REQUIRE(c.direction.z == Approx(1));
    math::Ray tl = GenerateCameraRay(cam, 4, 2, 0, 0);
    glm::dvec3 expected = glm::normalize(glm::dvec3(-0.75, 0.5, 2));
    REQUIRE(glm::length(tl.direction - expected) < 1e-12);
    cam.kind = Kind::Orthographic;
    math::Ray o = GenerateCameraRay(cam, 4, 2, 4, 2);  // bottom-right corner
    REQUIRE(glm::length(o.origin - glm::dvec3(1.75, 1.5, 3)) < 1e-12);
    REQUIRE(o.direction.z == Approx(1));
}

TEST_CASE("Every camera kind has one row, and looks along direction at the centre",
          "[render][camera]") {
    std::set<Kind> seen;
    for (const CameraKindRow& row : CameraKindTable()) {
        REQUIRE(seen.insert(row.kind).second);
        REQUIRE(row.ray != nullptr);
    }
    REQUIRE(seen.size() == std::size(scene::kCameraKindNames));
    for (Kind kind : seen) {
        // Omnimax's axis sits below the centre of a wide image.
        if (kind == Kind::Omnimax) continue;
        INFO(scene::NameOf(kind));
        math::Ray ray;
        REQUIRE(RayAt(Frame(kind), 0.5, 0.5, &ray));
        // Panoramic's centre column is the direction too (x0 = pi/2).
        REQUIRE(Near(ray.direction, {0, 0, 1}, 1e-9));
        REQUIRE(Near(ray.origin, {1, 2, 3}, 1e-12));
    }
}

TEST_CASE("Only perspective and orthographic rays are projectable", "[render][camera]") {
    for (const CameraKindRow& row : CameraKindTable())
        REQUIRE(CameraRaysProjectable(Frame(row.kind)) ==
                (row.kind == Kind::Perspective || row.kind == Kind::Orthographic));
    scene::Camera blur = Frame(Kind::Perspective);
    blur.aperture = 0.5;
    blur.blurSamples = 10;
    REQUIRE_FALSE(CameraRaysProjectable(blur));
    blur.blurSamples = 0;  // no samples: no blur
    REQUIRE(CameraRaysProjectable(blur));
    scene::Camera bumpy = Frame(Kind::Orthographic);
    bumpy.normal = std::make_shared<const scene::Normal>();
    REQUIRE_FALSE(CameraRaysProjectable(bumpy));
}

TEST_CASE("Fisheye: a disc of directions, half the angle at its rim", "[render][camera]") {
    scene::Camera cam = Frame(Kind::Fisheye);
    cam.right = {1, 0, 0};  // a circle on a square image
    cam.angle = 180;
    math::Ray ray;
    REQUIRE(RayAt(cam, 1.0, 0.5, &ray));  // the right rim: 90 degrees off the axis
    REQUIRE(Near(ray.direction, {1, 0, 0}, 1e-12));
    REQUIRE(RayAt(cam, 0.5, 0.0, &ray));  // the top rim
    REQUIRE(Near(ray.direction, {0, 1, 0}, 1e-12));
    REQUIRE(RayAt(cam, 0.75, 0.5, &ray));  // half way: 45 degrees
    REQUIRE(Near(ray.direction, glm::normalize(glm::dvec3(1, 0, 1)), 1e-12));
    REQUIRE_FALSE(RayAt(cam, 0.99, 0.01, &ray));  // a corner: outside the disc
    // GenerateCameraRay still answers there, along the direction.
    REQUIRE(Near(GenerateCameraRay(cam, 100, 100, 99, 1).direction, {0, 0, 1}));
}

TEST_CASE("Ultra wide angle, cylinders, panoramic and spherical map angles as POV-Ray",
          "[render][camera]") {
    math::Ray ray;
    scene::Camera uwa = Frame(Kind::UltraWideAngle);
    uwa.angle = 180;
    REQUIRE(RayAt(uwa, 1.0, 0.5, &ray));  // x0 = 90 degrees
    REQUIRE(Near(ray.direction, {1, 0, 0}, 1e-12));
    // Up's length over right's stretches the vertical angle: 1/1.5 of 180 at the top, 60.
    REQUIRE(RayAt(uwa, 0.5, 0.0, &ray));
    REQUIRE(
        Near(ray.direction, glm::normalize(glm::dvec3(0, std::sin(M_PI / 3), std::cos(M_PI / 3)))));

    scene::Camera c1 = Frame(Kind::Cylinder1);
    c1.angle = 180;
    REQUIRE(RayAt(c1, 1.0, 0.0, &ray));  // around up by 90 degrees, up by half up's length
    REQUIRE(Near(ray.direction, glm::normalize(glm::dvec3(1, 0.5, 0))));
    REQUIRE(Near(ray.origin, {1, 2, 3}));
    scene::Camera c3 = Frame(Kind::Cylinder3);
    c3.angle = 180;
    REQUIRE(RayAt(c3, 1.0, 0.0, &ray));  // the viewpoint moves up instead
    REQUIRE(Near(ray.direction, {1, 0, 0}));
    REQUIRE(Near(ray.origin, {1, 2.5, 3}));
    scene::Camera c2 = Frame(Kind::Cylinder2);
    c2.angle = 90;
    REQUIRE(RayAt(c2, 1.0, 0.0, &ray));  // around right by 45 degrees, right by 0.75
    REQUIRE(Near(ray.direction, glm::normalize(glm::dvec3(0.75, std::sqrt(0.5), std::sqrt(0.5)))));
    scene::Camera c4 = Frame(Kind::Cylinder4);
    c4.angle = 90;
    REQUIRE(RayAt(c4, 1.0, 0.0, &ray));
    REQUIRE(Near(ray.direction, glm::normalize(glm::dvec3(0, 1, 1))));
    REQUIRE(Near(ray.origin, {1.75, 2, 3}));

    scene::Camera pano = Frame(Kind::Panoramic);
    REQUIRE(RayAt(pano, 0.0, 0.5, &ray));  // the left edge looks back along -right
    REQUIRE(Near(ray.direction, {-1, 0, 0}, 1e-12));
    REQUIRE(RayAt(pano, 0.5, 0.0, &ray));  // the top row: straight up (the tangent's pole)
    REQUIRE(ray.direction.y > 0.999999);

    scene::Camera sph = Frame(Kind::Spherical);
    REQUIRE(RayAt(sph, 1.0, 0.5, &ray));  // 180 degrees of longitude: behind
    REQUIRE(Near(ray.direction, {0, 0, -1}, 1e-12));
    REQUIRE(RayAt(sph, 0.75, 0.5, &ray));  // 90 degrees: POV-Ray's rotation about up
    REQUIRE(std::fabs(std::fabs(ray.direction.x) - 1) < 1e-12);
    REQUIRE(RayAt(sph, 0.5, 0.0, &ray));  // 90 degrees of latitude: up
    REQUIRE(Near(ray.direction, {0, 1, 0}, 1e-12));
}

TEST_CASE("Omnimax sees nothing outside its disc", "[render][camera]") {
    scene::Camera cam = Frame(Kind::Omnimax);
    cam.right = {1.33, 0, 0};
    math::Ray ray;
    REQUIRE_FALSE(RayAt(cam, 0.0, 1.0, &ray));  // the bottom-left corner
    REQUIRE(RayAt(cam, 0.5, 0.2, &ray));
    REQUIRE(std::isfinite(ray.direction.x));
    REQUIRE(glm::length(ray.direction) == Approx(1));
}

TEST_CASE("The camera normal tilts the rays, deterministically", "[render][camera]") {
    scene::Camera cam = Frame(Kind::Perspective);
    scene::Normal n;
    n.kind = scene::Normal::Kind::Bumps;
    n.amount = 0.0;
    cam.normal = std::make_shared<const scene::Normal>(n);
    math::Ray flat, plain;
    REQUIRE(RayAt(cam, 0.3, 0.6, &flat));
    REQUIRE(RayAt(Frame(Kind::Perspective), 0.3, 0.6, &plain));
    REQUIRE(Near(flat.direction, plain.direction, 1e-9));
    n.amount = 1.0;
    n.pattern.kind = scene::Pattern::Kind::Bumps;
    cam.normal = std::make_shared<const scene::Normal>(n);
    math::Ray a, b;
    REQUIRE(RayAt(cam, 0.3, 0.6, &a));
    REQUIRE(RayAt(cam, 0.3, 0.6, &b));
    REQUIRE(a.direction == b.direction);
    REQUIRE(glm::length(a.direction) == Approx(1));
    REQUIRE_FALSE(Near(a.direction, plain.direction, 1e-6));
}

TEST_CASE("The chi-square quantile matches tables", "[render][camera]") {
    REQUIRE(InverseChiSquareComplement(2, 0.9) == Approx(-2 * std::log(0.9)).epsilon(1e-10));
    REQUIRE(InverseChiSquareComplement(1, 0.9) == Approx(0.0157908).epsilon(1e-5));
    REQUIRE(InverseChiSquareComplement(10, 0.05) == Approx(18.307038).epsilon(1e-6));
    REQUIRE(InverseChiSquareComplement(100, 0.9) == Approx(82.358136).epsilon(1e-6));
}

TEST_CASE("Focal blur: POV-Ray's lens pattern, rays through the focal plane", "[render][camera]") {
    scene::Camera cam = Frame(Kind::Perspective);
    cam.aperture = 0.8;
    cam.blurSamples = 19;
    cam.focalDistance = 5;
    FocalBlurPattern pattern(cam);
    REQUIRE(pattern.MaxSamples() == 19);
    REQUIRE(pattern.Grid().size() == 19);
    REQUIRE(pattern.Grid()[0] == glm::dvec2(0, 0));
    for (const glm::dvec2& g : pattern.Grid()) REQUIRE(glm::length(g) < 0.5);
    REQUIRE(pattern.TestPoints() == std::vector<int>{7, 13, 19});
    // Every lens ray of one image position meets the same point at the focal distance.
    CameraRays rays(cam, 100, 100);
    REQUIRE(rays.FocalBlur());
    const glm::dvec3 d = glm::dvec3(0, 0, 2) + (0.3 - 0.5) * glm::dvec3(1.5, 0, 0) +
                         (0.5 - 0.6) * glm::dvec3(0, 1, 0);
    const glm::dvec3 focus = cam.location + d * (5.0 / 2.0);
    for (int i = 0; i < 19; ++i) {
        glm::dvec2 offset, lens;
        pattern.Sample(3, 4, 0, i, &offset, &lens);
        REQUIRE(std::fabs(offset.x) <= 0.5);
        math::Ray ray;
        REQUIRE(rays.Ray(30, 60, &lens, &ray));
        const glm::dvec3 toFocus = focus - ray.origin;
        REQUIRE(glm::length(glm::cross(toFocus, ray.direction)) < 1e-9);
        if (i > 0) REQUIRE_FALSE(Near(ray.origin, cam.location, 1e-6));
    }
    // The same pixel sample draws the same positions; another pixel others.
    glm::dvec2 o1, l1, o2, l2, o3, l3;
    pattern.Sample(3, 4, 0, 5, &o1, &l1);
    pattern.Sample(3, 4, 0, 5, &o2, &l2);
    pattern.Sample(4, 4, 0, 5, &o3, &l3);
    REQUIRE((o1 == o2 && l1 == l2));
    REQUIRE(o1 != o3);
}

TEST_CASE("Focal blur stops when the samples agree, not before the minimum", "[render][camera]") {
    scene::Camera cam = Frame(Kind::Perspective);
    cam.aperture = 1;
    cam.blurSamples = 37;
    FocalBlurPattern pattern(cam);
    int calls = 0;
    auto constant = [&](double, double, const glm::dvec2&, glm::dvec4* c) {
        ++calls;
        *c = glm::dvec4(0.5, 0.25, 1, 1);
        return true;
    };
    glm::dvec4 c = FocalBlurSample(pattern, 10.5, 10.5, 10, 10, 0, constant);
    REQUIRE(calls == 7);  // no variance: the first test passes
    REQUIRE(c == glm::dvec4(0.5, 0.25, 1, 1));
    cam.blurSamplesMin = 20;
    FocalBlurPattern atLeast(cam);
    calls = 0;
    FocalBlurSample(atLeast, 10.5, 10.5, 10, 10, 0, constant);
    REQUIRE(calls == 25);  // the first test point at or past 20
    // Samples without a ray count as transparent black.
    calls = 0;
    auto none = [&](double, double, const glm::dvec2&, glm::dvec4*) {
        ++calls;
        return false;
    };
    REQUIRE(FocalBlurSample(pattern, 10.5, 10.5, 10, 10, 0, none) == glm::dvec4(0.0));
}

TEST_CASE("Cameras the seed map cannot project send NURBS camera rays to the secondary method",
          "[render][camera]") {
    // A bicubic patch in front of the camera.
    scene::NurbsPatch patch;
    patch.knotsU = {0, 0, 0, 0, 1, 1, 1, 1};
    patch.knotsV = patch.knotsU;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            patch.points.push_back({-1 + 2.0 * i / 3, -1 + 2.0 * j / 3, 3, 1});
    scene::Object o;
    o.shape = patch;
    scene::Description d;
    d.objects.push_back(o);
    const auto noCameraMethod = [&](const scene::Camera& cam) {
        d.camera = cam;
        SceneGeometry g;
        std::map<std::string, std::uint64_t> counters;
        g.Build(d, scene::NurbsMethod::SeedMap, scene::NurbsMethod::Clip, 40, 30, counters);
        // The camera ray through the centre still meets the patch, through the BVH.
        math::Ray ray;
        REQUIRE(CameraRays(cam, 40, 30).Ray(20, 15, &ray));
        shapes::SurfaceHit hit;
        REQUIRE(g.Intersect(ray, 0, math::kInfinity, &hit, /*skipCameraNurbs=*/true));
        REQUIRE(hit.t == Approx(3).epsilon(0.01));  // the camera normal tilts a little
        return !g.HasCameraNurbs() && std::string(g.CameraMethodName()) == "none";
    };
    scene::Camera fisheye;
    fisheye.kind = Kind::Fisheye;
    REQUIRE(noCameraMethod(fisheye));
    scene::Camera blur;
    blur.aperture = 0.1;
    blur.blurSamples = 7;
    REQUIRE(noCameraMethod(blur));
    scene::Camera bumpy;
    bumpy.normal = std::make_shared<const scene::Normal>();
    REQUIRE(noCameraMethod(bumpy));
}
