// cad_compare: nsc's own answers on an imported model against OpenCASCADE's (the oracle).
//
//   cad_compare classify MODEL INC N [SEED]
//     For every face, N random (u,v) in the patch's domain: nsc's trim test (nurbs::Trim, the
//     renderer's own, built from the loops the .inc holds) against BRepClass_FaceClassifier on
//     the file's face. A disagreement within kBoundaryBand of the domain's larger side from a
//     trim curve is counted as "at the boundary"; any other is a mismatch (exit 1).
//   cad_compare depth MODEL ORACLE.pfm AOV.exr [MAX_EDGE_FRACTION]
//     `cad_oracle depth` against the Z channel of `nsc render --aov` (same camera, same size):
//     hit/miss and depth within 1e-6 of the model's diagonal. A pixel that disagrees is excused
//     when it lies within a pixel of a silhouette or a trim edge (its 3x3 neighbourhood, in either
//     image, holds a miss and a hit, or two faces by nsc's objectid); excused pixels may be at most
//     MAX_EDGE_FRACTION of all (default 0.001). A miss inside the oracle's silhouette (every
//     neighbour hit) is a seam leak. Exit 1 on any other disagreement or any leak.
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <TopoDS.hxx>
#include <gp_Pnt2d.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/image/exr_writer.h"
#include "renderer/nurbs/trim.h"
#include "tests/cad/inc_reader.h"
#include "tests/cad/occt_faces.h"
#include "tests/cad/trim_eval.h"

