// Renders scenes built in C++ with nsc and, when `povray` (3.7) is installed, the same scenes
// written as POV-Ray SDL with POV-Ray itself; at least 99 % of pixels must agree within 4/255
// (the target; both without anti-aliasing). Cameras and transforms are given
// explicitly (direction/right/up, matrix) so the two descriptions are the same numbers.
//
// NURBS scenes use `bicubic_patch`, which POV-Ray tessellates (2^u_steps x 2^v_steps pieces of
// two triangles, smooth normals) while nsc is exact; they are written with fine settings
// (kPatchSteps, flatness 0). The teapot is POV-Ray's own teapot.inc data
// (Debian povray-examples), read as numbers: this test links the renderer only. The hidden
// test "[.povray-report]" prints the agreement of every NURBS scene with the mismatches sorted
// by cause (docs/methods.md, "Agreement with POV-Ray on NURBS scenes").
// ctest-requires: gl povray povray-examples
#include <catch2/catch.hpp>

#include <png.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>
#include <variant>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/render/render.h"
#include "renderer/shapes/shape_test_support.h"

using namespace nsc;
using namespace nsc::render;

namespace {

constexpr int kWidth = 160, kHeight = 120;
/// POV-Ray's subdivision levels for bicubic_patch in this test: 2^6 x 2^6 pieces per patch.
/// The report below measures 8 as well (POV-Ray then needs ~0.5 GB and 2.5 s for the teapot,
/// 15x the time of 6, for at most 0.35 % more pixels in agreement).
constexpr int kPatchSteps = 6;
/// The levels the scenes are written with (the report also tries coarser ones).
int gPatchSteps = kPatchSteps;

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
    s << "rgbft <" << c.r << "," << c.g << "," << c.b << "," << c.filter << "," << c.transmit
      << ">";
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

/// A pattern pigment in POV-Ray's words: the pattern, its modifiers, its map, and the
/// pigment's own transform (patternFromWorld without the object's, which follows the texture).
std::string PatternPigment(const scene::Pigment& pg, const glm::dmat4& worldFromObject) {
    const scene::Pattern& pt = pg.pattern;
    std::ostringstream s;
    s.precision(17);
    s << "pigment { ";
    for (const scene::PatternName& n : scene::kPatternNames)
        if (n.kind == pt.kind) s << n.name << " ";
    if (pt.kind == scene::Pattern::Kind::Gradient) s << V(pt.gradient) << " ";
    if (pt.hasTurbulence)
        s << "turbulence " << V(pt.turbulence) << " octaves " << pt.octaves << " omega " << pt.omega
          << " lambda " << pt.lambda << " ";
    static const char* const kWaves[] = {"ramp_wave",    "triangle_wave", "sine_wave",
                                         "scallop_wave", "cubic_wave",    "poly_wave"};
    s << "frequency " << pt.frequency << " phase " << pt.phase << " "
      << kWaves[static_cast<int>(pt.wave)] << " ";
    if (pt.noiseGenerator != 0) s << "noise_generator " << pt.noiseGenerator << " ";
    if (!pg.colorMap.empty()) {
        s << "color_map { ";
        for (const scene::ColorMapEntry& e : pg.colorMap)
            s << "[" << e.value << " " << C(e.color) << "] ";
        s << "} ";
    }
    s << Matrix(glm::inverse(pg.patternFromWorld * worldFromObject)) << " } ";
    return s.str();
}

std::string Texture(const scene::Object& o) {
    const auto& t = o.texture;
    const auto& f = t.finish;
    std::ostringstream s;
    s.precision(17);
    if (t.pigment.kind == scene::Pigment::Kind::Checker)
        s << "pigment { checker color " << C(t.pigment.color1) << " color " << C(t.pigment.color2)
          << " } ";
    else if (t.pigment.kind == scene::Pigment::Kind::Pattern)
        s << PatternPigment(t.pigment, o.worldFromObject);
    else
        s << "pigment { color " << C(t.pigment.color1) << " } ";
    s << "finish { ambient rgb " << V({f.ambient.r, f.ambient.g, f.ambient.b}) << " diffuse "
      << f.diffuse << " brilliance " << f.brilliance << " phong " << f.phong << " phong_size "
      << f.phongSize << " specular " << f.specular << " roughness " << f.roughness << " metallic "
      << f.metallic << " reflection rgb " << V({f.reflection.r, f.reflection.g, f.reflection.b})
      << " } ";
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
    p.pov << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level "
          << p.scene.settings.maxTraceLevel << " }\n"
          << "camera { location " << V(cam.location) << " direction " << V(cam.direction)
          << " right " << V(cam.right) << " up " << V(cam.up) << " }\n"
          << "background { color " << C(background) << " }\n";
}

void AddLight(Pair& p, const scene::Light& l) {
    p.pov << "light_source { " << V(l.position) << " color rgb "
          << V({l.color.r, l.color.g, l.color.b});
    if (l.kind == scene::Light::Kind::Spot)
        p.pov << " spotlight point_at " << V(l.pointAt) << " radius " << l.radius << " falloff "
              << l.falloff << " tightness " << l.tightness;
    if (l.shadowless) p.pov << " shadowless";
    if (l.fadePower > 0)
        p.pov << " fade_distance " << l.fadeDistance << " fade_power " << l.fadePower;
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

// A dusky sky, a key and a fill light, a checker floor at y = -1.
void AddStage(Pair& p) {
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
}

Pair BasicScene() {
    Pair p;
    AddStage(p);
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

// Pattern pigments with colour maps (and a default map): a gradient floor with a step in its
// map, marble, wood, granite and bozo spheres, with turbulence and the pigments' own scales.
scene::Pigment PatternPigmentOf(scene::Pattern::Kind kind, std::vector<scene::ColorMapEntry> map,
                                double scale) {
    scene::Pigment pg;
    pg.kind = scene::Pigment::Kind::Pattern;
    pg.pattern.kind = kind;
    const bool triangle =
        kind == scene::Pattern::Kind::Marble || kind == scene::Pattern::Kind::Wood;
    pg.pattern.wave = triangle ? scene::Pattern::Wave::Triangle : scene::Pattern::Wave::Ramp;
    pg.colorMap = std::move(map);
    pg.patternFromWorld = glm::scale(glm::dmat4(1.0), glm::dvec3(1 / scale));
    return pg;
}

Pair PatternScene() {
    using Kind = scene::Pattern::Kind;
    Pair p;
    Header(p, Camera(), {0.1, 0.15, 0.3});
    scene::Light l;
    l.position = {5, 8, -6};
    AddLight(p, l);
    l.position = {-6, 4, -2};
    l.color = {0.3, 0.3, 0.4};
    AddLight(p, l);
    auto plane = Obj(scene::Plane{{0, 1, 0}, -1}, {1, 1, 1});
    plane.texture.pigment = PatternPigmentOf(Kind::Gradient,
                                             {{0, {0.9, 0.9, 0.8}},
                                              {0.5, {0.2, 0.4, 0.7}},
                                              {0.5, {0.8, 0.3, 0.2}},
                                              {1, {0.9, 0.9, 0.8}}},
                                             1.5);
    plane.texture.pigment.pattern.gradient = {1, 0, 0.5};
    Add(p, plane, "plane { <0,1,0>, -1");
    auto marble = Obj(scene::Sphere{{-1.3, 0, 0}, 1}, {1, 1, 1});
    marble.texture.pigment = PatternPigmentOf(
        Kind::Marble, {{0, {0.9, 0.9, 0.9}}, {0.7, {0.3, 0.3, 0.45}}, {1, {0.1, 0.1, 0.2}}}, 0.8);
    marble.texture.pigment.pattern.hasTurbulence = true;
    marble.texture.pigment.pattern.turbulence = glm::dvec3(0.7);
    marble.texture.finish.phong = 0.6;
    Add(p, marble, "sphere { <-1.3,0,0>, 1");
    auto wood = Obj(scene::Sphere{{1.3, 0, 0.5}, 1}, {1, 1, 1});
    wood.texture.pigment = PatternPigmentOf(
        Kind::Wood, {{0, {0.7, 0.45, 0.2}}, {0.6, {0.5, 0.28, 0.1}}, {1, {0.35, 0.18, 0.05}}},
        0.15);
    wood.texture.pigment.pattern.hasTurbulence = true;
    wood.texture.pigment.pattern.turbulence = {0.05, 0.05, 0.1};
    wood.texture.pigment.pattern.octaves = 3;
    Add(p, wood, "sphere { <1.3,0,0.5>, 1");
    auto granite = Obj(scene::Sphere{{0, 1.4, 1.5}, 0.6}, {1, 1, 1});
    granite.texture.pigment = PatternPigmentOf(
        Kind::Granite, {{0, {0.1, 0.1, 0.1}}, {0.4, {0.6, 0.55, 0.5}}, {1, {1, 1, 1}}}, 1.2);
    Add(p, granite, "sphere { <0,1.4,1.5>, 0.6");
    auto bozo = Obj(scene::Sphere{{0, -0.55, -1.5}, 0.45}, {1, 1, 1});
    bozo.texture.pigment = PatternPigmentOf(Kind::Bozo, {}, 0.3);  // POV-Ray's default map
    Add(p, bozo, "sphere { <0,-0.55,-1.5>, 0.45");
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
    plane.texture.finish.reflectionMin = plane.texture.finish.reflection;
    Add(p, plane, "plane { <0,1,0>, -1");
    auto mirror = Obj(scene::Sphere{{-1.3, 0, 0}, 1}, {0.8, 0.8, 0.8});
    mirror.texture.finish.reflection = {0.6, 0.6, 0.6};
    mirror.texture.finish.reflectionMin = mirror.texture.finish.reflection;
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
    auto filter =
        Obj(scene::Sphere{{-0.2, 0.8, 1.5}, 0.7}, {0.2, 1, 0.2, 0.7, 0});  // coloured shadow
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
    for (auto& c : std::get<scene::Csg>(d.shape).children)
        c.worldFromObject = Rotated(0.5, {0, 1, 0}, {-2.2, 0, 0});
    p.pov << "difference { box { <-1,-0.99,-1>, <1,1,1> "
          << Texture(std::get<scene::Csg>(d.shape).children[0]) << "} sphere { <0,0,0>, 1.3 "
          << Texture(std::get<scene::Csg>(d.shape).children[1]) << "} "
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
    p.pov << "merge { cylinder { <0,-0.99,0>, <0,1,0>, 0.4 " << Texture(a)
          << "} cone { <0,1,0>, 0.8, <0,2,0>, 0 " << Texture(b) << "} " << Matrix(a.worldFromObject)
          << " }\n";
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
    p.pov << "intersection { sphere { <-0.4,0,0>, 1 " << Texture(c1) << "} sphere { <0.4,0,0>, 1 "
          << Texture(c2) << "} no_shadow }\n";
    p.scene.objects.push_back(i);

    auto cone = Obj(scene::Cone{{2.5, -1, 2.5}, 0.7, {3, 1, 3}, 0.2, true}, {0.9, 0.2, 0.4});
    Add(p, cone, "cone { <2.5,-1,2.5>, 0.7, <3,1,3>, 0.2 open");
    auto tri = Obj(scene::Triangle{{{-1, -1, 2}, {0, 1.5, 2.5}, {1, -1, 2}}}, {0.6, 0.6, 0.9});
    Add(p, tri, "triangle { <-1,-1,2>, <0,1.5,2.5>, <1,-1,2>");
    return p;
}

// POV-Ray's quadric: its ten coefficients in its own order.
std::string QuadricText(const scene::Quadric& q) {
    std::ostringstream s;
    s.precision(17);
    s << "quadric { " << V(q.square) << ", " << V(q.mixed) << ", " << V(q.linear) << ", "
      << q.constant;
    return s.str();
}

std::string LatheText(const scene::Lathe& l) {
    static constexpr const char* kSplines[] = {"linear_spline", "quadratic_spline", "cubic_spline",
                                               "bezier_spline"};
    std::ostringstream s;
    s.precision(17);
    s << "lathe { " << kSplines[static_cast<int>(l.spline)] << " " << l.points.size();
    for (const glm::dvec2& q : l.points) s << ", <" << q.x << "," << q.y << ">";
    return s.str();
}

// Lathes of the four spline types standing on the floor: a linear cup, a quadratic bulb, a
// turned cubic vase (its profile open at the top: the inside shows) and a Bezier bottle.
Pair LatheScene() {
    Pair p;
    AddStage(p);
    using Spline = scene::Lathe::Spline;
    const auto add = [&](const scene::Lathe& l, scene::Color color, const glm::dmat4& m) {
        auto o = Obj(l, color);
        o.worldFromObject = m;
        o.texture.finish.phong = 0.6;
        Add(p, o, LatheText(l));
    };
    add({Spline::Linear,
         {{0, 0},
          {0.6, 0},
          {0.6, 0.1},
          {0.2, 0.3},
          {0.5, 1.2},
          {0.45, 1.2},
          {0.15, 0.35},
          {0, 0.35}}},
        {0.9, 0.3, 0.2}, Rotated(0.3, {1, 0, 0}, {-2.2, -1, 0.5}));
    add({Spline::Quadratic, {{0.2, -0.5}, {0, 0}, {0.5, 0.2}, {0.6, 0.8}, {0.2, 1.3}, {0, 1.6}}},
        {0.2, 0.5, 0.9}, Rotated(0, {0, 1, 0}, {-0.8, -1, -0.5}));
    add({Spline::Cubic,
         {{0, -0.5}, {0, 0}, {0.5, 0.05}, {0.6, 0.6}, {0.25, 1.2}, {0.4, 1.9}, {0.5, 2.2}}},
        {0.9, 0.8, 0.2}, Rotated(-0.35, {0, 0, 1}, {0.7, -1, 0.2}));
    add({Spline::Bezier,
         {{0, 0},
          {0.9, 0},
          {0.9, 0.9},
          {0.25, 1.1},
          {0.25, 1.1},
          {0.1, 1.2},
          {0.3, 1.8},
          {0, 1.9}}},
        {0.3, 0.9, 0.4}, Rotated(0.2, {0, 1, 0}, {2.1, -1, 1}));
    return p;
}

// Quadrics, unbounded shapes: an ellipsoid placed by a matrix, a hyperboloid of one sheet with
// mixed and linear terms cut by a box, and a paraboloid cut by a box (CSG intersections).
Pair QuadricScene() {
    Pair p;
    AddStage(p);

    scene::Quadric ellipsoid;
    ellipsoid.square = {1, 1 / 0.36, 1 / 0.64};
    ellipsoid.constant = -1;
    auto e = Obj(ellipsoid, {0.9, 0.3, 0.2});
    e.texture.finish.phong = 0.8;
    e.worldFromObject = Rotated(0.6, {0, 1, 0.3}, {-1.9, 0, 0.3});
    Add(p, e, QuadricText(ellipsoid));

    auto cut = [&](const scene::Quadric& q, glm::dvec3 lo, glm::dvec3 hi, scene::Color color) {
        scene::Csg inter;
        inter.op = scene::Csg::Op::Intersection;
        auto a = Obj(q, color), b = Obj(scene::Box{lo, hi}, color);
        a.texture.finish.phong = b.texture.finish.phong = 0.5;
        inter.children = {a, b};
        scene::Object o;
        o.shape = inter;
        p.pov << "intersection { " << QuadricText(q) << " " << Texture(a) << "} box { " << V(lo)
              << ", " << V(hi) << " " << Texture(b) << "} }\n";
        p.scene.objects.push_back(o);
    };
    const glm::dmat3 R(glm::rotate(glm::dmat4(1.0), 0.5, glm::normalize(glm::dvec3(1, 0.3, 0.2))));
    cut(shapes::testing::PlacedQuadric({4, -1, 4}, -1, R, {0.3, 0.3, 0.6}), {-0.6, -0.99, -0.3},
        {1.2, 1.4, 1.5}, {0.3, 0.7, 0.9});
    scene::Quadric paraboloid;  // y = 1.5 (x - 2)^2 + 1.5 (z + 0.5)^2 - 1
    paraboloid.square = {1.5, 0, 1.5};
    paraboloid.linear = {-6, -1, 1.5};
    paraboloid.constant = 6 + 0.375 - 1;
    cut(paraboloid, {1.2, -1, -1.3}, {2.8, 0.6, 0.3}, {0.3, 0.9, 0.4});
    return p;
}

// --- NURBS scenes: bicubic_patch in both ---------------------------------------------------

using Patch16 = std::array<glm::dvec3, 16>;

/// POV-Ray's teapot.inc: 32 bicubic patches, read as numbers (16 "<x, y, z>" per patch).
std::vector<Patch16> TeapotPatches() {
    std::vector<Patch16> out;
    std::ifstream in("/usr/share/doc/povray/examples/advanced/teapot/teapot.inc");
    if (!in) return out;
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (std::size_t at = s.find("bicubic_patch"); at != std::string::npos;
         at = s.find("bicubic_patch", at + 1)) {
        Patch16 p;
        std::size_t q = at;
        int n = 0;
        for (; n < 16; ++n) {
            q = s.find('<', q);
            if (q == std::string::npos) break;
            if (std::sscanf(s.c_str() + q, "<%lf , %lf , %lf>", &p[n].x, &p[n].y, &p[n].z) != 3)
                break;
            ++q;
        }
        if (n != 16) return {};
        out.push_back(p);
    }
    return out;
}

/// nsc's reading of a bicubic_patch (lang/shapes.cpp): P(i, j) = P_{4i+j}, u fastest.
scene::NurbsPatch ToNurbs(const Patch16& p) {
    scene::NurbsPatch n;
    n.knotsU = n.knotsV = {0, 0, 0, 0, 1, 1, 1, 1};
    n.points.resize(16);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            n.points[std::size_t(i + 4 * j)] = glm::dvec4(p[4 * i + j], 1.0);
    return n;
}

std::string PatchSdl(const Patch16& p) {
    std::ostringstream s;
    s.precision(17);
    s << "bicubic_patch { type 1 flatness 0 u_steps " << gPatchSteps << " v_steps " << gPatchSteps;
    for (const glm::dvec3& q : p) s << " " << V(q);
    return s.str();
}

void AddPatches(Pair& p, const std::vector<Patch16>& patches, const scene::Object& proto) {
    for (const Patch16& q : patches) {
        scene::Object o = proto;
        o.shape = ToNurbs(q);
        Add(p, o, PatchSdl(q));
    }
}

scene::Camera TeapotCamera() {
    scene::Camera cam;
    cam.location = {0, 3, -7};
    glm::dvec3 dir = glm::normalize(glm::dvec3(0, 0.2, 0) - cam.location);
    cam.direction = dir * 1.4;
    cam.right = glm::dvec3(4.0 / 3.0, 0, 0);
    cam.up = glm::normalize(glm::cross(dir, glm::dvec3(1, 0, 0)));
    return cam;
}

/// teapot.inc is z-up: turn it y-up, standing on y = -1, its spout to the right, a little turned.
glm::dmat4 TeapotPlacement() {
    glm::dmat4 upright = Rotated(-M_PI / 2, {1, 0, 0}, {0, 0, 0});
    glm::dmat4 turn = Rotated(0.5, {0, 1, 0}, {0, -1, 0});
    return turn * glm::dmat4(glm::dmat3(0.8)) * upright;
}

void TeapotLights(Pair& p) {
    scene::Light l;
    l.position = {-4, 7, -5};
    AddLight(p, l);
    l.position = {6, 3, -4};
    l.color = {0.35, 0.35, 0.4};
    AddLight(p, l);
}

scene::Object TeapotProto(scene::Color color) {
    scene::Object o = Obj(scene::Sphere{}, color);
    o.worldFromObject = TeapotPlacement();
    return o;
}

Pair TeapotScene() {  // plain finish, no floor: silhouettes against the background
    Pair p;
    Header(p, TeapotCamera(), {0.1, 0.15, 0.3});
    TeapotLights(p);
    AddPatches(p, TeapotPatches(), TeapotProto({0.9, 0.5, 0.3}));
    return p;
}

void AddFloor(Pair& p, double reflection) {
    auto plane = Obj(scene::Plane{{0, 1, 0}, -1}, {1, 1, 1});
    plane.texture.pigment.kind = scene::Pigment::Kind::Checker;
    plane.texture.pigment.color2 = {0.25, 0.3, 0.45};
    plane.texture.finish.reflection = {reflection, reflection, reflection};
    plane.texture.finish.reflectionMin = plane.texture.finish.reflection;
    Add(p, plane, "plane { <0,1,0>, -1");
}

Pair TeapotFloorScene() {  // shadows of the teapot on a floor and on itself, phong
    Pair p;
    Header(p, TeapotCamera(), {0.1, 0.15, 0.3});
    TeapotLights(p);
    AddFloor(p, 0);
    scene::Object proto = TeapotProto({0.9, 0.5, 0.3});
    proto.texture.finish.phong = 0.7;
    proto.texture.finish.phongSize = 40;
    AddPatches(p, TeapotPatches(), proto);
    return p;
}

Pair TeapotReflectScene() {  // a mirror-like teapot on a reflecting floor
    Pair p;
    p.scene.settings.maxTraceLevel = 5;
    Header(p, TeapotCamera(), {0.3, 0.4, 0.6});
    TeapotLights(p);
    AddFloor(p, 0.2);
    scene::Object proto = TeapotProto({0.7, 0.75, 0.8});
    proto.texture.finish.reflection = {0.5, 0.5, 0.5};
    proto.texture.finish.reflectionMin = proto.texture.finish.reflection;
    proto.texture.finish.diffuse = 0.4;
    proto.texture.finish.specular = 0.6;
    proto.texture.finish.roughness = 0.02;
    AddPatches(p, TeapotPatches(), proto);
    return p;
}

/// One curved patch, a hump over [-1.5, 1.5]^2, seen from above at an angle.
Patch16 Hump(double height, double twist) {
    Patch16 q;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const double x = -1.5 + i, z = -1.5 + j;
            const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
            q[4 * i + j] = {x, (inner ? height : 0.0) + twist * x * z, z};
        }
    return q;
}

Pair SinglePatchScene() {
    Pair p;
    Header(p, Camera(), {0.1, 0.15, 0.3});
    TeapotLights(p);
    scene::Object proto = Obj(scene::Sphere{}, {0.3, 0.8, 0.5});
    proto.worldFromObject = Rotated(0.3, {0, 1, 0}, {0, -0.3, 0.5});
    AddPatches(p, {Hump(1.8, 0.15)}, proto);
    return p;
}

/// Four patches in a 2x2 grid (a wavy sheet, C0 at the borders) with phong highlights.
Pair PhongPatchesScene() {
    Pair p;
    Header(p, Camera(), {0.1, 0.15, 0.3});
    TeapotLights(p);
    std::vector<Patch16> patches;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
            const double heights[4] = {1.2, 0.5, 0.8, -0.4};
            Patch16 q = Hump(heights[2 * a + b], 0);  // no twist: the borders meet without cracks
            for (glm::dvec3& v : q)
                v = glm::dvec3(0.7 * v.x + 1.05 * (2 * a - 1), v.y * 0.7,
                               0.7 * v.z + 1.05 * (2 * b - 1));
            patches.push_back(q);
        }
    scene::Object proto = Obj(scene::Sphere{}, {0.8, 0.3, 0.5});
    proto.texture.finish.phong = 0.9;
    proto.texture.finish.phongSize = 60;
    proto.worldFromObject = Rotated(0.4, {0, 1, 0}, {0, -0.2, 0.8});
    AddPatches(p, patches, proto);
    return p;
}

bool ReadPng(const std::string& path, int width, int height, std::vector<unsigned char>& rgb) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
    img.format = PNG_FORMAT_RGB;
    if (int(img.width) != width || int(img.height) != height) {
        png_image_free(&img);
        return false;
    }
    rgb.resize(PNG_IMAGE_SIZE(img));
    return png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr) != 0;
}

