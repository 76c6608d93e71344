#include "renderer/validate/validate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "renderer/nurbs/surface.h"

namespace nsc::validate {

namespace {

bool UniformKnots(const std::vector<double>& k) {
    const double h = k[1] - k[0], scale = std::max(1e-300, k.back() - k.front());
    if (!(h > 0)) return false;
    for (std::size_t i = 1; i < k.size(); ++i)
        if (std::abs((k[i] - k[i - 1]) - h) > 1e-12 * scale) return false;
    return true;
}

// Bézier form for a cubic: 4 equal knots at each end, every interior value exactly 3 times.
bool BezierKnots(const std::vector<double>& k) {
    const std::size_t n = k.size();
    if (n < 8 || (n - 8) % 3 != 0) return false;
    for (int i = 1; i < 4; ++i)
        if (k[i] != k[0] || k[n - 1 - i] != k[n - 1]) return false;
    for (std::size_t i = 4; i + 4 < n; i += 3) {
        if (!(k[i] > k[i - 1]) || k[i + 1] != k[i] || k[i + 2] != k[i]) return false;
    }
    return k[n - 4] > k[n - 5];
}

}  // namespace

const char* EligibilityName(Eligibility e) {
    switch (e) {
        case Eligibility::UniformBSpline:
            return "uniform B-spline net";
        case Eligibility::BezierPatches:
            return "Bezier patches (basis change)";
        case Eligibility::Rational:
            return "rational";
        case Eligibility::NotBicubic:
            return "not bicubic";
        case Eligibility::NonUniform:
            return "non-uniform knots";
        case Eligibility::Invalid:
            return "invalid";
    }
    return "?";
}

Eligibility CheckEligibility(const nurbs::Surface& s, std::string* reason) {
    auto say = [&](Eligibility e, const std::string& why) {
        if (reason) *reason = why;
        return e;
    };
    if (!s.Valid()) return say(Eligibility::Invalid, "empty surface");
    if (s.OrderU() != 4 || s.OrderV() != 4) {
        std::ostringstream os;
        os << "order <" << s.OrderU() << ", " << s.OrderV()
           << ">: OpenSubdiv's regular limit surface is bicubic (order <4, 4>)";
        return say(Eligibility::NotBicubic, os.str());
    }
    if (s.IsRational())
        return say(Eligibility::Rational,
                   "weights differ (rational): OpenSubdiv's limit surface is polynomial");
    const bool uu = UniformKnots(s.KnotsU()), uv = UniformKnots(s.KnotsV());
    if (uu && uv) return say(Eligibility::UniformBSpline, "");
    const bool bu = BezierKnots(s.KnotsU()), bv = BezierKnots(s.KnotsV());
    if (bu && bv) return say(Eligibility::BezierPatches, "");
    return say(Eligibility::NonUniform,
               std::string("knots are neither uniformly spaced nor of Bezier form (") +
                   (uu || bu ? "v" : "u") + " knots); OpenSubdiv represents only uniform spans");
}

std::vector<UniformNet> ToUniformNets(const nurbs::Surface& s) {
    std::vector<UniformNet> nets;
    const Eligibility e = CheckEligibility(s);
    if (e == Eligibility::UniformBSpline) {
        UniformNet n;
        n.countU = s.CountU();
        n.countV = s.CountV();
        for (int j = 0; j < s.CountV(); ++j)
            for (int i = 0; i < s.CountU(); ++i) n.points.push_back(s.ControlPoint(i, j));
        n.u0 = s.KnotsU()[3];
        n.du = s.KnotsU()[4] - s.KnotsU()[3];
        n.v0 = s.KnotsV()[3];
        n.dv = s.KnotsV()[4] - s.KnotsV()[3];
        nets.push_back(std::move(n));
    } else if (e == Eligibility::BezierPatches) {
        // Patch (a, b) is the 4 x 4 block at rows 3a.., columns 3b.. of the net: taken straight
        // from the data, not from our own decomposition, to keep the comparison independent.
        const auto bu = s.BreaksU(), bv = s.BreaksV();
        for (std::size_t b = 0; b + 1 < bv.size(); ++b)
            for (std::size_t a = 0; a + 1 < bu.size(); ++a) {
                std::array<glm::dvec3, 16> bez;
                for (int j = 0; j < 4; ++j)
                    for (int i = 0; i < 4; ++i)
                        bez[i + 4 * j] = s.ControlPoint(int(3 * a) + i, int(3 * b) + j);
                const auto bs = BezierToBSpline(bez);
                UniformNet n;
                n.points.assign(bs.begin(), bs.end());
                n.u0 = bu[a];
                n.du = bu[a + 1] - bu[a];
                n.v0 = bv[b];
                n.dv = bv[b + 1] - bv[b];
                nets.push_back(std::move(n));
            }
    }
    return nets;
}

ValidationReport ValidateSurface(const nurbs::Surface& s, const ValidateOptions& options) {
    ValidationReport r;
    r.eligibility = CheckEligibility(s, &r.reason);
    r.eligible =
        r.eligibility == Eligibility::UniformBSpline || r.eligibility == Eligibility::BezierPatches;
    if (!r.eligible) return r;
    r.bound = options.bound > 0 ? options.bound
                                : 1e-12 * std::max(1.0, glm::length(s.HullBounds().Diagonal()));
    r.level = std::clamp(options.level, 0, 7);
    const int S = std::max(1, options.samplesPerSpan);
    for (const UniformNet& net : ToUniformNets(s)) {
        const OsdNet osd(net);
        ++r.nets;
        const int spansU = net.countU - 3, spansV = net.countV - 3;
        for (int b = 0; b < spansV; ++b)
            for (int a = 0; a < spansU; ++a)
                for (int y = 0; y <= S; ++y)
                    for (int x = 0; x <= S; ++x) {
                        const double u = net.u0 + (a + double(x) / S) * net.du;
                        const double v = net.v0 + (b + double(y) / S) * net.dv;
                        const double d = glm::length(s.Evaluate(u, v) - osd.EvaluateLimit(u, v));
                        r.maxEvalDeviation =
                            std::max(r.maxEvalDeviation, std::isnan(d) ? INFINITY : d);
                        ++r.samples;
                    }
        ReferenceMesh m = osd.LimitMesh(r.level, s.URange(), s.VRange());
        for (std::size_t k = 0; k < m.vertices.size(); ++k) {
            const double d = glm::length(s.Evaluate(m.uv[k].x, m.uv[k].y) - m.vertices[k]);
            r.maxMeshDeviation = std::max(r.maxMeshDeviation, std::isnan(d) ? INFINITY : d);
        }
        if (options.buildMesh) {
            const auto base = std::uint32_t(r.mesh.vertices.size());
            r.mesh.vertices.insert(r.mesh.vertices.end(), m.vertices.begin(), m.vertices.end());
            r.mesh.uv.insert(r.mesh.uv.end(), m.uv.begin(), m.uv.end());
            for (auto q : m.quads) {
                for (auto& i : q) i += base;
                r.mesh.quads.push_back(q);
            }
        }
    }
    r.passed = r.maxEvalDeviation <= r.bound && r.maxMeshDeviation <= r.bound;
    return r;
}

}  // namespace nsc::validate
