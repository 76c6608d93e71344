// Patterns as data: what `pattern { gradient x scale 2 turbulence 0.3 }` says, resolved.
//
// Design note. A pattern maps a point to a number in [0, 1]; pigments, normals, maps and
// `function { pattern { ... } }` all read it through the one evaluator
// (renderer/texture/pattern_value.h), so a pattern's value is the same wherever a scene uses
// it, and equal to POV-Ray's. Everything is resolved here: the transforms are one matrix, the
// turbulence is its numbers, the wave shape is an enum; the evaluator keeps no state.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace nsc::scene {

struct Pigment;  // description.h: pigment_pattern holds one

struct FunctionProgram;  // function.h

/// \brief The object of the object pattern (`pigment { object { O c1, c2 } }`): what answers
/// whether a point is inside it. The language hands the object to the renderer through the
/// scene queries (queries.h) once and keeps the answer here; it is thread-safe once the scene
/// is read. Without one (a program with no renderer) every point is outside.
struct PatternObject {
    std::function<bool(const glm::dvec3&)> inside;
};

/// \brief A density_file's voxels (POV-Ray's df3): sizes, then the raw values, x fastest,
/// each of `bytes` (1, 2 or 4) big-endian bytes in the file; the value is raw / (2^(8 bytes) - 1).
struct DensityFile {
    int sizeX = 0, sizeY = 0, sizeZ = 0;
    int bytes = 1;
    std::vector<std::uint32_t> voxels;
    std::uint32_t At(int x, int y, int z) const {
        return voxels[(static_cast<std::size_t>(z) * sizeY + y) * sizeX + x];
    }
};

/// \brief One of POV-Ray's warps (`warp { ... }`), or a transform between two of them: what a
/// pattern does to its point before it computes its value (renderer/texture/warps/).
struct Warp {
    enum class Kind {
        Transform,    ///< the point through `transform` (transforms written between warps)
        Turbulence,   ///< warp { turbulence V octaves omega lambda }
        Repeat,       ///< warp { repeat V offset V flip V }
        BlackHole,    ///< warp { black_hole C, R strength falloff inverse type repeat turbulence }
        Cylindrical,  ///< warp { cylindrical orientation V dist_exp F }
        Spherical,    ///< warp { spherical orientation V dist_exp F }
        Toroidal,     ///< warp { toroidal orientation V dist_exp F major_radius F }
        Planar,       ///< warp { planar [V, F] }
        Cubic,        ///< warp { cubic }
    };
    Kind kind = Kind::Transform;
    glm::dmat4 transform{1.0};  ///< Transform: maps the point (the inverse of the transforms)

    // Turbulence
    glm::dvec3 turbulence{0, 0, 0};
    int octaves = 6;
    double omega = 0.5;
    double lambda = 2.0;

    // Repeat: the axis (0, 1, 2), the width along it, the offset per block, the flip (-1 or
    // 1 per axis) of the odd blocks.
    int axis = 0;
    double width = 0.0;
    glm::dvec3 offset{0, 0, 0};
    glm::dvec3 flip{1, 1, 1};

    // BlackHole (POV-Ray's parser has already moved the centre and widened the repeat vector
    // as its Check_BH_Parameters does).
    glm::dvec3 center{0, 0, 0};
    double radius = 1.0;
    double strength = 1.0;
    double falloff = 2.0;
    bool inverse = false;
    int type = 0;  ///< only type 0 moves points (POV-Ray has no other)
    bool repeat = false;
    glm::dvec3 repeatVector{0, 0, 0};
    bool uncertain = false;
    glm::dvec3 uncertainty{0, 0, 0};

    // Cylindrical, Spherical, Toroidal, Planar
    glm::dvec3 orientation{0, 0, 1};  ///< normalised
    double distExp = 0.0;
    double majorRadius = 1.0;  ///< Toroidal
    double planeOffset = 0.0;  ///< Planar: the distance given after the orientation
};

