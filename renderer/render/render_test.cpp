#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/render/integrator.h"
#include "renderer/render/render.h"
#include "renderer/render/sampler.h"
#include "renderer/render/shading.h"
#include "renderer/texture/pattern.h"

using namespace nsc;
using namespace nsc::render;

namespace {

scene::Object MakeObject(scene::Shape shape, scene::Color color) {
    scene::Object o;
    o.shape = std::move(shape);
    o.texture.pigment.color1 = color;
    return o;
}

// A scene that exercises every path: shadows, reflection, refraction, CSG, a checker plane,
// a spotlight, a torus and a mesh.
scene::Description TestScene() {
    scene::Description d;
    d.camera.location = {0, 2, -6};
    d.camera.direction = glm::normalize(glm::dvec3(0, -0.25, 1));
    d.camera.right = {1.0, 0, 0};
    d.camera.up = {0, 1.0, 0};
    scene::Light l1;
    l1.position = {5, 8, -5};
    d.lights.push_back(l1);
    scene::Light spot;
    spot.kind = scene::Light::Kind::Spot;
    spot.position = {-4, 6, -2};
    spot.pointAt = {0, 0, 0};
    spot.color = {0.6, 0.6, 0.8};
    spot.radius = 15;
    spot.falloff = 25;
    spot.tightness = 5;
    d.lights.push_back(spot);
    d.settings.background = {0.1, 0.2, 0.3};

    auto plane = MakeObject(scene::Plane{{0, 1, 0}, -1}, {1, 1, 1});
    plane.texture.pigment.kind = scene::Pigment::Kind::Checker;
    plane.texture.pigment.color2 = {0.2, 0.2, 0.2};
    d.objects.push_back(plane);

    auto mirror = MakeObject(scene::Sphere{{-1.2, 0, 0.5}, 1}, {0.8, 0.2, 0.2});
    mirror.texture.finish.reflection = {0.4, 0.4, 0.4};
    mirror.texture.finish.reflectionMin = mirror.texture.finish.reflection;
    mirror.texture.finish.phong = 0.8;
    d.objects.push_back(mirror);

    auto glass = MakeObject(scene::Sphere{{1.2, 0, -0.5}, 0.8}, {0.9, 1, 0.9, 0.8, 0.1});
    glass.interior.ior = 1.5;
    glass.texture.finish.specular = 0.6;
    d.objects.push_back(glass);

    scene::Csg csg;
    csg.op = scene::Csg::Op::Difference;
    csg.children.push_back(MakeObject(scene::Box{{-0.5, -1, 2}, {0.5, 0, 3}}, {0.2, 0.6, 1}));
    csg.children.push_back(MakeObject(scene::Sphere{{0, 0, 2}, 0.6}, {1, 1, 0}));
    scene::Object csgObject;
    csgObject.shape = csg;
    d.objects.push_back(csgObject);

    auto torus = MakeObject(scene::Torus{0.6, 0.15}, {1, 0.6, 0.1});
    torus.worldFromObject = glm::translate(glm::dmat4(1.0), glm::dvec3(2.2, 0.2, 2)) *
                            glm::rotate(glm::dmat4(1.0), 1.0, glm::dvec3(1, 0, 0));
    torus.texture.finish.metallic = 1;
    torus.texture.finish.phong = 1;
    d.objects.push_back(torus);

    scene::Mesh mesh;
    mesh.vertices = {{-3, -1, 3}, {-2, 1, 3}, {-1, -1, 3}};
    mesh.indices = {0, 1, 2};
    d.objects.push_back(MakeObject(mesh, {0.5, 1, 0.5}));
    return d;
}

}  // namespace

TEST_CASE("Render is bit-identical for 1 and 2 threads (and with spp)", "[render][determinism]") {
    scene::Description d = TestScene();
    Options o;
    o.width = 96;
    o.height = 72;
    o.threads = 1;
    o.wantAovs = true;
    Stats s1, s2;
    Image a = Render(d, o, &s1);
    o.threads = 2;
    Image b = Render(d, o, &s2);
    REQUIRE(a.rgba == b.rgba);
    REQUIRE(a.aovs.size() == b.aovs.size());
    for (size_t i = 0; i < a.aovs.size(); ++i) REQUIRE(a.aovs[i].second == b.aovs[i].second);
    REQUIRE(s1.cameraRays == s2.cameraRays);
    REQUIRE(s1.shadowRays == s2.shadowRays);
    REQUIRE(s1.reflectionRays == s2.reflectionRays);
    REQUIRE(s1.cameraRays == 96u * 72u);
    REQUIRE(s1.shadowRays > 0);
    REQUIRE(s1.refractionRays > 0);
    // The image is not trivial: some misses (alpha 0), many hits, several colours.
    int misses = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) misses += a.rgba[i + 3] == 0.0f;
    REQUIRE(misses > 0);
    REQUIRE(misses < 96 * 72 / 2);

    o.samplesPerPixel = 5;  // not a square: Latin hypercube
    o.threads = 1;
    Image c = Render(d, o);
    o.threads = 2;
    Image e = Render(d, o);
    REQUIRE(c.rgba == e.rgba);
    REQUIRE(c.rgba != a.rgba);
}

