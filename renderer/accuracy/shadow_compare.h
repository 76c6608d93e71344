// Shadow rays of the random rational cases judged against the subdivision reference: the
// secondary rays of `nsc bench --stability --random`.
//
// Design note. From the reference's nearest root of each camera ray (a point on the surface to
// 1e-12), a ray runs to each point light. It is occluded when the reference finds a root with
// t in (tMin, 1), tMin = 1e-5 of the diagonal over the ray's length: what lies closer to the
// start is the start itself. Each method answers the same ray through its secondary-ray entry
// (NurbsMethod::IntersectSecondary, any hit, with the start's (u, v) on the surface it leaves),
// built for the case's surfaces as the renderer builds it. A *leak* is a ray the reference
// finds occluded and the method not (light through a hole), a *false shadow* the reverse
// (acne, a phantom occluder).
#pragma once

#include <vector>

#include "renderer/accuracy/subdivision_reference.h"
#include "renderer/scene/description.h"

namespace nsc::accuracy {

struct ShadowComparison {
    long rays = 0;      ///< shadow rays judged (camera rays with a root × point lights)
    long occluded = 0;  ///< of those, occluded by the reference
    long leaks = 0, falseShadows = 0;
    /// (leaks + falseShadows) / max(1, rays).
    double FailureRate() const;
};

/// The reference's answer for each camera ray × light (ray-major): 1 occluded, 0 lit, -1 not
/// judged (the camera ray has no root, or the reference left the shadow ray unresolved).
/// `threads` workers (0: hardware threads); the answers do not depend on them.
std::vector<signed char> ReferenceShadows(const scene::Description& scene,
                                          const SubdivisionReference& reference,
                                          const std::vector<ReferenceRay>& cameraRays, int threads);

/// `cameraRays` are the reference's rays of the case's camera (TraceCameraRays), `shadows`
/// ReferenceShadows of them; `method` the secondary method to judge. Only top-level NURBS
/// patches are placed (the random cases have nothing else).
ShadowComparison CompareShadowRays(const scene::Description& scene,
                                   const SubdivisionReference& reference,
                                   const std::vector<ReferenceRay>& cameraRays,
                                   const std::vector<signed char>& shadows,
                                   scene::NurbsMethod method);

}  // namespace nsc::accuracy
