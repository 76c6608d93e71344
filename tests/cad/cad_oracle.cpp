// cad_oracle: OpenCASCADE's answers about a CAD model, to judge nsc's trimmed patches against.
//
//   cad_oracle classify MODEL INC FACE N [SEED]
//     N random (u,v) in the domain of patch FACE (1-based) of INC (an `nsc import` of MODEL),
//     one line each: "u v in|out|on" from BRepClass_FaceClassifier, in the patch's own (u,v)
//     (a REVERSED face's u mirrored as the import writes it). nsc's trim test at the same
//     (u,v) must say the same away from the boundary.
//   cad_oracle depth MODEL OUT.pfm --width W --height H --location X,Y,Z --look-at X,Y,Z
//                    [--angle DEG] [--scale S]
//     POV-Ray's perspective camera (up y, right W/H, left-handed) cast through every pixel
//     centre at the model (coordinates times S, as `nsc import --scale S`) with
//     IntCurvesFace_ShapeIntersector: the distance to the first hit along the unit ray, -1 for
//     a miss, as a one-channel PFM (rows bottom to top). nsc's AOV depth of the imported model
//     must agree except within a pixel of silhouettes and trim edges.
// Prints a one-line summary on stderr.
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <Precision.hxx>
#include <TopoDS.hxx>
#include <gp_Lin.hxx>
#include <gp_Trsf.hxx>

#include <BRepBuilderAPI_Transform.hxx>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cad/inc_reader.h"
#include "tests/cad/occt_faces.h"

using namespace nsc::cad;
using namespace nsc::cad::test;

