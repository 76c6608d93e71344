// ctest: unit.render.uv_mapping. uv_mapping reads the surface's own (u, v): on a NURBS patch
// the exact surface parameter, so an image's texel edges lie on the patch's iso-parameter
// lines, wherever the (rational, non-uniform) parameterisation puts them in space. The
// expected texel of each pixel comes from the pixel's world point, inverted to u by
// bisection on the patch's own formula - not from the renderer's (u, v).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "renderer/render/render.h"

using namespace nsc;

namespace {

// The patch's x as a function of u: a rational quadratic with control x 0, 0.2, 1 and
// weights 1, 2, 1 (x(0.5) = 0.3: the middle iso-line is far from the middle of the patch).
double XOf(double u) {
    const double b0 = (1 - u) * (1 - u), b1 = 2 * u * (1 - u), b2 = u * u;
    return (0.2 * 2 * b1 + 1 * b2) / (b0 + 2 * b1 + b2);
}

double UOf(double x) {
    double lo = 0, hi = 1;
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        (XOf(mid) < x ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("uv_mapping on a NURBS patch: texel edges on the exact iso-parameter lines",
          "[uv_mapping]") {
    constexpr int kTexels = 4;
    auto pixels = std::make_shared<scene::ImagePixels>();
    pixels->width = kTexels;
    pixels->height = 1;
    for (int i = 0; i < kTexels; ++i)
        pixels->rgba.insert(pixels->rgba.end(), {0.1f + 0.2f * i, 0.5f, 0.25f, 1.0f});
    auto file = std::make_shared<scene::ImageFile>();
    file->pixels = pixels;

    scene::NurbsPatch patch;
    patch.orderU = 3;
    patch.countU = 3;
    patch.orderV = 2;
    patch.countV = 2;
    patch.knotsU = {0, 0, 0, 1, 1, 1};
    patch.knotsV = {0, 0, 1, 1};
    for (double y : {0.0, 1.0}) {
        patch.points.push_back({0.0, y, 0.0, 1.0});
        patch.points.push_back({0.2, y, 0.0, 2.0});
        patch.points.push_back({1.0, y, 0.0, 1.0});
    }
    scene::Object o;
    o.shape = patch;
    o.texture.pigment.kind = scene::Pigment::Kind::ImageMap;
    o.texture.pigment.uvMapping = true;
    o.texture.pigment.image.file = file;
    o.texture.finish.ambient = {1, 1, 1};
    o.texture.finish.diffuse = 0;

    scene::Description d;
    d.camera.location = {0.5, 0.5, -20};
    d.camera.direction = {0, 0, 20};  // the patch fills about the middle of the view
    d.camera.right = {1.2, 0, 0};
    d.camera.up = {0, 1.2, 0};
    d.objects.push_back(o);
    render::Options opt;
    opt.width = opt.height = 96;
    opt.threads = 1;
    opt.wantAovs = true;
    const render::Image img = render::Render(d, opt);
    const std::vector<float>& px = img.Channel(render::Aov::PX);
    const std::vector<float>& id = img.Channel(render::Aov::ObjectId);
    int checked = 0, nearEdge = 0;
    for (std::size_t i = 0; i < id.size(); ++i) {
        if (id[i] != 0.0f) continue;
        const double u = UOf(px[i]);
        const double texel = u * kTexels;
        // Points within the AOV's float precision of an edge may fall either way.
        if (std::abs(texel - std::round(texel)) < 1e-4) {
            ++nearEdge;
            continue;
        }
        const int expected = std::min(kTexels - 1, static_cast<int>(texel));
        INFO("pixel " << i << " x " << px[i] << " u " << u);
        REQUIRE(img.rgba[i * 4] == Approx(0.1f + 0.2f * expected).margin(1e-6));
        ++checked;
    }
    CHECK(checked > 2000);
    CHECK(nearEdge < checked / 20);
    // The middle iso-line u = 0.5 lies at x = 0.3: a pixel at x = 0.4 shows texel 2, where a
    // mapping by position (x = 0.4 in [0.25, 0.5)) would show texel 1.
    CHECK(UOf(0.4) > 0.5);
}
