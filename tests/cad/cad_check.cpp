// cad_check MODEL INC: the structural test of `nsc import`, with OpenCASCADE as the oracle.
// Until the language reads trimmed patches, this is how an import is judged:
//   - as many nurbs_patch objects as OpenCASCADE finds faces, each REVERSED face mirrored;
//   - each patch, evaluated by nsc's NURBS kernel, equals BRep_Tool::Surface of the face
//     (after OpenCASCADE's NURBS conversion) at a grid of (u,v), within 1e-9 of the part's
//     diagonal, and lies on the original analytic or B-spline surface (projection);
//   - each wire is a loop of its edges' pcurves: closed, each curve on its pcurve (projection in
//     (u,v)), and the patch at the curve on the edge's 3-D curve within the edge's tolerance;
//   - the even-odd rule over the loops agrees with BRepClass_FaceClassifier at random (u,v);
//   - in a solid, dS/du x dS/dv of each patch points out of it (BRepClass3d_SolidClassifier).
// Prints one line of maxima and exits 1 on a failure, naming the face.
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2dAPI_ProjectPointOnCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/nurbs/surface.h"
#include "tests/cad/inc_reader.h"
#include "tests/cad/occt_faces.h"
#include "tests/cad/trim_eval.h"

using namespace nsc::cad;
using namespace nsc::cad::test;

