// Patterns: where in pattern space each colour of a pigment goes.
//
// Design note. One table (pattern.cpp) maps every pattern kind of the scene description to its
// evaluator, one file per pattern in patterns/, so that pigments (and, as POV-Ray has them,
// normals and maps) ask the same place. Block patterns (checker, ...) answer which of their
// colours a point takes; the continuous patterns with their maps are to join the same table.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::texture {

/// Which colour (0, 1, ...) of a block pattern the pattern-space point p takes.
using BlockPatternFn = int (*)(const glm::dvec3& p);

/// The evaluator of `kind`; null for Solid.
BlockPatternFn BlockPatternOf(scene::Pigment::Kind kind);

/// The pigment's colour at a world point.
scene::Color EvaluatePigment(const scene::Pigment& pigment, const glm::dvec3& worldPoint);

}  // namespace nsc::texture
