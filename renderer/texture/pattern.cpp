#include "renderer/texture/pattern.h"

#include <glm/mat4x4.hpp>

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

}  // namespace

BlockPatternFn BlockPatternOf(scene::Pigment::Kind kind) {
    for (const BlockPatternRow& row : kBlockPatterns)
        if (row.kind == kind) return row.evaluate;
    return nullptr;
}

scene::Color EvaluatePigment(const scene::Pigment& pigment, const glm::dvec3& worldPoint) {
    const BlockPatternFn block = BlockPatternOf(pigment.kind);
    if (!block) return pigment.color1;
    const glm::dvec3 p = glm::dvec3(pigment.patternFromWorld * glm::dvec4(worldPoint, 1.0));
    return block(p) == 0 ? pigment.color1 : pigment.color2;
}

}  // namespace nsc::texture
