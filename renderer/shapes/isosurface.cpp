// The isosurface's root search follows POV-Ray 3.7's (R. Suzuki's "method 2") so that the
// same function, max_gradient and accuracy draw the same surface, holes included.
#include "renderer/shapes/isosurface.h"

#include "renderer/shapes/contained_by.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nsc::shapes {

namespace {

constexpr double kBoundHuge = 2.0e10;     // POV-Ray's BOUND_HUGE: the longest span searched
constexpr double kEpsilon = 1e-10;        // POV-Ray's EPSILON
constexpr double kDepthTolerance = 1e-6;  // POV-Ray's DEPTH_TOLERANCE (box exits)
constexpr int kMaxCrossings = 12;         // max_trace's 10, and the container's two
// Halvings below the first span: 2^-64 of it is far below any accuracy a double can tell, so
// the search of a span ends whatever accuracy says.
constexpr int kMaxDepth = 64;
// Function evaluations one root search may spend. POV-Ray's search with a huge max_gradient
// and a tiny accuracy halves every span down to accuracy (length / accuracy evaluations);
// past this budget the span is given up as rootless rather than the render hanging.
constexpr long kMaxEvaluations = 1L << 18;

void RaiseTo(std::atomic<double>& a, double v) {
    double seen = a.load(std::memory_order_relaxed);
    while (v > seen && !a.compare_exchange_weak(seen, v, std::memory_order_relaxed)) {
    }
}

}  // namespace

// One ray's search state (POV-Ray keeps it per thread as ISO_ThreadData): the ray, the sign
// the function is read with (flipped at each crossing, so the search always looks for a
// change from positive to negative), the gradient bound and the steepest slope met.
struct IsosurfaceShape::Walk {
    const IsosurfaceShape& shape;
    glm::dvec3 origin, direction;
    double length = 1;  // of the object-space direction: t is measured along the world ray
    double sign = 1;
    double maxGradient = 1;
    double gradient = 0;
    long evaluations = 0;

    double Signed(double t) {
        ++evaluations;
        return sign * shape.Value(origin + t * direction);
    }

    struct End {
        double t, f;
    };
    // POV-Ray's Function_Find_Root_R: on [a, b] the function falls by at most dt, so when
    // the ends' values sum to more than dt no point between them can be negative.
    bool Search(const End& a, const End& b, double dt, double span, double perUnit, int depth,
                double& root) {
        const double slope = std::fabs((b.f - a.f) * perUnit);
        gradient = std::max(gradient, slope);
        const auto& p = shape.s_.evaluateParams;
        if (shape.s_.evaluate && maxGradient < slope * p.y) {
            maxGradient = slope * p.y * p.y;
            dt = maxGradient * length * span;
        }
        if (span < shape.s_.accuracy || depth >= kMaxDepth) {
            if (b.f < 0) {
                root = b.t;
                return true;
            }
            return false;
        }
        if (!(a.f + b.f - dt < 0) || evaluations > kMaxEvaluations) return false;
        span *= 0.5;
        dt *= 0.5;
        const End mid{a.t + span, Signed(a.t + span)};
        return Search(a, mid, dt, span, perUnit * 2, depth + 1, root) ||
               Search(mid, b, dt, span, perUnit * 2, depth + 1, root);
    }
};

std::unique_ptr<Shape> IsosurfaceShape::Create(const scene::Isosurface& s) {
    if (!s.function) return nullptr;
    return std::make_unique<IsosurfaceShape>(s);
}

IsosurfaceShape::IsosurfaceShape(const scene::Isosurface& s) : s_(s) {
    context_.noiseGenerator = s.noiseGenerator;
}

Bounds3 IsosurfaceShape::ObjectBounds() const {
    return ContainerBounds(s_.container);
}

double IsosurfaceShape::Value(const glm::dvec3& p) const {
    const double args[3] = {p.x, p.y, p.z};
    return function::Run(*s_.function, args, context_) - s_.threshold;
}

bool IsosurfaceShape::Inside(const glm::dvec3& p) const {
    // POV-Ray 3.7's Inside: outside only where the value is above the threshold (the root
    // search's own inside test is the strict one).
    return InsideContainer(s_.container, p) && !(Value(p) > 0);
}

// One span's search (POV-Ray's Function_Find_Root, without its cache of the last ray's span,
// which would make a ray's answer depend on the ray the thread traced before it).
bool IsosurfaceShape::FindRoot(Walk& w, double t1, double t2, double& root) const {
    Walk::End a{t1, w.Signed(t1)};
    if (s_.open && a.f < 0) {  // starting inside an open isosurface: look for the way out
        w.sign = -w.sign;
        a.f = -a.f;
    }
    const Walk::End b{t2, w.Signed(t2)};
    const double span = t2 - t1;
    if (s_.evaluate && w.maxGradient > s_.evaluateParams.x) w.maxGradient *= s_.evaluateParams.z;
    const double dt = w.maxGradient * w.length * span;
    w.evaluations = 0;
    return w.Search(a, b, dt, span, 1.0 / (w.length * span), 0, root);
}

