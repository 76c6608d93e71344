// object { O }: 1 inside the object, 0 outside, as POV-Ray's object pattern; whether a point is
// inside is the scene's own answer (scene::PatternObject), asked at the pattern-space point.
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double ObjectValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    return pattern.object && pattern.object->inside && pattern.object->inside(p) ? 1.0 : 0.0;
}

}  // namespace nsc::texture::patterns
