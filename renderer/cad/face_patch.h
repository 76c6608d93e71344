// One OpenCASCADE face as a trimmed nurbs_patch (cad_model.h).
#pragma once

#include <TopoDS_Face.hxx>

#include <optional>
#include <string>
#include <vector>

#include "renderer/cad/cad_model.h"

namespace nsc::cad {

struct FaceConversion {
    std::optional<Patch> patch;         ///< empty when the face could not be converted
    std::string error;                  ///< why not
    std::vector<std::string> warnings;  ///< what was approximated or repaired
};

/// The name of the face's surface type ("plane", "cylinder", "B-spline", ...).
std::string SurfaceKind(const TopoDS_Face& face);

/// Whether GeomConvert turns the face's surface into a NURBS exactly (analytic surfaces,
/// revolutions and extrusions of exact curves, Bézier and B-spline surfaces).
bool ConvertsExactly(const TopoDS_Face& face);

/// Writes `nurbs` (the face after BRepBuilderAPI_NurbsConvert: a B-spline surface with
/// B-spline pcurves) as a patch: knots unperiodised, each wire a loop of its edges' pcurves in
/// wire order, and a REVERSED face mirrored in u (u -> u0 + u1 - u on the points, knots and
/// loops) so that dS/du x dS/dv points out of the solid as the face's normal does.
FaceConversion ConvertFace(const TopoDS_Face& nurbs);

}  // namespace nsc::cad
