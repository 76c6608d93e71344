#include "renderer/cad/extend_domain.h"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <array>
#include <vector>

namespace nsc::cad {
namespace {

using Hom = std::array<double, 4>;  // (w x, w y, w z, w)

Hom Lerp(const Hom& a, const Hom& b, double t) {
    return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t,
            a[3] + (b[3] - a[3]) * t};
}

// The Bezier polygon q (on [0,1]) re-expressed on [0,s] (high, s > 1: the left part of a de
// Casteljau subdivision at s, the first point of each level) or on [s,1] (s < 0: the right
// part, the last point of each level).
std::vector<Hom> Reparameterise(std::vector<Hom> q, double s, bool high) {
    const size_t n = q.size();
    std::vector<Hom> out(n);
    for (size_t r = 0; r < n; ++r) {
        if (high)
            out[r] = q[0];
        else
            out[n - 1 - r] = q[n - 1 - r];
        for (size_t k = 0; k + 1 < n - r; ++k) q[k] = Lerp(q[k], q[k + 1], s);
    }
    return out;
}

// Extends the u domain of `s` to [lo, hi] (each side only if beyond the current one).
Handle(Geom_BSplineSurface) ExtendU(Handle(Geom_BSplineSurface) s, double lo, double hi) {
    const int p = s->UDegree();
    const int nk = s->NbUKnots();
    const double a = s->UKnot(1), b = s->UKnot(nk);
    if (hi > b && nk > 2 && s->UMultiplicity(nk - 1) < p) s->IncreaseUMultiplicity(nk - 1, p);
    if (lo < a && nk > 2 && s->UMultiplicity(2) < p) s->IncreaseUMultiplicity(2, p);
    const int nu = s->NbUPoles(), nv = s->NbVPoles();
    TColgp_Array2OfPnt poles(1, nu, 1, nv);
    TColStd_Array2OfReal weights(1, nu, 1, nv);
    s->Poles(poles);
    s->Weights(weights);
    TColStd_Array1OfReal knots(1, s->NbUKnots());
    TColStd_Array1OfInteger mults(1, s->NbUKnots());
    s->UKnots(knots);
    s->UMultiplicities(mults);
    auto extend = [&](bool high, double target) -> bool {
        const int last = knots.Upper();
        const double end = high ? knots(last) : knots(1);
        const double inner = high ? knots(last - 1) : knots(2);
        // The end span as a Bezier on [inner, end] (or [end, inner]), parameter 0 at its start.
        const double span = high ? end - inner : inner - end;
        const double t = high ? (target - inner) / span : (target - end) / span;
        for (int j = 1; j <= nv; ++j) {
            std::vector<Hom> q(p + 1);
            for (int k = 0; k <= p; ++k) {
                const int i = high ? nu - p + k : 1 + k;
                const double w = weights(i, j);
                const gp_Pnt& P = poles(i, j);
                q[k] = {P.X() * w, P.Y() * w, P.Z() * w, w};
            }
            std::vector<Hom> r = Reparameterise(q, t, high);
            for (int k = 0; k <= p; ++k) {
                if (!(r[k][3] > 0)) return false;
                const int i = high ? nu - p + k : 1 + k;
                poles(i, j) = gp_Pnt(r[k][0] / r[k][3], r[k][1] / r[k][3], r[k][2] / r[k][3]);
                weights(i, j) = r[k][3];
            }
        }
        knots(high ? last : 1) = target;
        return true;
    };
    if (hi > b && !extend(true, hi)) return nullptr;
    if (lo < a && !extend(false, lo)) return nullptr;
    TColStd_Array1OfReal vk(1, s->NbVKnots());
    TColStd_Array1OfInteger vm(1, s->NbVKnots());
    s->VKnots(vk);
    s->VMultiplicities(vm);
    return new Geom_BSplineSurface(poles, weights, knots, vk, mults, vm, p, s->VDegree());
}

}  // namespace

Handle(Geom_BSplineSurface) ExtendDomain(const Handle(Geom_BSplineSurface) & surface, double u0,
                                         double u1, double v0, double v1) {
    Handle(Geom_BSplineSurface) s = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
    s = ExtendU(s, u0, u1);
    if (s.IsNull()) return s;
    s->ExchangeUV();
    s = ExtendU(s, v0, v1);
    if (s.IsNull()) return s;
    s->ExchangeUV();
    return s;
}

}  // namespace nsc::cad