TEST_CASE(
    "A region traces only its pixels, each equal to the whole render's, into an image of "
    "its size",
    "[render][region]") {
    scene::Description d = TestScene();
    Options o;
    o.width = 61;  // tiles of 16 do not divide it, nor the region's edges
    o.height = 45;
    o.samplesPerPixel = 4;
    o.wantAovs = true;
    o.threads = 2;
    const Image whole = Render(d, o);
    o.region = ImageRegion{7, 5, 40, 31};
    Stats s;
    const Image part = Render(d, o, &s);
    REQUIRE(s.cameraRays == 4u * 33u * 26u);
    REQUIRE(part.width == 33);
    REQUIRE(part.height == 26);
    REQUIRE(part.originX == 7);
    REQUIRE(part.originY == 5);
    REQUIRE(part.rgba.size() == 33u * 26u * 4u);
    REQUIRE(part.aovs.size() == whole.aovs.size());
    for (int y = 5; y < 31; ++y)
        for (int x = 7; x < 40; ++x) {
            const size_t i = static_cast<size_t>(y) * o.width + x;
            const size_t p = static_cast<size_t>(y - 5) * 33 + (x - 7);
            for (int c = 0; c < 4; ++c) REQUIRE(part.rgba[p * 4 + c] == whole.rgba[i * 4 + c]);
            for (size_t a = 0; a < whole.aovs.size(); ++a) {
                REQUIRE(part.aovs[a].second.size() == 33u * 26u);
                REQUIRE(part.aovs[a].second[p] == whole.aovs[a].second[i]);
            }
        }
}

TEST_CASE("A region with anti-aliasing equals the whole render's pixels", "[render][region]") {
    scene::Description d = TestScene();
    Options o;
    o.width = 70;  // the region cuts POV-Ray's 32 x 32 blocks on every side
    o.height = 50;
    o.threads = 2;
    for (int method : {1, 2}) {
        o.antialias.method = method;
        o.antialias.threshold = 0.1;
        o.region.reset();
        const Image whole = Render(d, o);
        o.region = ImageRegion{20, 10, 45, 40};
        const Image part = Render(d, o);
        REQUIRE(part.width == 25);
        REQUIRE(part.height == 30);
        for (int y = 10; y < 40; ++y)
            for (int x = 20; x < 45; ++x)
                for (int c = 0; c < 4; ++c)
                    REQUIRE(part.rgba[(static_cast<size_t>(y - 10) * 25 + (x - 20)) * 4 + c] ==
                            whole.rgba[(static_cast<size_t>(y) * 70 + x) * 4 + c]);
    }
}

TEST_CASE("Jittered area lights are bit-identical for 1 and 2 threads", "[render][determinism]") {
    scene::Description d = TestScene();
    scene::Light area;
    area.position = {2, 7, -3};
    scene::AreaLight grid;
    grid.axis1 = {2, 0, 0};
    grid.axis2 = {0, 0, 2};
    grid.size1 = grid.size2 = 5;
    grid.adaptive = 1;
    grid.jitter = true;
    grid.circular = true;
    grid.orient = true;
    area.area = grid;
    d.lights.push_back(area);
    Options o;
    o.width = 64;
    o.height = 48;
    o.threads = 1;
    const Image a = Render(d, o);
    o.threads = 2;
    const Image b = Render(d, o);
    REQUIRE(a.rgba == b.rgba);
    // The jitter changes the image (the grid points moved).
    d.lights.back().area->jitter = false;
    REQUIRE(Render(d, o).rgba != a.rgba);
}