namespace {

using namespace nsc::cad::test;

// Points this close to a trim curve (of the domain's larger side) may be classified either way:
// the .inc's curves agree with the file's pcurves to 1e-8 of the domain (cad_check), and
// OpenCASCADE's classifier itself decides within its tolerance there.
constexpr double kBoundaryBand = 1e-6;

std::vector<nsc::scene::NurbsPatch::TrimLoop> SceneLoops(const nsc::cad::Patch& p) {
    std::vector<nsc::scene::NurbsPatch::TrimLoop> loops;
    for (const auto& l : p.loops) {
        nsc::scene::NurbsPatch::TrimLoop loop;
        for (const auto& c : l.curves) {
            nsc::scene::NurbsPatch::TrimCurve curve;
            curve.order = c.order;
            curve.knots = c.knots;
            for (const auto& q : c.points) curve.points.push_back({q[0], q[1], q[2]});
            loop.curves.push_back(std::move(curve));
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

int Classify(int argc, char** argv) {
    if (argc < 5) return 2;
    const OcctFaces model = LoadFaces(argv[2]);
    std::ifstream in(argv[3]);
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<nsc::cad::Patch> patches = ReadIncPatches(text.str());
    const int n = std::atoi(argv[4]);
    unsigned long long s = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 1;
    if (patches.size() != model.faces.size()) {
        std::fprintf(stderr, "cad_compare: %zu patches, %zu faces\n", patches.size(),
                     model.faces.size());
        return 1;
    }
    auto next = [&] {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(s >> 11) * 0x1.0p-53;
    };
    long agree = 0, atBoundary = 0, mismatch = 0, on = 0;
    double worst = 0;
    for (std::size_t f = 0; f < patches.size(); ++f) {
        const nsc::cad::Patch& p = patches[f];
        const double u0 = p.knotsU[p.orderU - 1], u1 = p.knotsU[p.countU];
        const double v0 = p.knotsV[p.orderV - 1], v1 = p.knotsV[p.countV];
        const double side = std::max(u1 - u0, v1 - v0);
        const nsc::nurbs::Trim trim(SceneLoops(p));
        const auto polylines = Flatten(p.loops, 256);
        const TopoDS_Face face = TopoDS::Face(model.nurbs[f].Oriented(TopAbs_FORWARD));
        const bool reversed = model.faces[f].Orientation() == TopAbs_REVERSED;
        for (int i = 0; i < n; ++i) {
            const double u = u0 + (u1 - u0) * next(), v = v0 + (v1 - v0) * next();
            BRepClass_FaceClassifier c(face, gp_Pnt2d(reversed ? u0 + u1 - u : u, v), 1e-9);
            if (c.State() == TopAbs_ON) {
                ++on;
                continue;
            }
            const bool occt = c.State() == TopAbs_IN;
            const bool ours = trim.Empty() || trim.Inside(u, v);
            if (occt == ours) {
                ++agree;
                continue;
            }
            // The flattened loops are within (side / 256)^2-ish of the curves; the exact
            // distance matters only near the band, so refine the polylines there.
            double d = DistanceToPolylines(polylines, u, v);
            if (d < 1e-2 * side) d = DistanceToPolylines(Flatten(p.loops, 65536), u, v);
            if (d <= kBoundaryBand * side) {
                ++atBoundary;
                continue;
            }
            ++mismatch;
            worst = std::max(worst, d / side);
            std::printf(
                "face %zu: (%.17g, %.17g) nsc %s, OpenCASCADE %s, %.3g of the domain "
                "from the boundary\n",
                f + 1, u, v, ours ? "in" : "out", occt ? "in" : "out", d / side);
        }
    }
    std::printf(
        "classify: %zu faces, %ld points agree, %ld on the boundary (OpenCASCADE), %ld "
        "differ within %g of the boundary, %ld mismatches\n",
        patches.size(), agree, on, atBoundary, kBoundaryBand, mismatch);
    return mismatch == 0 ? 0 : 1;
}

bool ReadPfm(const char* path, int* w, int* h, std::vector<float>* d) {
    std::FILE* f = std::fopen(path, "rb");
    if (!f) return false;
    char magic[3] = {};
    double scale = 0;
    if (std::fscanf(f, "%2s %d %d %lf", magic, w, h, &scale) != 4 || std::strcmp(magic, "Pf")) {
        std::fclose(f);
        return false;
    }
    std::fgetc(f);
    d->resize(static_cast<std::size_t>(*w) * *h);
    std::vector<float> rows(d->size());
    const bool ok = std::fread(rows.data(), sizeof(float), rows.size(), f) == rows.size();
    std::fclose(f);
    for (int y = 0; y < *h; ++y)  // PFM rows run bottom to top
        std::copy_n(&rows[static_cast<std::size_t>(*h - 1 - y) * *w], *w,
                    &(*d)[static_cast<std::size_t>(y) * *w]);
    return ok;
}

const std::vector<float>* Channel(const nsc::image::ExrPlanes& p, const char* name) {
    for (const auto& c : p.channels)
        if (c.first == name) return &c.second;
    return nullptr;
}

int Depth(int argc, char** argv) {
    if (argc < 5) return 2;
    const double diagonal = LoadFaces(argv[2]).diagonal;
    int w = 0, h = 0;
    std::vector<float> oracle;
    if (!ReadPfm(argv[3], &w, &h, &oracle)) {
        std::fprintf(stderr, "cad_compare: cannot read %s\n", argv[3]);
        return 1;
    }
    nsc::image::ExrPlanes exr;
    const nsc::image::IoStatus st = nsc::image::ReadExr(argv[4], &exr);
    const std::vector<float>* z = Channel(exr, "Z");
    const std::vector<float>* alpha = Channel(exr, "A");
    const std::vector<float>* id = Channel(exr, "objectid");
    const std::vector<float>* uc = Channel(exr, "u");
    const std::vector<float>* vc = Channel(exr, "v");
    const std::vector<float>* px = Channel(exr, "P.X");
    const std::vector<float>* py = Channel(exr, "P.Y");
    const std::vector<float>* pz = Channel(exr, "P.Z");
    if (!st.ok || !z || !alpha || !id || exr.width != w || exr.height != h) {
        if (!st.ok) std::fprintf(stderr, "cad_compare: %s\n", st.message.c_str());
        std::fprintf(stderr, "cad_compare: %s: not a %dx%d AOV with A, Z, objectid\n", argv[4], w,
                     h);
        return 1;
    }
    const double maxEdge = argc > 5 ? std::atof(argv[5]) : 1e-3;
    auto at = [&](const std::vector<float>& c, int x, int y) {
        return c[static_cast<std::size_t>(y) * w + x];
    };
    auto nscHit = [&](int x, int y) { return at(*alpha, x, y) > 0; };
    auto occtHit = [&](int x, int y) { return at(oracle, x, y) > 0; };
    auto edge = [&](int x, int y) {
        bool anyHit = false, anyMiss = false;
        float firstId = -1;
        bool twoIds = false;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int xx = x + dx, yy = y + dy;
                if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                (occtHit(xx, yy) ? anyHit : anyMiss) = true;
                (nscHit(xx, yy) ? anyHit : anyMiss) = true;
                if (!nscHit(xx, yy)) continue;
                if (firstId < 0) firstId = at(*id, xx, yy);
                twoIds = twoIds || at(*id, xx, yy) != firstId;
            }
        return (anyHit && anyMiss) || twoIds;
    };
    // A seam leak: nsc misses where OpenCASCADE hits and every neighbour is hit too (inside the
    // silhouette, so the ray went through the solid, between two faces).
    auto inside = [&](int x, int y) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int xx = x + dx, yy = y + dy;
                if (xx < 0 || yy < 0 || xx >= w || yy >= h || !occtHit(xx, yy)) return false;
            }
        return true;
    };
    long hits = 0, agree = 0, excused = 0, bad = 0, leaks = 0;
    double worst = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool a = nscHit(x, y), b = occtHit(x, y);
            hits += b;
            leaks += !a && inside(x, y);
            double err = 0;
            if (a && b) err = std::abs(double(at(*z, x, y)) - double(at(oracle, x, y))) / diagonal;
            if (a == b && err <= 1e-6) {
                ++agree;
                if (a) worst = std::max(worst, err);
                continue;
            }
            if (edge(x, y)) {
                ++excused;
                continue;
            }
            ++bad;
            std::printf(
                "pixel (%d, %d): nsc %s %.9g (objectid %g, u %.9g, v %.9g), OpenCASCADE "
                "%s %.9g\n",
                x, y, a ? "hit" : "miss", a ? at(*z, x, y) : 0.0, at(*id, x, y),
                uc ? at(*uc, x, y) : 0.0, vc ? at(*vc, x, y) : 0.0, b ? "hit" : "miss",
                b ? at(oracle, x, y) : 0.0);
            if (a && px && py && pz)
                std::printf("  nsc's hit point %.9g %.9g %.9g\n", at(*px, x, y), at(*py, x, y),
                            at(*pz, x, y));
        }
    const double fraction = static_cast<double>(excused) / (static_cast<double>(w) * h);
    // Z is stored as a 32-bit float: depths that agree far below its rounding step are equal.
    std::printf(
        "depth: %dx%d, %ld hits (OpenCASCADE), %ld agree (worst depth error %.3g of the "
        "diagonal), %ld differ at silhouettes or trim edges (%.3f %%), %ld elsewhere, "
        "%ld seam leaks\n",
        w, h, hits, agree, worst, excused, 100 * fraction, bad, leaks);
    return bad == 0 && leaks == 0 && fraction <= maxEdge ? 0 : 1;
}

}  // namespace

