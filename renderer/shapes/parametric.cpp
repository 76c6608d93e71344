// The parametric's search follows POV-Ray 3.7's All_Parametric_Intersections: a stack of
// (u, v) rectangles, each bounded per function from its corners and max_gradient; a rectangle
// whose box the ray misses is dropped, one smaller than accuracy (in u, v or along the ray)
// gives its nearest possible depth, and the others are halved along their longer side.
#include "renderer/shapes/parametric.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/shapes/contained_by.h"

namespace nsc::shapes {

namespace {

constexpr double kEpsilon = 1e-10;    // POV-Ray's EPSILON: a direction component this small
constexpr int kStackSize = 32;        // POV-Ray's interval stack
constexpr int kMaxSector = 10000000;  // POV-Ray's Max_intNumber
// Rectangles one ray may examine: POV-Ray's search has no bound, so a huge max_gradient with a
// tiny accuracy would split without end; past this the ray keeps what it found.
constexpr long kMaxRectangles = 1L << 20;

// POV-Ray's Interval: the bounds of a function over a segment of length dx whose ends have
// values a and b, were it to change at max_gradient everywhere between them.
void Interval(double dx, double a, double b, double maxGradient, double& low, double& high) {
    const double dy = std::fabs(a - b);
    double ofs = maxGradient * (dx - dy / maxGradient) / 2;
    if (ofs < 0) ofs = 0;
    high = std::max(a, b) + ofs;
    low = std::min(a, b) - ofs;
}

}  // namespace

std::unique_ptr<Shape> ParametricShape::Create(const scene::Parametric& s) {
    for (const auto& f : s.functions)
        if (!f) return nullptr;
    return std::make_unique<ParametricShape>(s);
}

ParametricShape::ParametricShape(const scene::Parametric& s) : s_(s) {
    context_.noiseGenerator = s.noiseGenerator;
    if (s_.precomputeDepth > 0 && (s_.precompute[0] || s_.precompute[1] || s_.precompute[2])) {
        precomputed_ = 1 << s_.precomputeDepth;
        for (int axis = 0; axis < 3; ++axis)
            if (s_.precompute[axis]) {
                low_[axis].assign(static_cast<std::size_t>(precomputed_), 0.0);
                high_[axis].assign(static_cast<std::size_t>(precomputed_), 0.0);
            }
        Precompute(1, s_.uvMin, s_.uvMax);
    }
}

Bounds3 ParametricShape::ObjectBounds() const {
    return ContainerBounds(s_.container);
}

double ParametricShape::Value(int axis, const glm::dvec2& uv) const {
    const double args[3] = {uv.x, uv.y, 0.0};
    return function::Run(*s_.functions[axis], args, context_);
}

glm::dvec3 ParametricShape::Point(const glm::dvec2& uv) const {
    return {Value(0, uv), Value(1, uv), Value(2, uv)};
}

void ParametricShape::Bounds(int axis, const glm::dvec2& lo, const glm::dvec2& hi, double& low,
                             double& high) const {
    // POV-Ray subtracts the accuracy from the corners' values (its "threshold" argument).
    const double a = s_.accuracy;
    const double f00 = Value(axis, lo) - a;
    const double f01 = Value(axis, {lo.x, hi.y}) - a;
    const double f10 = Value(axis, {hi.x, lo.y}) - a;
    const double f11 = Value(axis, hi) - a;
    double min0, max0, min1, max1, unused;
    Interval(hi.y - lo.y, f00, f01, s_.maxGradient, min0, max0);
    Interval(hi.y - lo.y, f10, f11, s_.maxGradient, min1, max1);
    Interval(hi.x - lo.x, max0, max1, s_.maxGradient, unused, high);
    Interval(hi.x - lo.x, min0, min1, s_.maxGradient, low, unused);
}

void ParametricShape::Precompute(int sector, const glm::dvec2& lo, const glm::dvec2& hi) {
    if (sector >= precomputed_ / 2) {
        for (int axis = 0; axis < 3; ++axis)
            if (!low_[axis].empty())
                Bounds(axis, lo, hi, low_[axis][static_cast<std::size_t>(sector)],
                       high_[axis][static_cast<std::size_t>(sector)]);
        return;
    }
    // The same halving as the search's: the longer side, u when they are equal.
    glm::dvec2 midLo = lo, midHi = hi;
    const int split = hi.x - lo.x < hi.y - lo.y ? 1 : 0;
    midHi[split] = midLo[split] = (lo[split] + hi[split]) / 2.0;
    Precompute(2 * sector, lo, midHi);
    Precompute(2 * sector + 1, midLo, hi);
    for (int axis = 0; axis < 3; ++axis) {
        if (low_[axis].empty()) continue;
        auto& l = low_[axis];
        auto& h = high_[axis];
        const auto k = static_cast<std::size_t>(sector);
        h[k] = std::max(h[2 * k], h[2 * k + 1]);
        l[k] = std::min(l[2 * k], l[2 * k + 1]);
    }
}

glm::dvec3 ParametricShape::Normal(const glm::dvec2& uv) const {
    // POV-Ray's normal: the cross product of forward differences one accuracy long.
    const glm::dvec3 p = Point(uv);
    const glm::dvec3 ru = Point({uv.x + s_.accuracy, uv.y}) - p;
    const glm::dvec3 rv = Point({uv.x, uv.y + s_.accuracy}) - p;
    return glm::cross(ru, rv);
}

int ParametricShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                          int maxHits) const {
    ContainerSpan span;
    if (!IntersectContainer(s_.container, ray, span)) return 0;
    double d1 = span.t1;
    const double d2 = span.t2;
    if (d1 == d2) d1 = 0;
    d1 += 4 * s_.accuracy;
    if (d1 > d2) return 0;
    const glm::dvec3& P = ray.origin;
    const glm::dvec3& D = ray.direction;
    struct Rect {
        glm::dvec2 lo, hi;
        int sector;
    } stack[kStackSize];
    int i = 0;
    stack[0] = {s_.uvMin, s_.uvMax, 1};
    double result = std::numeric_limits<double>::infinity();
    glm::dvec2 uv(0.0);
    double potential = result;  // the nearest depth the current rectangle allows
    long examined = 0;
    while (i >= 0 && examined++ < kMaxRectangles) {
        Rect& rect = stack[i];
        const glm::dvec2 lo = rect.lo, hi = rect.hi;
        double len = hi.x - lo.x;
        int split = 0;
        if (hi.y - lo.y > len) {
            len = hi.y - lo.y;
            split = 1;
        }
        double alongRay = 0;
        bool parallel[3] = {false, false, false};
        double rayMin[3] = {0, 0, 0}, rayMax[3] = {0, 0, 0};
        bool missed = false;
        for (int axis = 0; axis < 3 && !missed; ++axis) {
            double low, high;
            if (rect.sector < precomputed_ && !low_[axis].empty()) {
                low = low_[axis][static_cast<std::size_t>(rect.sector)];
                high = high_[axis][static_cast<std::size_t>(rect.sector)];
            } else {
                Bounds(axis, lo, hi, low, high);
            }
            if (std::fabs(D[axis]) < kEpsilon) {
                parallel[axis] = true;
                missed = high < P[axis] || low > P[axis];
                continue;
            }
            double a = (high - P[axis]) / D[axis], b = (low - P[axis]) / D[axis];
            if (a > b) std::swap(a, b);
            if (a > d2 || b < d1 || (potential = a) > result) {
                missed = true;
                continue;
            }
            for (int k = 0; k < axis && !missed; ++k)
                missed = !parallel[k] && (a > rayMax[k] || b < rayMin[k]);
            rayMin[axis] = a;
            rayMax[axis] = b;
            alongRay = std::max(alongRay, b - a);
        }
        if (missed) {
            --i;
            continue;
        }
        if (len > alongRay) len = alongRay;
        if (len < s_.accuracy || i + 1 >= kStackSize) {
            if (result > potential && potential > d1) {
                result = potential;
                uv = lo;
            }
            --i;
            continue;
        }
        const int sector = std::min(rect.sector * 2, kMaxSector);
        Rect& lower = stack[i + 1];
        lower = {lo, hi, sector};
        rect.sector = sector + 1;
        const double mid = (hi[split] + lo[split]) / 2.0;
        lower.hi[split] = mid;
        rect.lo[split] = mid;
        ++i;
    }
    if (!(result < d2) || !(result > tMin && result < tMax)) return 0;
    int n = 0;
    PushHit(out, n, maxHits, result, Normal(uv), uv);
    return n;
}

}  // namespace nsc::shapes