namespace {

int failures = 0;

void Fail(int face, const std::string& what) {
    if (++failures <= 20) std::fprintf(stderr, "FAIL face %d: %s\n", face, what.c_str());
}

// A deterministic stream of numbers in [0,1): the same samples on every run.
struct Lcg {
    unsigned long long s;
    double Next() {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(s >> 11) * 0x1.0p-53;
    }
};

struct Maxima {
    double outside = 0;
    double surface = 0, onOriginal = 0, curve = 0, edge3d = 0, closure = 0;
    long normals = 0, strayPcurves = 0, classified = 0, skippedNearBoundary = 0, mismatches = 0;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: cad_check MODEL INC\n");
        return 2;
    }
    std::ifstream in(argv[2]);
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<Patch> patches = ReadIncPatches(text.str());
    const OcctFaces model = LoadFaces(argv[1]);
    if (patches.size() != model.faces.size()) {
        std::fprintf(stderr, "FAIL: %zu nurbs_patch objects, OpenCASCADE has %zu faces\n",
                     patches.size(), model.faces.size());
        return 1;
    }
    const double diag = model.diagonal;
    Maxima m;
    Lcg rng{12345};
    const bool solid = TopExp_Explorer(model.shape, TopAbs_SOLID).More();
    BRepClass3d_SolidClassifier solidClassifier;
    if (solid) solidClassifier.Load(model.shape);
    for (size_t f = 0; f < patches.size(); ++f) {
        const int id = static_cast<int>(f) + 1;
        const Patch& p = patches[f];
        const bool reversed = model.faces[f].Orientation() == TopAbs_REVERSED;
        if (p.reversed != reversed) Fail(id, "orientation: the patch is not mirrored as the face");
        std::vector<glm::dvec4> points;
        for (const auto& q : p.points) points.emplace_back(q[0], q[1], q[2], q[3]);
        nsc::nurbs::Surface s;
        try {
            s = nsc::nurbs::Surface(p.orderU, p.orderV, p.countU, p.countV, p.knotsU, p.knotsV,
                                    points);
        } catch (const std::exception& e) {
            Fail(id, std::string("not a valid patch: ") + e.what());
            continue;
        }
        const TopoDS_Face nf = TopoDS::Face(model.nurbs[f].Oriented(TopAbs_FORWARD));
        const TopoDS_Face of = TopoDS::Face(model.faces[f].Oriented(TopAbs_FORWARD));
        Handle(Geom_Surface) conv = BRep_Tool::Surface(nf);
        Handle(Geom_Surface) orig = BRep_Tool::Surface(of);
        const bool spline = model.nurbs[f].TShape() == model.faces[f].TShape();
        const glm::dvec2 ud = s.UDomain(), vd = s.VDomain();
        const double mirror = ud.x + ud.y;
        const double domainSize = std::max(ud.y - ud.x, vd.y - vd.x);
        auto toOcct = [&](double u) { return reversed ? mirror - u : u; };

        // The surface.
        const int n = 4;
        for (int a = 0; a <= n; ++a)
            for (int b = 0; b <= n; ++b) {
                const double u = ud.x + (ud.y - ud.x) * a / n, v = vd.x + (vd.y - vd.x) * b / n;
                const glm::dvec3 mine = s.Evaluate(u, v);
                const gp_Pnt q = conv->Value(toOcct(u), v);
                const double e = glm::length(mine - glm::dvec3(q.X(), q.Y(), q.Z())) / diag;
                m.surface = std::max(m.surface, e);
                if (e > 1e-9) Fail(id, "surface differs by " + std::to_string(e) + " of the size");
                // On the original surface where it is defined: a patch extended to pcurves
                // beyond its surface's domain is judged there by the comparison above alone
                // (OpenCASCADE evaluates a B-spline beyond its domain by its end spans).
                // (A B-spline or Bezier face is its own original: the comparison above is it.)
                if (spline) continue;
                double cu0, cu1, cv0, cv1;
                conv->Bounds(cu0, cu1, cv0, cv1);
                const double su = 1e-12 * (cu1 - cu0), sv = 1e-12 * (cv1 - cv0);
                if (!conv->IsUPeriodic() && (toOcct(u) < cu0 - su || toOcct(u) > cu1 + su))
                    continue;
                if (!conv->IsVPeriodic() && (v < cv0 - sv || v > cv1 + sv)) continue;
                GeomAPI_ProjectPointOnSurf proj(gp_Pnt(mine.x, mine.y, mine.z), orig);
                if (proj.NbPoints() > 0) {
                    const double d = proj.LowerDistance() / diag;
                    m.onOriginal = std::max(m.onOriginal, d);
                    if (d > 1e-7) Fail(id, "off the original surface by " + std::to_string(d));
                }
            }

        // The loops: the outer wire first, then the others, as the import writes them.
        const TopoDS_Wire outer = BRepTools::OuterWire(nf);
        std::vector<TopoDS_Wire> wires{outer};
        for (TopExp_Explorer w(nf, TopAbs_WIRE); w.More(); w.Next())
            if (!w.Current().IsSame(outer)) wires.push_back(TopoDS::Wire(w.Current()));
        if (wires.size() != p.loops.size()) {
            Fail(id, std::to_string(p.loops.size()) + " loops for " + std::to_string(wires.size()) +
                         " wires");
            continue;
        }
        const double uPeriod = conv->IsUPeriodic() ? conv->UPeriod() : 0;
        const double vPeriod = conv->IsVPeriodic() ? conv->VPeriod() : 0;
        for (size_t k = 0; k < wires.size(); ++k) {
            const TrimLoop& loop = p.loops[k];
            std::vector<TopoDS_Edge> edges;
            for (BRepTools_WireExplorer e(wires[k], nf); e.More(); e.Next())
                edges.push_back(e.Current());
            if (edges.size() != loop.curves.size()) {
                Fail(id, "a loop of " + std::to_string(loop.curves.size()) + " curves for " +
                             std::to_string(edges.size()) + " edges");
                continue;
            }
            for (size_t c = 0; c < edges.size(); ++c) {
                const TrimCurve& curve = loop.curves[c];
                const TrimCurve& next = loop.curves[(c + 1) % edges.size()];
                const auto end = EvaluateCurve(curve, CurveDomain(curve)[1]);
                const auto start = EvaluateCurve(next, CurveDomain(next)[0]);
                const double gap = std::hypot(end[0] - start[0], end[1] - start[1]) / domainSize;
                m.closure = std::max(m.closure, gap);
                if (gap > 1e-12) Fail(id, "a loop is open by " + std::to_string(gap));
                double first, last;
                Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(edges[c], nf, first, last);
                double f3, l3;
                Handle(Geom_Curve) c3 = BRep_Tool::Curve(edges[c], f3, l3);
                const double tol3 = BRep_Tool::Tolerance(edges[c]);
                const auto [t0, t1] = CurveDomain(curve);
                // How far the pcurve runs outside the patch's domain (the import clamps it in).
                auto clampU = [&](double u) {
                    return std::clamp(u, std::min(toOcct(ud.x), toOcct(ud.y)),
                                      std::max(toOcct(ud.x), toOcct(ud.y)));
                };
                auto clampV = [&](double v) { return std::clamp(v, vd.x, vd.y); };
                double outside = 0;
                for (int t = 0; t <= 32; ++t) {
                    const gp_Pnt2d q = pc->Value(first + (last - first) * t / 32);
                    outside = std::max({outside, std::abs(q.X() - clampU(q.X())),
                                        std::abs(q.Y() - clampV(q.Y()))});
                }
                outside /= domainSize;
                m.outside = std::max(m.outside, outside);
                // Where the file's pcurves leave their surface's domain (never, in a periodic
                // direction), the trims may leave the patch's by as much, and no more.
                double u0o, u1o, v0o, v1o, theirs = 0;
                conv->Bounds(u0o, u1o, v0o, v1o);
                for (int t = 0; t <= 32; ++t) {
                    const gp_Pnt2d q = pc->Value(first + (last - first) * t / 32);
                    if (!uPeriod) theirs = std::max({theirs, u0o - q.X(), q.X() - u1o});
                    if (!vPeriod) theirs = std::max({theirs, v0o - q.Y(), q.Y() - v1o});
                }
                double mine = 0;
                for (int t = 0; t <= 32; ++t) {
                    const auto q = EvaluateCurve(curve, t0 + (t1 - t0) * t / 32);
                    mine = std::max({mine, ud.x - q[0], q[0] - ud.y, vd.x - q[1], q[1] - vd.y});
                }
                if (mine > theirs + 1e-9 * domainSize)
                    Fail(id, "a trim curve leaves the patch's domain by " +
                                 std::to_string(mine / domainSize) + " (the file's pcurve: " +
                                 std::to_string(theirs / domainSize) + ")");
                for (int t = 1; t < 6; ++t) {
                    const auto uv = EvaluateCurve(curve, t0 + (t1 - t0) * t / 6);
                    double best = INFINITY, bestParam = first;
                    for (int ku = -1; ku <= 1; ++ku)
                        for (int kv = -1; kv <= 1; ++kv) {
                            if ((ku && !uPeriod) || (kv && !vPeriod)) continue;
                            Geom2dAPI_ProjectPointOnCurve proj(
                                gp_Pnt2d(toOcct(uv[0]) + ku * uPeriod, uv[1] + kv * vPeriod), pc,
                                first, last);
                            if (proj.NbPoints() > 0 && proj.LowerDistance() < best) {
                                best = proj.LowerDistance();
                                bestParam = proj.LowerDistanceParameter();
                            }
                        }
                    best /= domainSize;
                    m.curve = std::max(m.curve, best);
                    if (!(best <= 1e-8))
                        Fail(id, "a trim curve is off its pcurve by " + std::to_string(best));
                    if (c3.IsNull() || BRep_Tool::Degenerated(edges[c])) continue;
                    // The patch at the trim curve lies on the edge as closely as OpenCASCADE's
                    // own face at the pcurve does (some files' pcurves stray from their edges).
                    auto distance = [&](const gp_Pnt& q) {
                        GeomAPI_ProjectPointOnCurve proj(q, c3, f3, l3);
                        return proj.NbPoints() > 0 ? proj.LowerDistance() : 0.0;
                    };
                    const glm::dvec3 q = s.Evaluate(uv[0], uv[1]);
                    const double mine = distance(gp_Pnt(q.x, q.y, q.z));
                    const gp_Pnt2d at = pc->Value(bestParam);
                    const double theirs = distance(conv->Value(clampU(at.X()), clampV(at.Y())));
                    m.edge3d = std::max(m.edge3d, (mine - theirs) / diag);
                    if (theirs > 2 * tol3) ++m.strayPcurves;
                    if (mine > std::max(2 * tol3, theirs + 1e-9 * diag))
                        Fail(id,
                             "the patch at a trim curve is " + std::to_string(mine) +
                                 " from its edge (OpenCASCADE's face: " + std::to_string(theirs) +
                                 ", tolerance " + std::to_string(tol3) + ")");
                }
            }
        }

        // Inside and outside.
        const auto lines = Flatten(p.loops, 256);
        bool normalChecked = false;
        for (int r = 0; r < 24; ++r) {
            const double u = ud.x + (ud.y - ud.x) * rng.Next();
            const double v = vd.x + (vd.y - vd.x) * rng.Next();
            if (DistanceToPolylines(lines, u, v) < 1e-3 * domainSize) {
                ++m.skippedNearBoundary;
                continue;
            }
            BRepClass_FaceClassifier fc(nf, gp_Pnt2d(toOcct(u), v), 1e-9);
            if (fc.State() == TopAbs_ON) {
                ++m.skippedNearBoundary;
                continue;
            }
            ++m.classified;
            if (fc.State() == TopAbs_IN && solid && !normalChecked) {
                normalChecked = true;
                const nsc::nurbs::SurfaceDerivs d = s.EvaluateDerivs(u, v);
                const glm::dvec3 normal = glm::normalize(glm::cross(d.Su, d.Sv));
                const double eps = 1e-4 * diag;
                auto state = [&](const glm::dvec3& q) {
                    solidClassifier.Perform(gp_Pnt(q.x, q.y, q.z), 1e-9 * diag);
                    return solidClassifier.State();
                };
                ++m.normals;
                if (state(d.S + eps * normal) != TopAbs_OUT)
                    Fail(id, "dS/du x dS/dv does not point out of the solid");
            }
            if ((fc.State() == TopAbs_IN) != InsideEvenOdd(lines, u, v)) {
                ++m.mismatches;
                Fail(id, "even-odd and BRepClass_FaceClassifier disagree at (" + std::to_string(u) +
                             ", " + std::to_string(v) + ")");
            }
        }
    }
    std::printf(
        "%zu faces; max relative error: surface %.3g, off original %.3g, trim curve "
        "%.3g (pcurves outside the domain by up to %.3g), loop gap %.3g, edge distance beyond "
        "OpenCASCADE's %.3g (%ld samples of pcurves "
        "off their edges in the file); classified %ld (%ld "
        "mismatches, %ld near the boundary skipped); %ld outward normals checked\n",
        patches.size(), m.surface, m.onOriginal, m.curve, m.outside, m.closure, m.edge3d,
        m.strayPcurves, m.classified, m.mismatches, m.skippedNearBoundary, m.normals);
    return failures ? 1 : 0;
}