int Encode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    return static_cast<int>(std::lround(e * 255));
}

namespace fs = std::filesystem;

bool HavePovray() {
    return std::system("povray --version > /dev/null 2>&1") == 0;
}

/// How one scene agrees, and its mismatches (> 4/255 in some channel) by cause, from nsc's AOVs:
/// "edge" (the 3x3 neighbourhood holds another object or the background: a silhouette or an
/// outline, where POV-Ray's tessellated outline differs by a fraction of a pixel), "terminator"
/// (a NURBS pixel lit at a grazing angle, |N·L| < 0.15, where interpolated normals and shadow
/// tests against triangles differ most), "nurbs" (other NURBS pixels), "other object" (floor:
/// shadows and reflections of the NURBS), "background".
struct Agreement {
    int pixels = 0, within = 0, hits = 0;
    std::map<std::string, int> causes;
    double Fraction() const { return pixels ? double(within) / pixels : 0.0; }
};

/// Renders with POV-Ray in dir and with nsc; false (and *error) when POV-Ray's image is missing.
bool Compare(const fs::path& dir, const std::string& name, const Pair& p, int width, int height,
             Agreement* out, std::string* error) {
    fs::path pov = dir / (name + ".pov"), png = dir / (name + ".png");
    std::ofstream(pov) << p.pov.str();
    std::string cmd = "cd '" + dir.string() + "' && povray +I" + pov.filename().string() + " +O" +
                      png.filename().string() + " +W" + std::to_string(width) + " +H" +
                      std::to_string(height) + " -A -D -V -GA +WT1 > /dev/null 2>&1";
    std::vector<unsigned char> ref;
    if (std::system(cmd.c_str()) != 0 || !ReadPng(png.string(), width, height, ref)) {
        *error = "povray failed on " + pov.string();
        return false;
    }
    Options o;
    o.width = width;
    o.height = height;
    o.threads = 2;
    o.wantAovs = true;
    Stats stats;
    Image img = Render(p.scene, o, &stats);
    // The default camera method is the seed map: it must have run, not clip in its place.
    if (stats.counters.count("seedmap.nomap")) {
        *error = name + ": the seed map was not built (" +
                 (stats.warnings.empty() ? std::string("no warning") : stats.warnings[0]) + ")";
        return false;
    }
    auto channel = [&](const char* n) -> const std::vector<float>& {
        for (const auto& [k, v] : img.aovs)
            if (k == n) return v;
        static const std::vector<float> none;
        return none;
    };
    const auto& id = channel("objectid");
    const auto& nx = channel("N.X");
    const auto& ny = channel("N.Y");
    const auto& nz = channel("N.Z");
    const auto& px = channel("P.X");
    const auto& py = channel("P.Y");
    const auto& pz = channel("P.Z");
    Agreement a;
    a.pixels = width * height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int i = y * width + x;
            a.hits += img.rgba[i * 4 + 3] > 0;
            int worst = 0;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(Encode(img.rgba[i * 4 + c]) - ref[i * 3 + c]));
            if (worst <= 4) {
                ++a.within;
                continue;
            }
            if (id.empty()) {
                ++a.causes["unclassified"];
                continue;
            }
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx >= 0 && qy >= 0 && qx < width && qy < height &&
                        id[qy * width + qx] != id[i])
                        edge = true;
                }
            const int object = int(id[i]);
            const bool nurbs =
                object >= 0 && object < int(p.scene.objects.size()) &&
                std::holds_alternative<scene::NurbsPatch>(p.scene.objects[object].shape);
            bool grazing = false;
            if (nurbs)
                for (const scene::Light& l : p.scene.lights) {
                    const glm::dvec3 n(nx[i], ny[i], nz[i]), q(px[i], py[i], pz[i]);
                    if (std::abs(glm::dot(glm::normalize(n), glm::normalize(l.position - q))) <
                        0.15)
                        grazing = true;
                }
            ++a.causes[edge         ? "edge"
                       : object < 0 ? "background"
                       : grazing    ? "terminator"
                       : nurbs      ? "nurbs"
                                    : "other object"];
        }
    *out = a;
    return true;
}