TEST_CASE("AOVs describe the centre ray's hit; misses have alpha 0", "[render]") {
    scene::Description d;
    d.camera.right = {1, 0, 0};
    d.objects.push_back(MakeObject(scene::Sphere{{0, 0, 5}, 1}, {1, 0, 0}));
    d.objects.push_back(MakeObject(scene::Sphere{{0, 0, 50}, 0.01}, {1, 0, 0}));  // index 1, tiny
    Options o;
    o.width = o.height = 9;
    o.wantAovs = true;
    Image img = Render(d, o);
    auto channel = [&](const std::string& name) -> const std::vector<float>& {
        for (const auto& [n, v] : img.aovs)
            if (n == name) return v;
        FAIL("no channel " << name);
        static std::vector<float> none;
        return none;
    };
    size_t centre = 4 * 9 + 4;
    REQUIRE(channel("Z")[centre] == Approx(4.0f));
    REQUIRE(channel("P.Z")[centre] == Approx(4.0f));
    REQUIRE(channel("N.Z")[centre] == Approx(-1.0f));
    REQUIRE(channel("objectid")[centre] == 0.0f);
    REQUIRE(img.rgba[centre * 4 + 3] == 1.0f);
    REQUIRE(img.rgba[3] == 0.0f);  // corner misses
    REQUIRE(channel("objectid")[0] == -1.0f);
}

TEST_CASE("Shading formulas match POV-Ray's, computed by hand", "[render][shading]") {
    glm::dvec3 n(0, 1, 0);
    // Light at 60 degrees from the normal: cos = 0.5.
    glm::dvec3 l = glm::normalize(glm::dvec3(std::sqrt(3.0), 1, 0));
    REQUIRE(DiffuseIntensity(0.5, 1) == Approx(0.5));
    REQUIRE(DiffuseIntensity(0.5, 2) == Approx(0.25));
    // View straight down: the mirrored view is +y, R·L = 0.5, phong 0.8 size 3 -> 0.8/8.
    glm::dvec3 view(0, -1, 0);
    REQUIRE(PhongIntensity(view, n, l, 0.8, 3) == Approx(0.1));
    // Halfway between up (toward viewer) and l: angle 30 degrees; cos^(1/0.5) = 0.75.
    REQUIRE(SpecularIntensity(view, n, l, 1.0, 0.5) == Approx(0.75));
    // POV-Ray drops phong highlights below 0.0008 for sizes >= 60.
    glm::dvec3 grazing = glm::normalize(glm::dvec3(1, 0.0005, 0));
    REQUIRE(PhongIntensity(view, n, grazing, 1, 60) == 0.0);
    // Metallic 1 at normal incidence: the Fresnel term is ~0, the highlight takes the colour.
    Rgb tinted = HighlightColor(Rgb(1), Rgb(0.2, 0.4, 0.6), 1.0, 1.0);
    double f = 0.014567225 / (1.12 * 1.12) - 0.011612903;
    REQUIRE(tinted.x == Approx(1 + (1 - f) * (0.2 - 1)));
    REQUIRE(HighlightColor(Rgb(1), Rgb(0.2), 0.0, 1.0) == Rgb(1));

    scene::Color c{0.5, 0.2, 1.0, 0.5, 0.25};
    Rgb t = TransmittedColor(c);
    REQUIRE(t.x == Approx(0.5 * 0.5 + 0.25));
    REQUIRE(t.z == Approx(0.75));
    REQUIRE(Opacity(c) == Approx(0.25));
}

TEST_CASE("Checker pigment: floor parity with POV-Ray's offset, in pattern space",
          "[render][shading]") {
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::Checker;
    p.color1 = {1, 0, 0};
    p.color2 = {0, 0, 1};
    REQUIRE(texture::EvaluatePigment(p, {0.5, 0.5, 0.5}).r == 1);
    REQUIRE(texture::EvaluatePigment(p, {1.5, 0.5, 0.5}).b == 1);
    REQUIRE(texture::EvaluatePigment(p, {-0.5, 0.5, 0.5}).b == 1);
    REQUIRE(texture::EvaluatePigment(p, {-0.5, -0.5, 0.5}).r == 1);
    // On a plane at y = 0 the offset keeps y in cell 0 (not -1) despite rounding below zero,
    // but it is tiny: 1e-9 below is the next cell (as POV-Ray 3.7 renders it).
    REQUIRE(texture::EvaluatePigment(p, {0.5, -1e-12, 0.5}).r == 1);
    REQUIRE(texture::EvaluatePigment(p, {0.5, -1e-9, 0.5}).b == 1);
    p.patternFromWorld = glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));
    REQUIRE(texture::EvaluatePigment(p, {1.5, 0.5, 0.5}).r == 1);  // scaled by 2: still cell 0
}

