// The faces of a STEP or IGES file as OpenCASCADE reads them, for the tests' oracle: the
// plain readers (no XCAF), the whole file as one shape, faces in TopExp_Explorer order.
#pragma once

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

namespace nsc::cad::test {

struct OcctFaces {
    TopoDS_Shape shape;
    std::vector<TopoDS_Face> faces;  ///< as read (with their orientation)
    /// The same as NURBS: B-spline and Bezier faces as they are, the others after
    /// BRepBuilderAPI_NurbsConvert (FORWARD, as its ModifiedShape answers)
    std::vector<TopoDS_Face> nurbs;
    double diagonal = 0;  ///< of the shape's bounding box
};

/// Throws std::runtime_error when the file cannot be read.
OcctFaces LoadFaces(const std::string& path);

}  // namespace nsc::cad::test
