// ctest: unit.render.image_map. POV-Ray's image mapping (imageutil.cpp's map_pos and its
// interpolations) on small images built here: which texel a point lands on, and the mix of
// texels each interpolation gives. The same rules are checked against povray itself by the
// image parity scenes 600-699 (tests/image_parity/).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "renderer/texture/image_map.h"
#include "renderer/texture/pattern.h"

using namespace nsc;
using texture::ImageCoordinates;

namespace {

// A 4x4 image whose texel (x, y) (y downwards) has red x/4, green y/4 and blue 1 - its alpha
// index, so a colour says which texel it is.
std::shared_ptr<scene::ImageFile> Image4(bool alpha = false) {
    auto px = std::make_shared<scene::ImagePixels>();
    px->width = px->height = 4;
    px->hasAlpha = alpha;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            px->rgba.insert(px->rgba.end(),
                            {x / 4.0f, y / 4.0f, 0.5f, alpha ? (x + y) / 6.0f : 1.0f});
    auto f = std::make_shared<scene::ImageFile>();
    f->pixels = px;
    return f;
}

scene::ImageMap Map(int type = 0, int interpolate = 0, bool once = false) {
    scene::ImageMap m;
    m.file = Image4();
    m.mapType = type;
    m.interpolate = interpolate;
    m.once = once;
    return m;
}

// The texel (x, y) a colour of Image4 names.
std::pair<int, int> TexelOf(const scene::Color& c) {
    return {static_cast<int>(std::lround(c.r * 4)), static_cast<int>(std::lround(c.g * 4))};
}

}  // namespace

TEST_CASE("planar: the image covers [0,1] of x and y, row 0 at the top", "[image_map]") {
    const scene::ImageMap m = Map();
    // Texel centres: x = (i + 0.5) / 4, y = 1 - (j + 0.5) / 4.
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const glm::dvec3 p{(i + 0.5) / 4, 1 - (j + 0.5) / 4, 7.0};  // z is ignored
            CHECK(TexelOf(texture::ImageMapColor(m, p)) == std::pair{i, j});
        }
    ImageCoordinates at;
    REQUIRE(texture::MapToImage(m, 4, 4, {0.125, 0.875, 0}, &at));
    CHECK(at.x == Approx(0.5));
    CHECK(at.y == Approx(0.5));
    // A point on a texel edge takes the texel after it (POV-Ray adds EPSILON).
    CHECK(TexelOf(texture::ImageMapColor(m, {0.25, 0.5, 0})).first == 1);
}

TEST_CASE("planar: repeated outside [0,1] unless once", "[image_map]") {
    const scene::ImageMap repeated = Map();
    CHECK(TexelOf(texture::ImageMapColor(repeated, {1.125, 0.875, 0})) == std::pair{0, 0});
    CHECK(TexelOf(texture::ImageMapColor(repeated, {-0.125, -0.125, 0})) == std::pair{3, 0});
    const scene::ImageMap once = Map(0, 0, true);
    const scene::Color off = texture::ImageMapColor(once, {1.125, 0.5, 0});
    CHECK(off.r == 1);
    CHECK(off.transmit == 1);  // clear off the image
    CHECK(texture::ImageMapColor(once, {0.5, -0.01, 0}).transmit == 1);
    CHECK(TexelOf(texture::ImageMapColor(once, {0.125, 0.875, 0})) == std::pair{0, 0});
}

TEST_CASE("repeat and offset scale and move the image in the unit square", "[image_map]") {
    scene::ImageMap m = Map();
    m.repeat = {2, 2};  // twice in x and y: texel 0 at x in [0, 1/8)
    CHECK(TexelOf(texture::ImageMapColor(m, {0.0625, 0.9375, 0})) == std::pair{0, 0});
    CHECK(TexelOf(texture::ImageMapColor(m, {0.5625, 0.9375, 0})) == std::pair{0, 0});
    m = Map();
    m.offset = {0.25, 0};  // a quarter of the image to the left
    CHECK(TexelOf(texture::ImageMapColor(m, {0.125, 0.875, 0})) == std::pair{3, 0});
}

TEST_CASE("spherical, cylindrical and torus maps", "[image_map]") {
    // Spherical: longitude from +x towards +z across, latitude up the image.
    const scene::ImageMap s = Map(1);
    CHECK(TexelOf(texture::ImageMapColor(s, {1, 0.01, 0})) == std::pair{0, 1});
    CHECK(TexelOf(texture::ImageMapColor(s, {0, 0.01, 1})) == std::pair{1, 1});
    CHECK(TexelOf(texture::ImageMapColor(s, {-1, -0.01, 0})) == std::pair{2, 2});
    CHECK(TexelOf(texture::ImageMapColor(s, {0, -0.01, -1})) == std::pair{3, 2});
    CHECK(TexelOf(texture::ImageMapColor(s, {0.01, 0.999, 0})).second == 0);   // north: top
    CHECK(TexelOf(texture::ImageMapColor(s, {0.01, -0.999, 0})).second == 3);  // south: bottom
    CHECK(texture::ImageMapColor(s, {0, 0, 0}).transmit == 1);  // the centre has no place
    // Cylindrical: the same longitude, y in [0, 1] up the image.
    const scene::ImageMap c = Map(2);
    CHECK(TexelOf(texture::ImageMapColor(c, {0, 0.125, 1})) == std::pair{1, 3});
    CHECK(TexelOf(texture::ImageMapColor(c, {-1, 0.875, 0})) == std::pair{2, 0});
    // Torus (major radius 1): u round the axis (the other way), v round the tube from outside.
    const scene::ImageMap t = Map(5);
    CHECK(TexelOf(texture::ImageMapColor(t, {1.25, -0.01, 0})) == std::pair{0, 2});  // outside
    CHECK(TexelOf(texture::ImageMapColor(t, {0, 0.25, 1})) == std::pair{1, 0});      // on top
}

