#include "renderer/nurbs/tessellate.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/nurbs/basis.h"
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
// (edge and diagonal midpoints, the triangles' centroids), each compared with the point of the
// triangle at the same (u, v).
double MeasureDeviation(const Surface& surface, Resolution r);

}  // namespace

Tessellation Tessellate(const Surface& surface, Resolution resolution, std::size_t maxVertices) {
    Tessellation t;
    Tessellate(surface, resolution, TessellateOptions{}, &t, maxVertices);
    return t;
}

namespace {

// Per grid parameter of one direction, its span and the basis functions there, as
// Surface::EvaluateHomogeneousDerivs's first-order path computes them (the parameter clamped to
// the domain, BasisFunsDers1): a point summed from them in that path's order has the same bits.
struct GridBasis {
    int degree = 0;
    std::vector<int> span;
    std::vector<double> N;  ///< (degree + 1) per parameter

    void Compute(const std::vector<double>& knots, int count, int p, glm::dvec2 domain,
                 const std::vector<double>& at) {
        degree = p;
        span.resize(at.size());
        N.resize(at.size() * std::size_t(p + 1));
        double dN[kMaxOrder];
        for (std::size_t k = 0; k < at.size(); ++k) {
            const double u = at[k] > domain.x ? (at[k] < domain.y ? at[k] : domain.y) : domain.x;
            span[k] = FindSpan(count - 1, p, knots.data(), u);
            BasisFunsDers1(span[k], u, p, knots.data(), &N[k * std::size_t(p + 1)], dN);
        }
    }
};

}  // namespace

void Tessellate(const Surface& surface, Resolution resolution, const TessellateOptions& options,
                Tessellation* out, std::size_t maxVertices) {
    Tessellation& t = *out;
    t.verticesU = t.verticesV = 0;
    t.uv.clear();
    t.points.clear();
    t.normals.clear();
    t.indices.clear();
    if (!surface.Valid()) return;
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
    // The cells kept (cell (i, j) lies in span (i / ru, j / rv)) and the vertices they use.
    std::vector<std::uint8_t> keepCell, used;
    if (options.keepSpan) {
        keepCell.assign(std::size_t(t.verticesU - 1) * (t.verticesV - 1), 0);
        used.assign(n, 0);
        for (int j = 0; j + 1 < t.verticesV; ++j)
            for (int i = 0; i + 1 < t.verticesU; ++i) {
                if (!options.keepSpan(i / ru, j / rv)) continue;
                keepCell[i + std::size_t(j) * (t.verticesU - 1)] = 1;
                const std::size_t a = i + std::size_t(j) * t.verticesU;
                used[a] = used[a + 1] = used[a + t.verticesU] = used[a + t.verticesU + 1] = 1;
            }
    }
    t.uv.resize(n);
    t.points.assign(n, glm::dvec3(0));
    if (options.normals) t.normals.assign(n, glm::dvec3(0));
    GridBasis gu, gv;
    if (!options.normals) {
        gu.Compute(surface.KnotsU(), surface.CountU(), surface.DegreeU(), surface.UDomain(), us);
        gv.Compute(surface.KnotsV(), surface.CountV(), surface.DegreeV(), surface.VDomain(), vs);
    }
    const std::vector<glm::dvec4>& cw = surface.HomogeneousPoints();
    const int p = surface.DegreeU(), q = surface.DegreeV();
    for (int j = 0; j < t.verticesV; ++j)
        for (int i = 0; i < t.verticesU; ++i) {
            const std::size_t k = i + std::size_t(j) * t.verticesU;
            t.uv[k] = {us[i], vs[j]};
            if (!used.empty() && !used[k]) continue;
            if (options.normals) {
                const SurfaceDerivs d = surface.EvaluateDerivs(us[i], vs[j], 1);
                t.points[k] = d.S;
                t.normals[k] = surface.NormalFromDerivs(d, us[i], vs[j]);
                continue;
            }
            const double* Nu = &gu.N[std::size_t(i) * (p + 1)];
            const double* Nv = &gv.N[std::size_t(j) * (q + 1)];
            const int su = gu.span[i], sv = gv.span[j];
            glm::dvec4 s(0);
            for (int l = 0; l <= q; ++l) {
                const glm::dvec4* row =
                    &cw[std::size_t(su - p) + std::size_t(sv - q + l) * surface.CountU()];
                glm::dvec4 t0(0);
                for (int c = 0; c <= p; ++c) t0 += Nu[c] * row[c];
                s += Nv[l] * t0;
            }
            t.points[k] = glm::dvec3(s) * (1.0 / s.w);
        }
    t.indices.reserve(std::size_t(t.verticesU - 1) * (t.verticesV - 1) * 6);
    for (int j = 0; j + 1 < t.verticesV; ++j)
        for (int i = 0; i + 1 < t.verticesU; ++i) {
            if (!keepCell.empty() && !keepCell[i + std::size_t(j) * (t.verticesU - 1)]) continue;
            const std::uint32_t a = std::uint32_t(i + j * t.verticesU), b = a + 1,
                                c = a + std::uint32_t(t.verticesU), d = c + 1;
            t.indices.insert(t.indices.end(), {a, b, d, a, d, c});
        }
}

