// Accuracy of a render against a reference (see accuracy.h for the classification).
//
// The reference polish works on the scene description, not on the renderer's internals: the
// renderer reports a hit by top-level object index and (u, v), so the polish rebuilds the NURBS
// surfaces of each object, picks the one whose point at (u, v) is nearest the reported hit
// (a union of patches shares one object index), and runs Newton on the full ray–surface system
// S(u, v) = o + t·d in object space, where t is the same as in the world for an affine map.
#include "renderer/accuracy/accuracy.h"
#include "renderer/accuracy/percentile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "renderer/cameras/camera.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/nurbs/surface.h"

namespace nsc::accuracy {

namespace {

/// A NURBS surface of the scene placed in the world, with the top-level object it belongs to.
struct PlacedSurface {
    std::unique_ptr<nurbs::Surface> surface;
    glm::dmat4 worldFromObject{1.0}, objectFromWorld{1.0};
    int objectIndex = -1;
};

void CollectSurfaces(const scene::Object& object, int objectIndex,
                     std::vector<PlacedSurface>& out) {
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape)) {
        for (const auto& child : csg->children) CollectSurfaces(child, objectIndex, out);
        return;
    }
    const auto* patch = std::get_if<scene::NurbsPatch>(&object.shape);
    if (!patch) return;
    const double det = glm::determinant(object.worldFromObject);
    if (!std::isfinite(det) || std::abs(det) < 1e-300) return;  // the renderer skips it too
    PlacedSurface placed;
    try {
        placed.surface = std::make_unique<nurbs::Surface>(*patch);
    } catch (const std::exception&) {
        return;  // invalid data: the renderer skips it
    }
    placed.worldFromObject = object.worldFromObject;
    placed.objectFromWorld = glm::inverse(object.worldFromObject);
    placed.objectIndex = objectIndex;
    out.push_back(std::move(placed));
}

std::vector<PlacedSurface> SceneSurfaces(const scene::Description& scene) {
    std::vector<PlacedSurface> out;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        CollectSurfaces(scene.objects[i], static_cast<int>(i), out);
    return out;
}

glm::dvec3 Transform(const glm::dmat4& m, const glm::dvec3& p) {
    return glm::dvec3(m * glm::dvec4(p, 1.0));
}
glm::dvec3 TransformDir(const glm::dmat4& m, const glm::dvec3& d) {
    return glm::dvec3(m * glm::dvec4(d, 0.0));
}

/// Newton on F(u, v, t) = S(u, v) - (o + t·d) = 0 from (u, v, t), object space, Cramer's rule
/// on J = [Su Sv -d]. Succeeds when |F| stops above `tolerance` and (u, v) stays in the render
/// range; the solution replaces (u, v, t).
bool Polish(const nurbs::Surface& s, const glm::dvec3& o, const glm::dvec3& d, double tolerance,
            glm::dvec2* uv, double* t) {
    const glm::dvec2 ur = s.URange(), vr = s.VRange();
    double u = uv->x, v = uv->y, tt = *t;
    for (int it = 0; it < 30; ++it) {
        const nurbs::SurfaceDerivs e = s.EvaluateDerivs(u, v, 1);
        const glm::dvec3 F = e.S - (o + tt * d);
        if (glm::length(F) <= tolerance && it > 0) break;
        const glm::dmat3 J(e.Su, e.Sv, -d);  // columns
        const double det = glm::determinant(J);
        if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
        const glm::dvec3 step = glm::inverse(J) * F;
        u -= step.x, v -= step.y, tt -= step.z;
        if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(tt)) return false;
        u = std::clamp(u, ur.x, ur.y);
        v = std::clamp(v, vr.x, vr.y);
        if (it == 29) {
            const glm::dvec3 F2 = s.Evaluate(u, v) - (o + tt * d);
            if (glm::length(F2) > tolerance) return false;
        }
    }
    *uv = {u, v};
    *t = tt;
    return true;
}

}  // namespace

double Accuracy::FailureRate() const {
    return double(holes + falseHits + wrongRoots) / double(std::max(1L, referenceNurbs));
}

Capture RenderWithHits(const scene::Description& scene, render::Options options) {
    Capture capture;
    options.pixelHits = &capture.hits;
    capture.image = render::Render(scene, options, &capture.stats);
    return capture;
}

