// Ray-by-ray comparison with the subdivision reference (see reference_compare.h).

#include "renderer/accuracy/reference_compare.h"

#include "renderer/accuracy/percentile.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace nsc::accuracy {

const char* NameOf(RayClass c) {
    switch (c) {
        case RayClass::Unresolved:
            return "unresolved";
        case RayClass::Neither:
            return "neither";
        case RayClass::Agree:
            return "agree";
        case RayClass::Hole:
            return "hole";
        case RayClass::Farther:
            return "farther root";
        case RayClass::Off:
            return "off the surface";
        case RayClass::FalseHit:
            return "false hit";
    }
    return "?";
}

double ReferenceComparison::FailureRate() const {
    return double(holes + farther + off + falseHits) / double(std::max(1L, referenceHits));
}

ReferenceComparison CompareToReference(const SubdivisionReference& reference,
                                       const std::vector<ReferenceRay>& rays,
                                       const std::vector<render::PixelHit>& hits,
                                       const ReferenceCompareOptions& options,
                                       std::vector<RayClass>* classes) {
    ReferenceComparison c;
    const double diagonal = std::max(reference.Diagonal(), 1e-300);
    c.diagonal = reference.Diagonal();
    const double tol = options.rootTolerance * diagonal;
    std::vector<double> pointErrors, uvErrors;
    const size_t n = std::min(rays.size(), hits.size());
    if (classes) classes->assign(n, RayClass::Neither);
    auto mark = [&](size_t i, RayClass k) {
        if (classes) (*classes)[i] = k;
    };
    for (size_t i = 0; i < n; ++i) {
        const ReferenceRay& ray = rays[i];
        const render::PixelHit& hit = hits[i];
        ++c.rays;
        if (ray.unresolved) {
            ++c.unresolved;
            mark(i, RayClass::Unresolved);
            continue;
        }
        if (ray.roots.size() >= 3) ++c.multiRoot;
        // Only NURBS answers count: the random cases hold nothing else.
        const bool testHit = hit.objectIndex >= 0 && hit.method != render::MethodId::None;
        const bool refHit = !ray.roots.empty();
        if (refHit) ++c.referenceHits;
        if (testHit) ++c.testHits;
        if (!refHit) {
            if (testHit) ++c.falseHits, mark(i, RayClass::FalseHit);
            continue;
        }
        if (!testHit) {
            ++c.holes;
            mark(i, RayClass::Hole);
            continue;
        }
        const ReferenceRoot& r = ray.roots.front();
        const double distance = glm::length(hit.point - r.point);
        if (hit.objectIndex == r.objectIndex && distance <= tol) {
            ++c.agree;
            mark(i, RayClass::Agree);
            c.tErrorMax = std::max(c.tErrorMax, std::abs(hit.t - r.t) / diagonal);
            pointErrors.push_back(distance / diagonal);
            if (auto p = reference.PointAt(hit.objectIndex, hit.uv, hit.point))
                uvErrors.push_back(glm::length(*p - r.point) / diagonal);
            continue;
        }
        double nearest = INFINITY;
        bool another = false;
        for (const ReferenceRoot& k : ray.roots) {
            const double dk = glm::length(hit.point - k.point);
            nearest = std::min(nearest, dk);
            another = another || (k.objectIndex == hit.objectIndex && dk <= tol);
        }
        if (another) {
            ++c.farther;
            mark(i, RayClass::Farther);
            c.fartherMax = std::max(c.fartherMax, (hit.t - r.t) / diagonal);
        } else {
            ++c.off;
            mark(i, RayClass::Off);
            c.offMax = std::max(c.offMax, nearest / diagonal);
        }
    }
    if (!pointErrors.empty()) {
        c.pointErrorMax = *std::max_element(pointErrors.begin(), pointErrors.end());
        c.pointErrorP99 = Percentile(pointErrors, 0.99);
    }
    if (!uvErrors.empty()) {
        c.uvErrorMax = *std::max_element(uvErrors.begin(), uvErrors.end());
        c.uvErrorP99 = Percentile(uvErrors, 0.99);
    }
    return c;
}

}  // namespace nsc::accuracy
