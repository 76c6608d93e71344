#include "renderer/validate/osd_net.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace nsc::validate {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// The primvar type OpenSubdiv's templates interpolate.
struct Point3 {
    double x = 0, y = 0, z = 0;
    void Clear(void* = nullptr) { x = y = z = 0; }
    void AddWithWeight(const Point3& s, double w) {
        x += w * s.x;
        y += w * s.y;
        z += w * s.z;
    }
};

struct Point2 {
    double x = 0, y = 0;
    void Clear(void* = nullptr) { x = y = 0; }
    void AddWithWeight(const Point2& s, double w) {
        x += w * s.x;
        y += w * s.y;
    }
};

}  // namespace

struct OsdNet::Impl {
    int padU = 0, padV = 0;      // padded vertex counts
    std::vector<Point3> coarse;  // padded net
    std::unique_ptr<Far::TopologyRefiner> adaptive;
    std::unique_ptr<Far::PatchTable> patches;
    std::unique_ptr<Far::PatchMap> patchMap;
    std::vector<Point3> all;  // refined + local points for patch evaluation
    std::vector<int> vertsPerFace, faceVerts;

    std::unique_ptr<Far::TopologyRefiner> NewRefiner() const {
        Far::TopologyDescriptor desc;
        desc.numVertices = padU * padV;
        desc.numFaces = int(vertsPerFace.size());
        desc.numVertsPerFace = vertsPerFace.data();
        desc.vertIndicesPerFace = faceVerts.data();
        Sdc::Options sdc;
        sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
        using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
        Far::TopologyRefiner* r = Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc));
        if (!r) throw std::runtime_error("OpenSubdiv could not build the topology");
        return std::unique_ptr<Far::TopologyRefiner>(r);
    }
};

OsdNet::OsdNet(UniformNet net) : net_(std::move(net)), impl_(std::make_unique<Impl>()) {
    const int nu = net_.countU, nv = net_.countV;
    if (nu < 4 || nv < 4 || net_.points.size() != std::size_t(nu) * nv)
        throw std::invalid_argument("OsdNet: a net needs at least 4 x 4 points");
    Impl& m = *impl_;
    m.padU = nu + 2;
    m.padV = nv + 2;
    // Pad by linear extrapolation, first along u on each row, then along v on the padded rows.
    m.coarse.resize(std::size_t(m.padU) * m.padV);
    auto at = [&](int i, int j) -> Point3& { return m.coarse[(i + 1) + (j + 1) * m.padU]; };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const glm::dvec3& p = net_.points[i + j * nu];
            at(i, j) = {p.x, p.y, p.z};
        }
        const Point3 a = at(0, j), b = at(1, j), c = at(nu - 1, j), d = at(nu - 2, j);
        at(-1, j) = {2 * a.x - b.x, 2 * a.y - b.y, 2 * a.z - b.z};
        at(nu, j) = {2 * c.x - d.x, 2 * c.y - d.y, 2 * c.z - d.z};
    }
    for (int i = -1; i <= nu; ++i) {
        const Point3 a = at(i, 0), b = at(i, 1), c = at(i, nv - 1), d = at(i, nv - 2);
        at(i, -1) = {2 * a.x - b.x, 2 * a.y - b.y, 2 * a.z - b.z};
        at(i, nv) = {2 * c.x - d.x, 2 * c.y - d.y, 2 * c.z - d.z};
    }
    for (int j = 0; j + 1 < m.padV; ++j)
        for (int i = 0; i + 1 < m.padU; ++i) {
            // v0 -> v1 is +u, v0 -> v3 is +v: OpenSubdiv's face-local (s, t) is then (u, v).
            m.vertsPerFace.push_back(4);
            m.faceVerts.insert(m.faceVerts.end(), {i + j * m.padU, i + 1 + j * m.padU,
                                                   i + 1 + (j + 1) * m.padU, i + (j + 1) * m.padU});
        }

    m.adaptive = m.NewRefiner();
    Far::PatchTableFactory::Options po(3);
    po.SetPatchPrecision<double>();
    m.adaptive->RefineAdaptive(po.GetRefineAdaptiveOptions());
    m.patches.reset(Far::PatchTableFactory::Create(*m.adaptive, po));
    const int nRefined = m.adaptive->GetNumVerticesTotal();
    const int nLocal = m.patches->GetNumLocalPoints();
    m.all.assign(std::size_t(nRefined + nLocal), Point3{});
    std::copy(m.coarse.begin(), m.coarse.end(), m.all.begin());
    Far::PrimvarRefinerReal<double> primvar(*m.adaptive);
    Point3* src = m.all.data();
    for (int level = 1; level < m.adaptive->GetNumLevels(); ++level) {  // NOLINT
        Point3* dst = src + m.adaptive->GetLevel(level - 1).GetNumVertices();
        primvar.Interpolate(level, src, dst);
        src = dst;
    }
    if (nLocal > 0)
        m.patches->GetLocalPointStencilTable<double>()->UpdateValues(m.all.data(),
                                                                     m.all.data() + nRefined);
    m.patchMap = std::make_unique<Far::PatchMap>(*m.patches);
}

