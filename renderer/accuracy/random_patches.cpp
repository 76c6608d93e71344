// Generated random rational NURBS cases (see random_patches.h).
//
// The sheet's control polygon zig-zags in x in groups of three points while it steps along z
// (the camera's depth): a degree-5 spline averages about six control points, so groups of three
// are the shortest run whose legs survive the smoothing, and each leg is one more crossing of a
// ray looking along z. The fold does the same in y across v, placed by a random rigid motion so
// that it cuts through the sheet. Noise on every coordinate and the log-uniform weights keep the
// cases from having any symmetry a method could be tuned to.
#include "renderer/accuracy/random_patches.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace nsc::accuracy {

std::uint64_t SeededRandom::Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double SeededRandom::Uniform() {
    return double(Next() >> 11) * 0x1.0p-53;
}

double SeededRandom::Uniform(double lo, double hi) {
    return lo + (hi - lo) * Uniform();
}

double SeededRandom::LogUniform(double lo, double hi) {
    return std::exp(Uniform(std::log(lo), std::log(hi)));
}

int SeededRandom::Int(int lo, int hi) {
    return lo + int(Next() % std::uint64_t(hi - lo + 1));
}

namespace {

/// Clamped knots of `count` points of `order` with interior knots drawn uniformly, at least
/// `gap` apart (so every span is a real piece) and not evenly spaced.
std::vector<double> RandomKnots(SeededRandom& rng, int order, int count) {
    const int interior = count - order;
    std::vector<double> inner;
    const double gap = 0.5 / double(interior + 1);
    for (int attempt = 0; attempt < 1000; ++attempt) {
        inner.clear();
        for (int i = 0; i < interior; ++i) inner.push_back(rng.Uniform(0.02, 0.98));
        std::sort(inner.begin(), inner.end());
        bool ok = true;
        double prev = 0;
        for (double k : inner) ok = ok && k - prev >= gap, prev = k;
        if (ok && 1.0 - prev >= gap) break;
    }
    std::vector<double> knots(order, 0.0);
    knots.insert(knots.end(), inner.begin(), inner.end());
    knots.insert(knots.end(), order, 1.0);
    return knots;
}

/// +1 or -1 in runs of three: the zig-zag of the folds.
double Zigzag(int i) {
    return (i / 3) % 2 == 0 ? 1.0 : -1.0;
}

scene::NurbsPatch RandomSurface(SeededRandom& rng, const RandomCaseOptions& options,
                                bool foldAlongU) {
    scene::NurbsPatch p;
    const int degreeU = rng.Int(options.minDegree, options.maxDegree);
    const int degreeV = rng.Int(options.minDegree, options.maxDegree);
    p.orderU = degreeU + 1, p.orderV = degreeV + 1;
    // The folding direction gets enough points for three legs or more; the other a few spans.
    p.countU = p.orderU + (foldAlongU ? rng.Int(4, 5) : rng.Int(2, 3));
    p.countV = p.orderV + (foldAlongU ? rng.Int(2, 3) : rng.Int(4, 5));
    p.knotsU = RandomKnots(rng, p.orderU, p.countU);
    p.knotsV = RandomKnots(rng, p.orderV, p.countV);
    const double amplitude = rng.Uniform(1.2, 1.8);
    for (int j = 0; j < p.countV; ++j)
        for (int i = 0; i < p.countU; ++i) {
            const double a = double(i) / double(p.countU - 1), b = double(j) / double(p.countV - 1);
            glm::dvec3 q;
            if (foldAlongU)  // legs in x, stacked in z, extruded along y
                q = {amplitude * Zigzag(i), -1.3 + 2.6 * b, -1.0 + 2.0 * a};
            else  // legs in y, stacked in z, extruded along x
                q = {-1.3 + 2.6 * a, amplitude * Zigzag(j), -1.0 + 2.0 * b};
            for (int c = 0; c < 3; ++c) q[c] += rng.Uniform(-0.2, 0.2);
            const double w = rng.LogUniform(options.minWeight, options.maxWeight);
            p.points.emplace_back(q, w);
        }
    p.uRange = {0, 1}, p.vRange = {0, 1};
    return p;
}

scene::Object Place(scene::NurbsPatch patch, const glm::dmat4& worldFromObject,
                    const scene::Color& colour) {
    scene::Object o;
    o.shape = std::move(patch);
    o.worldFromObject = worldFromObject;
    o.texture.pigment.color1 = colour;
    return o;
}

}  // namespace

std::string RandomCaseName(std::uint64_t seed) {
    return "random_rational_" + std::to_string(seed);
}

