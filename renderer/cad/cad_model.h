// A CAD model as the import writes it: parts made of NURBS patches with trim loops, placed by
// assemblies. Plain data, free of OpenCASCADE types, so the writer and the tests' reader of
// the .inc share it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace nsc::cad {

using Rgb = std::array<double, 3>;

/// A 2-D rational B-spline in the patch's (u,v): points are <u, v, w>, Euclidean with weight w.
/// Clamped: knots.size() == points.size() + order.
struct TrimCurve {
    int order = 2;
    std::vector<double> knots;
    std::vector<std::array<double, 3>> points;
};

/// A closed chain of curves, each starting where the one before it ends.
struct TrimLoop {
    std::vector<TrimCurve> curves;
};

/// One face as a trimmed `nurbs_patch`: points <x, y, z, w> Euclidean with weight w, u fastest.
struct Patch {
    int orderU = 2, orderV = 2;
    int countU = 0, countV = 0;
    std::vector<double> knotsU, knotsV;
    std::vector<std::array<double, 4>> points;
    std::vector<TrimLoop> loops;  ///< the outer wire first, then the holes
    std::string kind;             ///< the face's surface before conversion ("plane", ...)
    bool reversed = false;        ///< the face was REVERSED: written with u mirrored
    std::optional<Rgb> color;
};

/// A face that could not be written, and why.
struct Skipped {
    int face = 0;  ///< 1-based, in the part's face order
    std::string reason;
};

struct Part {
    std::string name;   ///< identifier of its #declare
    std::string label;  ///< the name the file gives it (may be empty)
    std::vector<Patch> patches;
    std::vector<Skipped> skipped;
    std::optional<Rgb> color;
    int faceCount = 0;
};

/// A row-major 3x4 affine map: x' = M[0..2] . x + M[3], and so on for y and z.
using Placement = std::array<double, 12>;
inline constexpr Placement kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

/// A placed part or assembly (exactly one of the two indices is set).
struct Instance {
    int part = -1;
    int assembly = -1;
    Placement placement = kIdentity;
    std::optional<Rgb> color;  ///< the colour the file gives this placement (a component's)
};

struct Assembly {
    std::string name;
    std::string label;
    std::vector<Instance> children;
};

struct Model {
    std::string format;    ///< "STEP" or "IGES"
    std::string fileUnit;  ///< the length unit the file declares, as OpenCASCADE names it
    std::vector<Part> parts;
    std::vector<Assembly> assemblies;  ///< children before the assemblies that use them
    std::vector<Instance> roots;
};

}  // namespace nsc::cad
