// NURBS in whole renders: the seed map against triangles, threads, invalid data, acne.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/methods/nurbs_method.h"
#include "renderer/render/render.h"

using namespace nsc;
using namespace nsc::render;

namespace {

// A flat bicubic Bezier patch covering [-1,1]^2 at z = 2 (control points on a uniform grid),
// and the same square as two triangles.
scene::Object FlatPatch() {
    scene::NurbsPatch patch;
    patch.knotsU = {0, 0, 0, 0, 1, 1, 1, 1};
    patch.knotsV = patch.knotsU;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            patch.points.push_back({-1 + 2.0 * i / 3, -1 + 2.0 * j / 3, 2, 1});
    scene::Object o;
    o.shape = patch;
    o.texture.pigment.color1 = {0.8, 0.6, 0.2};
    o.texture.finish.phong = 0.5;
    return o;
}

scene::Object FlatTriangles() {
    scene::Mesh mesh;
    mesh.vertices = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    scene::Object o;
    o.shape = mesh;
    o.texture.pigment.color1 = {0.8, 0.6, 0.2};
    o.texture.finish.phong = 0.5;
    return o;
}

scene::Description SceneWith(scene::Object object) {
    scene::Description d;
    d.camera.location = {0.3, 0.2, -2};
    d.camera.right = {1, 0, 0};
    scene::Light l;
    l.position = {2, 3, -4};
    d.lights.push_back(l);
    d.objects.push_back(std::move(object));
    scene::Object ball;
    ball.shape = scene::Sphere{{0.2, 0.1, 1.2}, 0.3};  // casts a shadow onto the patch
    ball.texture.pigment.color1 = {0.2, 0.4, 0.9};
    d.objects.push_back(ball);
    return d;
}

// Fraction of pixels whose colour differs by more than 4/255 (alpha too).
double DifferingFraction(const Image& a, const Image& b) {
    int differ = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        for (int c = 0; c < 4; ++c)
            if (std::abs(a.rgba[i + c] - b.rgba[i + c]) > 4.0 / 255) {
                ++differ;
                break;
            }
    }
    return double(differ) / (a.rgba.size() / 4);
}

}  // namespace

TEST_CASE("A flat NURBS patch renders like the same square as triangles", "[render][nurbs]") {
    Options o;
    o.width = o.height = 64;
    o.threads = 2;
    o.wantAovs = true;
    Image reference = Render(SceneWith(FlatTriangles()), o);
    for (auto method : {scene::NurbsMethod::Clip, scene::NurbsMethod::SeedMap}) {
        Options m = o;
        m.cameraMethod = method;
        m.secondaryMethod = scene::NurbsMethod::Clip;
        Stats stats;
        const Image img = Render(SceneWith(FlatPatch()), m, &stats);
        INFO("method " << int(method));
        // Edge pixels may differ (the square's border is a silhouette); nothing else.
        REQUIRE(DifferingFraction(img, reference) < 0.03);
        // The method AOV names the NURBS method where the patch is hit: the seed map itself,
        // not clip standing in for it (as it would without an OpenGL context).
        const auto& methodAov = img.Channel(Aov::Method);
        const auto& objectAov = img.Channel(Aov::ObjectId);
        size_t centre = 20 * 64 + 20;  // on the patch, clear of the ball
        REQUIRE(objectAov[centre] == 0.0f);
        const MethodId want = method == scene::NurbsMethod::SeedMap
                                  ? IdOf(scene::NurbsMethod::SeedMap)
                                  : IdOf(scene::NurbsMethod::Clip);
        REQUIRE(methodAov[centre] == float(want));
        REQUIRE(stats.counters["render.nurbs_instances"] == 1u);
    }
}

TEST_CASE("NURBS renders are identical for 1 and 2 threads", "[render][nurbs][determinism]") {
    Options o;
    o.width = o.height = 48;
    o.cameraMethod = scene::NurbsMethod::Clip;
    o.threads = 1;
    Image a = Render(SceneWith(FlatPatch()), o);
    o.threads = 2;
    Image b = Render(SceneWith(FlatPatch()), o);
    REQUIRE(a.rgba == b.rgba);
}

TEST_CASE("Invalid NURBS data is skipped, not fatal", "[render][nurbs]") {
    scene::Object bad = FlatPatch();
    std::get<scene::NurbsPatch>(bad.shape).knotsU = {1, 0};  // wrong count, decreasing
    Options o;
    o.width = o.height = 16;
    Stats stats;
    Image img = Render(SceneWith(bad), o, &stats);
    REQUIRE(stats.counters["render.skipped_nurbs"] == 1u);
    REQUIRE(img.rgba.size() == 16u * 16u * 4u);
}

TEST_CASE("Curved NURBS: no self-shadowing acne at any scale", "[render][nurbs]") {
    for (double scale : {1e-4, 1.0, 1e4}) {
        // A rational biquadratic bump, lit from the front.
        scene::NurbsPatch patch;
        patch.orderU = patch.orderV = 3;
        patch.countU = patch.countV = 3;
        patch.knotsU = {0, 0, 0, 1, 1, 1};
        patch.knotsV = patch.knotsU;
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                double z = (i == 1 && j == 1) ? -1.5 : (i == 1 || j == 1 ? -0.5 : 0.0);
                patch.points.push_back({(-1 + i) * scale, (-1 + j) * scale, (2 + z) * scale,
                                        (i == 1 && j == 1) ? 2.0 : 1.0});
            }
        scene::Description d;
        d.camera.location = glm::dvec3(0, 0, -2) * scale;
        d.camera.right = {1, 0, 0};
        scene::Light l;
        l.position = glm::dvec3(0.5, 1, -3) * scale;
        d.lights.push_back(l);
        scene::Object o;
        o.shape = patch;
        o.texture.finish.ambient = {0, 0, 0};
        o.texture.pigment.color1 = {1, 1, 1};
        d.objects.push_back(o);
        Options opt;
        opt.width = opt.height = 40;
        opt.cameraMethod = scene::NurbsMethod::Clip;
        opt.wantAovs = true;
        Image img = Render(d, opt);
        const auto& nx = img.Channel(Aov::NX);
        const auto& ny = img.Channel(Aov::NY);
        const auto& nz = img.Channel(Aov::NZ);
        const auto& px = img.Channel(Aov::PX);
        const auto& py = img.Channel(Aov::PY);
        const auto& pz = img.Channel(Aov::PZ);
        int lit = 0;
        for (int i = 0; i < 40 * 40; ++i) {
            if (img.rgba[i * 4 + 3] == 0) continue;
            glm::dvec3 p(px[i], py[i], pz[i]), n(nx[i], ny[i], nz[i]);
            glm::dvec3 toEye = glm::normalize(d.camera.location - p);
            if (glm::dot(n, toEye) < 0) n = -n;
            glm::dvec3 L = glm::normalize(l.position - p);
            if (glm::dot(n, L) > 0.1) {
                INFO("scale " << scale << " pixel " << i);
                REQUIRE(img.rgba[i * 4] > 0.05f);
                ++lit;
            }
        }
        REQUIRE(lit > 200);
    }
}
