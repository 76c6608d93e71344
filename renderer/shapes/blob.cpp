#include "renderer/shapes/blob.h"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

namespace nsc::shapes {

namespace {

// POV-Ray's constants (blob.cpp, frame.h): crossings nearer the ray's start than kDepthTolerance
// are the surface the ray leaves; a point is inside when its density is above the threshold
// less kInsideTolerance; interval ends closer than kEpsilon are one; a first interval starting
// nearer than kSmallTolerance starts at the ray's origin.
constexpr double kDepthTolerance = 1e-2;
constexpr double kInsideTolerance = 1e-6;
constexpr double kEpsilon = 1e-10;
constexpr double kSmallTolerance = 1e-3;
constexpr double kMaxDistance = 1e7;

glm::dvec3 ApplyPoint(const glm::dmat4& m, const glm::dvec3& p) {
    return glm::dvec3(m * glm::dvec4(p, 1.0));
}
glm::dvec3 ApplyDirection(const glm::dmat4& m, const glm::dvec3& d) {
    return glm::dvec3(m * glm::dvec4(d, 0.0));
}

// A frame with its origin at `base` and its z axis along the unit `axis`.
glm::dmat4 AxisFrame(const glm::dvec3& base, const glm::dvec3& axis) {
    const glm::dvec3 helper = std::fabs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 x = glm::normalize(glm::cross(helper, axis));
    const glm::dvec3 y = glm::cross(axis, x);
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(x, 0);
    m[1] = glm::dvec4(y, 0);
    m[2] = glm::dvec4(axis, 0);
    m[3] = glm::dvec4(base, 1);
    return m;
}

// The density c0 r^4 + c1 r^2 + c2 along a ray, where r^2 = t2 s^2 + 2 t1 s + t0: ascending
// coefficients in s.
void DensityQuartic(double c0, double c1, double c2, double t0, double t1, double t2,
                    double out[5]) {
    out[4] = c0 * t2 * t2;
    out[3] = 4.0 * c0 * t1 * t2;
    out[2] = c0 * (4.0 * t1 * t1 + 2.0 * t0 * t2) + c1 * t2;
    out[1] = 2.0 * t1 * (2.0 * c0 * t0 + c1);
    out[0] = t0 * (c0 * t0 + c1) + c2;
}

// p(l + w u) for the ascending quartic p.
void MoveToUnit(const double p[5], double l, double w, double q[5]) {
    // Taylor coefficients of p at l, each times w^k.
    const double d0 = (((p[4] * l + p[3]) * l + p[2]) * l + p[1]) * l + p[0];
    const double d1 = ((4.0 * p[4] * l + 3.0 * p[3]) * l + 2.0 * p[2]) * l + p[1];
    const double d2 = (6.0 * p[4] * l + 3.0 * p[3]) * l + p[2];
    const double d3 = 4.0 * p[4] * l + p[3];
    const double d4 = p[4];
    q[0] = d0;
    q[1] = d1 * w;
    q[2] = d2 * w * w;
    q[3] = d3 * w * w * w;
    q[4] = d4 * w * w * w * w;
}

// Whether the quartic q on [0, 1] may have a root: its Bernstein coefficients (the control
// polygon, whose convex hull holds the curve) change sign.
bool MayCrossZero(const double q[5]) {
    const double b[5] = {q[0], q[0] + 0.25 * q[1], q[0] + 0.5 * q[1] + q[2] / 6.0,
                         q[0] + 0.75 * q[1] + 0.5 * q[2] + 0.25 * q[3],
                         q[0] + q[1] + q[2] + q[3] + q[4]};
    bool allAbove = true, allBelow = true;
    for (double v : b) {
        if (v < 0.0) allAbove = false;
        if (v > 0.0) allBelow = false;
    }
    return !(allAbove || allBelow);
}

}  // namespace

std::unique_ptr<Shape> BlobShape::Create(const scene::Blob& s) {
    return std::make_unique<BlobShape>(s);
}

BlobShape::BlobShape(const scene::Blob& s)
    : threshold_(s.threshold), method_(s.sturm ? math::RootMethod::Sturm : math::RootMethod::Auto) {
    using Comp = scene::Blob::Component;
    auto place = [](Element& e, const glm::dmat4& blobFromElement) {
        e.transformed = blobFromElement != glm::dmat4(1.0);
        e.elementFromBlob = glm::inverse(blobFromElement);
        e.normalToBlob = glm::transpose(glm::dmat3(e.elementFromBlob));
    };
    for (std::size_t i = 0; i < s.components.size(); ++i) {
        const Comp& c = s.components[i];
        Element e;
        e.rad2 = c.radius * c.radius;
        if (!(e.rad2 > kEpsilon) || !std::isfinite(e.rad2)) continue;  // no influence
        e.c0 = c.strength / (e.rad2 * e.rad2);
        e.c1 = -2.0 * c.strength / e.rad2;
        e.c2 = c.strength;
        if (c.kind == Comp::Kind::Sphere) {
            e.kind = Kind::Sphere;
            e.center = c.center;
            place(e, c.blobFromComponent);
            elements_.push_back(e);
            continue;
        }
        // A cylinder is three elements in its own frame (the axis from 0 to len along +z):
        // the body, and hemispheres below z = 0 and above z = len.
        const glm::dvec3 axis = c.apex - c.center;
        e.len = glm::length(axis);
        if (!(e.len > kEpsilon)) continue;  // the language rejects it
        place(e, c.blobFromComponent * AxisFrame(c.center, axis / e.len));
        for (Kind k : {Kind::CylinderBody, Kind::BaseHemisphere, Kind::ApexHemisphere}) {
            e.kind = k;
            elements_.push_back(e);
        }
    }
    // The bounds hold the influence of the positive elements: where the density is below zero
    // nothing can reach a positive threshold (POV-Ray bounds the same way).
    for (const Element& e : elements_) {
        if (!(e.c2 > 0.0)) continue;
        const double r = std::sqrt(e.rad2);
        glm::dvec3 lo = e.center - r, hi = e.center + r;
        if (e.kind != Kind::Sphere) {
            lo = glm::dvec3(-r, -r, e.kind == Kind::ApexHemisphere ? e.len - r : -r);
            hi = glm::dvec3(r, r, e.kind == Kind::BaseHemisphere ? r : e.len + r);
        }
        if (!e.transformed) {
            bounds_.Extend(Bounds3(lo, hi));
            continue;
        }
        const glm::dmat4 blobFromElement = glm::inverse(e.elementFromBlob);
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 q((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                               (corner & 4) ? hi.z : lo.z);
            bounds_.Extend(ApplyPoint(blobFromElement, q));
        }
    }
}

double BlobShape::ElementField(const Element& e, const glm::dvec3& p) const {
    const glm::dvec3 q = e.transformed ? ApplyPoint(e.elementFromBlob, p) : p;
    double r2 = 0;
    switch (e.kind) {
        case Kind::Sphere:
            r2 = glm::dot(q - e.center, q - e.center);
            if (!(r2 < e.rad2)) return 0.0;
            break;
        case Kind::BaseHemisphere:
            if (q.z > 0.0) return 0.0;
            r2 = glm::dot(q, q);
            if (r2 > e.rad2) return 0.0;
            break;
        case Kind::ApexHemisphere: {
            const glm::dvec3 v(q.x, q.y, q.z - e.len);
            if (v.z < 0.0) return 0.0;
            r2 = glm::dot(v, v);
            if (r2 > e.rad2) return 0.0;
            break;
        }
        case Kind::CylinderBody:
            if (q.z < 0.0 || q.z > e.len) return 0.0;
            r2 = q.x * q.x + q.y * q.y;
            if (r2 > e.rad2) return 0.0;
            break;
    }
    return r2 * (r2 * e.c0 + e.c1) + e.c2;
}

double BlobShape::Density(const glm::dvec3& p) const {
    double d = 0;
    for (const Element& e : elements_) d += ElementField(e, p);
    return d;
}

bool BlobShape::Inside(const glm::dvec3& p) const {
    return Density(p) > threshold_ - kInsideTolerance;
}

glm::dvec3 BlobShape::Normal(const glm::dvec3& p) const {
    glm::dvec3 n(0.0);
    for (const Element& e : elements_) {
        const glm::dvec3 q = e.transformed ? ApplyPoint(e.elementFromBlob, p) : p;
        glm::dvec3 v;
        switch (e.kind) {
            case Kind::Sphere:
                v = q - e.center;
                if (glm::dot(v, v) > e.rad2) continue;
                break;
            case Kind::BaseHemisphere:
                v = q;
                if (v.z > 0.0 || glm::dot(v, v) > e.rad2) continue;
                break;
            case Kind::ApexHemisphere:
                v = glm::dvec3(q.x, q.y, q.z - e.len);
                if (v.z < 0.0 || glm::dot(v, v) > e.rad2) continue;
                break;
            case Kind::CylinderBody:
                v = glm::dvec3(q.x, q.y, 0.0);
                if (q.z < 0.0 || q.z > e.len || glm::dot(v, v) > e.rad2) continue;
                break;
        }
        // Minus half the density's gradient: outward, where the density falls.
        const double scale = -2.0 * e.c0 * glm::dot(v, v) - e.c1;
        n += scale * (e.transformed ? e.normalToBlob * v : v);
    }
    if (n == glm::dvec3(0.0)) return glm::dvec3(1, 0, 0);
    return n;
}

bool BlobShape::Influence(const Element& e, const glm::dvec3& P, const glm::dvec3& D,
                          double mindist, double* tmin, double* tmax) const {
    glm::dvec3 pp = P, dd = D;
    double len = 1.0;
    if (e.transformed) {
        pp = ApplyPoint(e.elementFromBlob, P);
        dd = ApplyDirection(e.elementFromBlob, D);
        len = glm::length(dd);
        dd /= len;
    }
    if (e.kind == Kind::Sphere) {
        const glm::dvec3 v = pp - e.center;
        const double b = glm::dot(v, dd);
        double disc = b * b - glm::dot(v, v) + e.rad2;
        if (disc < kEpsilon) return false;
        disc = std::sqrt(disc);
        *tmin = (-b - disc) / len;
        *tmax = (-b + disc) / len;
        if (*tmin < mindist) *tmin = 0.0;
        if (*tmax < mindist) *tmax = 0.0;
        return *tmin != *tmax;
    }
    if (e.kind == Kind::CylinderBody) {
        // The ray's extent inside the finite cylinder: its crossings of the side and the
        // two end discs.
        double lo = math::kInfinity, hi = -math::kInfinity;
        auto take = [&](double t) {
            lo = std::min(lo, t);
            hi = std::max(hi, t);
        };
        const double a = dd.x * dd.x + dd.y * dd.y;
        if (a > kEpsilon) {
            const double b = pp.x * dd.x + pp.y * dd.y;
            const double c = pp.x * pp.x + pp.y * pp.y - e.rad2;
            double disc = b * b - a * c;
            if (disc > kEpsilon) {
                disc = std::sqrt(disc);
                for (double t : {(-b + disc) / a, (-b - disc) / a}) {
                    const double z = pp.z + t * dd.z;
                    if (z >= 0.0 && z <= e.len) take(t);
                }
            }
        }
        if (std::fabs(dd.z) > kEpsilon) {
            for (double zPlane : {0.0, e.len}) {
                const double t = (zPlane - pp.z) / dd.z;
                const double u = pp.x + t * dd.x, v = pp.y + t * dd.y;
                if (u * u + v * v <= e.rad2) take(t);
            }
        }
        *tmin = lo / len;
        *tmax = hi / len;
        if (*tmin < mindist) *tmin = 0.0;
        if (*tmax < mindist) *tmax = 0.0;
        return *tmin < *tmax;
    }
    // A hemisphere: its sphere's chord, cut at the plane through the cylinder's end. The
    // outside of the base hemisphere is z < 0, that of the apex hemisphere z > len.
    const bool apex = e.kind == Kind::ApexHemisphere;
    if (apex) pp.z -= e.len;
    const double b = glm::dot(pp, dd);
    double disc = b * b - glm::dot(pp, pp) + e.rad2;
    if (disc < kEpsilon) return false;
    disc = std::sqrt(disc);
    double t0 = -b - disc, t1 = -b + disc;
    const double z0 = pp.z + t0 * dd.z, z1 = pp.z + t1 * dd.z;
    auto within = [apex](double z) { return apex ? z > 0.0 : z < 0.0; };
    if (!within(z0) && !within(z1)) return false;
    if (!(within(z0) && within(z1))) {
        const double tPlane = -pp.z / dd.z;
        const double cut = tPlane < mindist ? 0.0 : tPlane;
        if (!within(z0))
            t0 = cut;  // the ray enters the half space at the plane
        else
            t1 = cut;  // and leaves it there
    }
    *tmin = t0 / len;
    *tmax = t1 / len;
    return true;
}

template <class Emit>
void BlobShape::Crossings(const Ray& ray, double tMin, double tMax, Emit emit) const {
    // Blob space with a unit direction: t = distance / len.
    const double len = glm::length(ray.direction);
    if (!(len > 0.0) || !std::isfinite(len)) return;
    glm::dvec3 P = ray.origin;
    glm::dvec3 D = ray.direction / len;

    // The sorted ends of the elements' intervals of influence.
    Event stackEvents[64];
    std::vector<Event> heapEvents;
    Event* events = stackEvents;
    if (2 * elements_.size() > 64) {
        heapEvents.resize(2 * elements_.size());
        events = heapEvents.data();
    }
    int count = 0;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
        double t0, t1;
        if (!Influence(elements_[i], P, D, kDepthTolerance, &t0, &t1)) continue;
        events[count++] = Event{t0, static_cast<int>(i), true};
        events[count++] = Event{t1, static_cast<int>(i), false};
    }
    if (count == 0) return;
    std::sort(events, events + count, [](const Event& a, const Event& b) {
        if (a.bound != b.bound) return a.bound < b.bound;
        return a.entering && !b.entering;
    });

