// The shapes the language builds: one table from keyword to builder, and per shape what the
// limits and `nsc dump` read of it.
//
// Design note. A shape is a keyword, a builder that reads its parameters (what follows the
// keyword, before the modifiers every object takes), its object-space box (for the limits on
// where an object may reach) and its fields (for dump). All four live in shape_table.cpp, in
// overload sets that std::visit the description's variant, so a shape added to
// scene::Shape without them does not compile. CSG, `object` and `light_source` are not shapes:
// the object builder (objects.cpp) makes them.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "lang/build/builders.h"

namespace nsc::lang {

/// Reads one shape's parameters from `r`; `loc` is the block's.
using ShapeBuilder = scene::Shape (*)(Evaluator& ev, BlockReader& r, SourceLoc loc);

struct ShapeKind {
    std::string_view keyword;
    ShapeBuilder build;
};

/// Every shape the language builds, in the order `nsc --help` and the docs list them.
std::span<const ShapeKind> ShapeKinds();
/// The shape called `keyword`, or null.
const ShapeKind* FindShapeKind(std::string_view keyword);
/// True for the shapes whose parameters include `function { }` values (isosurface,
/// parametric), which the other objects drop with a warning.
bool ShapeReadsFunctions(std::string_view keyword);
/// POV-Ray's shapes nsc does not build yet: each is read as an empty object (with a warning),
/// so that a scene that only declares them (shapes.inc) still runs.
bool IsUnsupportedShape(std::string_view keyword);

/// The object-space box of a shape (of its control hull for a NURBS: with positive weights the
/// surface lies inside it; for a plane the point nearest the origin of its object space);
/// false for CSG.
bool ObjectBoxOf(const scene::Shape& shape, glm::dvec3& lo, glm::dvec3& hi);

/// One parameter of a shape as dump prints it.
using ShapeFieldValue = std::variant<double, glm::dvec2, glm::dvec3, bool, std::size_t,
                                     const std::vector<double>*, const std::vector<glm::dvec4>*>;
struct ShapeField {
    const char* name;
    ShapeFieldValue value;
};
/// The keyword a shape is written with ("sphere", ..., the CSG operation) and its parameters.
std::string_view ShapeKeyword(const scene::Shape& shape);
std::vector<ShapeField> ShapeFields(const scene::Shape& shape);

// What the builders of lathe, prism, sor and polygon share (shape_table.cpp).
/// The number of points: a float POV-Ray truncates; `at` becomes where it was written.
int ReadPointCount(Evaluator& ev, BlockReader& r, std::string_view shape, SourceLoc& at);
/// Reads `n` 2-D points of `shape` (a located error when fewer follow), each within the
/// limits; `check(i, p, at)` may reject one.
std::vector<glm::dvec2> ReadPoints2(
    Evaluator& ev, BlockReader& r, SourceLoc loc, std::string_view shape, int n,
    const std::function<void(int, glm::dvec2, SourceLoc)>& check = nullptr);
/// Reads the trailing `open` and `sturm` in any order; `open` may be null (a lathe has none).
void ReadOpenSturm(BlockReader& r, bool* open, bool* sturm);

// Builders with files of their own: nurbs_builder.cpp,
scene::Shape BuildNurbs(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildBicubic(Evaluator& ev, BlockReader& r, SourceLoc loc);
// poly_builder.cpp: poly, cubic and quartic.
scene::Shape BuildPoly(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildCubic(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildQuartic(Evaluator& ev, BlockReader& r, SourceLoc loc);
// height_field_builder.cpp.
scene::Shape BuildHeightField(Evaluator& ev, BlockReader& r, SourceLoc loc);
// blob_builder.cpp: blob, and its sphere and cylinder components (a component block is read
// as a blob of one component, marked by a first string kBlobComponentMark + its keyword).
inline constexpr const char* kBlobComponentMark = "\x02blob component ";
scene::Shape BuildBlob(Evaluator& ev, BlockReader& r, SourceLoc loc);
// julia_builder.cpp: julia_fractal.
scene::Shape BuildJuliaFractal(Evaluator& ev, BlockReader& r, SourceLoc loc);
// prism_builder.cpp, sor_builder.cpp, flat_shapes_builder.cpp (disc and polygon).
scene::Shape BuildPrism(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildSor(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildDisc(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildPolygon(Evaluator& ev, BlockReader& r, SourceLoc loc);
// isosurface_builder.cpp: isosurface, and the contained_by { } parametric shares.
scene::Shape BuildIsosurface(Evaluator& ev, BlockReader& r, SourceLoc loc);
void ReadContainedBy(Evaluator& ev, BlockReader& r, const char* what, scene::ContainedBy& c);
// parametric_builder.cpp
scene::Shape BuildParametric(Evaluator& ev, BlockReader& r, SourceLoc loc);
// ovus_builder.cpp, lemon_builder.cpp
scene::Shape BuildOvus(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildLemon(Evaluator& ev, BlockReader& r, SourceLoc loc);
// sphere_sweep_builder.cpp, mesh2_builder.cpp
scene::Shape BuildSphereSweep(Evaluator& ev, BlockReader& r, SourceLoc loc);
scene::Shape BuildMesh2(Evaluator& ev, BlockReader& r, SourceLoc loc);

}  // namespace nsc::lang
