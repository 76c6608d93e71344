// Renders scenes built in C++ with nsc and, when `povray` (3.7) is installed, the same scenes
// written as POV-Ray SDL with POV-Ray itself; at least 99 % of pixels must agree within 4/255
// (the target; both without anti-aliasing). Cameras and transforms are given
// explicitly (direction/right/up, matrix) so the two descriptions are the same numbers.
#include <catch2/catch.hpp>

#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "renderer/render/render.h"

using namespace nsc;
using namespace nsc::render;

namespace {

constexpr int kWidth = 160, kHeight = 120;

struct Pair {
    scene::Description scene;
    std::ostringstream pov;
};

std::string V(const glm::dvec3& v) {
    std::ostringstream s;
    s.precision(17);
    s << "<" << v.x << "," << v.y << "," << v.z << ">";
    return s.str();
}

std::string C(const scene::Color& c) {
    std::ostringstream s;
    s.precision(17);
    s << "rgbft <" << c.r << "," << c.g << "," << c.b << "," << c.filter << "," << c.transmit << ">";
    return s.str();
}

std::string Matrix(const glm::dmat4& m) {
    std::ostringstream s;
    s.precision(17);
    // POV-Ray's matrix lists the 3x3 part row by row as it multiplies row vectors, then the
    // translation: that is GLM's column-major storage, column by column.
    s << "matrix <";
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) s << m[c][r] << ((c == 3 && r == 2) ? ">" : ",");
    return s.str();
}

std::string Texture(const scene::Object& o) {
    const auto& t = o.texture;
    const auto& f = t.finish;
    std::ostringstream s;
    s.precision(17);
    if (t.pigment.kind == scene::Pigment::Kind::Checker)
        s << "pigment { checker color " << C(t.pigment.color1) << " color " << C(t.pigment.color2) << " } ";
    else
        s << "pigment { color " << C(t.pigment.color1) << " } ";
    s << "finish { ambient rgb " << V({f.ambient.r, f.ambient.g, f.ambient.b}) << " diffuse " << f.diffuse
      << " brilliance " << f.brilliance << " phong " << f.phong << " phong_size " << f.phongSize
      << " specular " << f.specular << " roughness " << f.roughness << " metallic " << f.metallic
      << " reflection rgb " << V({f.reflection.r, f.reflection.g, f.reflection.b}) << " } ";
    s << "interior { ior " << o.interior.ior << " } ";
    if (o.noShadow) s << "no_shadow ";
    return s.str();
}

void Add(Pair& p, scene::Object o, const std::string& shapeText) {
    p.pov << shapeText << " " << Texture(o) << Matrix(o.worldFromObject) << " }\n";
    p.scene.objects.push_back(std::move(o));
}

scene::Object Obj(scene::Shape shape, scene::Color color) {
    scene::Object o;
    o.shape = std::move(shape);
    o.texture.pigment.color1 = color;
    return o;
}

void Header(Pair& p, const scene::Camera& cam, const scene::Color& background) {
    p.scene.camera = cam;
    p.scene.settings.background = background;
    p.pov << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level " << p.scene.settings.maxTraceLevel << " }\n"
          << "camera { location " << V(cam.location) << " direction " << V(cam.direction) << " right "
          << V(cam.right) << " up " << V(cam.up) << " }\n"
          << "background { color " << C(background) << " }\n";
}

void AddLight(Pair& p, const scene::Light& l) {
    p.pov << "light_source { " << V(l.position) << " color rgb " << V({l.color.r, l.color.g, l.color.b});
    if (l.kind == scene::Light::Kind::Spot)
        p.pov << " spotlight point_at " << V(l.pointAt) << " radius " << l.radius << " falloff " << l.falloff
              << " tightness " << l.tightness;
    if (l.shadowless) p.pov << " shadowless";
    if (l.fadePower > 0) p.pov << " fade_distance " << l.fadeDistance << " fade_power " << l.fadePower;
    p.pov << " }\n";
    p.scene.lights.push_back(l);
}

