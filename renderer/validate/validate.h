// Validation of our NURBS evaluation against OpenSubdiv, for the surfaces it can represent.
//
// Design note. OpenSubdiv reaches only uniform, non-rational, bicubic spans; for those its limit
// evaluation is an independent implementation of the same surface, so the distance between the
// two is a test of our kernel and the reference meshes it produces are ground-truth stand-ins
// for `nsc validate`. Two ways in: a surface whose knot vectors are uniformly spaced is one
// B-spline net as it stands; a surface whose knots have Bézier form (multiplicity 3 inside, 4 at
// the ends: a single Bézier patch, or a set of them such as the teapot) is taken patch by patch
// through the exact Bézier-to-B-spline basis change. Anything else is listed as ineligible with
// the reason; nothing is approximated.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "renderer/validate/osd_net.h"

namespace nsc::nurbs {
class Surface;
}

namespace nsc::validate {

enum class Eligibility {
    UniformBSpline,  ///< uniform knots in both directions: the control net itself
    BezierPatches,   ///< Bézier-form knots: each patch through the basis change
    Rational,        ///< weights differ
    NotBicubic,      ///< an order other than 4
    NonUniform,      ///< knots neither uniform nor of Bézier form
    Invalid,         ///< an empty surface
};

const char* EligibilityName(Eligibility e);

struct ValidateOptions {
    int level = 4;           ///< uniform refinement level of the reference meshes (0..7)
    int samplesPerSpan = 8;  ///< evaluation samples per span and direction (plus the ends)
    bool buildMesh = true;   ///< also build the limit-projected reference mesh
    /// Largest acceptable deviation; <= 0 means 1e-12 * max(1, hull diagonal).
    double bound = 0;
};

/// \brief The result for one surface.
struct ValidationReport {
    Eligibility eligibility = Eligibility::Invalid;
    bool eligible = false;
    std::string reason;           ///< why not eligible (empty when eligible)
    int nets = 0;                 ///< OpenSubdiv nets built (1, or one per Bézier patch)
    int level = 0;                ///< level actually used for the mesh
    std::size_t samples = 0;      ///< evaluation points compared
    double maxEvalDeviation = 0;  ///< max |ours - OpenSubdiv limit evaluation| at the samples
    double maxMeshDeviation = 0;  ///< max |ours - limit-projected mesh vertex| at its (u, v)
    double bound = 0;             ///< the bound both deviations are held to
    bool passed = false;          ///< eligible and both deviations <= bound
    ReferenceMesh mesh;           ///< reference mesh over the render range (if requested)
};

/// Eligibility of a surface for OpenSubdiv, with a human-readable reason when not eligible.
Eligibility CheckEligibility(const nurbs::Surface& surface, std::string* reason = nullptr);

/// The OpenSubdiv nets that represent an eligible surface (empty when ineligible).
std::vector<UniformNet> ToUniformNets(const nurbs::Surface& surface);

ValidationReport ValidateSurface(const nurbs::Surface& surface, const ValidateOptions& options);
inline ValidationReport ValidateSurface(const nurbs::Surface& surface, int level) {
    ValidateOptions o;
    o.level = level;
    return ValidateSurface(surface, o);
}

}  // namespace nsc::validate
