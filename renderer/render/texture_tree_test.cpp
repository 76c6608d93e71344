// ctest: unit.render.texture_tree. The blend-map search, pigment maps and the texture tree's
// shadow filter and entry weights, built by hand as the evaluator builds them.
#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "renderer/render/texture_tree.h"
#include "renderer/texture/blend_map.h"

using namespace nsc;

namespace {

scene::Pigment Solid(scene::Color c) {
    scene::Pigment p;
    p.color1 = c;
    return p;
}

std::shared_ptr<const scene::Pigment> SolidPtr(scene::Color c) {
    return std::make_shared<const scene::Pigment>(Solid(c));
}

scene::Pigment GradientX() {
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::Pattern;
    p.pattern.kind = scene::Pattern::Kind::Gradient;
    p.pattern.gradient = {1, 0, 0};
    return p;
}

}  // namespace

TEST_CASE("SearchBlendMap picks entries and weights as POV-Ray's search") {
    struct E {
        double value;
    };
    const std::vector<E> map = {{0.2}, {0.5}, {0.5}, {0.8}};
    auto pick = [&map](double v) { return texture::SearchBlendMap(std::span<const E>(map), v); };
    CHECK(pick(0.1).cur == 0);
    CHECK(pick(0.1).prev == 0);
    CHECK(pick(0.9).cur == 3);
    const texture::BlendPick mid = pick(0.35);
    CHECK(mid.prev == 0);
    CHECK(mid.cur == 1);
    CHECK(mid.curWeight == Approx(0.5));
    CHECK(mid.prevWeight == Approx(0.5));
    // A value equal to a step's takes its first entry alone.
    CHECK(pick(0.5).cur == 1);
    CHECK(pick(0.5).prev == 1);
    CHECK(pick(0.6).prev == 2);
    CHECK(pick(0.6).cur == 3);
}

TEST_CASE("A pigment_map mixes its entry pigments at the map's point") {
    scene::Pigment p = GradientX();
    auto inner = std::make_shared<scene::Pigment>(GradientX());
    inner->colorMap = {{0, {0, 0, 0}}, {1, {1, 1, 1}}};
    p.pigmentMap = {{0, SolidPtr({1, 0, 0})}, {1, inner}};
    // `scale 2` on the map pigment: the entries see the scaled point once.
    p.patternFromWorld = glm::dmat4(glm::dvec4(0.5, 0, 0, 0), glm::dvec4(0, 0.5, 0, 0),
                                    glm::dvec4(0, 0, 0.5, 0), glm::dvec4(0, 0, 0, 1));
    const scene::Color c = texture::EvaluatePigment(p, glm::dvec3(1.0, 0, 0));
    // value 0.5: half red, half the inner gradient at x = 0.5 (grey 0.5).
    CHECK(c.r == Approx(0.75));
    CHECK(c.g == Approx(0.25));
    CHECK(c.b == Approx(0.25));
}

TEST_CASE("average pigment_map is the weighted mean of its entries") {
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::Pattern;
    p.average = true;
    p.pigmentMap = {{1, SolidPtr({1, 0, 0})}, {3, SolidPtr({0, 0, 1})}};
    const scene::Color c = texture::EvaluatePigment(p, glm::dvec3(0.3, 0.1, 0.2));
    CHECK(c.r == Approx(0.25));
    CHECK(c.b == Approx(0.75));
}

TEST_CASE("Shadow rays keep the product of every layer's transmitted colour") {
    scene::Texture t;
    t.pigment = Solid({1, 0.5, 0.5, 0.5, 0.0});  // filter 0.5
    scene::Texture below;
    below.pigment = Solid({1, 1, 1, 0.0, 0.4});  // transmit 0.4
    t.layersBelow.push_back(below);
    texture::TexturePoint at;
    const render::Rgb f = render::ShadowFilter(t, at);
    CHECK(f.x == Approx(0.5 * 0.4));
    CHECK(f.y == Approx(0.25 * 0.4));
}

TEST_CASE("A texture_map gives its entries with the pattern's weights") {
    scene::Texture t;
    auto a = std::make_shared<scene::Texture>();
    a->pigment = Solid({0, 0, 0, 0, 1});
    auto b = std::make_shared<scene::Texture>();
    b->pigment = Solid({0, 0, 0, 0, 0});
    t.textureMap = {{0, a}, {1, b}};
    t.pattern.kind = scene::Pattern::Kind::Gradient;
    t.pattern.gradient = {1, 0, 0};
    texture::TexturePoint at;
    at.world = {0.25, 0, 0};
    texture::TexturePoint entryPoint;
    const std::vector<render::WeightedTexture> w = render::TextureMapEntries(t, at, &entryPoint);
    REQUIRE(w.size() == 2);
    CHECK(w[0].texture == b.get());
    CHECK(w[0].weight == Approx(0.25));
    CHECK(w[1].weight == Approx(0.75));
    CHECK(render::ShadowFilter(t, at).x == Approx(0.75));
}

TEST_CASE("A material_map picks the texture its image's red names, as POV-Ray walks them") {
    // A 3 x 1 image of red codes 0, 3, 4 (over 255) and three textures: 3 is not above the
    // count, so POV-Ray walks to the end of its list (the last); 4 is, so it is 4 mod 3.
    auto px = std::make_shared<scene::ImagePixels>();
    px->width = 3;
    px->height = 1;
    for (float code : {0.0f, 3.0f, 4.0f}) px->rgba.insert(px->rgba.end(), {code / 255.0f, 0, 0, 1});
    auto file = std::make_shared<scene::ImageFile>();
    file->pixels = px;
    auto map = std::make_shared<scene::ImageMap>();
    map->file = file;
    scene::Texture t;
    t.materialMap = map;
    std::vector<std::shared_ptr<scene::Texture>> entries;
    for (int i = 0; i < 3; ++i) {
        entries.push_back(std::make_shared<scene::Texture>());
        t.textureMap.push_back({static_cast<double>(i), entries.back()});
    }
    auto pick = [&](double x) {
        texture::TexturePoint at;
        at.world = {x, 0.5, 0};
        texture::TexturePoint entryPoint;
        const std::vector<render::WeightedTexture> w =
            render::TextureMapEntries(t, at, &entryPoint);
        REQUIRE(w.size() == 1);
        CHECK(w[0].weight == 1.0);
        return w[0].texture;
    };
    CHECK(pick(0.1) == entries[0].get());
    CHECK(pick(0.5) == entries[2].get());  // 3 of 3: the last
    CHECK(pick(0.9) == entries[1].get());  // 4 mod 3
    // `once`: off the image, the first.
    map->once = true;
    CHECK(pick(1.5) == entries[0].get());
}