scene::Camera Camera() {
    scene::Camera cam;
    cam.location = {0, 2, -6};
    glm::dvec3 dir = glm::normalize(glm::dvec3(0, -0.3, 1));
    glm::dvec3 right = glm::dvec3(4.0 / 3.0, 0, 0);
    glm::dvec3 up = glm::normalize(glm::cross(dir, glm::dvec3(1, 0, 0)));
    cam.direction = dir * 1.2;
    cam.right = right;
    cam.up = up;
    return cam;
}

glm::dmat4 Rotated(double angle, glm::dvec3 axis, glm::dvec3 translation) {
    glm::dmat4 m(1.0);
    double c = std::cos(angle), s = std::sin(angle);
    axis = glm::normalize(axis);
    glm::dmat3 r = glm::dmat3(c) + (1 - c) * glm::outerProduct(axis, axis) +
                   s * glm::dmat3(0, axis.z, -axis.y, -axis.z, 0, axis.x, axis.y, -axis.x, 0);
    m = glm::dmat4(r);
    m[3] = glm::dvec4(translation, 1);
    return m;
}

Pair BasicScene() {
    Pair p;
    Header(p, Camera(), {0.1, 0.15, 0.3});
    scene::Light l;
    l.position = {5, 8, -6};
    AddLight(p, l);
    l.position = {-6, 4, -2};
    l.color = {0.3, 0.3, 0.4};
    AddLight(p, l);
    auto plane = Obj(scene::Plane{{0, 1, 0}, -1}, {1, 1, 1});
    plane.texture.pigment.kind = scene::Pigment::Kind::Checker;
    plane.texture.pigment.color2 = {0.2, 0.3, 0.2};
    Add(p, plane, "plane { <0,1,0>, -1");
    auto s1 = Obj(scene::Sphere{{-1.3, 0, 0}, 1}, {0.9, 0.3, 0.2});
    s1.texture.finish.phong = 0.8;
    s1.texture.finish.phongSize = 30;
    Add(p, s1, "sphere { <-1.3,0,0>, 1");
    auto s2 = Obj(scene::Sphere{{1.3, 0, 0.5}, 1}, {0.2, 0.5, 0.9});
    s2.texture.finish.specular = 0.7;
    s2.texture.finish.roughness = 0.02;
    s2.texture.finish.brilliance = 2;
    s2.texture.finish.metallic = 0.5;
    Add(p, s2, "sphere { <1.3,0,0.5>, 1");
    auto box = Obj(scene::Box{{-0.4, -0.99, -0.4}, {0.4, -0.2, 0.4}}, {0.9, 0.8, 0.2});
    box.worldFromObject = Rotated(0.4, {0, 1, 0}, {0, 0, -1.5});
    Add(p, box, "box { <-0.4,-0.99,-0.4>, <0.4,-0.2,0.4>");
    auto torus = Obj(scene::Torus{0.5, 0.15}, {0.3, 0.9, 0.4});
    torus.worldFromObject = Rotated(1.1, {1, 0.2, 0}, {0.2, 1.4, 1.5});
    torus.texture.finish.phong = 1;
    Add(p, torus, "torus { 0.5, 0.15");
    return p;
}

