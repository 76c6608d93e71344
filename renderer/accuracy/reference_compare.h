// A method's camera-ray hits judged against the subdivision reference (subdivision_reference.h),
// ray by ray: the figures of the random rational stability cases.
//
// Design note. Unlike accuracy::Compare, which knows only the reference's nearest hit, this
// comparison sees every root of the ray, so it can tell a farther root of the right surface
// (Newton converged to another sheet: `farther`) from a hit that is no root at all (a bad solve,
// or a tessellation's chord: `off`). Classification, reference R (nearest root) against test T,
// both within `rootTolerance` × diagonal counting as the same point:
//   agree    T is R;
//   hole     R exists, T is a miss;
//   farther  T is another root of the ray, farther than R;
//   off      T is no root of the ray within the tolerance (a root nearer than R does not
//            exist, R being the nearest): T lies off the surfaces;
//   false    no root, T is a hit.
// Rays the reference could not resolve are skipped (counted in `unresolved`).
#pragma once

#include <vector>

#include "renderer/accuracy/subdivision_reference.h"
#include "renderer/render/render.h"

namespace nsc::accuracy {

struct ReferenceComparison {
    long rays = 0, unresolved = 0;
    long referenceHits = 0, testHits = 0;
    long multiRoot = 0;  ///< resolved rays with three roots or more (the sheets)
    long agree = 0, holes = 0, farther = 0, off = 0, falseHits = 0;
    /// Over agreeing rays, / diagonal: |t − t_ref|·|d|, hit-point distance, and the distance
    /// between the surface points at the test's (u, v) and the reference's (u, v).
    double tErrorMax = 0, pointErrorP99 = 0, pointErrorMax = 0, uvErrorP99 = 0, uvErrorMax = 0;
    /// Over `farther` rays: the largest (t − t_ref)·|d| / diagonal.
    double fartherMax = 0;
    /// Over `off` rays: the largest distance / diagonal from T to the nearest root of its ray.
    double offMax = 0;
    double diagonal = 0;
    /// (holes + farther + off + falseHits) / max(1, referenceHits).
    double FailureRate() const;
};

/// How one ray was judged (CompareToReference's per-ray output).
enum class RayClass : signed char { Unresolved, Neither, Agree, Hole, Farther, Off, FalseHit };
const char* NameOf(RayClass c);

struct ReferenceCompareOptions {
    double rootTolerance = 1e-4;  ///< of the diagonal, as accuracy::CompareOptions
};

/// `hits` are a render's pixel hits (render::Options::pixelHits), `rays` the reference's rays
/// for the same pixels (TraceCameraRays), whose directions `directionLength` gives (1 for
/// nsc's unit camera rays).
ReferenceComparison CompareToReference(const SubdivisionReference& reference,
                                       const std::vector<ReferenceRay>& rays,
                                       const std::vector<render::PixelHit>& hits,
                                       const ReferenceCompareOptions& options = {},
                                       std::vector<RayClass>* classes = nullptr);

}  // namespace nsc::accuracy
