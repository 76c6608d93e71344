// Accuracy of a render against a reference: the measurements `nsc bench` and the stability
// suite (tests/stability/) report.
//
// Design note. Both consumers compare what the camera ray through each pixel centre hits, in
// double precision (render::Options::pixelHits), never the 32-bit AOV file: hit-point errors
// of 1e-9 of the diagonal must be measurable. The reference is computed once per scene by
// `clip` at a tight tolerance for every ray, each hit then polished by Newton in double
// precision on the exact surface. A pixel is classified, reference against test, as
//   agree       both hit the same object, hit points within `rootTolerance` × diagonal;
//   hole        the reference hits a NURBS surface, the test sees nothing there or something
//               farther away (a crack, a missed silhouette);
//   false hit   the test hits a NURBS surface where the reference hits nothing or something
//               nearer (a phantom surface);
//   wrong root  both hit, but a different object, or the same object more than
//               rootTolerance × diagonal away (another fold of the surface, or a bad solve).
// Pixels where neither hits a NURBS surface are "other" and not counted as NURBS pixels.
#pragma once

#include <string>
#include <vector>

#include "renderer/render/render.h"
#include "renderer/scene/description.h"

namespace nsc::accuracy {

/// \brief Per-pixel classification counts and error statistics of one test render.
struct Accuracy {
    long pixels = 0;          ///< width × height
    long referenceNurbs = 0;  ///< pixels whose reference hit is a NURBS surface
    long testNurbs = 0;       ///< pixels whose test hit is a NURBS surface
    long agree = 0, holes = 0, falseHits = 0, wrongRoots = 0;
    /// Hit-point distance / diagonal over the agreeing pixels.
    double pointErrorMedian = 0, pointErrorP99 = 0, pointErrorMax = 0;
    /// Fraction of agreeing pixels within 1e-6 of the diagonal (the accuracy bound the method
    /// comparisons are held to).
    double withinOneMillionth = 1;
    /// One figure for speed-against-accuracy charts: the 99th percentile, over every pixel that
    /// either capture sees as NURBS, of the hit-point distance / diagonal, where a pixel only
    /// one of them hits counts as 1 (a whole diagonal). Failures on more than 1 % of the pixels
    /// therefore show as 1, small hit-point errors as themselves.
    double pixelErrorP99 = 0;
    /// Angle between shading normals in degrees over the agreeing pixels.
    double normalErrorMedianDeg = 0, normalErrorP99Deg = 0, normalErrorMaxDeg = 0;
    /// Image error of the test's linear RGB against the reference's, over all pixels.
    double rmse = 0, psnr = 0;  ///< psnr in dB for a peak of 1; +inf when identical
    double diagonal = 0;        ///< the scene's NURBS bounding-box diagonal used above
    /// (holes + falseHits + wrongRoots) / max(1, referenceNurbs).
    double FailureRate() const;
};

struct CompareOptions {
    double rootTolerance = 1e-4;  ///< of the diagonal; beyond it a hit is another root
};

/// \brief A render together with its per-pixel hits (double precision).
struct Capture {
    render::Image image;
    std::vector<render::PixelHit> hits;
    render::Stats stats;
};

/// Renders with `options` and records the per-pixel hits (options.pixelHits is set here).
Capture RenderWithHits(const scene::Description& scene, render::Options options);

/// The reference: clip at a tight tolerance for every ray, each NURBS hit polished by Newton in
/// double precision. Same width, height and samples as `options`; method fields are overridden.
Capture RenderReference(const scene::Description& scene, const render::Options& options);

/// Diagonal of the world bounding box of the scene's NURBS surfaces (control hulls
/// transformed by their instances); 0 when the scene has none.
double NurbsDiagonal(const scene::Description& scene);

Accuracy Compare(const Capture& reference, const Capture& test, double diagonal,
                 const CompareOptions& options = {});

}  // namespace nsc::accuracy