Pair GlassScene() {
    Pair p;
    p.scene.settings.maxTraceLevel = 6;
    Header(p, Camera(), {0.3, 0.4, 0.6});
    scene::Light l;
    l.position = {5, 8, -6};
    AddLight(p, l);
    auto plane = Obj(scene::Plane{{0, 1, 0}, -1}, {1, 1, 1});
    plane.texture.pigment.kind = scene::Pigment::Kind::Checker;
    plane.texture.pigment.color2 = {0.1, 0.1, 0.1};
    plane.texture.finish.reflection = {0.15, 0.15, 0.15};
    Add(p, plane, "plane { <0,1,0>, -1");
    auto mirror = Obj(scene::Sphere{{-1.3, 0, 0}, 1}, {0.8, 0.8, 0.8});
    mirror.texture.finish.reflection = {0.6, 0.6, 0.6};
    mirror.texture.finish.ambient = {0, 0, 0};
    mirror.texture.finish.diffuse = 0.2;
    mirror.texture.finish.phong = 1;
    mirror.texture.finish.metallic = 1;
    Add(p, mirror, "sphere { <-1.3,0,0>, 1");
    auto glass = Obj(scene::Sphere{{1.2, 0, -0.5}, 1}, {0.95, 1, 0.95, 0.85, 0});
    glass.interior.ior = 1.5;
    glass.texture.finish.specular = 0.8;
    glass.texture.finish.roughness = 0.01;
    glass.texture.finish.ambient = {0, 0, 0};
    glass.texture.finish.diffuse = 0.1;
    Add(p, glass, "sphere { <1.2,0,-0.5>, 1");
    auto clear = Obj(scene::Sphere{{0.3, -0.4, 2}, 0.6}, {1, 0.6, 0.2, 0, 0.5});
    Add(p, clear, "sphere { <0.3,-0.4,2>, 0.6");
    auto filter = Obj(scene::Sphere{{-0.2, 0.8, 1.5}, 0.7}, {0.2, 1, 0.2, 0.7, 0});  // coloured shadow
    Add(p, filter, "sphere { <-0.2,0.8,1.5>, 0.7");
    auto cyl = Obj(scene::Cylinder{{-3, -1, 3}, {-3, 2, 3}, 0.5, false}, {0.3, 0.9, 0.4});
    Add(p, cyl, "cylinder { <-3,-1,3>, <-3,2,3>, 0.5");
    return p;
}

Pair CsgLightsScene() {
    Pair p;
    Header(p, Camera(), {0.05, 0.05, 0.05});
    scene::Light spot;
    spot.kind = scene::Light::Kind::Spot;
    spot.position = {0, 6, -1};
    spot.pointAt = {0, -1, 0};
    spot.radius = 20;
    spot.falloff = 35;
    spot.tightness = 3;
    spot.color = {1, 0.9, 0.8};
    AddLight(p, spot);
    scene::Light fill;
    fill.position = {-5, 3, -4};
    fill.color = {0.3, 0.3, 0.35};
    fill.shadowless = true;
    AddLight(p, fill);
    scene::Light fade;
    fade.position = {4, 3, -3};
    fade.color = {1.2, 1.2, 1.2};
    fade.fadeDistance = 3;
    fade.fadePower = 2;
    AddLight(p, fade);
    Add(p, Obj(scene::Plane{{0, 1, 0}, -1}, {0.8, 0.8, 0.7}), "plane { <0,1,0>, -1");

    scene::Csg diff;
    diff.op = scene::Csg::Op::Difference;
    diff.children.push_back(Obj(scene::Box{{-1, -0.99, -1}, {1, 1, 1}}, {0.9, 0.4, 0.2}));
    diff.children.push_back(Obj(scene::Sphere{{0, 0, 0}, 1.3}, {0.9, 0.4, 0.2}));
    scene::Object d;
    d.shape = diff;
    for (auto& c : std::get<scene::Csg>(d.shape).children) c.worldFromObject = Rotated(0.5, {0, 1, 0}, {-2.2, 0, 0});
    p.pov << "difference { box { <-1,-0.99,-1>, <1,1,1> " << Texture(std::get<scene::Csg>(d.shape).children[0])
          << "} sphere { <0,0,0>, 1.3 " << Texture(std::get<scene::Csg>(d.shape).children[1]) << "} "
          << Matrix(Rotated(0.5, {0, 1, 0}, {-2.2, 0, 0})) << " }\n";
    p.scene.objects.push_back(d);

    scene::Csg merge;
    merge.op = scene::Csg::Op::Merge;
    auto a = Obj(scene::Cylinder{{0, -0.99, 0}, {0, 1, 0}, 0.4, false}, {0.5, 0.9, 0.3, 0, 0.4});
    auto b = Obj(scene::Cone{{0, 1, 0}, 0.8, {0, 2, 0}, 0, false}, {0.5, 0.9, 0.3, 0, 0.4});
    a.worldFromObject = b.worldFromObject = Rotated(0.0, {0, 1, 0}, {2.2, 0, 0});
    merge.children = {a, b};
    scene::Object m;
    m.shape = merge;
    p.pov << "merge { cylinder { <0,-0.99,0>, <0,1,0>, 0.4 " << Texture(a) << "} cone { <0,1,0>, 0.8, <0,2,0>, 0 "
          << Texture(b) << "} " << Matrix(a.worldFromObject) << " }\n";
    p.scene.objects.push_back(m);

    scene::Csg inter;
    inter.op = scene::Csg::Op::Intersection;
    auto c1 = Obj(scene::Sphere{{-0.4, 0, 0}, 1}, {0.3, 0.7, 0.9});
    auto c2 = Obj(scene::Sphere{{0.4, 0, 0}, 1}, {0.3, 0.7, 0.9});
    c1.texture.finish.phong = c2.texture.finish.phong = 0.6;
    inter.children = {c1, c2};
    scene::Object i;
    i.shape = inter;
    i.noShadow = true;
    for (auto& c : std::get<scene::Csg>(i.shape).children) c.noShadow = true;
    p.pov << "intersection { sphere { <-0.4,0,0>, 1 " << Texture(c1) << "} sphere { <0.4,0,0>, 1 " << Texture(c2)
          << "} no_shadow }\n";
    p.scene.objects.push_back(i);

    auto cone = Obj(scene::Cone{{2.5, -1, 2.5}, 0.7, {3, 1, 3}, 0.2, true}, {0.9, 0.2, 0.4});
    Add(p, cone, "cone { <2.5,-1,2.5>, 0.7, <3,1,3>, 0.2 open");
    auto tri = Obj(scene::Triangle{{{-1, -1, 2}, {0, 1.5, 2.5}, {1, -1, 2}}}, {0.6, 0.6, 0.9});
    Add(p, tri, "triangle { <-1,-1,2>, <0,1.5,2.5>, <1,-1,2>");
    return p;
}

