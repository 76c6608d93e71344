#include "renderer/texture/pattern.h"

#include <glm/mat4x4.hpp>

#include "renderer/function/vm.h"
#include "renderer/texture/pattern_value.h"
#include "renderer/texture/patterns/checker.h"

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

}  // namespace

BlockPatternFn BlockPatternOf(scene::Pigment::Kind kind) {
    for (const BlockPatternRow& row : kBlockPatterns)
        if (row.kind == kind) return row.evaluate;
    return nullptr;
}

scene::Color MapColor(std::span<const scene::ColorMapEntry> map, double value) {
    // Search_Blend_Map: the entry `cur` at or above the value, and `prev` below it.
    const std::size_t last = map.size() - 1;
    std::size_t prev = 0, cur = 0;
    if (value >= F(map[last].value)) {
        prev = cur = last;
    } else {
        while (value > F(map[cur].value)) prev = cur++;
    }
    if (value == F(map[cur].value)) prev = cur;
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

scene::Color EvaluatePigment(const scene::Pigment& pigment, const glm::dvec3& worldPoint,
                             int globalNoiseGenerator) {
    TexturePoint at;
    at.world = worldPoint;
    at.noiseGenerator = globalNoiseGenerator;
    return EvaluatePigment(pigment, at);
}

scene::Color EvaluatePigment(const scene::Pigment& pigment, const TexturePoint& at) {
    const glm::dvec3& worldPoint = at.world;
    const int globalNoiseGenerator = at.noiseGenerator;
    if (pigment.kind == scene::Pigment::Kind::Solid) return pigment.color1;
    const glm::dvec3 p = glm::dvec3(pigment.patternFromWorld * glm::dvec4(worldPoint, 1.0));
    if (pigment.kind == scene::Pigment::Kind::Pattern) {
        const double value =
            PatternValue(pigment.pattern, p, globalNoiseGenerator, &function::RunPatternFunction);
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
