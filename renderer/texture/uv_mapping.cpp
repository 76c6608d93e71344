#include "renderer/texture/uv_mapping.h"

#include <glm/mat4x4.hpp>

namespace nsc::texture {

glm::dvec3 PatternSpacePoint(const scene::Pigment& pigment, const TexturePoint& at) {
    const glm::dvec3 source = pigment.uvMapping ? glm::dvec3(at.uv, 0.0) : at.world;
    return glm::dvec3(pigment.patternFromWorld * glm::dvec4(source, 1.0));
}

}  // namespace nsc::texture