TEST_CASE("Pixel samples are stratified and deterministic", "[render]") {
    for (int n : {1, 4, 5, 9, 7}) {
        math::Rng a(3), b(3);
        PixelSampler sa(n, a), sb(n, b);
        const int side = int(std::lround(std::sqrt(n)));
        std::vector<int> cols(n, 0), rows(n, 0), cells(side * side, 0);
        for (int i = 0; i < n; ++i) {
            glm::dvec2 p = sa.Offset(i);
            REQUIRE(p == sb.Offset(i));
            REQUIRE(p.x >= 0);
            REQUIRE(p.x < 1);
            REQUIRE(p.y >= 0);
            REQUIRE(p.y < 1);
            cols[std::min(n - 1, int(p.x * n))]++;
            rows[std::min(n - 1, int(p.y * n))]++;
            cells[std::min(side - 1, int(p.y * side)) * side +
                  std::min(side - 1, int(p.x * side))]++;
        }
        if (side * side == n) {
            // A square count is a jittered grid: one sample in each of its side x side cells.
            for (int c : cells) REQUIRE(c == 1);
        } else {
            // Otherwise correlated multi-jittering: one sample in each column and each row.
            for (int i = 0; i < n; ++i) {
                REQUIRE(cols[i] == 1);
                REQUIRE(rows[i] == 1);
            }
        }
    }
    math::Rng r(1);
    REQUIRE(PixelSampler(1, r).Offset(0) == glm::dvec2(0.5, 0.5));
}

TEST_CASE("Secondary ray offsets scale with the scene: no acne at any scale", "[render]") {
    for (double scale : {1e-6, 1.0, 1e6}) {
        scene::Description d;
        d.camera.location = glm::dvec3(0, 0.5, -4) * scale;
        d.camera.right = {1, 0, 0};
        scene::Light l;
        l.position = glm::dvec3(3, 5, -3) * scale;
        d.lights.push_back(l);
        auto sphere = MakeObject(scene::Sphere{glm::dvec3(0), scale}, {1, 1, 1});
        sphere.texture.finish.ambient = {0, 0, 0};
        d.objects.push_back(sphere);
        Options o;
        o.width = o.height = 48;
        o.wantAovs = true;
        Image img = Render(d, o);
        // Every lit-side pixel (N·L > 0.1) must be lit: a self-shadowed pixel would be black.
        const auto& nx = img.Channel(Aov::NX);
        const auto& ny = img.Channel(Aov::NY);
        const auto& nz = img.Channel(Aov::NZ);
        const auto& px = img.Channel(Aov::PX);
        const auto& py = img.Channel(Aov::PY);
        const auto& pz = img.Channel(Aov::PZ);
        int lit = 0;
        for (int i = 0; i < 48 * 48; ++i) {
            if (img.rgba[i * 4 + 3] == 0) continue;
            glm::dvec3 p(px[i], py[i], pz[i]), n(nx[i], ny[i], nz[i]);
            glm::dvec3 L = glm::normalize(l.position - p);
            if (glm::dot(n, L) > 0.1) {
                INFO("scale " << scale << " pixel " << i);
                REQUIRE(img.rgba[i * 4] > 0.05f);
                ++lit;
            }
        }
        REQUIRE(lit > 100);
    }
}

TEST_CASE("Probe reports what Render shows at a pixel centre", "[render]") {
    scene::Description d = TestScene();
    Options o;
    o.width = 64;
    o.height = 48;
    o.wantAovs = true;
    Image img = Render(d, o);
    int hits = 0;
    for (int y = 0; y < 48; y += 7) {
        for (int x = 0; x < 64; x += 9) {
            ProbeResult p = Probe(d, o, x + 0.5, y + 0.5);
            size_t i = static_cast<size_t>(y) * 64 + x;
            REQUIRE(p.alpha == img.rgba[i * 4 + 3]);
            REQUIRE(static_cast<float>(p.r) == img.rgba[i * 4]);
            REQUIRE(static_cast<float>(p.g) == img.rgba[i * 4 + 1]);
            REQUIRE(float(p.objectIndex) == img.Channel(Aov::ObjectId)[i]);
            if (p.hit) {
                ++hits;
                REQUIRE(float(p.t) == img.Channel(Aov::Z)[i]);
                REQUIRE(glm::length(p.shadingNormal) == Approx(1));
            }
        }
    }
    REQUIRE(hits > 10);
}