namespace {

// Basis functions of one direction at a list of parameters, computed once: the measurement
// evaluates the surface at every pairing of a few hundred u and v values, and the basis (not the
// sum over control points) is most of the cost of each evaluation.
struct BasisTable {
    int degree = 0;
    std::vector<int> span;
    std::vector<double> N;  ///< (degree + 1) per parameter

    BasisTable(const std::vector<double>& knots, int count, int p, const std::vector<double>& at)
        : degree(p), span(at.size()), N(at.size() * std::size_t(p + 1)) {
        for (std::size_t k = 0; k < at.size(); ++k) {
            span[k] = FindSpan(count - 1, p, knots.data(), at[k]);
            BasisFuns(span[k], at[k], p, knots.data(), &N[k * std::size_t(p + 1)]);
        }
    }
};

glm::dvec3 EvaluateAt(const Surface& surface, const BasisTable& bu, std::size_t a,
                      const BasisTable& bv, std::size_t b) {
    const int p = bu.degree, q = bv.degree, su = bu.span[a], sv = bv.span[b];
    const double* Nu = &bu.N[a * std::size_t(p + 1)];
    const double* Nv = &bv.N[b * std::size_t(q + 1)];
    const std::vector<glm::dvec4>& cw = surface.HomogeneousPoints();
    glm::dvec4 s(0);
    for (int l = 0; l <= q; ++l) {
        const glm::dvec4* row =
            &cw[std::size_t(su - p) + std::size_t(sv - q + l) * surface.CountU()];
        glm::dvec4 t(0);
        for (int k = 0; k <= p; ++k) t += Nu[k] * row[k];
        s += Nv[l] * t;
    }
    return glm::dvec3(s) / s.w;
}

double MeasureDeviation(const Surface& surface, Resolution r) {
    const std::vector<double> bu = ClipBreaks(surface.BreaksU(), surface.URange());
    const std::vector<double> bv = ClipBreaks(surface.BreaksV(), surface.VRange());
    const std::vector<double> us = Samples(bu, r.perSpanU), vs = Samples(bv, r.perSpanV);
    // Bound the cost: on huge grids probe a lattice of cells, every `stride`-th in each
    // direction (deviation varies smoothly from cell to cell within a span).
    const std::size_t cells = (us.size() - 1) * (vs.size() - 1);
    const std::size_t stride =
        std::max<std::size_t>(1, std::size_t(std::ceil(std::sqrt(double(cells) / 131072.0))));
    // Each probed cell is sampled at these cell-local fractions: the corners (0, 1), the edge
    // and diagonal midpoints (1/2) and the two triangles' centroids (1/3, 2/3), which is where
    // the deviation of a surface that is nearly quadratic across the cell peaks.
    static const double kF[] = {0.0, 1.0 / 3, 0.5, 2.0 / 3, 1.0};
    constexpr std::size_t kFN = 5;
    std::vector<std::size_t> iu, jv;
    for (std::size_t i = 0; i + 1 < us.size(); i += stride) iu.push_back(i);
    for (std::size_t j = 0; j + 1 < vs.size(); j += stride) jv.push_back(j);
    auto at = [](const std::vector<double>& s, const std::vector<std::size_t>& cellsOf) {
        std::vector<double> out;
        out.reserve(cellsOf.size() * kFN);
        for (std::size_t c : cellsOf)
            for (double f : kF) out.push_back(f == 1.0 ? s[c + 1] : s[c] + f * (s[c + 1] - s[c]));
        return out;
    };
    const BasisTable tu(surface.KnotsU(), surface.CountU(), surface.DegreeU(), at(us, iu));
    const BasisTable tv(surface.KnotsV(), surface.CountV(), surface.DegreeV(), at(vs, jv));
    double worst = 0;
    for (std::size_t b = 0; b < jv.size(); ++b) {
        for (std::size_t a = 0; a < iu.size(); ++a) {
            auto S = [&](int fs, int ft) {
                return EvaluateAt(surface, tu, a * kFN + std::size_t(fs), tv,
                                  b * kFN + std::size_t(ft));
            };
            const glm::dvec3 pa = S(0, 0), pb = S(4, 0), pc = S(0, 4), pd = S(4, 4);
            auto probe = [&](int fs, int ft) {
                // Triangles (a, b, d) below the diagonal s = t and (a, d, c) above it.
                const double s = kF[fs], t = kF[ft];
                const glm::dvec3 lin = s >= t ? (1 - s) * pa + (s - t) * pb + t * pd
                                              : (1 - t) * pa + s * pd + (t - s) * pc;
                worst = std::max(worst, glm::length(S(fs, ft) - lin));
            };
            probe(2, 0);  // edge midpoints ...
            probe(4, 2);
            probe(2, 2);  // ... the diagonal's ...
            probe(0, 2);
            probe(2, 4);
            probe(3, 1);  // ... and the centroids
            probe(1, 3);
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
                    du = std::max(
                        du, glm::length(b.Euclidean(i + 2, j) - 2.0 * b.Euclidean(i + 1, j) + c));
                if (j + 2 <= q)
                    dv = std::max(
                        dv, glm::length(b.Euclidean(i, j + 2) - 2.0 * b.Euclidean(i, j + 1) + c));
                if (i + 1 <= p && j + 1 <= q)
                    duv = std::max(duv,
                                   glm::length(b.Euclidean(i + 1, j + 1) - b.Euclidean(i + 1, j) -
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
