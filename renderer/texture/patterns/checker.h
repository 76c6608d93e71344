// POV-Ray's checker: unit cubes alternating between its two colours.
#pragma once

#include <glm/vec3.hpp>

namespace nsc::texture {

/// 0 or 1 by the parity of the unit cube holding p.
int CheckerBlock(const glm::dvec3& p);

}  // namespace nsc::texture