struct Named {
    const char* name;
    Pair (*make)();
    double minHits;  ///< the fraction of the frame nsc must hit (the scene is where it should be)
};

}  // namespace

TEST_CASE("nsc matches POV-Ray 3.7 on shared scenes (>= 99% of pixels within 4/255)",
          "[render][povray]") {
    // ctest runs this file only where POV-Ray and its examples are installed (ctest-requires
    // above); run by hand without them, the test fails rather than passing untested.
    REQUIRE(HavePovray());
    REQUIRE(TeapotPatches().size() == 32);
    fs::path dir = fs::temp_directory_path() / ("nsc_parity_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::vector<Named> scenes = {
        {"basic", BasicScene, 0.5},          {"glass", GlassScene, 0.5},
        {"csg_lights", CsgLightsScene, 0.5}, {"quadrics", QuadricScene, 0.5},
        {"lathes", LatheScene, 0.5},         {"patterns", PatternScene, 0.5}};
    // NURBS scenes that meet the aim (docs/methods.md has the figures of all of them).
    scenes.insert(scenes.end(), {{"teapot", TeapotScene, 0.1},
                                 {"teapot_floor", TeapotFloorScene, 0.5},
                                 {"teapot_reflect", TeapotReflectScene, 0.5}});
    scenes.insert(scenes.end(), {{"single_patch", SinglePatchScene, 0.05},
                                 {"phong_patches", PhongPatchesScene, 0.05}});
    for (const Named& n : scenes) {
        Pair p = n.make();
        Agreement a;
        std::string error;
        INFO(n.name);
        const bool compared = Compare(dir, n.name, p, kWidth, kHeight, &a, &error);
        INFO(error);
        REQUIRE(compared);
        INFO(n.name << ": " << 100 * a.Fraction() << "% within 4/255");
        CHECK(a.Fraction() >= 0.99);
        CHECK(a.hits > n.minHits * a.pixels);
    }
    fs::remove_all(dir);
}