bool ReadPng(const std::string& path, std::vector<unsigned char>& rgb) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
    img.format = PNG_FORMAT_RGB;
    if (int(img.width) != kWidth || int(img.height) != kHeight) { png_image_free(&img); return false; }
    rgb.resize(PNG_IMAGE_SIZE(img));
    return png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr) != 0;
}

int Encode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    return static_cast<int>(std::lround(e * 255));
}

}  // namespace

TEST_CASE("nsc matches POV-Ray 3.7 on shared scenes (>= 99% of pixels within 4/255)", "[render][povray]") {
    if (std::system("povray --version > /dev/null 2>&1") != 0) {
        WARN("povray not installed: parity test skipped");
        return;
    }
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("nsc_parity_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    struct Named { const char* name; Pair (*make)(); };
    for (Named n : {Named{"basic", BasicScene}, Named{"glass", GlassScene}, Named{"csg_lights", CsgLightsScene}}) {
        Pair p = n.make();
        fs::path pov = dir / (std::string(n.name) + ".pov"), png = dir / (std::string(n.name) + ".png");
        std::ofstream(pov) << p.pov.str();
        std::string cmd = "cd '" + dir.string() + "' && povray +I" + pov.filename().string() + " +O" +
                          png.filename().string() + " +W" + std::to_string(kWidth) + " +H" + std::to_string(kHeight) +
                          " -A -D -V -GA +WT1 > /dev/null 2>&1";
        REQUIRE(std::system(cmd.c_str()) == 0);
        std::vector<unsigned char> ref;
        REQUIRE(ReadPng(png.string(), ref));
        Options o;
        o.width = kWidth;
        o.height = kHeight;
        o.threads = 2;
        Image img = Render(p.scene, o);
        int within = 0, hits = 0;
        for (int i = 0; i < kWidth * kHeight; ++i) {
            hits += img.rgba[i * 4 + 3] > 0;
            int worst = 0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(Encode(img.rgba[i * 4 + c]) - ref[i * 3 + c]));
            within += worst <= 4;
        }
        double fraction = double(within) / (kWidth * kHeight);
        INFO(n.name << ": " << 100 * fraction << "% within 4/255");
        CHECK(fraction >= 0.99);
        CHECK(hits > kWidth * kHeight / 2);  // the scene fills the frame (a plane under all)
    }
    fs::remove_all(dir);
}
