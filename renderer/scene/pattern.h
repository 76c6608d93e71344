// Patterns as data: what `pattern { gradient x scale 2 turbulence 0.3 }` says, resolved.
//
// Design note. A pattern maps a point to a number in [0, 1]; pigments, normals, maps and
// `function { pattern { ... } }` all read it through the one evaluator
// (renderer/texture/pattern_value.h), so a pattern's value is the same wherever a scene uses
// it, and equal to POV-Ray's. Everything is resolved here: the transforms are one matrix, the
// turbulence is its numbers, the wave shape is an enum; the evaluator keeps no state.
#pragma once

#include <memory>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace nsc::scene {

struct Pigment;  // description.h: pigment_pattern holds one

struct Pattern {
    /// POV-Ray's continuous patterns (and the block patterns' values: checker 0/1, hexagon
    /// 0/1/2, brick 0/1), by their keyword.
    enum class Kind {
        Agate,
        Boxed,
        Bozo,
        Brick,
        Bumps,
        Checker,
        Cylindrical,
        Dents,
        Gradient,
        Granite,
        Hexagon,
        Leopard,
        Marble,
        Onion,
        Planar,
        Radial,
        Ripples,
        Spherical,
        Spiral1,
        Spiral2,
        Spotted,
        Waves,
        Wood,
        Wrinkles,
        /// The angle between the surface normal and the ray (texture::PatternValueAt); 0
        /// where there is no surface (functions), as POV-Ray.
        Aoi,
        /// The surface normal's slope against slopeDirection (texture::PatternValueAt); 0
        /// where there is no surface.
        Slope,
        /// pigment_pattern { }: the greyscale of `pigment` at the point
        /// (texture::PatternValueAt); 0 in functions, which have no pigments.
        PigmentPattern,
    };
    /// How the value is shaped after the pattern computes it (POV-Ray's wave types).
    enum class Wave { Ramp, Triangle, Sine, Scallop, Cubic, Poly };

    Kind kind = Kind::Bozo;
    glm::dvec3 gradient{1, 0, 0};  ///< gradient's direction
    double agateTurbulence = 1.0;  ///< agate_turb
    int arms = 0;                  ///< spiral1 / spiral2: the number of arms
    glm::dvec3 brickSize{8, 3, 4.5};
    double mortar = 0.5;
    /// slope { <direction> [, low, high] }: the unit direction, and the slopes mapped to 0 and 1.
    glm::dvec3 slopeDirection{0, 1, 0};
    double slopeLow = 0.0, slopeHigh = 1.0;
    std::shared_ptr<const Pigment> pigment;  ///< pigment_pattern's pigment

    // Turbulence (POV-Ray's classic turbulence warp, or the patterns that use it inside).
    bool hasTurbulence = false;
    glm::dvec3 turbulence{0, 0, 0};
    int octaves = 6;
    double omega = 0.5;
    double lambda = 2.0;

    double frequency = 1.0;  ///< 0: no wrapping (POV-Ray's default for checker, brick, hexagon)
    double phase = 0.0;
    Wave wave = Wave::Ramp;     ///< POV-Ray's default for marble, wood, spiral1/2: Triangle
    double waveExponent = 1.0;  ///< poly_wave's exponent

    /// 0: global_settings' noise_generator; else the pattern's own (1, 2 or 3).
    int noiseGenerator = 0;
    /// Maps the point asked about to pattern space (the inverse of the pattern's transforms).
    glm::dmat4 patternFromPoint{1.0};
};

/// The patterns by keyword: the one list the language and the evaluator's table read.
struct PatternName {
    Pattern::Kind kind;
    const char* name;
};
// clang-format off
inline constexpr PatternName kPatternNames[] = {
    {Pattern::Kind::Agate, "agate"},        {Pattern::Kind::Boxed, "boxed"},
    {Pattern::Kind::Bozo, "bozo"},          {Pattern::Kind::Brick, "brick"},
    {Pattern::Kind::Bumps, "bumps"},        {Pattern::Kind::Checker, "checker"},
    {Pattern::Kind::Cylindrical, "cylindrical"}, {Pattern::Kind::Dents, "dents"},
    {Pattern::Kind::Gradient, "gradient"},  {Pattern::Kind::Granite, "granite"},
    {Pattern::Kind::Hexagon, "hexagon"},    {Pattern::Kind::Leopard, "leopard"},
    {Pattern::Kind::Marble, "marble"},      {Pattern::Kind::Onion, "onion"},
    {Pattern::Kind::Planar, "planar"},      {Pattern::Kind::Radial, "radial"},
    {Pattern::Kind::Ripples, "ripples"},    {Pattern::Kind::Spherical, "spherical"},
    {Pattern::Kind::Spiral1, "spiral1"},    {Pattern::Kind::Spiral2, "spiral2"},
    {Pattern::Kind::Spotted, "spotted"},    {Pattern::Kind::Waves, "waves"},
    {Pattern::Kind::Wood, "wood"},          {Pattern::Kind::Wrinkles, "wrinkles"},
    {Pattern::Kind::Aoi, "aoi"},            {Pattern::Kind::Slope, "slope"},
};
// clang-format on

}  // namespace nsc::scene
