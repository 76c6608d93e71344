#include "renderer/texture/pattern_value.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "renderer/texture/noise.h"

namespace nsc::texture {

// The noise patterns alone, without turbulence or wave shaping: the rest of POV-Ray's
// patterns are evaluated by their own files as they are written (docs/patterns.md lists them).
double PatternValue(const scene::Pattern& pattern, const glm::dvec3& point,
                    int globalNoiseGenerator) {
    const glm::dvec3 p = glm::dvec3(pattern.patternFromPoint * glm::dvec4(point, 1.0));
    const int number = pattern.noiseGenerator != 0 ? pattern.noiseGenerator : globalNoiseGenerator;
    switch (pattern.kind) {
        case scene::Pattern::Kind::Bozo:
        case scene::Pattern::Kind::Spotted:
        case scene::Pattern::Kind::Bumps:
            return Noise(p, NoiseGeneratorFromNumber(number));
        default:
            return 0.0;
    }
}

bool PatternKindEvaluated(scene::Pattern::Kind kind) {
    return kind == scene::Pattern::Kind::Bozo || kind == scene::Pattern::Kind::Spotted ||
           kind == scene::Pattern::Kind::Bumps;
}

}  // namespace nsc::texture
