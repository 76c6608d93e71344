#include "renderer/shapes/sphere_sweep.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

// POV-Ray's spline matrices: row k holds the weights of the four control spheres for t^k.
constexpr double kBSpline[4][4] = {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
                                   {-3.0 / 6, 0, 3.0 / 6, 0},
                                   {3.0 / 6, -6.0 / 6, 3.0 / 6, 0},
                                   {-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6}};
constexpr double kCatmullRom[4][4] = {
    {0, 1, 0, 0}, {-0.5, 0, 0.5, 0}, {1, -2.5, 2, -0.5}, {-0.5, 1.5, -1.5, 0.5}};

}  // namespace

std::vector<glm::dvec4> SphereSweepShape::SampleSpline(const scene::SphereSweep& s) {
    using Spline = scene::SphereSweep::Spline;
    if (s.spline == Spline::Linear) return s.spheres;
    const auto& m = s.spline == Spline::BSpline ? kBSpline : kCatmullRom;
    std::vector<glm::dvec4> out;
    const int segments = static_cast<int>(s.spheres.size()) - 3;
    for (int seg = 0; seg < segments; ++seg) {
        for (int k = seg == 0 ? 0 : 1; k <= kPiecesPerSegment; ++k) {
            const double t = static_cast<double>(k) / kPiecesPerSegment;
            const double powers[4] = {1, t, t * t, t * t * t};
            glm::dvec4 p(0);
            for (int j = 0; j < 4; ++j) {
                double w = 0;
                for (int row = 0; row < 4; ++row) w += powers[row] * m[row][j];
                p += w * s.spheres[seg + j];
            }
            out.push_back(p);
        }
    }
    return out;
}

std::unique_ptr<Shape> SphereSweepShape::Create(const scene::SphereSweep& s) {
    return std::make_unique<SphereSweepShape>(SampleSpline(s));
}

SphereSweepShape::SphereSweepShape(std::vector<glm::dvec4> spheres) {
    for (std::size_t i = 0; i + 1 < spheres.size(); ++i) {
        Piece p;
        p.c0 = glm::dvec3(spheres[i]);
        p.c1 = glm::dvec3(spheres[i + 1]);
        p.r0 = std::fabs(spheres[i].w);
        p.r1 = std::fabs(spheres[i + 1].w);
        const glm::dvec3 e = p.c1 - p.c0;
        p.length = glm::length(e);
        if (p.length <= std::fabs(p.r1 - p.r0)) {
            p.sphereOnly = true;  // the larger sphere holds the smaller
            if (p.r1 > p.r0) {
                std::swap(p.c0, p.c1);
                std::swap(p.r0, p.r1);
            }
        } else {
            p.axis = e / p.length;
            p.nx = (p.r0 - p.r1) / p.length;
            p.nr = std::sqrt(1 - p.nx * p.nx);
        }
        p.boundCentre = 0.5 * (p.c0 + p.c1);
        p.boundRadius = 0.5 * p.length + std::max(p.r0, p.r1);
        if (p.sphereOnly) {
            p.boundCentre = p.c0;
            p.boundRadius = p.r0;
        }
        bounds_.Extend(Bounds3(p.c0 - glm::dvec3(p.r0), p.c0 + glm::dvec3(p.r0)));
        bounds_.Extend(Bounds3(p.c1 - glm::dvec3(p.r1), p.c1 + glm::dvec3(p.r1)));
        pieces_.push_back(p);
    }
}

