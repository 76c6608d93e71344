// The interpreter of compiled user functions (renderer/scene/function.h), run while a scene is
// parsed (F(1, 2, 3) in a #declare) and while it renders (isosurfaces, function patterns).
//
// Design note. One small library below both `lang` and the renderer: the language calls it to
// evaluate functions as POV-Ray's parser does, the renderer to shade and intersect, so a
// function gives the same value in both places. It depends on the scene description and the
// noise only; it allocates nothing per call when the program's stack fits the fixed buffer.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/function.h"

namespace nsc::function {

/// What a program may read besides its arguments: global_settings the internal functions use.
struct Context {
    int noiseGenerator = 2;  ///< global_settings { noise_generator N } (POV-Ray's default 2)
    /// While an internal function runs: its program's FunctionProgram::firstCall (Run sets it;
    /// null when the program has none, or when the evaluator is called directly, which then
    /// behaves as a function called for the first time).
    scene::FirstCallMemory* firstCall = nullptr;
};

/// How a program computes a pigment function's colour (`F(x, y, z).red`): the renderer's
/// pigment evaluator, which lives above this library and registers itself here (render::
/// MakeSceneQueries and the integrator do, before any program runs). Writes r, g, b, filter,
/// transmit; `noiseGenerator` is global_settings' for the patterns that name none.
using PigmentColour = void (*)(const scene::Pigment& pigment, const glm::dvec3& point,
                               int noiseGenerator, double rgbft[5]);
void RegisterPigmentColour(PigmentColour evaluate);
/// True once a pigment evaluator is registered.
bool HasPigmentColour();

/// The value of `program` for `args` (program.parameterCount of them).
double Run(const scene::FunctionProgram& program, const double* args, const Context& context);

/// A function pattern's program at a point: its x, y, z (POV-Ray's function pattern passes
/// no other arguments), the noise generator as global_settings gives it. The runner pigments
/// hand to texture::PatternValue.
double RunPatternFunction(const scene::FunctionProgram& program, const glm::dvec3& point,
                          int noiseGenerator);

/// The value of a MathFunction for its `count` arguments, as the scene language computes it.
double EvaluateMath(scene::MathFunction function, const double* args, int count);

}  // namespace nsc::function
