// The value of a pattern at a point, as POV-Ray computes it: the one place pigments, normals,
// maps and `function { pattern { ... } }` ask (renderer/scene/pattern.h says what a pattern
// holds). Pure and thread-safe; built into nsc_patterns, which the function interpreter links.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/pattern.h"

namespace nsc::texture {

/// The pattern's value in [0, 1] at `point` (before patternFromPoint), with the wave shape,
/// frequency and phase applied; `globalNoiseGenerator` is global_settings' noise_generator,
/// used when the pattern names none.
/// The point the pattern's formula reads: `point` taken through patternFromPoint, displaced
/// by the turbulence (but for marble and wood, whose formula folds it in) and held to POV-Ray's
/// coordinate limit. The entries of a pigment_map or texture_map are evaluated here, as
/// POV-Ray hands them its warped point.
glm::dvec3 PatternSpacePoint(const scene::Pattern& pattern, const glm::dvec3& point);

/// Step 5 alone (frequency, phase, wave) on a raw value: for the patterns whose raw value
/// needs more than the point (aoi, texture::PatternValueAt).
double ShapedValue(const scene::Pattern& pattern, double raw);

double PatternValue(const scene::Pattern& pattern, const glm::dvec3& point,
                    int globalNoiseGenerator);

/// What runs a function pattern's program at a point (renderer/function/vm.h's
/// RunPatternFunction): the interpreter links this library, not the other way round, so the
/// callers that can run functions hand it in. Pure: no state.
using FunctionRunner = double (*)(const scene::FunctionProgram& program, const glm::dvec3& point,
                                  int noiseGenerator);

/// As above, the function pattern run by `runFunction` (without one it is 0).
double PatternValue(const scene::Pattern& pattern, const glm::dvec3& point,
                    int globalNoiseGenerator, FunctionRunner runFunction);

}  // namespace nsc::texture