bool SphereSweepShape::Interval(const Piece& p, const glm::dvec3& o, const glm::dvec3& d,
                                Crossing* in, Crossing* out) {
    {
        const glm::dvec3 q = o - p.boundCentre;
        const double b = glm::dot(q, d);
        if (glm::dot(q, q) - b * b > p.boundRadius * p.boundRadius) return false;
    }
    bool any = false;
    auto add = [&](double s, const glm::dvec3& n) {
        if (!any || s < in->t) *in = Crossing{s, n};
        if (!any || s > out->t) *out = Crossing{s, n};
        any = true;
    };
    // A sphere's crossings on its side of the cone's tangent circle (all of it, alone).
    auto sphere = [&](const glm::dvec3& c, double r, int side) {
        if (!(r > 0)) return;  // a point: no surface of its own
        const glm::dvec3 q = o - c;
        double s[2];
        const int k =
            math::SolveQuadratic(1.0, 2 * glm::dot(q, d), glm::dot(q, q) - r * r, &s[0], &s[1]);
        for (int i = 0; i < k; ++i) {
            const glm::dvec3 x = q + s[i] * d;
            // The sphere shows beyond its tangent circle, at axial offset r nx from its centre.
            if (side != 0 && side * (glm::dot(x, p.axis) - r * p.nx) < 0) continue;
            add(s[i], x / r);
        }
    };
    if (p.sphereOnly) {
        sphere(p.c0, p.r0, 0);
        return any;
    }
    sphere(p.c0, p.r0, -1);
    sphere(p.c1, p.r1, 1);
    // The cone: nx * x + nr * rho = r0 with x along the axis from c0 and rho from it, between
    // the tangent circles (x from r0 nx to length + r1 nx).
    const glm::dvec3 q = o - p.c0;
    const double qa = glm::dot(q, p.axis), da = glm::dot(d, p.axis);
    const glm::dvec3 qr = q - qa * p.axis, dr = d - da * p.axis;
    // nr^2 |qr + s dr|^2 = (r0 - nx (qa + s da))^2
    const double k0 = p.r0 - p.nx * qa, k1 = -p.nx * da;
    const double a = p.nr * p.nr * glm::dot(dr, dr) - k1 * k1;
    const double b = 2 * (p.nr * p.nr * glm::dot(qr, dr) - k0 * k1);
    const double c = p.nr * p.nr * glm::dot(qr, qr) - k0 * k0;
    double s[2];
    const int k = math::SolveQuadratic(a, b, c, &s[0], &s[1]);
    for (int i = 0; i < k; ++i) {
        const double x = qa + s[i] * da;
        if (p.r0 - p.nx * x < 0) continue;  // the other nappe
        if (x < p.r0 * p.nx || x > p.length + p.r1 * p.nx) continue;
        const glm::dvec3 radial = qr + s[i] * dr;
        const double rho = glm::length(radial);
        if (!(rho > 0)) continue;
        add(s[i], p.nx * p.axis + p.nr * radial / rho);
    }
    return any;
}

int SphereSweepShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                           int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0)) return 0;
    const glm::dvec3 d = ray.direction / len;
    struct Span {
        Crossing in, out;
    };
    std::vector<Span> spans;
    for (const Piece& p : pieces_) {
        Span sp;
        if (Interval(p, ray.origin, d, &sp.in, &sp.out) && sp.out.t > sp.in.t) spans.push_back(sp);
    }
    std::sort(spans.begin(), spans.end(),
              [](const Span& x, const Span& y) { return x.in.t < y.in.t; });
    int n = 0;
    const double lo = tMin * len, hi = tMax * len;
    auto emit = [&](const Crossing& c) {
        if (c.t > lo && c.t < hi) PushHit(out, n, maxHits, c.t / len, c.n);
    };
    // The union's boundary: merge overlapping spans.
    for (std::size_t i = 0; i < spans.size() && n < maxHits;) {
        Crossing enter = spans[i].in, leave = spans[i].out;
        std::size_t j = i + 1;
        for (; j < spans.size() && spans[j].in.t <= leave.t; ++j)
            if (spans[j].out.t > leave.t) leave = spans[j].out;
        if (leave.t > lo && enter.t < hi) {
            emit(enter);
            emit(leave);
        }
        i = j;
    }
    return n;
}

bool SphereSweepShape::InsidePiece(const Piece& p, const glm::dvec3& q) {
    const glm::dvec3 a = q - p.c0, b = q - p.c1;
    if (glm::dot(a, a) < p.r0 * p.r0 || glm::dot(b, b) < p.r1 * p.r1) return true;
    if (p.sphereOnly) return false;
    const double x = glm::dot(a, p.axis);
    if (x < p.r0 * p.nx || x > p.length + p.r1 * p.nx) return false;
    const double rho = glm::length(a - x * p.axis);
    return p.nx * x + p.nr * rho < p.r0;
}

bool SphereSweepShape::Inside(const glm::dvec3& q) const {
    for (const Piece& p : pieces_)
        if (InsidePiece(p, q)) return true;
    return false;
}

}  // namespace nsc::shapes
