#include "renderer/texture/normal.h"
#include "renderer/texture/blend_map.h"

#include <cmath>
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "renderer/function/vm.h"
#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"
#include "renderer/texture/pattern_value.h"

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

// POV-Ray's Warp_EPoint: the point through the normal's whole warp list, once, at the centre
// the samples are taken around: the transforms, the warps, then the turbulence warp (except for
// marble and wood on the generic path, which fold their turbulence into their own formula).
glm::dvec3 WarpPoint(const scene::Normal& normal, const glm::dvec3& point) {
    return PatternSpacePoint(normal.pattern,
                             glm::dvec3(normal.patternFromWorld * glm::dvec4(point, 1.0)));
}

// The linear map POV-Ray's Warp_Normal takes a normal through: every transform in the warp
// list (the other warps do not turn normals), in the order they act on the point.
glm::dmat3 PatternFromParent(const scene::Normal& normal) {
    glm::dmat3 m =
        glm::dmat3(normal.pattern.patternFromPoint) * glm::dmat3(normal.patternFromWorld);
    for (const scene::Warp& warp : normal.pattern.warps)
        if (warp.kind == scene::Warp::Kind::Transform) m = glm::dmat3(warp.transform) * m;
    return m;
}

// The pattern's value at a sample around the warped centre: pigment_pattern reads the surface
// point (its pigment may be aoi, slope or uv-mapped), the others the point alone.
double SampleValue(const scene::Pattern& sample, const glm::dvec3& q, const TexturePoint& at,
                   int generator) {
    if (sample.kind == scene::Pattern::Kind::PigmentPattern) return PatternValueAt(sample, q, at);
    return PatternValue(sample, q, generator, &function::RunPatternFunction);
}

// POV-Ray's Perturb_Normal: `point` and `n` are in the space the normal is asked about (the
// world, or a normal_map's pattern space for its entries); `at` is the surface point.
glm::dvec3 Perturb(const scene::Normal& normal, const glm::dvec3& point, glm::dvec3 n,
                   const TexturePoint& at) {
    const int generator =
        normal.pattern.noiseGenerator != 0 ? normal.pattern.noiseGenerator : at.noiseGenerator;
    const glm::dmat3 patternFromParent = PatternFromParent(normal);
    const Frame frame{patternFromParent, glm::inverse(patternFromParent), !normal.noBumpScale};
    const glm::dvec3 p = WarpPoint(normal, point);
    if (normal.kind == Kind::Average) {
        // average: each entry tilts the same warped normal; their weighted mean, the weights
        // and their sum in single precision as POV-Ray's ComputeAverage keeps them.
        const glm::dvec3 warped = frame.Warp(n);
        glm::dvec3 sum(0.0);
        float total = 0.0f;
        for (const scene::NormalMapEntry& entry : normal.normalMap) {
            const float weight = static_cast<float>(entry.value);
            sum += static_cast<double>(weight) * Perturb(*entry.normal, p, warped, at);
            total += weight;
        }
        return frame.Unwarp(sum / static_cast<double>(total));
    }
    if (!normal.normalMap.empty()) {
        // normal_map: the entries at and below the pattern's value, blended by where it lies
        // between them (as every map is searched, values in single precision).
        const std::span<const scene::NormalMapEntry> map(normal.normalMap);
        const double value = SampleValue(normals::SamplePattern(normal.pattern), p, at, generator);
        const BlendPick pick = SearchBlendMap(map, value);
        const std::size_t prev = pick.prev, cur = pick.cur;
        glm::dvec3 np = frame.Warp(n);
        glm::dvec3 below = np;
        np = Perturb(*map[cur].normal, p, np, at);
        if (prev != cur) {
            const double curWeight =
                (value - F(map[prev].value)) / (F(map[cur].value) - F(map[prev].value));
            below = Perturb(*map[prev].normal, p, below, at);
            np = (1.0 - curWeight) * below + curWeight * np;
        }
        return Normalized(frame.Unwarp(np));
    }
    if (normal.kind == Kind::Pattern &&
        normal.pattern.kind == scene::Pattern::Kind::PigmentPattern) {
        const scene::Pattern sample = normals::SamplePattern(normal.pattern);
        glm::dvec3 np = frame.Warp(n);
        normals::GenericSampled(
            normal, p, [&](const glm::dvec3& q) { return SampleValue(sample, q, at, generator); },
            np);
        return frame.Unwarp(np);
    }
    const normals::PerturbFn perturb = PerturbOf(normal.kind);
    if (!perturb) return n;
    glm::dvec3 np = frame.Warp(n);
    perturb(normal, p, normals::NormalNoise{generator, at.waveCount}, np);
    return frame.Unwarp(np);
}

bool Usable(const glm::dvec3& v) {
    const double length2 = v.x * v.x + v.y * v.y + v.z * v.z;
    return std::isfinite(length2) && length2 > 0.0;
}

}  // namespace

glm::dvec3 PerturbNormal(const scene::Normal& normal, const TexturePoint& at, glm::dvec3 n) {
    const glm::dvec3 tilted = Perturb(normal, at.world, n, at);
    // A tilt that cancels the normal, or a degenerate transform, leaves the surface's own.
    if (!Usable(tilted)) return n;
    const glm::dvec3 unit = Normalized(tilted);
    return Usable(unit) ? unit : n;
}

}  // namespace nsc::texture