TEST_CASE("Colour maps: ends, linear mix of all five components, steps, order as given",
          "[render][shading]") {
    const std::vector<scene::ColorMapEntry> map = {
        {0.25, {1, 0, 0, 0, 0}}, {0.75, {0, 0, 1, 0.5, 1}}, {0.75, {0, 1, 0, 0, 0}}};
    // Below the first entry and from the last on: the end colours.
    REQUIRE(texture::MapColor(map, -3).r == 1);
    REQUIRE(texture::MapColor(map, 0.25).r == 1);
    REQUIRE(texture::MapColor(map, 0.9).g == 1);
    // Between two entries: every component mixed linearly.
    const scene::Color mid = texture::MapColor(map, 0.5);
    REQUIRE(mid.r == Approx(0.5));
    REQUIRE(mid.b == Approx(0.5));
    REQUIRE(mid.filter == Approx(0.25));
    REQUIRE(mid.transmit == Approx(0.5));
    // From the last value on, the last entry, even where two share that value.
    REQUIRE(texture::MapColor(map, 0.75).g == 1);
    REQUIRE(texture::MapColor(map, 0.7499999).b > 0.999);
    // Two equal values make a step: at the value the first, just above it the second.
    const std::vector<scene::ColorMapEntry> step = {
        {0, {1, 0, 0}}, {0.5, {1, 0, 0}}, {0.5, {0, 0, 1}}, {1, {0, 0, 1}}};
    REQUIRE(texture::MapColor(step, 0.5).r == 1);
    REQUIRE(texture::MapColor(step, 0.5000001).b == 1);
    // One entry: its colour everywhere.
    const std::vector<scene::ColorMapEntry> one = {{0.3, {0.2, 0.4, 0.6}}};
    REQUIRE(texture::MapColor(one, 0.9).g == Approx(0.4));
    // Entries out of order are searched as given (POV-Ray's Search_Blend_Map): from the last
    // value on the last colour, below it the first entry above the value.
    const std::vector<scene::ColorMapEntry> unordered = {{0.8, {1, 1, 1}}, {0.2, {1, 0, 0}}};
    REQUIRE(texture::MapColor(unordered, 0.5).g == 0);  // 0.5 >= 0.2: the last, red
    REQUIRE(texture::MapColor(unordered, 0.1).g == 1);
    // Single precision, as POV-Ray stores colours: 0.3 is the float nearest it.
    REQUIRE(texture::MapColor(one, 0).r == static_cast<double>(0.2f));
}

TEST_CASE("Pattern pigments: the pattern's value through the map, the default maps",
          "[render][shading]") {
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::Pattern;
    p.pattern.kind = scene::Pattern::Kind::Gradient;
    p.pattern.gradient = {1, 0, 0};
    // No map: POV-Ray's black-to-white ramp for gradient.
    REQUIRE(texture::EvaluatePigment(p, {0.25, 0, 0}).g == Approx(0.25));
    p.colorMap = {{0, {1, 0, 0}}, {1, {0, 0, 1}}};
    const scene::Color c = texture::EvaluatePigment(p, {0.25, 7, -3});
    REQUIRE(c.r == Approx(0.75));
    REQUIRE(c.b == Approx(0.25));
    // The pigment's transforms: scaled by 2, x = 0.5 is the pattern's 0.25.
    p.patternFromWorld = glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));
    REQUIRE(texture::EvaluatePigment(p, {0.5, 0, 0}).r == Approx(0.75));
    // Wood's default map is two equal values: light below 0.6, dark above.
    scene::Pigment wood;
    wood.kind = scene::Pigment::Kind::Pattern;
    wood.pattern.kind = scene::Pattern::Kind::Wood;
    wood.pattern.wave = scene::Pattern::Wave::Triangle;
    const scene::Color w = texture::EvaluatePigment(wood, {0.1, 0.2, 0.3});
    REQUIRE((w.r == static_cast<double>(0.666f) || w.r == static_cast<double>(0.4f)));
    // Deterministic: the same point gives the same colour.
    const scene::Color w2 = texture::EvaluatePigment(wood, {0.1, 0.2, 0.3});
    REQUIRE(w.r == w2.r);
    REQUIRE(scene::DefaultColorMap(scene::Pattern::Kind::Bozo).size() == 6);
    REQUIRE(scene::DefaultColorMap(scene::Pattern::Kind::Spotted).size() == 2);
}
