// The scene description: the one interface between the language and the renderer.
//
// Design note. `lang` evaluates a scene file into this plain data (no AST, no source text, no
// renderer types); the renderer builds its own acceleration structures from it. Everything here
// is already resolved: transforms are composed matrices, camera vectors are final (look_at,
// angle and sky applied), textures are flattened. Values are in double precision, in POV-Ray's
// left-handed world (x right, y up, z into the screen). The only things this header may include
// are the standard library, GLM, scene/pattern.h and scene/image_map.h (GLM alone), so either side
// can be built and tested without the other.
#pragma once

#include <cstdint>
#include <iterator>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene/image_map.h"
#include "renderer/scene/pattern.h"

namespace nsc::scene {

/// \brief Where an entity came from, for messages that point back at the scene file.
struct SourceRef {
    std::string file;
    int line = 0;
    int column = 0;
};

/// \brief POV-Ray's five-component colour: red, green, blue, filter, transmit (linear values).
struct Color {
    double r = 0, g = 0, b = 0, filter = 0, transmit = 0;
};

/// POV-Ray's greyscale of a colour, its colour.h weights: 0.297 R + 0.589 G + 0.114 B.
inline double Greyscale(double r, double g, double b) {
    return 0.297 * r + 0.589 * g + 0.114 * b;
}

/// The same in single precision, as POV-Ray's float colours compute it (an image's grey).
inline float GreyscaleSingle(const Color& c) {
    return 0.297f * static_cast<float>(c.r) + 0.589f * static_cast<float>(c.g) +
           0.114f * static_cast<float>(c.b);
}

/// \brief One entry of a color_map: from `value` on, the colour (POV-Ray keeps both in single
/// precision; the evaluator rounds them as it does).
struct ColorMapEntry {
    double value = 0;
    Color color{};
};

/// POV-Ray 3.7's colour maps for a pattern pigment that gives none (its Post_Pigment), entry
/// for entry: bozo, wood, agate, marble, radial, brick, hexagon and checker have their own,
/// the rest a black-to-white ramp. The block patterns' colour lists start from theirs.
// clang-format off
inline constexpr ColorMapEntry kGrayMap[] = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
inline constexpr ColorMapEntry kBozoMap[] = {
    {0.4, {1, 1, 1}}, {0.4, {0, 1, 0}}, {0.6, {0, 1, 0}},
    {0.6, {0, 0, 1}}, {0.8, {0, 0, 1}}, {0.8, {1, 0, 0}},
};
inline constexpr ColorMapEntry kWoodMap[] = {{0.6, {0.666, 0.312, 0.2}}, {0.6, {0.4, 0.1333, 0.066}}};
inline constexpr ColorMapEntry kAgateMap[] = {
    {0.0, {1.0, 1.0, 1.0}}, {0.5, {0.95, 0.75, 0.5}}, {0.5, {0.9, 0.7, 0.5}},
    {0.6, {0.9, 0.7, 0.4}}, {0.6, {1.0, 0.7, 0.4}},   {1.0, {0.6, 0.3, 0.0}},
};
inline constexpr ColorMapEntry kRadialMap[] = {
    {0.0, {0, 1, 1}}, {0.333, {1, 1, 0}}, {0.666, {1, 0, 1}}, {1.0, {0, 1, 1}},
};
inline constexpr ColorMapEntry kMarbleMap[] = {
    {0.0, {0.9, 0.8, 0.8}}, {0.9, {0.9, 0.08, 0.08}}, {0.9, {0.0, 0.0, 0.0}},
};
inline constexpr ColorMapEntry kBrickMap[] = {{0.0, {0.5, 0.5, 0.5}}, {1.0, {0.6, 0.15, 0.15}}};
inline constexpr ColorMapEntry kHexagonMap[] = {{0.0, {0, 0, 1}}, {1.0, {0, 1, 0}}, {2.0, {1, 0, 0}}};
// square, cubic and triangular: POV-Ray's colour lists, red, green, blue, yellow, cyan,
// magenta (square the first four), one per block value.
inline constexpr ColorMapEntry kSixBlockMap[] = {
    {0.0, {1, 0, 0}}, {1.0, {0, 1, 0}}, {2.0, {0, 0, 1}},
    {3.0, {1, 1, 0}}, {4.0, {0, 1, 1}}, {5.0, {1, 0, 1}},
};
inline constexpr ColorMapEntry kMandelMap[] = {
    {0.001, {0, 0, 0}}, {0.001, {0, 1, 1}}, {0.012, {1, 1, 0}}, {0.015, {1, 0, 1}}, {0.1, {0, 1, 1}},
};
// clang-format on

inline std::span<const ColorMapEntry> DefaultColorMap(Pattern::Kind kind) {
    switch (kind) {
        case Pattern::Kind::Bozo:
            return kBozoMap;
        case Pattern::Kind::Wood:
            return kWoodMap;
        case Pattern::Kind::Agate:
            return kAgateMap;
        case Pattern::Kind::Radial:
            return kRadialMap;
        case Pattern::Kind::Marble:
            return kMarbleMap;
        case Pattern::Kind::Brick:
            return kBrickMap;
        case Pattern::Kind::Hexagon:
            return kHexagonMap;
        case Pattern::Kind::Checker:
        case Pattern::Kind::Object:  // 0 outside blue, 1 inside green, as checker's
            return std::span<const ColorMapEntry>(kHexagonMap, 2);  // POV-Ray's Check_Default_Map
        case Pattern::Kind::Square:
            return std::span<const ColorMapEntry>(kSixBlockMap, 4);
        case Pattern::Kind::Cubic:
        case Pattern::Kind::Triangular:
            return kSixBlockMap;
        case Pattern::Kind::Mandel:
            return kMandelMap;  // POV-Ray's own for exponent 2; the others have the gray ramp
        default:
            return kGrayMap;
    }
}

/// The default map of the pattern itself: as DefaultColorMap(kind), but a mandel of exponent
/// 3 or more has the gray ramp (POV-Ray gives its own map to the quadratic mandel only).
inline std::span<const ColorMapEntry> DefaultColorMap(const Pattern& pattern) {
    if (pattern.kind == Pattern::Kind::Mandel && pattern.fractalExponent != 2) return kGrayMap;
    return DefaultColorMap(pattern.kind);
}

/// POV-Ray's limit on the entries of a map (MAX_BLEND_MAP_ENTRIES).
inline constexpr std::size_t kMaxColorMapEntries = 256;

struct Pigment;

/// \brief One entry of a pigment_map (or one pigment of a block pattern: `checker pigment {...}
/// pigment {...}` is the entries 0 and 1): from `value` on, the pigment. Shared, as a declared
/// pigment is in every map that names it.
struct PigmentMapEntry {
    double value = 0;
    std::shared_ptr<const Pigment> pigment;
};

struct Pigment {
    /// Solid; checker with its two colours; or a pattern (any of scene::kPatternNames) whose
    /// value picks a colour from the colour map.
    /// ImageMap: the colour of an image (image_map); ImagePattern: an image's grey or alpha
    /// picking a colour from the colour map (image_pattern).
    enum class Kind { Solid, Checker, Pattern, ImageMap, ImagePattern };
    Kind kind = Kind::Solid;
    Color color1{};         ///< the solid colour, or the checker's first colour
    Color color2{1, 1, 1};  ///< the checker's second colour
    /// Kind::Pattern: the pattern and its modifiers. Its patternFromPoint stays the identity:
    /// every transform of the pigment is in patternFromWorld.
    Pattern pattern{};
    /// Kind::Pattern: the entries as given (POV-Ray neither sorts nor checks them); empty means
    /// POV-Ray's default map for the pattern (DefaultColorMap). A block pattern's
    /// colour list (`hexagon c1 c2 c3`) is the entries 0, 1, 2.
    std::vector<ColorMapEntry> colorMap;
    /// Kind::Pattern: when not empty, the pattern picks among these pigments instead of
    /// colorMap (pigment_map, or a block pattern of pigments). Each entry pigment is evaluated
    /// at this pigment's pattern-space point (after its transforms and turbulence), as
    /// POV-Ray's PigmentBlendMap hands it on; its own patternFromWorld holds only its own
    /// transforms.
    std::vector<PigmentMapEntry> pigmentMap;
    /// With pigmentMap: `average`, the entries' weighted mean (their values are the weights)
    /// instead of a pattern's pick.
    bool average = false;
    /// Maps world space to pattern space (the inverse of every transform applied to the
    /// texture, including those of the object that carries it).
    glm::dmat4 patternFromWorld{1.0};
    /// Kind::ImageMap and Kind::ImagePattern: the image and its mapping.
    ImageMap image{};
    /// uv_mapping: the pattern is evaluated at the surface's (u, v, 0), not at the point.
    bool uvMapping = false;
};

/// \brief The block patterns by name: the one list the language (pigment { NAME c1 c2 }), dump
/// and the renderer's pattern table (renderer/texture/pattern.cpp) read. A new pattern is a
/// Pigment::Kind, a row here, its file in renderer/texture/patterns/ and its row there.
struct PigmentPatternName {
    Pigment::Kind kind;
    const char* name;
    Color defaultColor1, defaultColor2;  ///< POV-Ray's colours when the scene gives none
};
inline constexpr PigmentPatternName kPigmentPatterns[] = {
    {Pigment::Kind::Checker, "checker", {0, 0, 1}, {0, 1, 0}},  // blue and green
};

/// "checker", ...; "solid" for Solid.
inline const char* NameOf(Pigment::Kind kind) {
    for (const PigmentPatternName& p : kPigmentPatterns)
        if (p.kind == kind) return p.name;
    return kind == Pigment::Kind::Pattern        ? "pattern"
           : kind == Pigment::Kind::ImageMap     ? "image_map"
           : kind == Pigment::Kind::ImagePattern ? "image_pattern"
                                                 : "solid";
}

/// \brief POV-Ray 3.7's finish block; defaults are POV-Ray's.
struct Finish {
    Color ambient{0.1, 0.1, 0.1};
    double diffuse = 0.6;
    double brilliance = 1.0;
    double phong = 0.0;
    double phongSize = 40.0;
    double specular = 0.0;
    double roughness = 0.05;
    Color reflection{0, 0, 0};  ///< the maximum (facing away) of reflection { min, max }
    double metallic = 0.0;
    // reflection { [min,] max fresnel falloff exponent metallic }, reflection_exponent
    Color reflectionMin{0, 0, 0};    ///< reflection facing the viewer
    bool reflectionFresnel = false;  ///< between min and max by the Fresnel term of the ior
    double reflectionFalloff = 1.0;
    double reflectionExponent = 1.0;  ///< POV-Ray's Reflect_Exp: 1 / the exponent given
    double reflectionMetallic = 0.0;
    bool conserveEnergy = false;  ///< what is reflected is taken from what is transmitted
    Color emission{0, 0, 0};
    double diffuseBack = 0.0;  ///< `diffuse A, B`: light from behind a thin surface
    double crand = 0.0;
    double irid = 0.0, iridThickness = 0.0, iridTurbulence = 0.0;  ///< irid { amount ... }
};

struct Normal;

/// \brief One entry of a slope_map: from `value` on, the height the pattern's value maps to
/// and the slope there (POV-Ray joins two entries by a Hermite cubic).
struct SlopeMapEntry {
    double value = 0;
    double height = 0;
    double slope = 0;
};

/// \brief One entry of a normal_map: from `value` on, this normal.
struct NormalMapEntry {
    double value = 0;
    std::shared_ptr<const Normal> normal;  ///< never null
};

/// \brief POV-Ray 3.7's `normal { }`: a pattern that tilts the shading normal.
///
/// Bumps, dents, ripples, waves, wrinkles, quilted and facets have POV-Ray's own perturbation
/// (renderer/texture/normals/); every other pattern tilts the normal along the gradient of its
/// value, sampled `accuracy` apart and shaped by the slope_map. A normal_map instead blends the
/// normals of its entries by the pattern's value. Amount and accuracy are single precision, as
/// POV-Ray keeps them.
struct Normal {
    /// Pattern: the generic path through `pattern`'s value; the others are POV-Ray's special
    /// normals (Bumps ... Wrinkles also set `pattern` to their value pattern, for normal_map).
    /// BumpMap: `bump_map { }`, the image's grey as heights (`image`). Average: `average
    /// normal_map { [W N] ... }`, the entries' normals weighted by W (no pattern of its own).
    enum class Kind {
        Pattern,
        Bumps,
        Dents,
        Ripples,
        Waves,
        Wrinkles,
        Quilted,
        Facets,
        BumpMap,
        Average
    };
    Kind kind = Kind::Pattern;
    /// Its patternFromPoint stays the identity: every transform is in patternFromWorld.
    Pattern pattern{};
    double amount = 0.5;     ///< bump_size, or the number after the pattern
    double accuracy = 0.02;  ///< the generic path's sampling distance
    bool noBumpScale = false;
    double control0 = 1.0, control1 = 1.0;  ///< quilted
    double facetsSize = 0.1, facetsCoords = 0.0, facetsMetric = 2.0;
    std::vector<SlopeMapEntry> slopeMap;    ///< empty: the value itself
    std::vector<NormalMapEntry> normalMap;  ///< empty: no normal_map
    ImageMap image{};                       ///< BumpMap: the image and its mapping
    /// Maps the space the normal is asked about in (world space; for a normal_map entry, its
    /// parent's pattern space) to pattern space.
    glm::dmat4 patternFromWorld{1.0};
};

struct Texture;

/// \brief One entry of a texture_map (or one texture of a block pattern of textures).
struct TextureMapEntry {
    double value = 0;
    std::shared_ptr<const Texture> texture;
};

/// \brief A texture: a plain layer (pigment and finish) with the layers below it, or a
/// pattern of textures (texture_map, `checker texture {...} texture {...}`, average).
struct Texture {
    Pigment pigment{};
    Finish finish{};
    std::optional<Normal> normal;  ///< absent: the surface's own normal
    /// The layers under this one, top to bottom (`texture {A} texture {B}` is B with A
    /// below it, as POV-Ray links them). Each is a plain layer (its own layersBelow and
    /// textureMap empty); a transform of the texture moves them all.
    std::vector<Texture> layersBelow;
    /// When not empty, the texture is this pattern of textures and pigment, finish and
    /// layersBelow are unused: `pattern` (identity patternFromPoint) at the point
    /// patternFromWorld gives picks the entries, each evaluated at that pattern-space point.
    std::vector<TextureMapEntry> textureMap;
    Pattern pattern{};
    glm::dmat4 patternFromWorld{1.0};
    /// With textureMap: `average`, the entries' weighted mean (their values are the weights).
    bool average = false;
    /// With textureMap: material_map { }, the entry the image picks at the point (its red
    /// times 255: above the number of entries modulo it, equal to it the last; entry 0 off
    /// the image; renderer/texture/material_map.h). Null: none.
    std::shared_ptr<const ImageMap> materialMap;
};

struct Interior {
    double ior = 1.0;
    /// Light travelling inside fades with distance: fade_distance, fade_power, fade_color.
    double fadeDistance = 0.0, fadePower = 0.0;
    Color fadeColor{0, 0, 0};
    double caustics = 0.0;  ///< POV-Ray's stored value: the scene's caustics times 45
    double dispersion = 1.0;
    int dispersionSamples = 7;
};

// ---- shapes, each in its own object space ----

struct Sphere {
    glm::dvec3 center{0};
    double radius = 1;
};
struct Box {
    glm::dvec3 corner1{-1}, corner2{1};
};
struct Plane {
    glm::dvec3 normal{0, 1, 0};
    double distance = 0;
};  ///< normal·p = distance
struct Cylinder {
    glm::dvec3 base{0}, cap{0, 1, 0};
    double radius = 1;
    bool open = false;
};
struct Cone {
    glm::dvec3 base{0};
    double baseRadius = 1;
    glm::dvec3 cap{0, 1, 0};
    double capRadius = 0;
    bool open = false;
};
/// Major radius in the x-z plane around the y axis, as POV-Ray's torus.
struct Torus {
    double major = 1, minor = 0.25;
};
/// POV-Ray's quadric: square.x x^2 + square.y y^2 + square.z z^2 + mixed.x xy + mixed.y xz
/// + mixed.z yz + linear.x x + linear.y y + linear.z z + constant = 0; inside where <= 0.
struct Quadric {
    glm::dvec3 square{1}, mixed{0}, linear{0};
    double constant = 1;
};
/// The 2-D spline types of POV-Ray's lathe and prism (renderer/shapes/profile_spline.h).
enum class SplineKind { Linear, Quadratic, Cubic, Bezier };
/// POV-Ray's lathe: a 2-D spline in the (r, y) plane (points[i].x the radius, .y the
/// height) turned about the y axis. Linear splines interpolate every point; quadratic ones
/// use points[0] only for the first slope, cubic (Catmull-Rom) ones points[0] and the last
/// point for the end slopes; Bezier splines take four points a segment (ends and two
/// control points). The evaluator checks the counts.
struct Lathe {
    using Spline = SplineKind;
    Spline spline = Spline::Linear;
    std::vector<glm::dvec2> points;
    bool sturm = false;  ///< accepted; nsc's root isolation needs no Sturm sequences
};
/// POV-Ray's prism: a closed 2-D spline in the x-z plane (points[i].x is x, .y is z) swept along
/// y from height1 to height2 (height1 <= height2), straight up (linear sweep) or scaled by the
/// height about the y axis (conic sweep: the curve at height h is h times the points). One
/// prism may hold several sub-polygons; `segments` is where each spline piece's points start
/// in `points` (the evaluator applies POV-Ray's closing rules). Inside is the even-odd rule in
/// the cross-section; `open` drops the two caps.
struct Prism {
    enum class Sweep { Linear, Conic };
    SplineKind spline = SplineKind::Linear;
    Sweep sweep = Sweep::Linear;
    double height1 = 0, height2 = 1;
    std::vector<glm::dvec2> points;
    std::vector<std::uint32_t> segments;  ///< first point of each piece; empty: draws nothing
    bool open = false;
    bool sturm = false;  ///< accepted; the pieces' roots are isolated exactly
};
/// POV-Ray's disc: the ring hole <= |p - center| <= radius in the plane through `center`
/// perpendicular to the unit `normal`; inside is the half-space behind the normal.
struct Disc {
    glm::dvec3 center{0}, normal{0, 0, 1};
    double radius = 1, holeRadius = 0;
};
/// POV-Ray's polygon: flat sub-polygons in the plane through `origin` spanned by the unit axes
/// `axisU`, `axisV` (normal = axisU x axisV); `points` are in those axes, each sub-polygon
/// closed by repeating its first point. Inside is the even-odd rule over all of them; the
/// polygon holds no volume (Inside is false everywhere, as POV-Ray's). Empty: draws nothing.
struct Polygon {
    glm::dvec3 origin{0}, axisU{1, 0, 0}, axisV{0, 1, 0};
    std::vector<glm::dvec2> points;
};
/// POV-Ray's surface of revolution: r^2 as a piecewise cubic of the height, each piece through
/// points[i+1] and points[i+2] (x the radius, y the height) with slopes from their neighbours,
/// turned about the y axis; caps at the lowest and highest height unless `open`.
struct Sor {
    std::vector<glm::dvec2> points;  ///< at least 4, heights increasing from the second on
    bool open = false;
    bool sturm = false;  ///< accepted; the cubic's roots are isolated exactly
};
/// POV-Ray's poly (cubic is order 3, quartic order 4): sum of c x^i y^j z^k = 0 over
/// i + j + k <= order, the (order+1)(order+2)(order+3)/6 coefficients in POV-Ray's term order
/// (i from order down to 0, then j from order - i down, then k from order - i - j down);
/// unbounded, inside where the polynomial is below 1e-4.
struct Poly {
    int order = 4;
    std::vector<double> coefficients;
    bool sturm = false;
};
/// POV-Ray's superellipsoid { <e, n> }: |x|^(2/e) + |y|^(2/e) raised to e/n, plus |z|^(2/n),
/// equals 1 (inside where below), within the box [-1, 1]^3. e and n are as the scene gives
/// them (positive; the evaluator checks).
struct Superellipsoid {
    double e = 1, n = 1;
};
/// POV-Ray's height_field: a grid of heights over the unit square (x, z in [0, 1], y in
/// [0, 1)), each cell split into the triangles POV-Ray uses. `width` x `depth` grid points;
/// heights[x + z * width] in POV-Ray's 16-bit units (the height is h / 65536), z = 0 the
/// image's bottom row. From `function W, H { }` the language fills them; from an image file
/// `image` names it and the renderer computes them from its pixels (heights empty until then).
struct HeightField {
    int width = 0, depth = 0;
    std::vector<std::uint16_t> heights;
    std::shared_ptr<ImageFile> image;
    double waterLevel = 0;  ///< the part below is cut away (the unit height, 0 to 1)
    bool smooth = false;    ///< POV-Ray's interpolated vertex normals
    bool hierarchy = true;  ///< accepted: nsc's grid traversal is the same either way
};
/// POV-Ray's blob: the surface where the summed density of its components equals `threshold`,
/// inside where the density is above it. A component of strength s and radius r adds
/// s (1 - d^2 / r^2)^2 at a distance d < r from its centre (sphere) or from its axis segment
/// (cylinder, with hemispherical ends); its own transform places it in the blob's space.
struct Blob {
    struct Component {
        enum class Kind { Sphere, Cylinder };
        Kind kind = Kind::Sphere;
        glm::dvec3 center{0};      ///< sphere: the centre; cylinder: the base point
        glm::dvec3 apex{0, 1, 0};  ///< cylinder: the other end
        double radius = 1, strength = 1;
        glm::dmat4 blobFromComponent{1.0};  ///< the component's own transforms
    };
    double threshold = 1;
    std::vector<Component> components;
    bool sturm = false;
};
/// POV-Ray's julia_fractal: the 3-D slice of a 4-D Julia set of z -> f(z) + c, in the
/// quaternion or the hypercomplex algebra. The slice is the hyperplane slice . x = distance
/// (slice a unit 4-vector); a point is in the set when `maxIteration` steps stay bounded.
struct JuliaFractal {
    enum class Algebra { Quaternion, Hypercomplex };
    /// POV-Ray's functions; quaternions take sqr and cube only.
    enum class Function {
        Sqr,
        Cube,
        Exp,
        Reciprocal,
        Sin,
        Asin,
        Sinh,
        Asinh,
        Cos,
        Acos,
        Cosh,
        Acosh,
        Tan,
        Atan,
        Tanh,
        Atanh,
        Ln,
        Pwr
    };
    glm::dvec4 c{0};
    Algebra algebra = Algebra::Quaternion;
    Function function = Function::Sqr;
    glm::dvec2 exponent{0};  ///< pwr's complex exponent
    int maxIteration = 20;
    double precision = 20;
    glm::dvec4 slice{0, 0, 0, 1};
    double distance = 0;
};
struct Triangle {
    glm::dvec3 p[3];
};
struct SmoothTriangle {
    glm::dvec3 p[3];
    glm::dvec3 n[3];
};
struct Mesh {
    std::vector<glm::dvec3> vertices;
    std::vector<glm::dvec3> normals;     ///< empty, or one per vertex (smooth triangles)
    std::vector<std::uint32_t> indices;  ///< three per triangle
    /// uv_vectors: empty, or one (u, v) per vertex, the surface's (u, v) uv_mapping reads.
    std::vector<glm::dvec2> uvs;
    /// The textures of single triangles (a mesh's triangles' own, mesh2's texture_list), in
    /// the mesh's object space; faceTextures: empty, or one per triangle, an index into
    /// textures or -1 for the object's texture.
    std::vector<Texture> textures;
    std::vector<std::int32_t> faceTextures;
    /// Empty, or three per triangle: the textures (indices into textures) of its corners,
    /// which POV-Ray mixes whole across the face by the point's barycentric weights (mesh2's
    /// three texture indices); a face of one texture repeats it.
    std::vector<std::int32_t> cornerTextures;
    /// inside_vector: the mesh is a solid; a point is inside when a ray from it along this
    /// direction crosses the mesh an odd number of times.
    bool hasInsideVector = false;
    glm::dvec3 insideVector{0, 0, 1};
};

/// \brief POV-Ray's sphere_sweep: a sphere moved along a spline of centres, its radius a
/// spline too; the surface is the envelope of the spheres (renderer/shapes/sphere_sweep.h).
struct SphereSweep {
    enum class Spline { Linear, BSpline, Cubic };
    Spline spline = Spline::Linear;
    std::vector<glm::dvec4> spheres;  ///< centre and radius (w), as given
    double tolerance = 1e-6;          ///< POV-Ray's depth tolerance for self-intersection
};

/// \brief A tensor-product NURBS surface, validated by the evaluator.
///
/// Control points are stored u fastest: points[i + j*countU] is P(i, j). Each point is the
/// Euclidean position with its weight in .w (not premultiplied; w > 0). Knot vectors have
/// count + order entries and are non-decreasing. The rendered part of the domain is
/// [uRange.x, uRange.y] x [vRange.x, vRange.y], inside the knots' valid interval.
struct NurbsPatch {
    /// The highest order (degree + 1) the renderer evaluates; the evaluator rejects more. The
    /// kernel sizes its stack arrays by it (renderer/nurbs/basis.h checks they agree).
    static constexpr int kMaxOrder = 16;
    int orderU = 4, orderV = 4;
    int countU = 4, countV = 4;
    std::vector<double> knotsU, knotsV;
    std::vector<glm::dvec4> points;
    glm::dvec2 uRange{0, 1}, vRange{0, 1};
    /// A 2-D NURBS curve in the patch's (u, v): points (u, v, w), Euclidean with weight w > 0;
    /// count + order knots. The evaluator orients each loop's curves head to tail.
    struct TrimCurve {
        int order = 2;
        std::vector<double> knots;
        std::vector<glm::dvec3> points;
    };
    struct TrimLoop {
        std::vector<TrimCurve> curves;  ///< closed: each ends where the next starts
    };
    /// `trimmed_by`: (u, v) is rendered when a ray from it crosses the loops an odd number of
    /// times (even-odd; orientation does not matter). Empty: the whole range.
    std::vector<TrimLoop> trimLoops;
};

/// \brief POV-Ray's `text`: glyph outlines of a TrueType font, laid out by the language (in
/// text units: one unit per em, the first glyph's left edge at x = 0, the baseline at y = 0)
/// and extruded along +z from 0 to `thickness`.
///
/// Each glyph is a closed set of contours given as segments (lines and quadratic Béziers);
/// a point is inside a glyph when a ray from it crosses the glyph's segments an odd number of
/// times (POV-Ray's rule), inside the text when it is inside any glyph.
struct Text {
    struct Segment {
        glm::dvec2 from{0}, control{0}, to{0};  ///< `control` only when curved
        bool curved = false;
    };
    struct Glyph {
        std::vector<Segment> segments;
        /// POV-Ray's box of the glyph (the font's glyph header, laid out): min_extent and
        /// max_extent report the union of these, from z = -1e-6 to thickness + 1e-6.
        glm::dvec2 boxMin{0}, boxMax{0};
    };
    std::vector<Glyph> glyphs;
    double thickness = 1;
};

/// The box or sphere an isosurface or a parametric is cut to (`contained_by { }`); a box by
/// default, <-1, -1, -1> to <1, 1, 1>.
struct ContainedBy {
    enum class Kind { Box, Sphere };
    Kind kind = Kind::Box;
    glm::dvec3 corner1{-1}, corner2{1};  ///< the box's, each coordinate ordered
    glm::dvec3 center{0};                ///< the sphere's
    double radius = 1;
};

/// \brief POV-Ray's isosurface: the surface where `function` (of x, y, z) equals `threshold`,
/// inside where it is below, cut to its container.
///
/// The renderer finds the surface along a ray as POV-Ray does (renderer/shapes/isosurface.cpp):
/// the function changes by at most `maxGradient` per unit, so an interval whose ends' values
/// cannot reach the threshold between them holds no root; the others are halved down to
/// `accuracy`. Unless `open`, the container's surface is drawn where the function is inside it.
struct Isosurface {
    std::shared_ptr<const FunctionProgram> function;  ///< x, y, z to the value
    ContainedBy container;
    double threshold = 0;
    double accuracy = 0.001;
    double maxGradient = 1.1;
    /// `evaluate P0, P1, P2`: the gradient bound adapts along each ray (POV-Ray's eval_param).
    bool evaluate = false;
    glm::dvec3 evaluateParams{0};
    bool open = false;
    int maxTrace = 1;        ///< crossings found per ray (all_intersections: POV-Ray's 10)
    int noiseGenerator = 2;  ///< global_settings' noise_generator, for the internal functions
    std::string functionAt;  ///< "file:line:col" of the function, for the max_gradient message
};

/// \brief POV-Ray's parametric: the surface (x(u, v), y(u, v), z(u, v)) for u, v in
/// [uvMin, uvMax], within its container; a surface without inside.
///
/// The functions take u and v as their first two parameters (x and y). The renderer bounds
/// each function over a (u, v) rectangle from its corners and `maxGradient` and splits the
/// rectangles the ray may meet down to `accuracy`, as POV-Ray does; `precompute` keeps the
/// bounds of the first `precomputeDepth` levels of that split for the functions it names.
struct Parametric {
    std::shared_ptr<const FunctionProgram> functions[3];
    glm::dvec2 uvMin{0}, uvMax{1};
    ContainedBy container;
    double accuracy = 0.001;
    double maxGradient = 1;
    int precomputeDepth = 0;                     ///< 0: none; else 1 to 20
    bool precompute[3] = {false, false, false};  ///< for x, y, z
    int noiseGenerator = 2;
};

/// \brief POV-Ray's ovus: the bottom sphere (centred at the origin) and the top sphere
/// (centred at (0, bottomRadius, 0)) joined by a spindle tangent to both (renderer/shapes/ovus.h).
struct Ovus {
    double bottomRadius = 1, topRadius = 0.5;  ///< both > 0
};

/// \brief POV-Ray's lemon: the spindle of a torus from `base` to `apex` through the rims of the
/// discs of radii baseRadius and apexRadius there (capped unless `open`); innerRadius is the
/// spindle circle's radius (renderer/shapes/lemon.h).
struct Lemon {
    glm::dvec3 base{0}, apex{0, 1, 0};
    double baseRadius = 0, apexRadius = 0, innerRadius = 0.5;
    bool open = false;
};

struct Object;

/// CSG keeps its children; each child carries its own transform (relative to the world).
struct Csg {
    enum class Op { Union, Merge, Intersection, Difference };
    Op op = Op::Union;
    std::vector<Object> children;
};

using Shape = std::variant<Sphere, Box, Plane, Cylinder, Cone, Torus, Quadric, Lathe, Triangle,
                           SmoothTriangle, Mesh, NurbsPatch, Text, Csg, Poly, Superellipsoid,
                           HeightField, Blob, JuliaFractal, Prism, Disc, Polygon, Sor, Isosurface,
                           Parametric, Ovus, Lemon, SphereSweep>;

/// \brief One object: its geometry, where it is, what it looks like.
struct Object {
    Shape shape;
    /// Object space to world space (for CSG children: already composed with the parent's).
    glm::dmat4 worldFromObject{1.0};
    Texture texture{};
    /// interior_texture: the texture seen from inside (a ray along the raw normal); null
    /// means `texture` on both sides.
    std::shared_ptr<const Texture> interiorTexture;
    Interior interior{};
    bool noShadow = false;
    /// POV-Ray's `hollow`: fog fills the object; a ray inside one that is not hollow sees
    /// no fog (docs/textures.md).
    bool hollow = false;
    bool inverse = false;  ///< POV-Ray's `inverse`: inside and outside swap (for CSG)
    /// POV-Ray's object modifiers that change what is drawn (docs/shapes.md, "Object
    /// modifiers"). clipped_by: the surface is kept, and the object is inside, only where a
    /// point is inside every one of these (world space: the object's later transforms
    /// included).
    std::vector<Object> clippedBy;
    /// bounded_by: a ray that misses one of these and does not start inside it misses the
    /// object (world space, as clippedBy).
    std::vector<Object> boundedBy;
    /// POV-Ray dropped this top-level object's bounded_by as unnecessary (Link_To_Frame, for
    /// shapes other than CSG, poly, text and quadric): boundedBy then changes nothing.
    bool boundedByDropped = false;
    bool noImage = false;       ///< no_image: camera rays and their refractions pass through
    bool noReflection = false;  ///< no_reflection: reflected rays pass through
    /// double_illuminate: lit from both sides (a light behind the surface lights it too).
    bool doubleIlluminate = false;
    /// uv_mapping (the object's): its textures are evaluated at the surface's (u, v, 0), not
    /// at the point, and its later transforms do not move them (POV-Ray's UV_FLAG).
    bool uvMapping = false;
    SourceRef source{};
};

// ---- camera, lights, settings ----

/// \brief The camera with every POV-Ray modifier already applied.
///
/// A ray through normalized image coordinates (sx, sy) in [0,1]^2 (sx right, sy down) leaves
/// `location` in direction `direction + (sx-0.5)*right + (0.5-sy)*up` (perspective); an
/// orthographic camera moves the origin by `(sx-0.5)*right + (0.5-sy)*up` instead and keeps
/// `direction`. The other kinds are POV-Ray's projections of the same vectors
/// (renderer/cameras/, docs/cameras.md).
struct Camera {
    enum class Kind {
        Perspective,
        Orthographic,
        Fisheye,
        UltraWideAngle,
        Omnimax,
        Panoramic,
        Cylinder1,  ///< `cylinder 1`: vertical axis, fixed viewpoint
        Cylinder2,  ///< horizontal axis, fixed viewpoint
        Cylinder3,  ///< vertical axis, the viewpoint moves along up
        Cylinder4,  ///< horizontal axis, the viewpoint moves along right
        Spherical,
    };
    Kind kind = Kind::Perspective;
    glm::dvec3 location{0, 0, 0};
    glm::dvec3 direction{0, 0, 1};
    glm::dvec3 right{1.33, 0, 0};
    glm::dvec3 up{0, 1, 0};
    /// POV-Ray's viewing angle in degrees, which the fisheye, ultra_wide_angle and cylinder
    /// kinds read (perspective and orthographic have it in the vectors already).
    double angle = 90;
    double hAngle = 360, vAngle = 180;  ///< spherical: horizontal and vertical field of view
    /// The camera `normal { }`: tilts every ray's direction, evaluated at the ray's image
    /// position (x0, y0, 0) as POV-Ray does; null: none.
    std::shared_ptr<const Normal> normal;
    /// Focal blur: on when aperture > 0 and blurSamples > 0. Up to blurSamples rays a pixel,
    /// at least blurSamplesMin, fewer once the confidence test says the mean is good enough.
    double aperture = 0;
    int blurSamples = 0, blurSamplesMin = 0;
    double confidence = 0.9, variance = 1.0 / 10000.0;
    double focalDistance = 1;  ///< from the location to the plane in focus
};

/// \brief The camera kinds by keyword (the cylinders as `cylinder N`): the one list the
/// language, dump and the renderer's table read.
struct CameraKindName {
    Camera::Kind kind;
    const char* name;
};
inline constexpr CameraKindName kCameraKindNames[] = {
    {Camera::Kind::Perspective, "perspective"}, {Camera::Kind::Orthographic, "orthographic"},
    {Camera::Kind::Fisheye, "fisheye"},         {Camera::Kind::UltraWideAngle, "ultra_wide_angle"},
    {Camera::Kind::Omnimax, "omnimax"},         {Camera::Kind::Panoramic, "panoramic"},
    {Camera::Kind::Cylinder1, "cylinder 1"},    {Camera::Kind::Cylinder2, "cylinder 2"},
    {Camera::Kind::Cylinder3, "cylinder 3"},    {Camera::Kind::Cylinder4, "cylinder 4"},
    {Camera::Kind::Spherical, "spherical"},
};

inline const char* NameOf(Camera::Kind kind) {
    for (const CameraKindName& k : kCameraKindNames)
        if (k.kind == kind) return k.name;
    return "perspective";
}

/// \brief POV-Ray's `area_light <axis1>, <axis2>, size1, size2` and its modifiers: a grid of
/// size1 x size2 lights spread over the two axes, centred on the light's position
/// (renderer/lights/area.cpp, docs/lights.md).
struct AreaLight {
    glm::dvec3 axis1{0, 0, 1}, axis2{0, 1, 0};
    int size1 = 1, size2 = 1;
    int adaptive = 100;  ///< subdivision levels always taken; POV-Ray's default samples all
    bool jitter = false;
    bool circular = false;
    bool orient = false;            ///< the grid turned to face each lit point
    bool fullIllumination = false;  ///< area_illumination: diffuse and highlights per lightlet
};

/// \brief A light source (renderer/lights/, docs/lights.md).
struct Light {
    enum class Kind { Point, Spot, Cylinder };
    Kind kind = Kind::Point;
    glm::dvec3 position{0};
    Color color{1, 1, 1};
    glm::dvec3 pointAt{0, 0, 1};
    /// The cone of a spotlight in degrees (defaults 30, 45, 0); of a cylinder light, distances
    /// from its axis (defaults 0.75, 1, 0).
    double radius = 30, falloff = 45, tightness = 0;
    bool parallel = false;  ///< rays parallel to pointAt - position (a cylinder light is)
    bool shadowless = false;
    double fadeDistance = 0, fadePower = 0;  ///< 0: no fading
    std::optional<AreaLight> area;
    /// projected_through { }: the light reaches only the points that see it through this
    /// object (in world space, moved with the light).
    std::shared_ptr<const Object> projectedThrough;
    /// media_interaction, media_attenuation: read and kept; nsc has no media yet.
    bool mediaInteraction = true, mediaAttenuation = false;
    SourceRef source{};
};

/// \brief Which algorithm intersects rays with NURBS surfaces (nsc's extension).
enum class NurbsMethod { Default, SeedMap, Clip, Martin, Mesh };

/// \brief The NURBS methods by name: the one list the language (global_settings), the
/// command line (--nurbs-method), dump, bench and probe read. A new method is a row here and
/// its factory case in renderer/methods/nurbs_method.cpp.
struct NurbsMethodName {
    NurbsMethod kind;
    const char* name;
};
inline constexpr NurbsMethodName kNurbsMethodNames[] = {
    {NurbsMethod::SeedMap, "seedmap"},
    {NurbsMethod::Clip, "clip"},
    {NurbsMethod::Martin, "martin"},
    {NurbsMethod::Mesh, "mesh"},
    // Default: for camera rays the cheaper of seedmap and clip by a cost model
    // (renderer/render/camera_method_choice.h), for secondary rays clip.
    {NurbsMethod::Default, "auto"},
};

/// "seedmap", ...; "auto" for Default.
inline const char* NameOf(NurbsMethod kind) {
    for (const NurbsMethodName& m : kNurbsMethodNames)
        if (m.kind == kind) return m.name;
    return "default";
}

/// The method called `name`; Default when there is none (and for "auto").
inline NurbsMethod NurbsMethodNamed(std::string_view name) {
    for (const NurbsMethodName& m : kNurbsMethodNames)
        if (name == m.name) return m.kind;
    return NurbsMethod::Default;
}
/// Whether `name` is one of kNurbsMethodNames.
inline bool IsNurbsMethodName(std::string_view name) {
    for (const NurbsMethodName& m : kNurbsMethodNames)
        if (name == m.name) return true;
    return false;
}

/// "seedmap, clip, martin or mesh", for messages.
inline std::string NurbsMethodList() {
    std::string list;
    const std::size_t n = std::size(kNurbsMethodNames);
    for (std::size_t i = 0; i < n; ++i)
        list += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kNurbsMethodNames[i].name;
    return list;
}

struct Settings {
    double assumedGamma = 1.0;
    bool assumedGammaSet = false;
    /// POV-Ray 3.7's compatibility mode for a scene whose #version is below 3.7 and that sets no
    /// assumed_gamma: no gamma handling, a computed value goes to the image as it is (0.3 is
    /// 77/255, not the 149/255 of assumed_gamma 1).
    bool legacyGamma = false;
    /// A scene whose #version is below 3.7: POV-Ray scales a texture layer's own light by 3.6's
    /// opacity, 1 - (filter * max(r, g, b) + transmit), instead of 1 - (filter + transmit).
    bool legacyOpacity = false;
    int maxTraceLevel = 5;
    /// A secondary ray whose contribution to the pixel falls below this is not traced
    /// (POV-Ray's adc_bailout; its default 1/255).
    double adcBailout = 1.0 / 255.0;
    int noiseGenerator =
        2;  ///< POV-Ray's noise: 1 original, 2 range-corrected, 3 Perlin's improved
    /// number_of_waves: the wave sources ripples and waves sum while rendering (1 to 4096;
    /// functions and patterns evaluated while the scene is read keep 10, as in POV-Ray).
    int numberOfWaves = 10;
    Color ambientLight{1, 1, 1};
    Color iridWavelength{0.70, 0.52, 0.48};  ///< irid_wavelength: POV-Ray 3.7's default
    Color background{0, 0, 0};
    NurbsMethod nurbsMethod = NurbsMethod::Default;      ///< camera rays
    NurbsMethod secondaryMethod = NurbsMethod::Default;  ///< shadow, reflection, refraction rays
};

// ---- the atmosphere: what a ray meets besides objects (renderer/atmosphere/) ----

/// \brief POV-Ray's sky_sphere: the colour of a ray that misses every object, a function of its
/// direction alone.
struct SkySphere {
    /// In the order given. POV-Ray composes them from the last to the first: the last one is
    /// outermost, and what it lets through (filter, transmit) shows the ones before it, then
    /// the background.
    std::vector<Pigment> pigments;
    Color emission{1, 1, 1};  ///< scales every pigment's colour
    /// The inverse of the sky sphere's transforms: the unit ray direction, taken as a point,
    /// is mapped by it before the pigments are evaluated (a translation moves that point too).
    glm::dmat4 skyFromWorld{1.0};
    /// A scene of #version before 3.7: POV-Ray then composes the layers as 3.6 did (each
    /// layer's opacity scaled by the summed filter and transmit of those above, the background
    /// seen through their product) instead of as a layered texture.
    bool legacyLayers = false;
};

/// \brief One of POV-Ray's fogs (they combine: attenuations multiply, colours add).
struct Fog {
    /// fog_type: 1 constant, 2 ground fog; POV-Ray warns of other numbers and draws them as
    /// constant fog, so the number is kept as given.
    int type = 1;
    double distance = 0;     ///< the distance at which 1/e of the light is left; 0: no fog
    Color color{};           ///< filter tints what passes through, transmit is the least left
    double offset = 0;       ///< ground fog: fog_offset, the height below which it is dense
    double altitude = 0;     ///< ground fog: fog_alt, how fast it thins above the offset
    glm::dvec3 up{0, 1, 0};  ///< unit; the direction ground fog's heights are measured along
    /// turbulence: the density varies with POV-Ray's Turbulence() at the middle of the ray,
    /// scaled component-wise by `turbulence`.
    bool turbulent = false;
    glm::dvec3 turbulence{0};
    double turbDepth = 0.5;
    int octaves = 6;
    double omega = 0.5, lambda = 2.0;
};

/// \brief One of POV-Ray's rainbows, resolved as its parser leaves it (angles in radians).
struct Rainbow {
    glm::dvec3 antisolar{0, 0, 1};  ///< unit: `direction`, away from the sun
    glm::dvec3 up{0, 1, 0};         ///< unit, perpendicular to antisolar
    glm::dvec3 right{1, 0, 0};      ///< unit, up x antisolar
    double angle = 0;               ///< where the colour map starts: (angle - width/2), in radians
    double width = 0;       ///< the angular width the colour map spans, radians; 0: no rainbow
    double distance = 1e7;  ///< POV-Ray's MAX_DISTANCE by default; 0: no rainbow
    double jitter = 0;
    /// Half the arc's angle, and where its fading starts, in radians (POV-Ray's arc_angle
    /// default is 180 taken as radians: a full circle).
    double arcAngle = 180.0, falloffAngle = 180.0, falloffWidth = 0;
    /// The colours across the band, index 0 at the inner edge; empty: no rainbow (POV-Ray
    /// draws none without a color_map).
    std::vector<ColorMapEntry> colorMap;
};

/// \brief Everything the renderer needs; produced by the evaluator.
struct Description {
    Camera camera{};
    std::vector<Light> lights;
    std::vector<Object> objects;  ///< top level, in source order: the object index is the position
    Settings settings{};
    std::optional<SkySphere> skySphere;  ///< the last sky_sphere of the scene
    std::vector<Fog> fogs;               ///< in source order
    std::vector<Rainbow> rainbows;       ///< in source order
    /// Every image file the pigments read, once each (loaded before rendering).
    std::vector<std::shared_ptr<ImageFile>> images;
};

}  // namespace nsc::scene