// The distance from a point to the model and the face (1-based) nearest it: whether a hit
// that only one side reports lies on the part.
int Near(int argc, char** argv) {
    if (argc < 6) return 2;
    const OcctFaces model = LoadFaces(argv[2]);
    const gp_Pnt p(std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]));
    const TopoDS_Shape v = BRepBuilderAPI_MakeVertex(p).Shape();
    double best = 1e300;
    std::size_t face = 0;
    for (std::size_t f = 0; f < model.faces.size(); ++f) {
        BRepExtrema_DistShapeShape d(v, model.faces[f]);
        if (d.IsDone() && d.Value() < best) best = d.Value(), face = f + 1;
    }
    std::printf("near: %.9g from face %zu (%.3g of the diagonal)\n", best, face,
                best / model.diagonal);
    return 0;
}

int main(int argc, char** argv) {
    int rc = 2;
    try {
        if (argc > 1 && std::strcmp(argv[1], "classify") == 0) rc = Classify(argc, argv);
        if (argc > 1 && std::strcmp(argv[1], "depth") == 0) rc = Depth(argc, argv);
        if (argc > 1 && std::strcmp(argv[1], "near") == 0) rc = Near(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "cad_compare: %s\n", e.what());
        return 1;
    }
    if (rc == 2)
        std::fprintf(stderr,
                     "usage: cad_compare classify MODEL INC N [SEED]\n"
                     "       cad_compare depth MODEL ORACLE.pfm AOV.exr [MAX_FRACTION]\n");
    return rc;
}
