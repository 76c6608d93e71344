// Values of the scene language as the evaluator holds them.
//
// Design note. Numbers, vectors and colours live inline (five doubles and a component count,
// as POV-Ray's own expression evaluator does); everything larger is shared and immutable
// (strings, objects, textures) or copy-on-write (arrays), so passing values around, storing
// them in symbol tables and copying them into macro scopes never deep-copies big data.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "lang/syntax/ast.h"
#include "renderer/scene/description.h"
#include "renderer/scene/function.h"

namespace nsc::lang {

enum class ValueKind {
    None,
    Float,
    Vector,
    Color,
    String,
    Array,
    Object,
    Pigment,
    Finish,
    Texture,
    Interior,
    Camera,
    Transform,
    Macro,
    Ignored,     ///< a declared block nsc ignores (normal, color_map, ...): using it does nothing
    File,        ///< a file opened by #fopen
    Spline,      ///< spline { ... }, called as S(t)
    Function,    ///< function { ... } compiled: a scene::FunctionProgram, called as F(x, y, z)
    ColorMap,    ///< color_map { ... }: its entries as given
    PigmentMap,  ///< pigment_map { ... }: its entries as given
    TextureMap,  ///< texture_map { ... }: its entries as given
    InteriorTexture,  ///< interior_texture { ... }: the texture seen from inside
    Material,         ///< material { ... }: a texture, an interior_texture and an interior
    Normal,           ///< normal { ... }
    SlopeMap,         ///< slope_map { ... }: its entries as given
    NormalMap,        ///< normal_map { ... }: its entries as given
    SkySphere,        ///< sky_sphere { ... } (lang/build/atmosphere.cpp)
    Fog,              ///< fog { ... }
    Rainbow,          ///< rainbow { ... }
    PigmentPattern,   ///< pigment_pattern { ... }: its pigment, as a pattern's value
    Warp,             ///< warp { ... } in a pattern: a scene::Warp
    /// clipped_by { } (n 0) or bounded_by { } (n 1): the objects as a CSG node's children;
    /// num[0] 1 for `clipped_by { bounded_by }` (the other list, shared)
    ClipBound,
};

const char* KindName(ValueKind kind);

/// POV-Ray's truth test: a float is true when |x| > 1e-10 (its parser's EPSILON), so tiny
/// rounding residue counts as false in #if, #while, !, &, | and ?:.
inline bool IsTrue(double x) {
    return x > 1e-10 || x < -1e-10;
}

struct Value;
class SceneFile;

/// \brief A spline { } as POV-Ray 3.7 keeps it: (time, 5-D point) entries sorted by time, a
/// time given twice keeping its last point; `terms` is the widest point's component count.
struct SplineValue {
    enum class Type { Linear, Quadratic, Cubic, Natural };
    Type type = Type::Linear;
    struct Entry {
        double time = 0;
        double point[5] = {0, 0, 0, 0, 0};
    };
    std::vector<Entry> entries;
    int terms = 2;
};

struct ArrayValue {
    std::vector<std::int64_t> dims;
    std::vector<Value> elems;  ///< row-major; kind None = not yet initialised
    bool isList = false;       ///< a `{ ... }` list or a long `< ... >` (matrix)
};

/// \brief An object as the evaluator builds it: CSG children kept as a tree until the scene
/// is finished, with the bookkeeping POV-Ray needs for texture inheritance.
struct ObjNode {
    scene::Object obj;              ///< shape, transform, texture; a Csg's children are below
    std::vector<ObjNode> children;  ///< CSG children (world-composed transforms)
    bool textured = false;          ///< a texture/pigment/finish was given (not inherited)
    bool inheritsTexture = false;   ///< carries a CSG parent's texture (moves with transforms)
    /// An interior was given (interior { } or a material's): a CSG's reaches the children
    /// that have none, as POV-Ray's Post_Process hands them its own.
    bool hasInterior = false;
    bool isLight = false;
    scene::Light light;  ///< for light_source (position already transformed)
    /// What this node is to the light it is a child of: its looks_like or projected_through
    /// object (lang/build/lights.cpp), moved with the light.
    enum class LightPart : std::uint8_t { None, LooksLike, ProjectedThrough };
    LightPart lightPart = LightPart::None;
    /// A light part's own modifiers, the transform they composed (lang/build/lights.cpp).
    glm::dmat4 partModifiers{1.0};
    std::uint32_t depth = 1;   ///< CSG levels, this one included
    std::size_t parts = 1;     ///< objects in the tree, this one included
    bool clipsLinked = false;  ///< clipped_by { bounded_by } or the reverse was given
};

/// \brief A material: what of a texture, an interior_texture and an interior it gives (null:
/// not given, the object keeps its own).
struct MaterialValue {
    std::shared_ptr<const scene::Texture> texture;
    std::shared_ptr<const scene::Texture> interiorTexture;
    std::shared_ptr<const scene::Interior> interior;
};

/// \brief A camera value: the resolved camera plus what a later `camera { C ... }` needs.
struct CameraValue {
    scene::Camera camera;
    glm::dvec3 sky{0, 1, 0};
    glm::dvec3 lookAt{0, 0, 1};
    double angle = -1;
    bool focalSet = false;  ///< a focal_point gave the focal distance (a copy keeps it)
};

/// \brief A transform value: its matrix and, composed beside it step by step as POV-Ray does,
/// its inverse (which a pattern's point goes through; inverting the composed matrix differs in
/// the last bits).
struct TransformValue {
    glm::dmat4 matrix{1.0};
    glm::dmat4 inverse{1.0};
};

struct Value {
    ValueKind kind = ValueKind::None;
    int n = 0;  ///< components of a Float (1), Vector (2..5) or Color (5)
    double num[5] = {0, 0, 0, 0, 0};
    std::variant<std::monostate, std::shared_ptr<const std::string>, std::shared_ptr<ArrayValue>,
                 std::shared_ptr<const ObjNode>, std::shared_ptr<const scene::Pigment>,
                 std::shared_ptr<const scene::Finish>, std::shared_ptr<const scene::Texture>,
                 std::shared_ptr<const scene::Interior>, std::shared_ptr<const CameraValue>,
                 std::shared_ptr<const TransformValue>, const Item*, std::shared_ptr<SceneFile>,
                 std::shared_ptr<const SplineValue>, std::shared_ptr<const scene::FunctionProgram>,
                 std::shared_ptr<const std::vector<scene::ColorMapEntry>>,
                 std::shared_ptr<const std::vector<scene::PigmentMapEntry>>,
                 std::shared_ptr<const std::vector<scene::TextureMapEntry>>,
                 std::shared_ptr<const MaterialValue>, std::shared_ptr<const scene::Normal>,
                 std::shared_ptr<const std::vector<scene::SlopeMapEntry>>,
                 std::shared_ptr<const std::vector<scene::NormalMapEntry>>,
                 std::shared_ptr<const scene::SkySphere>, std::shared_ptr<const scene::Fog>,
                 std::shared_ptr<const scene::Rainbow>, std::shared_ptr<const scene::Warp>>
        ref;