namespace {

struct Vec {
    double x, y, z;
    Vec operator+(Vec o) const { return {x + o.x, y + o.y, z + o.z}; }
    Vec operator-(Vec o) const { return {x - o.x, y - o.y, z - o.z}; }
    Vec operator*(double s) const { return {x * s, y * s, z * s}; }
};
double Dot(Vec a, Vec b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec Cross(Vec a, Vec b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec Unit(Vec a) {
    return a * (1 / std::sqrt(Dot(a, a)));
}

Vec ParseVec(const char* s) {
    Vec v{};
    if (std::sscanf(s, "%lf,%lf,%lf", &v.x, &v.y, &v.z) != 3) {
        std::fprintf(stderr, "cad_oracle: '%s' is not X,Y,Z\n", s);
        std::exit(2);
    }
    return v;
}

int Classify(int argc, char** argv) {
    if (argc < 6) return 2;
    const OcctFaces model = LoadFaces(argv[2]);
    std::ifstream in(argv[3]);
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<Patch> patches = ReadIncPatches(text.str());
    const int face = std::atoi(argv[4]), n = std::atoi(argv[5]);
    unsigned long long s = argc > 6 ? std::strtoull(argv[6], nullptr, 10) : 1;
    if (face < 1 || face > static_cast<int>(patches.size()) ||
        patches.size() != model.faces.size()) {
        std::fprintf(stderr, "cad_oracle: no face %d (%zu patches, %zu faces)\n", face,
                     patches.size(), model.faces.size());
        return 1;
    }
    const Patch& p = patches[face - 1];
    const double u0 = p.knotsU[p.orderU - 1], u1 = p.knotsU[p.countU];
    const double v0 = p.knotsV[p.orderV - 1], v1 = p.knotsV[p.countV];
    const TopoDS_Face f = TopoDS::Face(model.nurbs[face - 1].Oriented(TopAbs_FORWARD));
    const bool reversed = model.faces[face - 1].Orientation() == TopAbs_REVERSED;
    int counts[3] = {0, 0, 0};
    auto next = [&] {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(s >> 11) * 0x1.0p-53;
    };
    for (int i = 0; i < n; ++i) {
        const double u = u0 + (u1 - u0) * next(), v = v0 + (v1 - v0) * next();
        BRepClass_FaceClassifier c(f, gp_Pnt2d(reversed ? u0 + u1 - u : u, v), 1e-9);
        const int k = c.State() == TopAbs_IN ? 0 : c.State() == TopAbs_OUT ? 1 : 2;
        ++counts[k];
        std::printf("%.17g %.17g %s\n", u, v, k == 0 ? "in" : k == 1 ? "out" : "on");
    }
    std::fprintf(stderr, "face %d: %d in, %d out, %d on\n", face, counts[0], counts[1], counts[2]);
    return 0;
}

int Depth(int argc, char** argv) {
    if (argc < 4) return 2;
    const char* model = argv[2];
    const char* out = argv[3];
    int width = 64, height = 48;
    double angle = 67.380135, scale = 1;
    Vec location{0, 0, -10}, lookAt{0, 0, 0};
    for (int i = 4; i + 1 < argc; i += 2) {
        const std::string o = argv[i];
        if (o == "--width")
            width = std::atoi(argv[i + 1]);
        else if (o == "--height")
            height = std::atoi(argv[i + 1]);
        else if (o == "--angle")
            angle = std::atof(argv[i + 1]);
        else if (o == "--scale")
            scale = std::atof(argv[i + 1]);
        else if (o == "--location")
            location = ParseVec(argv[i + 1]);
        else if (o == "--look-at")
            lookAt = ParseVec(argv[i + 1]);
        else
            return 2;
    }
    OcctFaces faces = LoadFaces(model);
    TopoDS_Shape shape = faces.shape;
    if (scale != 1) {
        gp_Trsf t;
        t.SetScaleFactor(scale);
        shape = BRepBuilderAPI_Transform(shape, t, true).Shape();
    }
    IntCurvesFace_ShapeIntersector hit;
    hit.Load(shape, Precision::Confusion());
    // POV-Ray's perspective camera after look_at: direction towards the target, right
    // horizontal (sky y), up perpendicular to both; left-handed, so right = sky x direction.
    const double aspect = static_cast<double>(width) / height;
    const Vec forward = Unit(lookAt - location);
    const Vec right = Unit(Cross(Vec{0, 1, 0}, forward));
    const Vec up = Cross(forward, right);
    const double dirLength = 0.5 * aspect / std::tan(angle * M_PI / 360);
    std::vector<float> depth(static_cast<size_t>(width) * height, -1);
    long hits = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double sx = ((x + 0.5) / width - 0.5) * aspect;
            const double sy = 0.5 - (y + 0.5) / height;
            const Vec d = Unit(forward * dirLength + right * sx + up * sy);
            hit.Perform(gp_Lin(gp_Pnt(location.x, location.y, location.z), gp_Dir(d.x, d.y, d.z)),
                        0, Precision::Infinite());
            if (!hit.IsDone() || hit.NbPnt() == 0) continue;
            double best = Precision::Infinite();
            for (int i = 1; i <= hit.NbPnt(); ++i) best = std::min(best, hit.WParameter(i));
            depth[static_cast<size_t>(height - 1 - y) * width + x] = static_cast<float>(best);
            ++hits;
        }
    std::FILE* f = std::fopen(out, "wb");
    if (!f) return 1;
    std::fprintf(f, "Pf\n%d %d\n-1.0\n", width, height);
    std::fwrite(depth.data(), sizeof(float), depth.size(), f);
    std::fclose(f);
    std::fprintf(stderr, "%dx%d rays: %ld hits, %ld misses\n", width, height, hits,
                 static_cast<long>(depth.size()) - hits);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int rc = 2;
    if (argc > 1 && std::strcmp(argv[1], "classify") == 0) rc = Classify(argc, argv);
    if (argc > 1 && std::strcmp(argv[1], "depth") == 0) rc = Depth(argc, argv);
    if (rc == 2)
        std::fprintf(stderr,
                     "usage: cad_oracle classify MODEL INC FACE N [SEED]\n"
                     "       cad_oracle depth MODEL OUT.pfm [--width W] [--height H] "
                     "[--location X,Y,Z] [--look-at X,Y,Z] [--angle DEG] [--scale S]\n");
    return rc;
}
