#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/accuracy/accuracy.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::accuracy;

namespace {

// A bicubic Bézier bump over [-1,1]^2 near z = 2 (inner control points pulled towards the
// camera), and a sphere beside it that is not NURBS.
scene::NurbsPatch Bump() {
    return nurbs::testing::BumpPatch(2.0, 1.4);
}

scene::Description BumpScene() {
    scene::Description d;
    d.camera.location = {0.2, 0.1, -2};
    d.camera.right = {1, 0, 0};
    scene::Light l;
    l.position = {2, 3, -4};
    d.lights.push_back(l);
    scene::Object o;
    o.shape = Bump();
    o.texture.pigment.color1 = {0.8, 0.6, 0.2};
    d.objects.push_back(o);
    scene::Object ball;
    ball.shape = scene::Sphere{{1.3, 0.9, 2.5}, 0.3};
    d.objects.push_back(ball);
    return d;
}

render::Options SmallOptions() {
    render::Options o;
    o.width = o.height = 40;
    o.threads = 2;
    return o;
}

}  // namespace

TEST_CASE("NurbsDiagonal spans the transformed control points", "[accuracy]") {
    scene::Description d = BumpScene();
    // x, y in [-1, 1], z in [1.4, 2]
    CHECK(NurbsDiagonal(d) == Approx(std::sqrt(4 + 4 + 0.36)));
    d.objects[0].worldFromObject = glm::dmat4(2.0);
    d.objects[0].worldFromObject[3][3] = 1.0;
    CHECK(NurbsDiagonal(d) == Approx(2 * std::sqrt(4 + 4 + 0.36)));
    d.objects.erase(d.objects.begin());
    CHECK(NurbsDiagonal(d) == 0.0);
}

TEST_CASE("The reference's NURBS hits lie on the exact surface and on the pixel's ray",
          "[accuracy]") {
    const scene::Description d = BumpScene();
    const Capture ref = RenderReference(d, SmallOptions());
    REQUIRE(ref.hits.size() == 40u * 40u);
    CHECK(ref.stats.counters.at("reference.polish_failed") == 0);
    CHECK(ref.stats.counters.at("reference.polished") > 300);
    const nurbs::Surface surface(Bump());
    long nurbs = 0, sphere = 0;
    for (const render::PixelHit& h : ref.hits) {
        if (h.objectIndex == 1) ++sphere;
        if (h.method == render::MethodId::None) continue;
        ++nurbs;
        CHECK(h.objectIndex == 0);
        CHECK(glm::length(surface.Evaluate(h.uv.x, h.uv.y) - h.point) < 1e-12);
    }
    CHECK(std::uint64_t(nurbs) == ref.stats.counters.at("reference.polished"));
    CHECK(sphere > 0);
}

TEST_CASE("Compare counts holes, false hits and shifted points", "[accuracy]") {
    const scene::Description d = BumpScene();
    const double diagonal = NurbsDiagonal(d);
    const Capture ref = RenderReference(d, SmallOptions());

    const Accuracy same = Compare(ref, ref, diagonal);
    CHECK(same.pixels == 1600);
    CHECK(same.referenceNurbs > 300);
    CHECK(same.agree == same.referenceNurbs);
    CHECK(same.holes + same.falseHits + same.wrongRoots == 0);
    CHECK(same.FailureRate() == 0.0);
    CHECK(same.pointErrorMax == 0.0);
    CHECK(same.pixelErrorP99 == 0.0);
    CHECK(same.withinOneMillionth == 1.0);
    CHECK(std::isinf(same.psnr));

    // Find a NURBS pixel and a pixel where nothing is hit.
    size_t nurbsPixel = 0, missPixel = 0, shiftPixel = 0, nearPixel = 0;
    int found = 0;
    for (size_t i = 0; i < ref.hits.size(); ++i) {
        if (ref.hits[i].method != render::MethodId::None) {
            if (found == 0)
                nurbsPixel = i;
            else if (found == 1)
                shiftPixel = i;
            else if (found == 2)
                nearPixel = i;
            ++found;
        }
    }
    for (size_t i = 0; i < ref.hits.size(); ++i)
        if (ref.hits[i].objectIndex < 0) {
            missPixel = i;
            break;
        }
    REQUIRE(found > 3);
    REQUIRE(ref.hits[missPixel].objectIndex < 0);

    Capture test = ref;
    test.hits[nurbsPixel] = render::PixelHit{};                        // a hole
    test.hits[missPixel] = ref.hits[nurbsPixel];                       // a phantom surface
    test.hits[shiftPixel].point += glm::dvec3(0, 0, 1e-2 * diagonal);  // another root
    test.hits[nearPixel].point += glm::dvec3(0, 0, 1e-7 * diagonal);   // agrees, with an error
    test.image.rgba[0] += 0.5f;
    const Accuracy a = Compare(ref, test, diagonal);
    CHECK(a.holes == 1);
    CHECK(a.falseHits == 1);
    CHECK(a.wrongRoots == 1);
    CHECK(a.agree == same.referenceNurbs - 2);
    CHECK(a.testNurbs == same.referenceNurbs);  // one lost, one gained
    CHECK(a.FailureRate() == Approx(3.0 / double(same.referenceNurbs)));
    CHECK(a.pointErrorMax == Approx(1e-7).epsilon(1e-3));
    CHECK(a.withinOneMillionth == 1.0);
    CHECK(a.rmse > 0);
    CHECK(std::isfinite(a.psnr));

    // A looser root tolerance accepts the shifted point as a (poor) agreement.
    CompareOptions loose;
    loose.rootTolerance = 0.1;
    const Accuracy b = Compare(ref, test, diagonal, loose);
    CHECK(b.wrongRoots == 0);
    CHECK(b.pointErrorMax == Approx(1e-2).epsilon(1e-3));
    CHECK(b.withinOneMillionth < 1.0);
}

TEST_CASE("clip at its default tolerance agrees with the reference; a coarse mesh does not",
          "[accuracy]") {
    const scene::Description d = BumpScene();
    const double diagonal = NurbsDiagonal(d);
    const Capture ref = RenderReference(d, SmallOptions());

    render::Options o = SmallOptions();
    o.cameraMethod = scene::NurbsMethod::Clip;
    o.secondaryMethod = scene::NurbsMethod::Clip;
    const Accuracy clip = Compare(ref, RenderWithHits(d, o), diagonal);
    CHECK(clip.FailureRate() == 0.0);
    CHECK(clip.pointErrorP99 < 1e-6);

    render::MethodParameters coarse;
    coarse.meshSegmentsPerSpan = 2;
    o.cameraMethod = scene::NurbsMethod::Mesh;
    o.secondaryMethod = scene::NurbsMethod::Mesh;
    o.methodParameters = &coarse;
    const Capture meshCapture = RenderWithHits(d, o);
    const Accuracy mesh = Compare(ref, meshCapture, diagonal);
    CHECK(mesh.FailureRate() > 0.1);  // most chords are beyond 1e-4 of the diagonal
    CHECK(mesh.pixelErrorP99 > 1e-3);
    CHECK(clip.pixelErrorP99 < 1e-6);
    CompareOptions loose;
    loose.rootTolerance = 0.1;
    const Accuracy meshLoose = Compare(ref, meshCapture, diagonal, loose);
    CHECK(meshLoose.pointErrorP99 > 1e-3);
    CHECK(meshLoose.pointErrorP99 > 1000 * std::max(clip.pointErrorP99, 1e-12));
}