// The figures of docs/methods.md: every NURBS scene at two sizes, mismatches by cause.
// Run: nsc_render_tests "[.povray-report]"  (hidden: it renders each scene four times).
TEST_CASE("agreement with POV-Ray 3.7 on NURBS scenes, by cause", "[.povray-report]") {
    REQUIRE(HavePovray());
    REQUIRE(TeapotPatches().size() == 32);
    fs::path dir = fs::temp_directory_path() / ("nsc_parity_report_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::vector<Named> scenes = {{"teapot", TeapotScene, 0.1},
                                       {"teapot_floor", TeapotFloorScene, 0.5},
                                       {"teapot_reflect", TeapotReflectScene, 0.5},
                                       {"single_patch", SinglePatchScene, 0.1},
                                       {"phong_patches", PhongPatchesScene, 0.1}};
    std::printf("POV-Ray bicubic_patch: type 1, flatness 0, u_steps = v_steps = steps\n");
    std::printf("%-16s %5s %9s %9s %10s  mismatches by cause\n", "scene", "steps", "size", "within",
                "hit");
    // steps 8: the finest practical; 6: the parity test's; 5: teapot.inc's own; 3: coarse.
    for (auto [steps, w, h] :
         {std::tuple{8, 160, 120}, std::tuple{8, 256, 192}, std::tuple{6, 160, 120},
          std::tuple{6, 256, 192}, std::tuple{5, 256, 192}, std::tuple{3, 256, 192}})
        for (const Named& n : scenes) {
            gPatchSteps = steps;
            Agreement a;
            std::string error;
            REQUIRE(Compare(dir, n.name, n.make(), w, h, &a, &error));
            CHECK(a.hits > n.minHits * a.pixels);
            std::printf("%-16s %5d %4dx%-4d %8.2f%% %9.1f%% ", n.name, steps, w, h,
                        100 * a.Fraction(), 100.0 * a.hits / a.pixels);
            for (const auto& [cause, count] : a.causes) std::printf(" %s %d", cause.c_str(), count);
            std::printf("\n");
            std::fflush(stdout);
        }
    gPatchSteps = kPatchSteps;
    if (std::getenv("NSC_PARITY_KEEP"))
        std::printf("scenes and POV-Ray images kept in %s\n", dir.c_str());
    else
        fs::remove_all(dir);
}