TEST_CASE("interpolate 2, 3 and 4 are exact at texel centres and mix between", "[image_map]") {
    for (int interpolate : {2, 3, 4}) {
        INFO("interpolate " << interpolate);
        const scene::ImageMap m = Map(0, interpolate);
        const scene::Color centre = texture::ImageMapColor(m, {0.375, 0.625, 0});  // texel (1, 1)
        CHECK(centre.r == Approx(0.25));
        CHECK(centre.g == Approx(0.25));
    }
    // Halfway between the centres of (1, 1) and (2, 1): bilinear mixes the two; normalized
    // distance also takes the row above (the four texels around it, by inverse square
    // distance: 5/12 each for the two, 1/12 each for the two above, whose green is 0).
    const scene::Color mid = texture::ImageMapColor(Map(0, 2), {0.5, 0.625, 0});
    CHECK(mid.r == Approx(0.375));
    CHECK(mid.g == Approx(0.25));
    const scene::Color midNd = texture::ImageMapColor(Map(0, 4), {0.5, 0.625, 0});
    CHECK(midNd.r == Approx(0.375));
    CHECK(midNd.g == Approx(0.25 * 10 / 12.0));
    // Bilinear a quarter of the way: 3/4 of the nearer texel.
    const scene::Color quarter = texture::ImageMapColor(Map(0, 2), {0.4375, 0.625, 0});
    CHECK(quarter.r == Approx(0.75 * 0.25 + 0.25 * 0.5));
    // Normalized distance weighs by the inverse square distance: nearer than bilinear's.
    const scene::Color nd = texture::ImageMapColor(Map(0, 4), {0.4375, 0.625, 0});
    CHECK(nd.r < quarter.r);
    // Repeated, the texels across the edge are the other side's; once, the edge texel itself.
    const scene::Color wrapped = texture::ImageMapColor(Map(0, 2), {0.0, 0.625, 0});
    CHECK(wrapped.r == Approx(0.5 * 0.0 + 0.5 * 0.75));
    const scene::Color clamped = texture::ImageMapColor(Map(0, 2, true), {0.0, 0.625, 0});
    CHECK(clamped.r == Approx(0.0));
}

TEST_CASE("alpha becomes transmit; filter all and transmit all add to every texel", "[image_map]") {
    scene::ImageMap m = Map();
    m.file = Image4(true);
    const scene::Color a = texture::ImageMapColor(m, {0.375, 0.625, 0});  // alpha 2/6
    CHECK(a.transmit == Approx(1 - 2 / 6.0));
    CHECK(a.filter == 0);
    m.filterAll = 0.5;
    m.transmitAll = 0.25;
    const scene::Color b = texture::ImageMapColor(m, {0.375, 0.625, 0});
    CHECK(b.filter == Approx(0.5));
    CHECK(b.transmit == Approx(1 - 2 / 6.0 + 0.25));
    const scene::Color opaque = texture::ImageMapColor(Map(), {0.375, 0.625, 0});
    CHECK(opaque.transmit == 0);
}

TEST_CASE("image_pattern: the grey, or the alpha's transmit, through the colour map",
          "[image_map]") {
    scene::ImageMap m = Map();
    const double grey = texture::ImagePatternValue(m, {0.375, 0.625, 0});
    CHECK(grey == Approx(0.297 * 0.25 + 0.589 * 0.25 + 0.114 * 0.5).epsilon(1e-6));
    m.use = scene::ImageMap::Use::Alpha;
    CHECK(texture::ImagePatternValue(m, {0.375, 0.625, 0}) == Approx(0.25));  // no alpha: red
    m.file = Image4(true);
    CHECK(texture::ImagePatternValue(m, {0.375, 0.625, 0}) == Approx(1 - 2 / 6.0));
    m.once = true;
    CHECK(texture::ImagePatternValue(m, {2, 2, 0}) == 0);
    // As a pigment: the value picks from the colour map (black to white by default).
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::ImagePattern;
    p.image = Map();
    const scene::Color c = texture::EvaluatePigment(p, glm::dvec3(0.375, 0.625, 0));
    CHECK(c.r == Approx(grey).epsilon(1e-6));
}

TEST_CASE("uv_mapping reads the surface's (u, v) as the point (u, v, 0)", "[image_map]") {
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::ImageMap;
    p.image = Map();
    p.uvMapping = true;
    texture::TexturePoint at;
    at.world = {100, -100, 3};  // ignored
    at.uv = {0.625, 0.125};     // texel (2, 3)
    at.hasUv = true;
    CHECK(TexelOf(texture::EvaluatePigment(p, at)) == std::pair{2, 3});
    p.uvMapping = false;
    at.world = {0.625, 0.125, 0};
    CHECK(TexelOf(texture::EvaluatePigment(p, at)) == std::pair{2, 3});
}

TEST_CASE("an image not loaded is clear, never a crash", "[image_map]") {
    scene::ImageMap m;
    m.file = std::make_shared<scene::ImageFile>();
    CHECK(texture::ImageMapColor(m, {0.5, 0.5, 0}).transmit == 1);
    CHECK(texture::ImagePatternValue(m, {0.5, 0.5, 0}) == 0);
}
