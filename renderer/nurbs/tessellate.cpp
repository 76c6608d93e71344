#include "renderer/nurbs/tessellate.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/nurbs/surface.h"

namespace nsc::nurbs {

namespace {

// Span boundaries inside [lo, hi], ends included.
std::vector<double> ClipBreaks(const std::vector<double>& breaks, glm::dvec2 range) {
    std::vector<double> out{range.x};
    for (double b : breaks)
        if (b > range.x && b < range.y) out.push_back(b);
    out.push_back(range.y);
    return out;
}

std::vector<double> Samples(const std::vector<double>& breaks, int perSpan) {
    std::vector<double> s;
    s.reserve((breaks.size() - 1) * perSpan + 1);
    for (std::size_t a = 0; a + 1 < breaks.size(); ++a)
        for (int k = 0; k < perSpan; ++k)
            s.push_back(breaks[a] + (breaks[a + 1] - breaks[a]) * double(k) / perSpan);
    s.push_back(breaks.back());
    return s;
}

// Largest distance between the triangle grid and the surface at sample points of every cell
// (edge and diagonal midpoints, a 4 x 4 interior lattice), each compared with the point of the
// triangle at the same (u, v).
double MeasureDeviation(const Surface& surface, Resolution r);

}  // namespace

Tessellation Tessellate(const Surface& surface, Resolution resolution, std::size_t maxVertices) {
    Tessellation t;
    if (!surface.Valid()) return t;
    const std::vector<double> bu = ClipBreaks(surface.BreaksU(), surface.URange());
    const std::vector<double> bv = ClipBreaks(surface.BreaksV(), surface.VRange());
    const double spansU = double(bu.size() - 1), spansV = double(bv.size() - 1);
    int ru = std::max(1, resolution.perSpanU), rv = std::max(1, resolution.perSpanV);
    // Honour the vertex budget by shrinking both directions by the same factor.
    const double budget = double(std::max<std::size_t>(maxVertices, 4));
    const double want = (spansU * ru + 1) * (spansV * rv + 1);
    if (want > budget) {
        const double f = std::sqrt(budget / want);
        ru = std::max(1, int(ru * f));
        rv = std::max(1, int(rv * f));
    }
    const std::vector<double> us = Samples(bu, ru), vs = Samples(bv, rv);
    t.verticesU = int(us.size());
    t.verticesV = int(vs.size());
    const std::size_t n = us.size() * vs.size();
    t.uv.resize(n);
    t.points.resize(n);
    t.normals.resize(n);
    for (int j = 0; j < t.verticesV; ++j)
        for (int i = 0; i < t.verticesU; ++i) {
            const std::size_t k = i + std::size_t(j) * t.verticesU;
            const SurfaceDerivs d = surface.EvaluateDerivs(us[i], vs[j], 1);
            t.uv[k] = {us[i], vs[j]};
            t.points[k] = d.S;
            t.normals[k] = surface.NormalFromDerivs(d, us[i], vs[j]);
        }
    t.indices.reserve(std::size_t(t.verticesU - 1) * (t.verticesV - 1) * 6);
    for (int j = 0; j + 1 < t.verticesV; ++j)
        for (int i = 0; i + 1 < t.verticesU; ++i) {
            const std::uint32_t a = std::uint32_t(i + j * t.verticesU), b = a + 1,
                                c = a + std::uint32_t(t.verticesU), d = c + 1;
            t.indices.insert(t.indices.end(), {a, b, d, a, d, c});
        }
    return t;
}

namespace {

double MeasureDeviation(const Surface& surface, Resolution r) {
    const std::vector<double> bu = ClipBreaks(surface.BreaksU(), surface.URange());
    const std::vector<double> bv = ClipBreaks(surface.BreaksV(), surface.VRange());
    const std::vector<double> us = Samples(bu, r.perSpanU), vs = Samples(bv, r.perSpanV);
    // Cell-local (s, t) samples: edge and diagonal midpoints and a 4 x 4 interior lattice.
    static const double kS[] = {0.5, 0.0, 0.5, 0.125, 0.375, 0.625, 0.875};
    // Bound the cost (at most ~2.5 M evaluations): on huge grids probe a lattice of
    // cells, every `stride`-th in each direction.
    const std::size_t cells = (us.size() - 1) * (vs.size() - 1);
    const std::size_t stride =
        std::max<std::size_t>(1, std::size_t(std::ceil(std::sqrt(double(cells) / 131072.0))));
    double worst = 0;
    for (std::size_t j = 0; j + 1 < vs.size(); j += stride) {
        for (std::size_t i = 0; i + 1 < us.size(); i += stride) {
            const glm::dvec3 a = surface.Evaluate(us[i], vs[j]);
            const glm::dvec3 b = surface.Evaluate(us[i + 1], vs[j]);
            const glm::dvec3 c = surface.Evaluate(us[i], vs[j + 1]);
            const glm::dvec3 d = surface.Evaluate(us[i + 1], vs[j + 1]);
            auto probe = [&](double s, double t) {
                // Triangles (a, b, d) below the diagonal s = t and (a, d, c) above it.
                const glm::dvec3 lin = s >= t ? (1 - s) * a + (s - t) * b + t * d
                                              : (1 - t) * a + s * d + (t - s) * c;
                const glm::dvec3 p = surface.Evaluate(us[i] + s * (us[i + 1] - us[i]),
                                                      vs[j] + t * (vs[j + 1] - vs[j]));
                worst = std::max(worst, glm::length(p - lin));
            };
            probe(0.5, 0.0);
            probe(0.0, 0.5);
            probe(0.5, 0.5);
            for (int y = 3; y < 7; ++y)
                for (int x = 3; x < 7; ++x) probe(kS[x], kS[y]);
            probe(0.5, 1.0);
            probe(1.0, 0.5);
        }
    }
    return worst;
}

}  // namespace

Resolution ChooseResolution(const Surface& surface, double tolerance, int maxPerSpan) {
    maxPerSpan = std::max(1, maxPerSpan);
    if (!surface.Valid()) return {1, 1};
    if (!(tolerance > 0) || !std::isfinite(tolerance)) return {maxPerSpan, maxPerSpan};
    const int p = surface.DegreeU(), q = surface.DegreeV();
    // Normalised second differences: with n x m segments per span the chordal error is about
    // eu/n² + euv/(n·m) + ev/m² (second-derivative bounds of a Bézier patch from its net).
    double eu = 0, ev = 0, euv = 0;
    for (const BezierPatch& b : surface.DecomposeBezier()) {
        double wmin = b.points[0].w, wmax = wmin;
        for (const auto& c : b.points) wmin = std::min(wmin, c.w), wmax = std::max(wmax, c.w);
        const double ratio = wmax / wmin;  // rational nets: a heuristic inflation
        double du = 0, dv = 0, duv = 0;
        for (int j = 0; j <= q; ++j)
            for (int i = 0; i <= p; ++i) {
                const glm::dvec3 c = b.Euclidean(i, j);
                if (i + 2 <= p)
                    du = std::max(du, glm::length(b.Euclidean(i + 2, j) -
                                                  2.0 * b.Euclidean(i + 1, j) + c));
                if (j + 2 <= q)
                    dv = std::max(dv, glm::length(b.Euclidean(i, j + 2) -
                                                  2.0 * b.Euclidean(i, j + 1) + c));
                if (i + 1 <= p && j + 1 <= q)
                    duv = std::max(duv, glm::length(b.Euclidean(i + 1, j + 1) -
                                                    b.Euclidean(i + 1, j) -
                                                    b.Euclidean(i, j + 1) + c));
            }
        eu = std::max(eu, ratio * p * (p - 1) * du / 8.0);
        ev = std::max(ev, ratio * q * (q - 1) * dv / 8.0);
        // Triangles (not bilinear cells) also carry the twist over the cell diagonal.
        euv = std::max(euv, ratio * p * q * duv / 4.0);
    }
    auto need = [&](double e) { return e > 0 ? std::sqrt(3.0 * e / tolerance) : 1.0; };
    double n = std::max(1.0, need(eu)), m = std::max(1.0, need(ev));
    const double nm = euv > 0 ? 3.0 * euv / tolerance : 0.0;
    if (n * m < nm) {
        const double f = std::sqrt(nm / (n * m));
        n *= f;
        m *= f;
    }
    Resolution r;
    r.perSpanU = int(std::clamp(std::ceil(n), 1.0, double(maxPerSpan)));
    r.perSpanV = int(std::clamp(std::ceil(m), 1.0, double(maxPerSpan)));
    if (!surface.IsRational()) return r;
    // The rational bound above is a heuristic: measure the grid, and where it fails refine with
    // a margin (the samples are not quite the maximum over each triangle).
    const double first = MeasureDeviation(surface, r);
    if (first <= 0.8 * tolerance) return r;
    const double target = 0.7 * tolerance;
    for (int round = 0; round < 8; ++round) {
        if (r.perSpanU == maxPerSpan && r.perSpanV == maxPerSpan) break;
        const double dev = round == 0 ? first : MeasureDeviation(surface, r);
        if (dev <= target) break;
        const double f = std::min(4.0, 1.1 * std::sqrt(dev / target));
        r.perSpanU = std::min(maxPerSpan, std::max(r.perSpanU + 1, int(std::ceil(r.perSpanU * f))));
        r.perSpanV = std::min(maxPerSpan, std::max(r.perSpanV + 1, int(std::ceil(r.perSpanV * f))));
    }
    return r;
}

}  // namespace nsc::nurbs