Capture RenderReference(const scene::Description& scene, const render::Options& options) {
    render::Options o = options;
    o.cameraMethod = scene::NurbsMethod::Clip;
    o.secondaryMethod = scene::NurbsMethod::Clip;
    render::MethodParameters parameters;
    parameters.clipParamTolerance = 1e-10;  // 1000x below the default; the polish does the rest
    o.methodParameters = &parameters;
    Capture capture = RenderWithHits(scene, o);

    const std::vector<PlacedSurface> surfaces = SceneSurfaces(scene);
    const double diagonal = std::max(NurbsDiagonal(scene), 1e-300);
    const int width = capture.image.width, height = capture.image.height;
    std::uint64_t polished = 0, failed = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            render::PixelHit& hit = capture.hits[static_cast<size_t>(y) * width + x];
            if (hit.method == render::MethodId::None) continue;  // not a NURBS hit
            // The surface of this object whose point at (u, v) is nearest the reported hit.
            const PlacedSurface* best = nullptr;
            double bestDistance = std::numeric_limits<double>::infinity();
            for (const PlacedSurface& p : surfaces) {
                if (p.objectIndex != hit.objectIndex) continue;
                const double dist = glm::length(
                    Transform(p.worldFromObject, p.surface->Evaluate(hit.uv.x, hit.uv.y)) -
                    hit.point);
                if (dist < bestDistance) bestDistance = dist, best = &p;
            }
            if (!best || bestDistance > 1e-3 * diagonal) {
                ++failed;
                continue;
            }
            const math::Ray ray =
                render::GenerateCameraRay(scene.camera, width, height, x + 0.5, y + 0.5);
            const glm::dvec3 o3 = Transform(best->objectFromWorld, ray.origin);
            const glm::dvec3 d3 = TransformDir(best->objectFromWorld, ray.direction);
            const double scale =
                std::max(glm::length(best->surface->HullBounds().Diagonal()), 1e-300);
            glm::dvec2 uv = hit.uv;
            double t = hit.t;
            if (!Polish(*best->surface, o3, d3, 1e-14 * scale, &uv, &t) ||
                std::abs(t - hit.t) * glm::length(ray.direction) > 1e-4 * diagonal) {
                ++failed;  // keep clip's hit (already within its tight tolerance)
                continue;
            }
            hit.uv = uv;
            hit.t = t;
            hit.point = ray.At(t);
            glm::dvec3 n = best->surface->Normal(uv.x, uv.y);
            n = glm::normalize(glm::transpose(glm::dmat3(best->objectFromWorld)) * n);
            if (glm::dot(n, hit.shadingNormal) < 0) n = -n;
            hit.shadingNormal = n;
            ++polished;
        }
    }
    capture.stats.counters["reference.polished"] += polished;
    capture.stats.counters["reference.polish_failed"] += failed;
    return capture;
}

double NurbsDiagonal(const scene::Description& scene) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()),
        hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for (const PlacedSurface& p : SceneSurfaces(scene)) {
        const nurbs::Surface& s = *p.surface;
        for (int j = 0; j < s.CountV(); ++j)
            for (int i = 0; i < s.CountU(); ++i) {
                const glm::dvec3 w = Transform(p.worldFromObject, s.ControlPoint(i, j));
                lo = glm::min(lo, w), hi = glm::max(hi, w);
                any = true;
            }
    }
    return any ? glm::length(hi - lo) : 0.0;
}

Accuracy Compare(const Capture& reference, const Capture& test, double diagonal,
                 const CompareOptions& options) {
    Accuracy a;
    a.diagonal = diagonal;
    const size_t n = std::min(reference.hits.size(), test.hits.size());
    a.pixels = static_cast<long>(n);
    const double tol = options.rootTolerance * diagonal;
    std::vector<double> pointErrors, normalErrors, pixelErrors;
    for (size_t i = 0; i < n; ++i) {
        const render::PixelHit& r = reference.hits[i];
        const render::PixelHit& t = test.hits[i];
        const bool rHit = r.objectIndex >= 0, tHit = t.objectIndex >= 0;
        const bool rNurbs = rHit && r.method != render::MethodId::None,
                   tNurbs = tHit && t.method != render::MethodId::None;
        if (rNurbs) ++a.referenceNurbs;
        if (tNurbs) ++a.testNurbs;
        if (!rNurbs && !tNurbs) continue;  // "other"
        const double distance = (rHit && tHit) ? glm::length(t.point - r.point) : 0.0;
        pixelErrors.push_back(
            rHit && tHit ? std::min(1.0, diagonal > 0 ? distance / diagonal : distance) : 1.0);
        if (rNurbs) {
            if (!tHit) {
                ++a.holes;
            } else if (t.objectIndex == r.objectIndex && distance <= tol) {
                ++a.agree;
                pointErrors.push_back(diagonal > 0 ? distance / diagonal : distance);
                const double c =
                    glm::dot(r.shadingNormal, t.shadingNormal) /
                    std::max(glm::length(r.shadingNormal) * glm::length(t.shadingNormal), 1e-300);
                normalErrors.push_back(std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
            } else if (t.t > r.t && (t.objectIndex != r.objectIndex || !tNurbs)) {
                ++a.holes;  // seen through the surface: a crack or a missed silhouette
            } else {
                ++a.wrongRoots;  // another fold of the same object, or something nearer
            }
        } else {
            // The test hits a NURBS surface the reference does not see there.
            if (!rHit || t.t < r.t)
                ++a.falseHits;
            else
                ++a.wrongRoots;  // behind the reference's (non-NURBS) nearer hit
        }
    }
    if (!pointErrors.empty()) {
        a.pointErrorMax = *std::max_element(pointErrors.begin(), pointErrors.end());
        const long within = std::count_if(pointErrors.begin(), pointErrors.end(),
                                          [](double e) { return e <= 1e-6; });
        a.withinOneMillionth = double(within) / double(pointErrors.size());
        a.pointErrorMedian = Percentile(pointErrors, 0.5);
        a.pointErrorP99 = Percentile(pointErrors, 0.99);
    }
    a.pixelErrorP99 = Percentile(pixelErrors, 0.99);
    if (!normalErrors.empty()) {
        a.normalErrorMaxDeg = *std::max_element(normalErrors.begin(), normalErrors.end());
        a.normalErrorMedianDeg = Percentile(normalErrors, 0.5);
        a.normalErrorP99Deg = Percentile(normalErrors, 0.99);
    }
    const size_t channels = std::min(reference.image.rgba.size(), test.image.rgba.size()) / 4;
    double sum = 0;
    for (size_t p = 0; p < channels; ++p)
        for (int c = 0; c < 3; ++c) {
            const double d =
                double(reference.image.rgba[p * 4 + c]) - double(test.image.rgba[p * 4 + c]);
            sum += d * d;
        }
    const double mse = channels ? sum / double(channels * 3) : 0.0;
    a.rmse = std::sqrt(mse);
    a.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
    return a;
}

}  // namespace nsc::accuracy
