#include "renderer/texture/pattern.h"

#include <glm/mat4x4.hpp>

#include "renderer/function/vm.h"
#include "renderer/scene/description.h"
#include "renderer/texture/blend_map.h"
#include "renderer/texture/image_map.h"
#include "renderer/texture/pattern_value.h"
#include "renderer/texture/patterns/aoi.h"
#include "renderer/texture/patterns/checker.h"
#include "renderer/texture/patterns/slope.h"
#include "renderer/texture/patterns/values.h"
#include "renderer/texture/uv_mapping.h"

namespace nsc::texture {

namespace {

struct BlockPatternRow {
    scene::Pigment::Kind kind;
    BlockPatternFn evaluate;
};

// One row per block pattern of scene::kPigmentPatterns.
constexpr BlockPatternRow kBlockPatterns[] = {
    {scene::Pigment::Kind::Checker, &CheckerBlock},
};

float F(double x) {
    return static_cast<float>(x);
}

// POV-Ray's Blend of two colours: weight * colour summed in its single-precision channels.
scene::Color Blend(const scene::Color& a, double wa, const scene::Color& b, double wb) {
    auto mix = [wa, wb](double x, double y) {
        return static_cast<double>(F(F(x) * F(wa)) + F(F(y) * F(wb)));
    };
    return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.filter, b.filter),
            mix(a.transmit, b.transmit)};
}

// A pigment_map (or block pattern of pigments) at pattern-space point p: the entry pigments
// at the warped point, mixed by the map (POV-Ray's PigmentBlendMap::Compute), or their
// weighted mean for `average` (ComputeAverage: the weights summed in single precision).
scene::Color EvaluatePigmentMap(const scene::Pigment& pigment, const glm::dvec3& p,
                                const TexturePoint& at) {
    const std::span<const scene::PigmentMapEntry> map(pigment.pigmentMap);
    TexturePoint sub = at;
    sub.world = PatternSpacePoint(pigment.pattern, p);
    if (pigment.average) {
        float total = 0.0f;
        double sum[5] = {0, 0, 0, 0, 0};
        for (const scene::PigmentMapEntry& e : map) {
            const scene::Color c = EvaluatePigment(*e.pigment, sub);
            const float w = F(e.value);
            const double ch[5] = {c.r, c.g, c.b, c.filter, c.transmit};
            for (int i = 0; i < 5; ++i) sum[i] = F(sum[i] + F(w * F(ch[i])));
            total += w;
        }
        if (total == 0.0f) return {};  // weights summing to 0: black, never a NaN
        for (double& v : sum) v = F(v / total);
        return {sum[0], sum[1], sum[2], sum[3], sum[4]};
    }
    const double value = PatternValueAt(pigment.pattern, p, at);
    const BlendPick pick = SearchBlendMap(map, value);
    const scene::Color cur = EvaluatePigment(*map[pick.cur].pigment, sub);
    if (pick.prev == pick.cur) return cur;
    const scene::Color prev = EvaluatePigment(*map[pick.prev].pigment, sub);
    return Blend(prev, pick.prevWeight, cur, pick.curWeight);
}

}  // namespace

BlockPatternFn BlockPatternOf(scene::Pigment::Kind kind) {
    for (const BlockPatternRow& row : kBlockPatterns)
        if (row.kind == kind) return row.evaluate;
    return nullptr;
}

scene::Color MapColor(std::span<const scene::ColorMapEntry> map, double value) {
    // Search_Blend_Map: the entry `cur` at or above the value, and `prev` below it.
    const BlendPick pick = SearchBlendMap(map, value);
    const std::size_t prev = pick.prev, cur = pick.cur;
    const scene::Color& c = map[cur].color;
    if (prev == cur) return {F(c.r), F(c.g), F(c.b), F(c.filter), F(c.transmit)};
    // Compute_Pigment's mix, in POV-Ray's single-precision colour arithmetic.
    const scene::Color& t = map[prev].color;
    const double fraction = (value - F(map[prev].value)) / (F(map[cur].value) - F(map[prev].value));
    auto mix = [fraction](double from, double to) {
        const float d = F(to) - F(from);
        return static_cast<double>(F(from) + F(fraction * d));
    };
    return {mix(t.r, c.r), mix(t.g, c.g), mix(t.b, c.b), mix(t.filter, c.filter),
            mix(t.transmit, c.transmit)};
}