OsdNet::~OsdNet() = default;
OsdNet::OsdNet(OsdNet&&) noexcept = default;
OsdNet& OsdNet::operator=(OsdNet&&) noexcept = default;

glm::dvec3 OsdNet::EvaluateLimit(double u, double v) const {
    const Impl& m = *impl_;
    const int nu = net_.countU, nv = net_.countV;
    // Net index coordinates of (u, v), clamped to the faces that carry surface.
    const double x = std::clamp(1.0 + (u - net_.u0) / net_.du, 1.0, double(nu - 2));
    const double y = std::clamp(1.0 + (v - net_.v0) / net_.dv, 1.0, double(nv - 2));
    const int fx = std::min(int(std::floor(x)), nu - 3), fy = std::min(int(std::floor(y)), nv - 3);
    const double s = x - fx, t = y - fy;
    const int face = (fx + 1) + (fy + 1) * (m.padU - 1);  // +1: the padding ring
    const Far::PatchTable::PatchHandle* h = m.patchMap->FindPatch(face, s, t);
    if (!h) return glm::dvec3(NAN);
    double w[20], wu[20], wv[20];
    m.patches->EvaluateBasis(*h, s, t, w, wu, wv);
    const Far::ConstIndexArray cvs = m.patches->GetPatchVertices(*h);
    Point3 r;
    for (int k = 0; k < cvs.size(); ++k) r.AddWithWeight(m.all[cvs[k]], w[k]);
    return {r.x, r.y, r.z};
}

ReferenceMesh OsdNet::LimitMesh(int level, glm::dvec2 uRange, glm::dvec2 vRange) const {
    const Impl& m = *impl_;
    level = std::clamp(level, 0, 7);
    std::unique_ptr<Far::TopologyRefiner> refiner = m.NewRefiner();
    Far::TopologyRefiner::UniformOptions uo(level);
    uo.fullTopologyInLastLevel = true;  // PrimvarRefiner::Limit needs it
    refiner->RefineUniform(uo);
    std::vector<Point3> pos(refiner->GetNumVerticesTotal());
    std::vector<Point2> coord(refiner->GetNumVerticesTotal());
    std::copy(m.coarse.begin(), m.coarse.end(), pos.begin());
    for (int j = 0; j < m.padV; ++j)
        for (int i = 0; i < m.padU; ++i) coord[i + j * m.padU] = {double(i - 1), double(j - 1)};
    Far::PrimvarRefinerReal<double> primvar(*refiner);
    Point3* src = pos.data();
    Point2* csrc = coord.data();
    for (int l = 1; l <= level; ++l) {
        const int n = refiner->GetLevel(l - 1).GetNumVertices();
        Point3* dst = src + n;
        Point2* cdst = csrc + n;
        primvar.Interpolate(l, src, dst);
        // Varying interpolation is bilinear: it carries each vertex's net coordinates.
        primvar.InterpolateVarying(l, csrc, cdst);
        src += n;
        csrc += n;
    }
    const Far::TopologyLevel& last = refiner->GetLevel(level);
    std::vector<Point3> limit(last.GetNumVertices());
    primvar.Limit(src, limit);

    const int nu = net_.countU, nv = net_.countV;
    ReferenceMesh mesh;
    std::vector<std::int64_t> remap(last.GetNumVertices(), -1);
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        const Far::ConstIndexArray fv = last.GetFaceVertices(f);
        if (fv.size() != 4) continue;
        double cx = 0, cy = 0;
        for (int k = 0; k < 4; ++k) cx += 0.25 * csrc[fv[k]].x, cy += 0.25 * csrc[fv[k]].y;
        const double cu = net_.u0 + (cx - 1) * net_.du, cv = net_.v0 + (cy - 1) * net_.dv;
        if (cx < 1 || cx > nu - 2 || cy < 1 || cy > nv - 2) continue;  // outside the surface
        if (cu < uRange.x || cu > uRange.y || cv < vRange.x || cv > vRange.y) continue;
        std::array<std::uint32_t, 4> q{};
        for (int k = 0; k < 4; ++k) {
            std::int64_t& r = remap[fv[k]];
            if (r < 0) {
                r = std::int64_t(mesh.vertices.size());
                const Point3& p = limit[fv[k]];
                const Point2& c = csrc[fv[k]];
                mesh.vertices.push_back({p.x, p.y, p.z});
                mesh.uv.push_back({net_.u0 + (c.x - 1) * net_.du, net_.v0 + (c.y - 1) * net_.dv});
            }
            q[k] = std::uint32_t(r);
        }
        mesh.quads.push_back(q);
    }
    return mesh;
}

std::array<glm::dvec3, 16> BezierToBSpline(const std::array<glm::dvec3, 16>& b) {
    static const double M[4][4] = {{6, -7, 2, 0}, {0, 2, -1, 0}, {0, -1, 2, 0}, {0, 2, -7, 6}};
    std::array<glm::dvec3, 16> rows, out;
    rows.fill(glm::dvec3(0));
    out.fill(glm::dvec3(0));
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) rows[i + 4 * j] += M[i][k] * b[k + 4 * j];
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) out[i + 4 * j] += M[j][k] * rows[i + 4 * k];
    return out;
}

}  // namespace nsc::validate