    // As POV-Ray: the polynomials are built from the first interval's start, in a parameter
    // scaled so that the last interval ends at 1, which keeps their coefficients moderate for
    // far rays.
    double start = events[0].bound;
    if (start < kSmallTolerance) start = 0.0;
    P += start * D;
    double maxBound = 0.0;
    for (int i = 0; i < count; ++i) {
        events[i].bound -= start;
        maxBound = std::max(maxBound, events[i].bound);
    }
    if (maxBound != 0.0) {
        D *= maxBound;
        for (int i = 0; i < count; ++i) events[i].bound /= maxBound;
    } else {
        maxBound = 1.0;
    }

    double stackCoeffs[5 * 32];
    std::vector<double> heapCoeffs;
    double* elementCoeffs = stackCoeffs;
    if (elements_.size() > 32) {
        heapCoeffs.resize(5 * elements_.size());
        elementCoeffs = heapCoeffs.data();
    }
    double coeffs[5] = {-threshold_, 0, 0, 0, 0};
    int active = 0;
    for (int i = 0; i < count; ++i) {
        const Element& e = elements_[static_cast<std::size_t>(events[i].element)];
        double* f = &elementCoeffs[5 * static_cast<std::size_t>(events[i].element)];
        if (events[i].entering) {
            ++active;
            glm::dvec3 pp = P, dd = D;
            if (e.transformed) {
                pp = ApplyPoint(e.elementFromBlob, P);
                dd = ApplyDirection(e.elementFromBlob, D);
            }
            glm::dvec3 v = pp;
            if (e.kind == Kind::Sphere) v -= e.center;
            if (e.kind == Kind::ApexHemisphere) v.z -= e.len;
            if (e.kind == Kind::CylinderBody) {
                v.z = 0.0;
                dd.z = 0.0;
            }
            DensityQuartic(e.c0, e.c1, e.c2, glm::dot(v, v), glm::dot(v, dd), glm::dot(dd, dd), f);
            for (int j = 0; j < 5; ++j) coeffs[j] += f[j];
        } else {
            for (int j = 0; j < 5; ++j) coeffs[j] -= f[j];
            if (--active == 0) continue;
        }
        // Ends this close are one: the next element joins before the interval is solved.
        if (i + 1 < count && std::fabs(events[i].bound - events[i + 1].bound) < kEpsilon) continue;
        if (i + 1 >= count) break;
        const double l = events[i].bound, w = events[i + 1].bound - l;
        double q[5];
        MoveToUnit(coeffs, l, w, q);
        if (!MayCrossZero(q)) continue;
        double roots[4];
        const int n = math::PolynomialRoots(q, -1e-9, 1.0 + 1e-9, roots, method_);
        for (int j = 0; j < n; ++j) {
            const double u = std::clamp(roots[j], 0.0, 1.0);
            const double t = ((l + w * u) * maxBound + start) / len;
            if (!(t > kDepthTolerance && t < kMaxDistance)) continue;
            if (!(t > tMin && t < tMax)) continue;
            if (!emit(t)) return;
        }
    }
}

int BlobShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    int n = 0;
    double last = -math::kInfinity;
    Crossings(ray, tMin, tMax, [&](double t) {
        if (t <= last) return true;  // an interval's end found from both sides
        last = t;
        PushHit(out, n, maxHits, t, Normal(ray.origin + t * ray.direction));
        return n < maxHits;
    });
    return n;
}

bool BlobShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    bool found = false;
    Crossings(ray, tMin, tMax, [&](double t) {
        hit->t = t;
        hit->n = Normal(ray.origin + t * ray.direction);
        hit->ns = glm::dvec3(0.0);
        hit->uv = glm::dvec2(0.0);
        found = true;
        return false;
    });
    return found;
}

}  // namespace nsc::shapes