struct Pattern {
    /// POV-Ray's continuous patterns (and the block patterns' values: checker 0/1, hexagon
    /// 0/1/2, brick 0/1, square 0..3, cubic and triangular 0..5), by their keyword.
    enum class Kind {
        Agate,
        Boxed,
        Bozo,
        Brick,
        Bumps,
        Cells,
        Checker,
        Crackle,
        Cubic,
        Cylindrical,
        Dents,
        Function,  ///< `pigment { function { ... } }`: not a keyword of kPatternNames
        Gradient,
        Granite,
        Hexagon,
        Julia,
        Leopard,
        Magnet,
        Mandel,
        Marble,
        Onion,
        Planar,
        Quilted,
        Radial,
        Ripples,
        Spherical,
        Spiral1,
        Spiral2,
        Spotted,
        Square,
        Tiling,    ///< POV-Ray 3.7's 27 tilings of the x-z plane (tilingType)
        Pavement,  ///< polyiamonds, polyominoes and polyhexes paving the x-z plane
        Triangular,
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
        /// object { O }: 1 inside the object, 0 outside (`object`).
        Object,
        /// density_file df3 "F": the voxels of `densityFile`, interpolated (0 none, 1
        /// trilinear, 2 tricubic).
        DensityFile,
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
    /// slope { point_at <p> [, low, high] }: slopeDirection is the point, not a direction.
    bool slopePointAt = false;
    /// slope { ... altitude <direction> [, low, high] }: the unit direction, the heights mapped
    /// to 0 and 1 (a width of 0: not mapped), and the weights of the slope and the altitude
    /// (the lengths of the two vectors given, over their sum; POV-Ray's slopeLen, altitudeLen).
    glm::dvec3 altitudeDirection{0, 0, 0};
    double altitudeLow = 0.0, altitudeWidth = 0.0;
    double slopeWeight = 1.0, altitudeWeight = 0.0;
    std::shared_ptr<const Pigment> pigment;  ///< pigment_pattern's pigment

    // crackle: the weights of the distances to the nearest three cell nuclei, the metric's
    // exponent, the offset added to each distance, and `solid` (the nucleus' noise instead).
    glm::dvec3 crackleForm{-1, 1, 0};
    double crackleMetric = 2.0;
    double crackleOffset = 0.0;
    bool crackleSolid = false;

    std::shared_ptr<const PatternObject> object;     ///< Object
    std::shared_ptr<const DensityFile> densityFile;  ///< DensityFile
    int densityInterpolate = 0;                      ///< DensityFile: 0, 1 or 2

    /// Function: the compiled function of x, y, z (renderer/function/vm.h runs it).
    std::shared_ptr<const FunctionProgram> function;

    // tiling: POV-Ray's tiling number, 1 to 27.
    int tilingType = 1;
    // pavement: POV-Ray's defaults; the parser checks the pattern number against the tables.
    int pavementSides = 3;   ///< number_of_sides: 3, 4 or 6 (another is taken as 3)
    int pavementTiles = 1;   ///< number_of_tiles: the cells of one paver
    int pavementNumber = 1;  ///< pattern: which paver of that many cells
    // exterior, interior and form as POV-Ray keeps them (a byte), which it reads modulo 3
    // (form: modulo 4 for squares, whose form 3 draws no corner).
    int pavementExterior = 0;  ///< how the outer corners are drawn
    int pavementInterior = 0;  ///< how the inner corners are drawn
    int pavementForm = 0;      ///< how the corners of a cell are shaped

    // quilted
    double control0 = 1.0;
    double control1 = 1.0;

