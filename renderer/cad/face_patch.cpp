#include "renderer/cad/face_patch.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Geom2dConvert.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>

#include "renderer/cad/extend_domain.h"

namespace nsc::cad {
namespace {

// The flat knot vector from the distinct knots and their multiplicities (rebuilt here rather
// than read from KnotSequence, which keeps the periodic sequence after SetNotPeriodic).
std::vector<double> FlatKnots(const TColStd_Array1OfReal& knots,
                              const TColStd_Array1OfInteger& multiplicities) {
    std::vector<double> out;
    for (int i = knots.Lower(); i <= knots.Upper(); ++i)
        out.insert(out.end(), multiplicities(i - knots.Lower() + multiplicities.Lower()), knots(i));
    return out;
}

// The (u,v) extent of a loop's curves, from samples of them.
struct Box {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    void Add(double u, double v) {
        lo[0] = std::min(lo[0], u), hi[0] = std::max(hi[0], u);
        lo[1] = std::min(lo[1], v), hi[1] = std::max(hi[1], v);
    }
};

TrimCurve ToTrimCurve(const Handle(Geom2d_BSplineCurve) & c) {
    TrimCurve t;
    t.order = c->Degree() + 1;
    TColStd_Array1OfReal knots(1, c->NbKnots());
    TColStd_Array1OfInteger mults(1, c->NbKnots());
    c->Knots(knots);
    c->Multiplicities(mults);
    t.knots = FlatKnots(knots, mults);
    for (int i = 1; i <= c->NbPoles(); ++i) {
        const gp_Pnt2d p = c->Pole(i);
        t.points.push_back({p.X(), p.Y(), c->Weight(i)});
    }
    return t;
}

// The edge's pcurve on `face` over the edge's range, as a clamped B-spline running the way
// the wire runs.
std::optional<TrimCurve> EdgeCurve(const TopoDS_Edge& edge, const TopoDS_Face& face, Box* box,
                                   std::string* error) {
    double first = 0, last = 0;
    Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(edge, face, first, last);
    if (c.IsNull()) {
        *error = "an edge has no curve in the face's (u,v) (no pcurve)";
        return std::nullopt;
    }
    Handle(Geom2d_BSplineCurve) b =
        Geom2dConvert::CurveToBSplineCurve(new Geom2d_TrimmedCurve(c, first, last));
    if (b.IsNull()) {
        *error = "an edge's pcurve cannot be converted to a B-spline";
        return std::nullopt;
    }
    if (b->IsPeriodic()) b->SetNotPeriodic();
    // Clamped, so that the curve starts and ends at its end points (Segment clamps the ends).
    if (b->Multiplicity(1) <= b->Degree() || b->Multiplicity(b->NbKnots()) <= b->Degree())
        b->Segment(b->FirstParameter(), b->LastParameter());
    if (b->NbPoles() + b->Degree() + 1 != [&] {
            int n = 0;
            for (int i = 1; i <= b->NbKnots(); ++i) n += b->Multiplicity(i);
            return n;
        }()) {
        *error = "an edge's pcurve has knots that do not match its poles";
        return std::nullopt;
    }
    if (edge.Orientation() == TopAbs_REVERSED) b->Reverse();
    const int samples = 64;
    for (int i = 0; i <= samples; ++i) {
        const gp_Pnt2d q = b->Value(b->FirstParameter() +
                                    (b->LastParameter() - b->FirstParameter()) * i / samples);
        box->Add(q.X(), q.Y());
    }
    return ToTrimCurve(b);
}

std::array<double, 2> Start(const TrimCurve& c) {
    return {c.points.front()[0], c.points.front()[1]};
}
std::array<double, 2> End(const TrimCurve& c) {
    return {c.points.back()[0], c.points.back()[1]};
}

// Clamped B-splines pass through their end points: a loop is closed when each curve's last
// point is the next one's first. Gaps of the order of the file's tolerance are closed by moving
// both ends to their midpoint; larger ones are closed the same way and reported.
void CloseLoop(TrimLoop& loop, double domainSize, std::vector<std::string>* warnings) {
    const size_t n = loop.curves.size();
    double worst = 0;
    for (size_t i = 0; i < n; ++i) {
        TrimCurve& a = loop.curves[i];
        TrimCurve& b = loop.curves[(i + 1) % n];
        const auto e = End(a), s = Start(b);
        const double gap = std::hypot(e[0] - s[0], e[1] - s[1]);
        worst = std::max(worst, gap);
        const double mu = (e[0] + s[0]) / 2, mv = (e[1] + s[1]) / 2;
        a.points.back()[0] = b.points.front()[0] = mu;
        a.points.back()[1] = b.points.front()[1] = mv;
    }
    if (worst > 1e-4 * domainSize)
        warnings->push_back("a trim loop had a gap of " + std::to_string(worst) +
                            " in (u,v) (closed at the midpoint)");
}

// Pcurves that run a little outside their surface's domain (OpenCASCADE extrapolates the end
// spans there): the surface's domain is extended to them by continuing its end spans, so the
// face reaches its edges. Kept only when the surface is unchanged on its own domain.
// `boxes` hold the loops' control points too (the language wants those in the domain);
// `curves` the curves alone, whose leaving the domain is worth a warning.
void ExtendToLoops(Handle(Geom_BSplineSurface) & bs, const std::vector<Box>& boxes,
                   const std::vector<Box>& curves, std::vector<std::string>* warnings) {
    double a0, a1, b0, b1;
    bs->Bounds(a0, a1, b0, b1);
    auto beyond = [&](const std::vector<Box>& bx, Box* all) {
        for (const Box& b : bx) {
            all->Add(b.lo[0], b.lo[1]);
            all->Add(b.hi[0], b.hi[1]);
        }
        return std::max({a0 - all->lo[0], all->hi[0] - a1, b0 - all->lo[1], all->hi[1] - b1});
    };
    Box all, curveAll;
    const double size = std::max(a1 - a0, b1 - b0);
    const double need = beyond(boxes, &all), curveNeed = beyond(curves, &curveAll);
    // A bilinear surface (a plane) continues as itself however far; a curved one is
    // extrapolated only a little, since its end spans' polynomials diverge from the face.
    const bool bilinear = bs->UDegree() == 1 && bs->VDegree() == 1;
    if (boxes.empty() || need <= 1e-9 * size || (need > 0.1 * size && !bilinear)) return;
    Handle(Geom_BSplineSurface) e =
        ExtendDomain(bs, std::min(a0, all.lo[0]), std::max(a1, all.hi[0]), std::min(b0, all.lo[1]),
                     std::max(b1, all.hi[1]));
    if (e.IsNull()) return;
    Bnd_Box box;
    for (int i = 1; i <= bs->NbUPoles(); ++i)
        for (int j = 1; j <= bs->NbVPoles(); ++j) box.Add(bs->Pole(i, j));
    const double diag = std::sqrt(box.SquareExtent());
    for (int i = 0; i <= 8; ++i)
        for (int j = 0; j <= 8; ++j) {
            const double u = a0 + (a1 - a0) * i / 8, v = b0 + (b1 - b0) * j / 8;
            if (bs->Value(u, v).Distance(e->Value(u, v)) > 1e-12 * diag) return;
        }
    bs = e;
    if (curveNeed <= 1e-9 * size) return;
    warnings->push_back("its trim loops leave the surface's (u,v) domain by " +
                        std::to_string(curveNeed / size) +
                        " of its size: the surface is extended to them by its end spans");
}

}  // namespace

std::string SurfaceKind(const TopoDS_Face& face) {
    switch (BRepAdaptor_Surface(face, false).GetType()) {
        case GeomAbs_Plane:
            return "plane";
        case GeomAbs_Cylinder:
            return "cylinder";
        case GeomAbs_Cone:
            return "cone";
        case GeomAbs_Sphere:
            return "sphere";
        case GeomAbs_Torus:
            return "torus";
        case GeomAbs_BezierSurface:
            return "Bezier";
        case GeomAbs_BSplineSurface:
            return "B-spline";
        case GeomAbs_SurfaceOfRevolution:
            return "revolution";
        case GeomAbs_SurfaceOfExtrusion:
            return "extrusion";
        case GeomAbs_OffsetSurface:
            return "offset";
        case GeomAbs_OtherSurface:
            return "other";
    }
    return "other";
}

bool ConvertsExactly(const TopoDS_Face& face) {
    const std::string kind = SurfaceKind(face);
    return kind != "offset" && kind != "other";
}

FaceConversion ConvertFace(const TopoDS_Face& nurbs) {
    FaceConversion out;
    try {
        const TopoDS_Face face = TopoDS::Face(nurbs.Oriented(TopAbs_FORWARD));
        Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
        if (surface.IsNull()) {
            out.error = "the face has no surface";
            return out;
        }
        Handle(Geom_BSplineSurface) bs = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
        if (bs.IsNull()) bs = GeomConvert::SurfaceToBSplineSurface(surface);
        if (bs.IsNull()) {
            out.error = "the surface cannot be converted to a B-spline";
            return out;
        }
        // The outer wire first, then the holes, each in its edges' order along the wire.
        const TopoDS_Wire outer = BRepTools::OuterWire(face);
        std::vector<TopoDS_Wire> wires;
        if (!outer.IsNull()) wires.push_back(outer);
        for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next())
            if (!w.Current().IsSame(outer)) wires.push_back(TopoDS::Wire(w.Current()));
        std::vector<TrimLoop> loops;
        std::vector<Box> boxes;
        for (const TopoDS_Wire& wire : wires) {
            TrimLoop loop;
            std::vector<Box> curveBoxes;
            int edges = 0, explored = 0;
            for (TopExp_Explorer e(wire, TopAbs_EDGE); e.More(); e.Next()) ++edges;
            for (BRepTools_WireExplorer e(wire, face); e.More(); e.Next()) {
                ++explored;
                curveBoxes.emplace_back();
                std::optional<TrimCurve> c =
                    EdgeCurve(e.Current(), face, &curveBoxes.back(), &out.error);
                if (!c) return out;
                loop.curves.push_back(std::move(*c));
            }
            if (loop.curves.empty()) {
                out.error = "a wire has no edges in order";
                return out;
            }
            if (explored != edges)
                out.warnings.push_back("a wire's edges do not chain: " + std::to_string(explored) +
                                       " of " + std::to_string(edges) + " edges in the loop");
            // On a periodic surface each edge's pcurve may lie whole periods from the one
            // before it: each is moved to start where the previous one ends.
            for (int d = 0; d < 2; ++d) {
                const bool isPeriodic = d == 0 ? bs->IsUPeriodic() : bs->IsVPeriodic();
                if (!isPeriodic) continue;
                const double period = d == 0 ? bs->UPeriod() : bs->VPeriod();
                for (size_t c = 1; c < loop.curves.size(); ++c) {
                    const double delta =
                        loop.curves[c].points.front()[d] - loop.curves[c - 1].points.back()[d];
                    const double shift = -period * std::round(delta / period);
                    if (shift == 0) continue;
                    for (auto& q : loop.curves[c].points) q[d] += shift;
                    curveBoxes[c].lo[d] += shift;
                    curveBoxes[c].hi[d] += shift;
                }
            }
            Box box;
            for (const Box& b : curveBoxes) {
                box.Add(b.lo[0], b.lo[1]);
                box.Add(b.hi[0], b.hi[1]);
            }
            loops.push_back(std::move(loop));
            boxes.push_back(box);
        }

        // A periodic surface: its pcurves may lie any whole number of periods apart, and the
        // face may straddle the surface's seam. Every loop is moved into the period that starts
        // at the outer loop's lowest parameter, and the surface is cut to that window
        // (Segment), which also makes it non-periodic, so the face is one piece of the patch.
        double a0, a1, b0, b1;
        bs->Bounds(a0, a1, b0, b1);
        double window[2][2] = {{a0, a1}, {b0, b1}};
        const bool periodic[2] = {bs->IsUPeriodic() == Standard_True,
                                  bs->IsVPeriodic() == Standard_True};
        bool cut = false;
        for (int d = 0; d < 2; ++d) {
            if (!periodic[d] || loops.empty()) continue;
            const double period = d == 0 ? bs->UPeriod() : bs->VPeriod();
            const double base = window[d][0], tol = 1e-9 * period;
            // A start a rounding error from a whole period of the surface's own start is that
            // start: no cut, and no window a rounding error short of the period.
            double start = boxes[0].lo[d];
            const double whole = base + period * std::round((start - base) / period);
            if (std::abs(start - whole) < tol) start = whole;
            double hi = boxes[0].hi[d];
            for (size_t k = 1; k < loops.size(); ++k) {
                const double shift = -period * std::floor((boxes[k].lo[d] - start + tol) / period);
                for (TrimCurve& c : loops[k].curves)
                    for (auto& q : c.points) q[d] += shift;
                boxes[k].lo[d] += shift;
                boxes[k].hi[d] += shift;
                hi = std::max(hi, boxes[k].hi[d]);
            }
            if (hi - start > period - tol || hi - start < tol) hi = start + period;
            if (start == base && hi == base + period) continue;  // the surface's own period
            window[d][0] = start;
            window[d][1] = hi;
            cut = true;
        }
        if (cut) bs->Segment(window[0][0], window[0][1], window[1][0], window[1][1]);
        if (bs->IsUPeriodic()) bs->SetUNotPeriodic();
        if (bs->IsVPeriodic()) bs->SetVNotPeriodic();
        // Clamped knot vectors (end multiplicity = order): the surface on its domain is the
        // same, and a clamped patch is what every reader of nurbs_patch expects.
        {
            bs->Bounds(a0, a1, b0, b1);
            const int nu = bs->NbUKnots(), nv = bs->NbVKnots();
            if (bs->UMultiplicity(1) <= bs->UDegree() || bs->UMultiplicity(nu) <= bs->UDegree() ||
                bs->VMultiplicity(1) <= bs->VDegree() || bs->VMultiplicity(nv) <= bs->VDegree())
                bs->Segment(a0, a1, b0, b1);
        }

        // The language checks the trim curves' control points against the patch's domain (a
        // curve lies in their hull): a curve inside the domain may have points just outside it,
        // so the extension covers them too.
        const std::vector<Box> curveBoxes = boxes;
        for (size_t k = 0; k < loops.size(); ++k)
            for (const TrimCurve& c : loops[k].curves)
                for (const auto& q : c.points) boxes[k].Add(q[0], q[1]);
        ExtendToLoops(bs, boxes, curveBoxes, &out.warnings);
        {
            // What the extension could not cover, the language refuses (1e-5 of the larger
            // side, docs/language.md): said here, where the face is known.
            bs->Bounds(a0, a1, b0, b1);
            double worst = 0;
            for (const Box& b : boxes)
                worst = std::max({worst, a0 - b.lo[0], b.hi[0] - a1, b0 - b.lo[1], b.hi[1] - b1});
            const double size = std::max(a1 - a0, b1 - b0);
            if (worst > 1e-5 * size)
                out.warnings.push_back(
                    "trim control points lie outside the patch's (u,v) domain by " +
                    std::to_string(worst / size) +
                    " of its size, beyond what the language accepts (1e-5): nsc check will "
                    "refuse this patch");
        }

        Patch p;
        p.orderU = bs->UDegree() + 1;
        p.orderV = bs->VDegree() + 1;
        p.countU = bs->NbUPoles();
        p.countV = bs->NbVPoles();
        TColStd_Array1OfReal uk(1, bs->NbUKnots()), vk(1, bs->NbVKnots());
        TColStd_Array1OfInteger um(1, bs->NbUKnots()), vm(1, bs->NbVKnots());
        bs->UKnots(uk);
        bs->VKnots(vk);
        bs->UMultiplicities(um);
        bs->VMultiplicities(vm);
        p.knotsU = FlatKnots(uk, um);
        p.knotsV = FlatKnots(vk, vm);
        if (p.knotsU.size() != static_cast<size_t>(p.countU + p.orderU) ||
            p.knotsV.size() != static_cast<size_t>(p.countV + p.orderV)) {
            out.error = "the surface's knots do not match its poles after unperiodising";
            return out;
        }
        for (int j = 1; j <= p.countV; ++j)
            for (int i = 1; i <= p.countU; ++i) {
                const gp_Pnt q = bs->Pole(i, j);
                p.points.push_back({q.X(), q.Y(), q.Z(), bs->Weight(i, j)});
            }
        double u0, u1, v0, v1;
        bs->Bounds(u0, u1, v0, v1);
        const double domainSize = std::max(u1 - u0, v1 - v0);
        // Some files' pcurves run slightly outside their surface's domain, where OpenCASCADE
        // extrapolates the last span. A patch ends at its domain: the loops are written as
        // they are (moving control points would move the curves much further), and the face
        // then stops at the domain's edge, short of its edge there.
        double overshoot = 0;
        for (const Box& b : boxes)
            overshoot =
                std::max({overshoot, u0 - b.lo[0], b.hi[0] - u1, v0 - b.lo[1], b.hi[1] - v1});
        if (overshoot > 1e-6 * domainSize)
            out.warnings.push_back("its trim loops leave the surface's (u,v) domain by " +
                                   std::to_string(overshoot / domainSize) +
                                   " of its size; the patch ends at its domain there");
        for (TrimLoop& loop : loops) CloseLoop(loop, domainSize, &out.warnings);
        p.loops = std::move(loops);

        if (nurbs.Orientation() == TopAbs_REVERSED) {
            p.reversed = true;
            const double sum = u0 + u1;
            std::vector<std::array<double, 4>> mirrored(p.points.size());
            for (int j = 0; j < p.countV; ++j)
                for (int i = 0; i < p.countU; ++i)
                    mirrored[i + j * p.countU] = p.points[(p.countU - 1 - i) + j * p.countU];
            p.points = std::move(mirrored);
            std::reverse(p.knotsU.begin(), p.knotsU.end());
            for (double& k : p.knotsU) k = sum - k;
            for (TrimLoop& loop : p.loops)
                for (TrimCurve& c : loop.curves)
                    for (auto& q : c.points) q[0] = sum - q[0];
        }
        out.patch = std::move(p);
    } catch (const Standard_Failure& e) {
        out.error = std::string("OpenCASCADE failed: ") + e.GetMessageString();
    }
    return out;
}

}  // namespace nsc::cad