glm::dvec3 IsosurfaceShape::Gradient(const glm::dvec3& p) const {
    // POV-Ray's normal: forward differences one accuracy long.
    const double h = s_.accuracy;
    const double f = Value(p);
    glm::dvec3 n(Value(p + glm::dvec3(h, 0, 0)) - f, Value(p + glm::dvec3(0, h, 0)) - f,
                 Value(p + glm::dvec3(0, 0, h)) - f);
    if (n == glm::dvec3(0.0)) n.x = 1.0;
    return n;
}

int IsosurfaceShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                          int maxHits) const {
    ContainerSpan span;
    if (!IntersectContainer(s_.container, ray, span)) return 0;
    double d1 = span.t1, d2 = span.t2;
    const glm::dvec3 n1 = span.n1, n2 = span.n2;
    if (d1 < 0.0) d1 = 0.0;
    struct Crossing {
        double t;
        bool container;
        glm::dvec3 n;
    } found[kMaxCrossings];
    int count = 0;
    Walk w{*this, ray.origin, ray.direction};
    w.length = glm::length(ray.direction);
    if (!(w.length > 0)) return 0;
    w.maxGradient = s_.maxGradient;
    const double accuracy = s_.accuracy;
    const double nearSurface = w.maxGradient * accuracy * 4.0;
    auto valueAt = [&](double t) { return Value(ray.origin + t * ray.direction); };
    int traced = 0;
    if (!s_.open) {
        const double f1 = valueAt(d1);
        if (d1 > accuracy) {
            if (f1 < 0.0) {  // the ray enters the container where the function is inside
                found[count++] = {d1, true, n1};
                ++traced;
                w.sign = -1;
            }
        } else {
            if (f1 < nearSurface) {
                // On the surface or inside it at the origin (a secondary ray): step off and
                // look for the way out if still inside.
                d1 = accuracy * 5.0;
                if (valueAt(d1) < 0.0) w.sign = -1;
            }
            if (valueAt(d2) < 0.0) found[count++] = {d2, true, n2};
        }
    }
    d2 = std::min(d2, kBoundHuge);
    d1 = std::min(d1, d2);
    if (d2 - d1 < accuracy) return 0;  // POV-Ray drops the container's crossing too
    double from = d1;
    if (d1 < accuracy && w.sign == 1 && std::fabs(valueAt(from)) < nearSurface) {
        from = accuracy * 5.0;
        if (valueAt(from) < 0.0) w.sign = -1;
    }
    for (; traced < s_.maxTrace; ++traced) {
        double root;
        if (!FindRoot(w, from, d2, root)) break;
        found[count++] = {root, false, glm::dvec3(0.0)};
        from = root + accuracy * 5.0;
        if (d2 - from < accuracy) break;
        w.sign = -w.sign;
    }
    RaiseTo(foundGradient_, w.gradient);
    int n = 0;
    for (int i = 0; i < count; ++i) {
        const Crossing& c = found[i];
        if (!(c.t > tMin && c.t < tMax)) continue;
        PushHit(out, n, maxHits, c.t, c.container ? c.n : Gradient(ray.At(c.t)));
    }
    return n;
}

std::string IsosurfaceShape::GradientWarning() const {
    // POV-Ray's test after the render (IsoSurface::DispatchShutdownMessages), with its words.
    const double found = FoundGradient(), given = s_.maxGradient;
    if (s_.evaluate || !(found > kEpsilon) || !(given > kEpsilon)) return {};
    const double diff = given - found;
    const double ratio = std::fabs(given / found);
    char text[320];
    if ((ratio <= 0.9 && diff <= -0.5) || ((ratio <= 0.95 || diff <= -0.1) && given < 10.0)) {
        std::snprintf(text, sizeof text,
                      "The maximum gradient found was %0.3f, but max_gradient of the isosurface "
                      "was set to %0.3f. The isosurface may contain holes! Adjust max_gradient "
                      "to get a proper rendering of the isosurface.",
                      static_cast<float>(found), static_cast<float>(given));
    } else if (diff >= 10.0 || (ratio >= 1.1 && diff >= 0.5)) {
        std::snprintf(text, sizeof text,
                      "The maximum gradient found was %0.3f, but max_gradient of the isosurface "
                      "was set to %0.3f. Adjust max_gradient to get a faster rendering of the "
                      "isosurface.",
                      static_cast<float>(found), static_cast<float>(given));
    } else {
        return {};
    }
    return (s_.functionAt.empty() ? std::string() : s_.functionAt + ": ") + text;
}

}  // namespace nsc::shapes
