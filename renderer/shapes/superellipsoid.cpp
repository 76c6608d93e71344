#include "renderer/shapes/superellipsoid.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

namespace {

// POV-Ray's box around the shape and its depth tolerance (superellipsoid.cpp).
constexpr double kBox = 1.01;
constexpr double kDepthTolerance = 1e-4;
// A sample this close to 0 is a crossing (POV-Ray's ZERO_TOLERANCE).
constexpr double kZero = 1e-10;
// Samples per piece between the cutting planes: enough that two crossings in one piece are
// told apart (a piece holds at most two for the convex shapes, and the minimum search below
// catches a pair that falls between two samples).
constexpr int kSamplesPerPiece = 4;

// (a^p + b^p)^(1/p) for a, b >= 0, written about the larger so that it neither overflows nor
// loses the smaller (POV-Ray's evaluate_g).
double G(double a, double b, double p) {
    if (a < b) std::swap(a, b);
    if (a == 0) return 0;
    const double r = std::pow(b / a, p);
    return r == 0 ? a : a * std::pow(1 + r, 1 / p);
}

// d/da of G at (a, b): (a / G)^(p - 1); 0 for a = 0 (the crease POV-Ray's normal has too).
double dG(double a, double g, double p) {
    return a > 0 && g > 0 ? std::pow(a / g, p - 1) : 0.0;
}

}  // namespace

std::unique_ptr<Shape> SuperellipsoidShape::Create(const scene::Superellipsoid& s) {
    return std::make_unique<SuperellipsoidShape>(s.e, s.n);
}

SuperellipsoidShape::SuperellipsoidShape(double e, double n) : ew_(2 / e), ns_(2 / n) {}

Bounds3 SuperellipsoidShape::ObjectBounds() const {
    return Bounds3(glm::dvec3(-1.0001), glm::dvec3(1.0001));
}

double SuperellipsoidShape::Value(const glm::dvec3& p) const {
    return G(G(std::fabs(p.x), std::fabs(p.y), ew_), std::fabs(p.z), ns_) - 1;
}

glm::dvec3 SuperellipsoidShape::Gradient(const glm::dvec3& p) const {
    const double a = std::fabs(p.x), b = std::fabs(p.y), c = std::fabs(p.z);
    const double g1 = G(a, b, ew_), g2 = G(g1, c, ns_);
    const double outer = dG(g1, g2, ns_);
    glm::dvec3 n(std::copysign(outer * dG(a, g1, ew_), p.x),
                 std::copysign(outer * dG(b, g1, ew_), p.y), std::copysign(dG(c, g2, ns_), p.z));
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) {
        // An exponent below 1 makes the gradient unbounded near an axis: the normal is that
        // axis.
        glm::dvec3 axis(0.0);
        int k = 0;
        for (int i = 1; i < 3; ++i)
            if (!std::isfinite(n[i]) || std::fabs(n[i]) > std::fabs(n[k])) k = i;
        if (!std::isfinite(n.x)) k = 0;
        axis[k] = p[k] < 0 ? -1 : 1;
        return axis;
    }
    if (n == glm::dvec3(0.0)) return p == glm::dvec3(0.0) ? glm::dvec3(0, 1, 0) : p;
    return n;
}

bool SuperellipsoidShape::Inside(const glm::dvec3& p) const {
    return Value(p) < 1e-10;
}

int SuperellipsoidShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                              int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0)) return 0;
    const glm::dvec3 o = ray.origin, d = ray.direction / len;
    // The chord inside the box, in units of the normalised direction.
    double t1 = -math::kInfinity, t2 = math::kInfinity;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0) {
            if (std::fabs(o[i]) > kBox) return 0;
            continue;
        }
        double a = (-kBox - o[i]) / d[i], b = (kBox - o[i]) / d[i];
        if (a > b) std::swap(a, b);
        t1 = std::max(t1, a);
        t2 = std::min(t2, b);
    }
    t1 = std::max(t1, std::max(tMin, kDepthTolerance) * len);
    t2 = std::min(t2, tMax * len);
    if (!(t1 < t2)) return 0;

    // The pieces: the chord cut by the nine planes.
    static constexpr double kPlanes[9][3] = {{1, 1, 0},  {1, -1, 0}, {1, 0, 1},
                                             {1, 0, -1}, {0, 1, 1},  {0, 1, -1},
                                             {1, 0, 0},  {0, 1, 0},  {0, 0, 1}};
    double cuts[11];
    int nc = 0;
    cuts[nc++] = t1;
    for (const auto& pl : kPlanes) {
        const double dn = pl[0] * d.x + pl[1] * d.y + pl[2] * d.z;
        if (dn == 0) continue;
        const double t = -(pl[0] * o.x + pl[1] * o.y + pl[2] * o.z) / dn;
        if (t > t1 && t < t2) cuts[nc++] = t;
    }
    cuts[nc++] = t2;
    for (int i = 1; i < nc; ++i)  // insertion sort: at most eleven
        for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);

    const auto f = [&](double t) { return Value(o + t * d); };
    const auto slope = [&](double t) { return glm::dot(Gradient(o + t * d), d); };
    int n = 0;
    double last = -math::kInfinity;
    const auto push = [&](double t) {
        if (t - last <= 1e-12 * (1 + std::fabs(t))) return;  // the same crossing twice
        last = t;
        PushHit(out, n, maxHits, t / len, Gradient(o + t * d));
    };
    // A root between a and b, where fa and fb have opposite signs: the secant step, kept
    // inside the bracket, with bisection whenever it fails to halve the bracket.
    const auto solve = [&](double a, double fa, double b, double fb) {
        for (int it = 0; it < 200; ++it) {
            if (std::fabs(fa) < 1e-15) return a;
            if (std::fabs(fb) < 1e-15) return b;
            const double width = b - a;
            double m = a + width * (fa / (fa - fb));
            if (!(m > a && m < b) || it % 3 == 2) m = 0.5 * (a + b);
            const double fm = f(m);
            if ((fm < 0) == (fa < 0)) {
                a = m;
                fa = fm;
            } else {
                b = m;
                fb = fm;
            }
            if (b - a <= 1e-15 * (1 + std::fabs(a))) break;
        }
        return std::fabs(fa) < std::fabs(fb) ? a : b;
    };
    double ta = cuts[0], fa = f(ta);
    if (std::fabs(fa) < kZero) push(ta);
    for (int k = 1; k < nc; ++k) {
        const double lo = cuts[k - 1], hi = cuts[k];
        if (!(hi > lo)) continue;
        for (int s = 1; s <= kSamplesPerPiece; ++s) {
            const double tb = s == kSamplesPerPiece ? hi : lo + (hi - lo) * s / kSamplesPerPiece;
            const double fb = f(tb);
            if ((fa < 0) != (fb < 0) && std::fabs(fa) >= kZero) {
                push(solve(ta, fa, tb, fb));
            } else if (fa > 0 && fb > 0 && slope(ta) < 0 && slope(tb) > 0) {
                // Outside at both ends, falling then rising: the least value between may be
                // below zero (a ray grazing the surface). Golden-section search for it.
                double a = ta, b = tb;
                const double r = 0.5 * (std::sqrt(5.0) - 1);
                double c = b - r * (b - a), e = a + r * (b - a);
                double fc = f(c), fe = f(e);
                for (int it = 0; it < 80 && fc > 0 && fe > 0; ++it) {
                    if (fc < fe) {
                        b = e;
                        e = c;
                        fe = fc;
                        c = b - r * (b - a);
                        fc = f(c);
                    } else {
                        a = c;
                        c = e;
                        fc = fe;
                        e = a + r * (b - a);
                        fe = f(e);
                    }
                }
                const double tm = fc < fe ? c : e, fm = std::min(fc, fe);
                if (fm < 0) {
                    push(solve(ta, fa, tm, fm));
                    push(solve(tm, fm, tb, fb));
                }
            }
            if (std::fabs(fb) < kZero) push(tb);
            ta = tb;
            fa = fb;
        }
    }
    return n;
}

}  // namespace nsc::shapes