    // mandel, julia, magnet: POV-Ray's fractals in the x-y plane.
    int maxIterations = 0;
    int fractalExponent = 2;   ///< mandel and julia: 2 to kMaxFractalExponent
    glm::dvec2 juliaC{0, 0};   ///< julia and `magnet N julia`: the constant c
    int magnetType = 1;        ///< magnet: 1 or 2
    bool magnetJulia = false;  ///< magnet: `julia` (else `mandel`)
    int exteriorType = 1;      ///< 0..8, POV-Ray's ExteriorColour
    double exteriorFactor = 1.0;
    int interiorType = 0;  ///< 0..6, POV-Ray's InteriorColour
    double interiorFactor = 1.0;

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
    /// Maps the point asked about to pattern space (the inverse of the pattern's transforms
    /// after its last warp, the first thing done to the point).
    glm::dmat4 patternFromPoint{1.0};
    /// The warps and the transforms between them, in the order they act on the point (POV-Ray's
    /// warp list: the last written acts first); the classic turbulence acts after them all.
    std::vector<Warp> warps;
};

/// The patterns by keyword: the one list the language and the evaluator's table read.
struct PatternName {
    Pattern::Kind kind;
    const char* name;
};
// clang-format off
inline constexpr PatternName kPatternNames[] = {
    {Pattern::Kind::Agate, "agate"}, {Pattern::Kind::Boxed, "boxed"},
    {Pattern::Kind::Bozo, "bozo"}, {Pattern::Kind::Brick, "brick"},
    {Pattern::Kind::Bumps, "bumps"}, {Pattern::Kind::Cells, "cells"},
    {Pattern::Kind::Checker, "checker"}, {Pattern::Kind::Crackle, "crackle"},
    {Pattern::Kind::Cubic, "cubic"}, {Pattern::Kind::Cylindrical, "cylindrical"},
    {Pattern::Kind::Dents, "dents"}, {Pattern::Kind::Gradient, "gradient"},
    {Pattern::Kind::Granite, "granite"}, {Pattern::Kind::Hexagon, "hexagon"},
    {Pattern::Kind::Julia, "julia"}, {Pattern::Kind::Leopard, "leopard"},
    {Pattern::Kind::Magnet, "magnet"}, {Pattern::Kind::Mandel, "mandel"},
    {Pattern::Kind::Marble, "marble"}, {Pattern::Kind::Onion, "onion"},
    {Pattern::Kind::Planar, "planar"}, {Pattern::Kind::Quilted, "quilted"},
    {Pattern::Kind::Radial, "radial"}, {Pattern::Kind::Ripples, "ripples"},
    {Pattern::Kind::Spherical, "spherical"}, {Pattern::Kind::Spiral1, "spiral1"},
    {Pattern::Kind::Spiral2, "spiral2"}, {Pattern::Kind::Spotted, "spotted"},
    {Pattern::Kind::Square, "square"}, {Pattern::Kind::Triangular, "triangular"},
    {Pattern::Kind::Tiling, "tiling"}, {Pattern::Kind::Pavement, "pavement"},
    {Pattern::Kind::Waves, "waves"}, {Pattern::Kind::Wood, "wood"},
    {Pattern::Kind::Wrinkles, "wrinkles"},
    {Pattern::Kind::Aoi, "aoi"}, {Pattern::Kind::Slope, "slope"},
    {Pattern::Kind::DensityFile, "density_file"},
};
// clang-format on

/// pavement: how many shapes a paver of number_of_tiles 1, 2, ... cells has, for triangle,
/// square and hexagon cells (the sizes of POV-Ray's paver tables; its parser refuses a
/// `pattern` beyond them).
inline constexpr int kPavementTriangleShapes[6] = {1, 1, 1, 3, 4, 12};
inline constexpr int kPavementSquareShapes[6] = {1, 1, 2, 5, 12, 35};
inline constexpr int kPavementHexagonShapes[5] = {1, 1, 3, 7, 22};

/// POV-Ray's largest fractal exponent (kFractalMaxExponent).
inline constexpr int kMaxFractalExponent = 33;

}  // namespace nsc::scene
