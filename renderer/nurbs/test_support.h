// Test-only helpers shared by the kernel's and the methods' unit tests: seeded random NURBS
// surfaces and the Newell teaset loader. Header-only so it adds nothing to nsc_render.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "renderer/nurbs/surface.h"
#include "renderer/scene/description.h"

namespace nsc::nurbs::testing {

/// Random non-decreasing knots: `count + order` values, ends clamped when `clamped`, interior
/// gaps random (some repeated up to multiplicity order-1), on [lo, hi].
inline std::vector<double> RandomKnots(std::mt19937_64& rng, int count, int order, bool clamped,
                                       double lo = 0, double hi = 1) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const int m = count + order;
    std::vector<double> k(m);
    if (clamped) {
        const int interior = count - order;
        std::vector<double> in;
        while (int(in.size()) < interior) {
            const double x = lo + (hi - lo) * (0.02 + 0.96 * uni(rng));
            int mult = uni(rng) < 0.2 ? 1 + int(uni(rng) * (order - 1)) : 1;
            for (int r = 0; r < mult && int(in.size()) < interior; ++r) in.push_back(x);
        }
        std::sort(in.begin(), in.end());
        for (int i = 0; i < order; ++i) k[i] = lo, k[m - 1 - i] = hi;
        for (int i = 0; i < interior; ++i) k[order + i] = in[i];
    } else {
        double x = lo;
        for (int i = 0; i < m; ++i) {
            k[i] = x;
            x += (hi - lo) / m * (0.2 + 1.6 * uni(rng));
        }
    }
    return k;
}

/// A random surface: points in [-1,1]^3, weights log-uniform in [wMin, wMax] (1 when wMin ==
/// wMax == 1).
inline Surface RandomSurface(std::mt19937_64& rng, int orderU, int orderV, int countU, int countV,
                             bool clamped = true, double wMin = 0.01, double wMax = 100) {
    std::uniform_real_distribution<double> uni(-1.0, 1.0), lw(std::log(wMin), std::log(wMax));
    std::vector<glm::dvec4> pts(std::size_t(countU) * countV);
    for (auto& p : pts) {
        p = glm::dvec4(uni(rng), uni(rng), uni(rng), 1.0);
        p.w = wMin == wMax ? wMin : std::exp(lw(rng));
    }
    auto ku = RandomKnots(rng, countU, orderU, clamped, -0.5, 1.7);
    auto kv = RandomKnots(rng, countV, orderV, clamped, 0.0, 3.0);
    return Surface(orderU, orderV, countU, countV, ku, kv, pts);
}

/// \brief The Newell teaset as bicubic Bézier patches (Martin Newell, University of Utah).
///
/// Format (tests/data/teaset/SOURCE.md): patch count, 16 one-based indices per patch (row by
/// row, corners 1, 4, 13, 16), vertex count, "x,y,z" per line. Patch index i of a row is u.
inline std::vector<Surface> LoadTeaset(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : text)
        if (c == ',') c = ' ';
    std::istringstream is(text);
    int np = 0;
    is >> np;
    std::vector<std::array<int, 16>> patches(np);
    for (auto& p : patches)
        for (int& i : p) is >> i;
    int nv = 0;
    is >> nv;
    std::vector<glm::dvec3> verts(nv);
    for (auto& v : verts) is >> v.x >> v.y >> v.z;
    if (!is) throw std::runtime_error("bad teaset file " + path);
    std::vector<Surface> out;
    for (const auto& p : patches) {
        std::vector<glm::dvec4> pts(16);
        for (int k = 0; k < 16; ++k) pts[k] = glm::dvec4(verts.at(p[k] - 1), 1.0);
        out.emplace_back(4, 4, 4, 4, std::vector<double>{}, std::vector<double>{}, pts);
    }
    return out;
}

/// A bicubic Bézier patch over [-1, 1]^2 in the plane z = `z`, its four inner control points
/// moved to z = `innerZ`: a smooth bump (towards the camera when innerZ < z) with a silhouette.
inline scene::NurbsPatch BumpPatch(double z, double innerZ) {
    scene::NurbsPatch patch;
    patch.knotsU = {0, 0, 0, 0, 1, 1, 1, 1};
    patch.knotsV = patch.knotsU;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
            patch.points.push_back({-1 + 2.0 * i / 3, -1 + 2.0 * j / 3, inner ? innerZ : z, 1});
        }
    return patch;
}

/// A file of the repository's test data (tests/data/), e.g. "teaset/teapot.txt".
inline std::string TestData(const std::string& rel) {
#ifdef NSC_TEST_DATA_DIR
    return std::string(NSC_TEST_DATA_DIR) + "/" + rel;
#else
    return "tests/data/" + rel;
#endif
}

}  // namespace nsc::nurbs::testing
