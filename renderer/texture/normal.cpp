#include "renderer/texture/normal.h"
#include "renderer/texture/blend_map.h"

#include <cmath>
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture {

namespace {

using Kind = scene::Normal::Kind;

struct NormalRow {
    Kind kind;
    normals::PerturbFn perturb;
};

// One row per scene::Normal::Kind that nsc draws.
constexpr NormalRow kNormals[] = {
    {Kind::Pattern, &normals::Generic}, {Kind::Bumps, &normals::Bumps},
    {Kind::Dents, &normals::Dents},     {Kind::Ripples, &normals::Ripples},
    {Kind::Waves, &normals::Waves},     {Kind::Wrinkles, &normals::Wrinkles},
    {Kind::Quilted, &normals::Quilted}, {Kind::Facets, &normals::Facets},
    {Kind::BumpMap, &normals::BumpMap},
};

normals::PerturbFn PerturbOf(Kind kind) {
    for (const NormalRow& row : kNormals)
        if (row.kind == kind) return row.perturb;
    return nullptr;
}

double F(double v) {
    return static_cast<double>(static_cast<float>(v));
}

glm::dvec3 Normalized(const glm::dvec3& v) {
    const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return length > 0.0 ? v / length : v;
}

// The pattern's frame: its point and its normal there. POV-Ray's Warp_Normal takes a normal
// into pattern space by the transpose of the pattern-to-world transform (and UnWarp_Normal back
// by the transpose of its inverse), normalising before and after unless no_bump_scale.
struct Frame {
    glm::dmat3 patternFromParent;  // linear part
    glm::dmat3 parentFromPattern;
    bool scaleBumps;

    glm::dvec3 Warp(glm::dvec3 n) const {
        if (scaleBumps) n = Normalized(n);
        n = glm::transpose(parentFromPattern) * n;
        return scaleBumps ? Normalized(n) : n;
    }
    glm::dvec3 Unwarp(glm::dvec3 n) const {
        if (scaleBumps) n = Normalized(n);
        n = glm::transpose(patternFromParent) * n;
        return scaleBumps ? Normalized(n) : n;
    }
};

// POV-Ray's Warp_EPoint: the transforms, then the turbulence warp (except for marble and
// wood, which fold their turbulence into their own formula).
glm::dvec3 WarpPoint(const scene::Normal& normal, const glm::dvec3& point) {
    const glm::dvec3 p = glm::dvec3(normal.patternFromWorld * glm::dvec4(point, 1.0));
    const scene::Pattern& pattern = normal.pattern;
    const bool folds =
        pattern.kind == scene::Pattern::Kind::Marble || pattern.kind == scene::Pattern::Kind::Wood;
    const bool special = normal.kind != Kind::Pattern;
    if (!pattern.hasTurbulence || (folds && !special)) return p;
    return p +
           VectorTurbulence(p, pattern.octaves, pattern.lambda, pattern.omega) * pattern.turbulence;
}

// POV-Ray's Perturb_Normal: `point` and `n` are in the space the normal is asked about (the
// world, or a normal_map's pattern space for its entries).
glm::dvec3 Perturb(const scene::Normal& normal, const glm::dvec3& point, glm::dvec3 n,
                   int globalGenerator) {
    const int generator =
        normal.pattern.noiseGenerator != 0 ? normal.pattern.noiseGenerator : globalGenerator;
    const glm::dmat3 patternFromParent(normal.patternFromWorld);
    const Frame frame{patternFromParent, glm::inverse(patternFromParent), !normal.noBumpScale};
    const glm::dvec3 p = WarpPoint(normal, point);
    if (!normal.normalMap.empty()) {
        // normal_map: the entries at and below the pattern's value, blended by where it lies
        // between them (as every map is searched, values in single precision).
        const std::span<const scene::NormalMapEntry> map(normal.normalMap);
        const double value = normals::WarpedPatternValue(normal.pattern, p, generator);
        const BlendPick pick = SearchBlendMap(map, value);
        const std::size_t prev = pick.prev, cur = pick.cur;
        glm::dvec3 np = frame.Warp(n);
        glm::dvec3 below = np;
        np = Perturb(*map[cur].normal, p, np, globalGenerator);
        if (prev != cur) {
            const double curWeight =
                (value - F(map[prev].value)) / (F(map[cur].value) - F(map[prev].value));
            below = Perturb(*map[prev].normal, p, below, globalGenerator);
            np = (1.0 - curWeight) * below + curWeight * np;
        }
        return Normalized(frame.Unwarp(np));
    }
    const normals::PerturbFn perturb = PerturbOf(normal.kind);
    if (!perturb) return n;
    glm::dvec3 np = frame.Warp(n);
    perturb(normal, p, generator, np);
    return frame.Unwarp(np);
}

bool Usable(const glm::dvec3& v) {
    const double length2 = v.x * v.x + v.y * v.y + v.z * v.z;
    return std::isfinite(length2) && length2 > 0.0;
}

}  // namespace

glm::dvec3 PerturbNormal(const scene::Normal& normal, const TexturePoint& at, glm::dvec3 n) {
    const glm::dvec3 tilted = Perturb(normal, at.world, n, at.noiseGenerator);
    // A tilt that cancels the normal, or a degenerate transform, leaves the surface's own.
    if (!Usable(tilted)) return n;
    const glm::dvec3 unit = Normalized(tilted);
    return Usable(unit) ? unit : n;
}

}  // namespace nsc::texture