    static Value Float(double f) {
        Value r;
        r.kind = ValueKind::Float;
        r.n = 1;
        r.num[0] = f;
        return r;
    }
    static Value Vector(int n, const double* c) {
        Value r;
        r.kind = ValueKind::Vector;
        r.n = n;
        for (int i = 0; i < n; ++i) r.num[i] = c[i];
        return r;
    }
    static Value Vec3(glm::dvec3 p) {
        double c[3] = {p.x, p.y, p.z};
        return Vector(3, c);
    }
    static Value Color(const double* c) {
        Value r;
        r.kind = ValueKind::Color;
        r.n = 5;
        for (int i = 0; i < 5; ++i) r.num[i] = c[i];
        return r;
    }
    static Value String(std::string s) {
        Value r;
        r.kind = ValueKind::String;
        r.ref = std::make_shared<const std::string>(std::move(s));
        return r;
    }
    bool IsNumeric() const {
        return kind == ValueKind::Float || kind == ValueKind::Vector || kind == ValueKind::Color;
    }
    const std::string& Str() const { return *std::get<std::shared_ptr<const std::string>>(ref); }
    const std::shared_ptr<ArrayValue>& Arr() const {
        return std::get<std::shared_ptr<ArrayValue>>(ref);
    }
    const ObjNode& Obj() const { return *std::get<std::shared_ptr<const ObjNode>>(ref); }
    glm::dvec3 AsVec3() const { return {num[0], num[1], num[2]}; }
};

}  // namespace nsc::lang
