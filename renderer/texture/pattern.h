// Patterns: where in pattern space each colour of a pigment goes.
//
// Design note. One table (pattern.cpp) maps every pattern kind of the scene description to its
// evaluator, so that pigments (and, as POV-Ray has them, normals and maps) ask the same place.
// Block patterns (checker with its two colours) answer which of their colours a point takes;
// every other pattern pigment gives the value of its pattern (pattern_value.h, the evaluator
// `function { pattern { } }` uses too) and reads its colour from the colour map.
#pragma once

#include <span>

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::texture {

/// Which colour (0, 1, ...) of a block pattern the pattern-space point p takes.
using BlockPatternFn = int (*)(const glm::dvec3& p);

/// The evaluator of `kind`; null for Solid and Pattern.
BlockPatternFn BlockPatternOf(scene::Pigment::Kind kind);

/// The colour of `map` at `value`, as POV-Ray's Search_Blend_Map and Compute_Pigment find it:
/// below the first entry the first colour, from the last on the last colour, between two
/// entries the linear mix of their five components (two equal values make a step; the value
/// equal to an entry's takes the first such entry). Entries are read in the order given,
/// values and colours in single precision as POV-Ray stores them. `map` must not be empty (an empty
/// pigment map is scene::DefaultColorMap).
scene::Color MapColor(std::span<const scene::ColorMapEntry> map, double value);

/// \brief Where a texture is evaluated: the point, and what the patterns and mappings that
/// depend on more than the point read (aoi and slope the normal and the ray, uv_mapping and
/// image maps the surface's (u,v)).
struct TexturePoint {
    glm::dvec3 world{0.0};                   ///< the world point
    glm::dvec3 normal{0.0, 1.0, 0.0};        ///< the unperturbed shading normal, world space, unit
    glm::dvec3 rayDirection{0.0, 0.0, 1.0};  ///< the incoming ray's direction, unit
    glm::dvec2 uv{0.0};                      ///< the surface's (u,v): exact on NURBS
    bool hasUv = false;                      ///< false where the shape has no (u,v)
    /// false at a bare point (eval_pigment, functions): normal and ray are not a surface's
    bool onSurface = false;
    /// global_settings' noise_generator (1, 2 or 3; POV-Ray's default 2), used by the
    /// patterns that name none.
    int noiseGenerator = 2;
    /// global_settings' number_of_waves, the wave sources of ripples and waves: the scene's
    /// while rendering, POV-Ray's default 10 while the scene is read (as POV-Ray sets them up).
    int waveCount = 10;
};

/// The value of `pattern` at pattern-space point p for the surface point `at`: the patterns
/// that read the normal and the ray (aoi) from `at`, the others PatternValue's.
double PatternValueAt(const scene::Pattern& pattern, const glm::dvec3& p, const TexturePoint& at);

/// The pigment's colour at `at`. Pure and thread-safe.
scene::Color EvaluatePigment(const scene::Pigment& pigment, const TexturePoint& at);

/// The pigment's colour at a world point alone (no normal, ray or (u,v)).
scene::Color EvaluatePigment(const scene::Pigment& pigment, const glm::dvec3& worldPoint,
                             int globalNoiseGenerator = 2);

/// Lets compiled functions read pigment functions' colours (`F(x, y, z).red`, function/vm.h):
/// the interpreter sits below this library, so this library hands it EvaluatePigment. Called
/// before a scene is parsed (render::MakeSceneQueries) and before it renders (the integrator).
void RegisterPigmentFunctions();

}  // namespace nsc::texture