double PatternValueAt(const scene::Pattern& pattern, const glm::dvec3& p, const TexturePoint& at) {
    // Off a surface (eval_pigment, a function of a pigment) POV-Ray's aoi and slope are worth
    // 0, which the frequency step still moves (phase 0.3 gives 0.3).
    if (pattern.kind == scene::Pattern::Kind::Aoi)
        return ShapedValue(pattern, at.onSurface ? AoiValue(at.normal, at.rayDirection) : 0.0);
    if (pattern.kind == scene::Pattern::Kind::Slope)
        return ShapedValue(
            pattern, at.onSurface
                         ? SlopeValue(pattern, at.normal, PatternSpacePoint(pattern, p), at.world)
                         : 0.0);
    if (pattern.kind == scene::Pattern::Kind::PigmentPattern) {
        // The pigment at the pattern's warped point, its greyscale (POV-Ray's weights;
        // filter and transmit not counted, nothing clamped: the frequency wraps it).
        if (!pattern.pigment) return 0.0;
        TexturePoint sub = at;
        sub.world = PatternSpacePoint(pattern, p);
        const scene::Color c = EvaluatePigment(*pattern.pigment, sub);
        // POV-Ray's greyscale of a colour is itself a single-precision value.
        return ShapedValue(pattern, F(scene::Greyscale(F(c.r), F(c.g), F(c.b))));
    }
    if (at.waveCount != patterns::kDefaultWaveCount &&
        (pattern.kind == scene::Pattern::Kind::Ripples ||
         pattern.kind == scene::Pattern::Kind::Waves)) {
        // The render's number_of_waves: the same steps as PatternValue's, the sum over more or
        // fewer sources.
        const glm::dvec3 q = PatternSpacePoint(pattern, p);
        const double frequency = F(pattern.frequency), phase = F(pattern.phase);
        return ShapedValue(pattern, pattern.kind == scene::Pattern::Kind::Ripples
                                        ? patterns::RipplesValue(q, frequency, phase, at.waveCount)
                                        : patterns::WavesValue(q, frequency, phase, at.waveCount));
    }
    return PatternValue(pattern, p, at.noiseGenerator, &function::RunPatternFunction);
}

scene::Color EvaluatePigment(const scene::Pigment& pigment, const glm::dvec3& worldPoint,
                             int globalNoiseGenerator) {
    TexturePoint at;
    at.world = worldPoint;
    at.noiseGenerator = globalNoiseGenerator;
    return EvaluatePigment(pigment, at);
}

void RegisterPigmentFunctions() {
    function::RegisterPigmentColour([](const scene::Pigment& pigment, const glm::dvec3& point,
                                       int noiseGenerator, double rgbft[5]) {
        const scene::Color c = EvaluatePigment(pigment, point, noiseGenerator);
        rgbft[0] = c.r;
        rgbft[1] = c.g;
        rgbft[2] = c.b;
        rgbft[3] = c.filter;
        rgbft[4] = c.transmit;
    });
}

scene::Color EvaluatePigment(const scene::Pigment& pigment, const TexturePoint& at) {
    if (pigment.kind == scene::Pigment::Kind::Solid) return pigment.color1;
    const glm::dvec3 p = PatternSpacePoint(pigment, at);
    if (pigment.kind == scene::Pigment::Kind::ImageMap) return ImageMapColor(pigment.image, p);
    if (pigment.kind == scene::Pigment::Kind::ImagePattern)
        return MapColor(pigment.colorMap.empty()
                            ? std::span<const scene::ColorMapEntry>(scene::kGrayMap)
                            : std::span<const scene::ColorMapEntry>(pigment.colorMap),
                        ImagePatternValue(pigment.image, p));
    if (pigment.kind == scene::Pigment::Kind::Pattern && !pigment.pigmentMap.empty())
        return EvaluatePigmentMap(pigment, p, at);
    if (pigment.kind == scene::Pigment::Kind::Pattern) {
        const double value = PatternValueAt(pigment.pattern, p, at);
        return MapColor(pigment.colorMap.empty()
                            ? scene::DefaultColorMap(pigment.pattern)
                            : std::span<const scene::ColorMapEntry>(pigment.colorMap),
                        value);
    }
    const BlockPatternFn block = BlockPatternOf(pigment.kind);
    if (!block) return pigment.color1;
    return block(p) == 0 ? pigment.color1 : pigment.color2;
}

}  // namespace nsc::texture