scene::Description RandomRationalCase(std::uint64_t seed, const RandomCaseOptions& options) {
    // Mixing the seed keeps neighbouring seeds' streams unrelated.
    SeededRandom rng(seed * 0xd1342543de82ef95ULL + 0x2545f4914f6cdd1dULL);
    scene::Description d;
    const scene::Color colours[] = {{0.8, 0.35, 0.2}, {0.25, 0.6, 0.85}, {0.5, 0.8, 0.3}};
    for (int s = 0; s < std::max(1, options.surfaces); ++s) {
        const bool sheet = s == 0;
        scene::NurbsPatch patch = RandomSurface(rng, options, sheet);
        glm::dmat4 m(1.0);
        if (!sheet) {  // a rigid motion so the fold cuts the sheet at no special angle
            m = glm::translate(
                m, {rng.Uniform(-0.4, 0.4), rng.Uniform(-0.4, 0.4), rng.Uniform(-0.3, 0.3)});
            m = glm::rotate(m, rng.Uniform(-0.5, 0.5), glm::dvec3(0, 0, 1));
            m = glm::rotate(m, rng.Uniform(-0.4, 0.4), glm::dvec3(0, 1, 0));
            m = glm::rotate(m, rng.Uniform(-0.4, 0.4), glm::dvec3(1, 0, 0));
        }
        d.objects.push_back(Place(std::move(patch), m, colours[s % 3]));
    }
    // Looking along +z (the folds' depth) from a little off the axis, 40 degrees wide.
    scene::Camera& c = d.camera;
    c.kind = scene::Camera::Kind::Perspective;
    c.location = {rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), -6.5};
    const glm::dvec3 lookAt(0, 0, 0);
    const glm::dvec3 forward = glm::normalize(lookAt - c.location);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), forward));
    const glm::dvec3 up = glm::cross(forward, right);
    c.angle = 40;
    c.right = right;  // square images: the suite's default
    c.up = up;
    c.direction = forward * (0.5 / std::tan(0.5 * c.angle * M_PI / 180.0));
    scene::Light light;
    light.position = {-3, 5, -6};
    d.lights.push_back(light);
    return d;
}

namespace {

std::string Num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string Vec(const glm::dvec3& v) {
    return "<" + Num(v.x) + ", " + Num(v.y) + ", " + Num(v.z) + ">";
}

}  // namespace

std::string RandomCaseScene(const scene::Description& scene, const std::string& title) {
    std::ostringstream f;
    f << "// " << title
      << ": a generated random rational stability case (renderer/accuracy/random_patches.h).\n"
         "// Written by nsc bench --stability --random; the suite renders it from the generator,\n"
         "// not from this file. Square images: the camera's right vector assumes width = height.\n"
         "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n\n";
    const scene::Camera& c = scene.camera;
    f << "camera {\n  perspective\n  location " << Vec(c.location) << "\n  direction "
      << Vec(c.direction) << "\n  right " << Vec(c.right) << "\n  up " << Vec(c.up) << "\n}\n";
    for (const scene::Light& l : scene.lights)
        f << "light_source { " << Vec(l.position) << " color rgb <" << Num(l.color.r) << ", "
          << Num(l.color.g) << ", " << Num(l.color.b) << "> }\n";
    for (const scene::Object& o : scene.objects) {
        const auto* p = std::get_if<scene::NurbsPatch>(&o.shape);
        if (!p) continue;
        f << "\nnurbs_patch {\n  order <" << p->orderU << ", " << p->orderV << ">\n  size <"
          << p->countU << ", " << p->countV << ">\n";
        auto knots = [&](const char* name, const std::vector<double>& k) {
            f << "  " << name << " {";
            for (size_t i = 0; i < k.size(); ++i) f << (i ? ", " : " ") << Num(k[i]);
            f << " }\n";
        };
        knots("u_knots", p->knotsU);
        knots("v_knots", p->knotsV);
        f << "  points {\n";
        for (const glm::dvec4& q : p->points)
            f << "    <" << Num(q.x) << ", " << Num(q.y) << ", " << Num(q.z) << ", " << Num(q.w)
              << ">\n";
        f << "  }\n  pigment { color rgb <" << Num(o.texture.pigment.color1.r) << ", "
          << Num(o.texture.pigment.color1.g) << ", " << Num(o.texture.pigment.color1.b) << "> }\n";
        const glm::dmat4& m = o.worldFromObject;
        if (m != glm::dmat4(1.0)) {
            // POV-Ray's matrix: the 3 x 3 part row by row as it multiplies a row vector, then
            // the translation.
            f << "  matrix <";
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 3; ++row)
                    f << ((col || row) ? ", " : "") << Num(m[col][row]);
            f << ">\n";
        }
        f << "}\n";
    }
    return f.str();
}

}  // namespace nsc::accuracy
