// `auto`'s choice of camera method: the break-even between the seed map's fixed cost and its
// per-sample saving over clip, from the patches' screen boxes.
#include <catch2/catch.hpp>

#include <vector>

#include "renderer/nurbs/surface.h"
#include "renderer/render/camera_method_choice.h"

using namespace nsc;
using namespace nsc::render;

namespace {

// A bilinear square [-s, s]^2 in the plane z = z0.
nurbs::Surface Square(double s, double z0) {
    std::vector<glm::dvec4> p = {{-s, -s, z0, 1}, {s, -s, z0, 1}, {-s, s, z0, 1}, {s, s, z0, 1}};
    return nurbs::Surface(2, 2, 2, 2, {0, 0, 1, 1}, {0, 0, 1, 1}, p);
}

scene::Camera LookingAlongZ() {
    scene::Camera c;  // at the origin, looking along +z, 4:3
    c.location = {0, 0, 0};
    c.direction = {0, 0, 1};
    c.right = {1.33, 0, 0};
    c.up = {0, 1, 0};
    return c;
}

NurbsInstance Placed(const nurbs::Surface& s, glm::dvec3 offset) {
    NurbsInstance inst;
    inst.surface = &s;
    inst.worldFromObject = glm::dmat4(1.0);
    inst.worldFromObject[3] = glm::dvec4(offset, 1.0);
    inst.objectFromWorld = glm::inverse(inst.worldFromObject);
    return inst;
}

}  // namespace

TEST_CASE("auto: a small patch in a small image goes to clip, a large one to the seed map",
          "[render][auto]") {
    const nurbs::Surface small = Square(0.1, 0), large = Square(1.0, 0);
    const scene::Camera cam = LookingAlongZ();
    std::vector<NurbsInstance> one = {Placed(small, {0, 0, 3})};
    const CameraMethodChoice c1 = ChooseCameraMethod(cam, one, 320, 240, 1);
    INFO(c1.Explain());
    CHECK(c1.kind == scene::NurbsMethod::Clip);
    CHECK(c1.coveredPixels > 0);
    CHECK(c1.coveredPixels < 0.05 * 320 * 240);
    // The same patch nearer fills a 1920x1080 image: millions of samples amortise the map.
    std::vector<NurbsInstance> near = {Placed(large, {0, 0, 1.2})};
    const CameraMethodChoice c2 = ChooseCameraMethod(cam, near, 1920, 1080, 1);
    INFO(c2.Explain());
    CHECK(c2.kind == scene::NurbsMethod::SeedMap);
    CHECK(c2.coveredPixels > 0.5 * 1920 * 1080);
    CHECK(c2.coveredPixels <= 1920.0 * 1080);
    // More samples per pixel weigh the saving up: the small image's patch at 64 samples.
    std::vector<NurbsInstance> mid = {Placed(large, {0, 0, 3})};
    CHECK(ChooseCameraMethod(cam, mid, 320, 240, 1).kind == scene::NurbsMethod::Clip);
    CHECK(ChooseCameraMethod(cam, mid, 320, 240, 64).kind == scene::NurbsMethod::SeedMap);
}

TEST_CASE("auto: overlapping boxes count once; boxes off the view or behind the camera",
          "[render][auto]") {
    const nurbs::Surface s = Square(0.3, 0);
    const scene::Camera cam = LookingAlongZ();
    std::vector<NurbsInstance> one = {Placed(s, {0, 0, 4})};
    std::vector<NurbsInstance> twice = {Placed(s, {0, 0, 4}), Placed(s, {0, 0, 4.001})};
    const double a = ChooseCameraMethod(cam, one, 640, 480, 1).coveredPixels;
    CHECK(ChooseCameraMethod(cam, twice, 640, 480, 1).coveredPixels == Approx(a).epsilon(0.05));
    std::vector<NurbsInstance> aside = {Placed(s, {40, 0, 4})};  // far outside the frustum
    CHECK(ChooseCameraMethod(cam, aside, 640, 480, 1).coveredPixels == 0);
    std::vector<NurbsInstance> across = {Placed(s, {0, 0, 0.1})};  // box reaches behind
    CHECK(ChooseCameraMethod(cam, across, 640, 480, 1).coveredPixels == 640.0 * 480);
    // The prediction is the model's: the seed map pays its fixed cost whatever it covers.
    const CameraMethodChoice none = ChooseCameraMethod(cam, aside, 640, 480, 1);
    CHECK(none.kind == scene::NurbsMethod::Clip);
    CHECK(none.seedmapSeconds == Approx(CameraMethodCosts{}.seedmapFixed));
}
