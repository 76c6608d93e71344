// The subdivision reference (see subdivision_reference.h for the algorithm and its tolerance).
//
// Everything after the Bézier decomposition is long double and written here: the ray planes,
// de Casteljau halving, the Bernstein evaluation Newton uses, and the Cox–de Boor evaluation
// the comparisons map a method's (u, v) through. Nothing of renderer/methods is used.
#include "renderer/accuracy/subdivision_reference.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <thread>

#include <glm/matrix.hpp>

#include "renderer/accuracy/accuracy.h"
#include "renderer/cameras/camera.h"
#include "renderer/nurbs/surface.h"

namespace nsc::accuracy {

namespace {

using LD = long double;

struct V3 {
    LD x = 0, y = 0, z = 0;
};
LD Dot(const V3& a, const V3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 Cross(const V3& a, const V3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 Normalized(const V3& a) {
    const LD l = std::sqrt(Dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}
V3 Apply(const glm::dmat4& m, const glm::dvec3& p, LD w) {  // w = 1: point, 0: direction
    V3 r;
    LD* out[3] = {&r.x, &r.y, &r.z};
    for (int row = 0; row < 3; ++row)
        *out[row] =
            LD(m[0][row]) * p.x + LD(m[1][row]) * p.y + LD(m[2][row]) * p.z + LD(m[3][row]) * w;
    return r;
}

/// Index of the knot span holding u (clamped into the domain), p the degree.
int FindSpan(const std::vector<double>& knots, int count, int p, LD u) {
    if (u >= LD(knots[count])) {
        int k = count - 1;
        while (k > p && !(knots[k] < knots[k + 1])) --k;
        return k;
    }
    int k = p;
    while (k + 1 < count && LD(knots[k + 1]) <= u) ++k;
    return k;
}

/// The p + 1 non-zero B-spline basis functions at u over span k (Cox–de Boor triangle).
void BasisFunctions(const std::vector<double>& knots, int k, int p, LD u, LD* N) {
    LD left[scene::NurbsPatch::kMaxOrder + 1], right[scene::NurbsPatch::kMaxOrder + 1];
    N[0] = 1;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - LD(knots[k + 1 - j]);
        right[j] = LD(knots[k + j]) - u;
        LD saved = 0;
        for (int r = 0; r < j; ++r) {
            const LD temp = N[r] / (right[r + 1] + left[j - r]);
            N[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        N[j] = saved;
    }
}

/// Bernstein basis of degree n at s and its derivative.
void Bernstein(int n, LD s, LD* B, LD* dB) {
    LD lower[scene::NurbsPatch::kMaxOrder + 1];
    auto basis = [&](int deg, LD* out) {
        for (int i = 0; i <= deg; ++i) out[i] = 0;
        out[0] = 1;
        for (int d = 1; d <= deg; ++d)
            for (int i = d; i >= 0; --i) out[i] = (1 - s) * out[i] + (i > 0 ? s * out[i - 1] : 0);
    };
    basis(n, B);
    if (n == 0) {
        dB[0] = 0;
        return;
    }
    basis(n - 1, lower);
    for (int i = 0; i <= n; ++i)
        dB[i] = LD(n) * ((i > 0 ? lower[i - 1] : 0) - (i < n ? lower[i] : 0));
}

struct Piece {
    int degreeU = 0, degreeV = 0;
    std::vector<LD> hx, hy, hz, hw;  ///< homogeneous control points, u fastest
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
    int Count() const { return (degreeU + 1) * (degreeV + 1); }
};

struct PlacedPatch {
    scene::NurbsPatch patch;
    std::unique_ptr<nurbs::Surface> surface;  ///< for the Bézier decomposition and the trim
    glm::dmat4 worldFromObject{1.0}, objectFromWorld{1.0};
    int objectIndex = -1;
    LD hullDiagonal = 1;
    std::vector<Piece> pieces;
};

/// Four numbers per control point: distances from the two ray planes times w, t times w, w.
constexpr int kComponents = 4;

/// A parameter box of a piece, local [0,1]^2 coordinates, with its net in double: the
/// subdivision only has to be conservative (the hull margin covers double's rounding); the
/// roots themselves come from Newton in long double on the piece's long double net.
struct Box {
    double s0 = 0, s1 = 1, t0 = 0, t1 = 1;
    std::vector<double> net;  ///< kComponents per control point, u fastest
};

/// Halves a box's net at the midpoint of s (alongU) or t by de Casteljau.
void Halve(const Box& box, int degreeU, int degreeV, bool alongU, Box* lo, Box* hi) {
    const int nu = degreeU + 1, nv = degreeV + 1;
    lo->net.resize(box.net.size());
    hi->net.resize(box.net.size());
    const int degree = alongU ? degreeU : degreeV;
    const int lines = alongU ? nv : nu;
    double work[scene::NurbsPatch::kMaxOrder];
    for (int line = 0; line < lines; ++line)
        for (int c = 0; c < kComponents; ++c) {
            auto index = [&](int i) {
                return ((alongU ? i + line * nu : line + i * nu) * kComponents) + c;
            };
            for (int i = 0; i <= degree; ++i) work[i] = box.net[index(i)];
            lo->net[index(0)] = work[0];
            hi->net[index(degree)] = work[degree];
            for (int level = 1; level <= degree; ++level) {
                for (int i = 0; i <= degree - level; ++i) work[i] = 0.5 * (work[i] + work[i + 1]);
                lo->net[index(level)] = work[0];
                hi->net[index(degree - level)] = work[degree - level];
            }
        }
    *lo = Box{box.s0, box.s1, box.t0, box.t1, std::move(lo->net)};
    *hi = Box{box.s0, box.s1, box.t0, box.t1, std::move(hi->net)};
    if (alongU) {
        const double mid = 0.5 * (box.s0 + box.s1);
        lo->s1 = mid, hi->s0 = mid;
    } else {
        const double mid = 0.5 * (box.t0 + box.t1);
        lo->t1 = mid, hi->t0 = mid;
    }
}

/// Values and partials of the four polynomials at local (s, t) of the whole piece.
struct NetEval {
    LD f[kComponents] = {}, fs[kComponents] = {}, ft[kComponents] = {};
};
NetEval Evaluate(const std::vector<LD>& net, int degreeU, int degreeV, LD s, LD t) {
    LD Bu[scene::NurbsPatch::kMaxOrder + 1], dBu[scene::NurbsPatch::kMaxOrder + 1];
    LD Bv[scene::NurbsPatch::kMaxOrder + 1], dBv[scene::NurbsPatch::kMaxOrder + 1];
    Bernstein(degreeU, s, Bu, dBu);
    Bernstein(degreeV, t, Bv, dBv);
    NetEval e;
    const int nu = degreeU + 1;
    for (int j = 0; j <= degreeV; ++j)
        for (int i = 0; i <= degreeU; ++i) {
            const LD* q = &net[(i + j * nu) * kComponents];
            for (int c = 0; c < kComponents; ++c) {
                e.f[c] += q[c] * Bu[i] * Bv[j];
                e.fs[c] += q[c] * dBu[i] * Bv[j];
                e.ft[c] += q[c] * Bu[i] * dBv[j];
            }
        }
    return e;
}

/// Newton on the two distance polynomials from (s, t); true with the root in (s, t) when the
/// distance from the ray falls to `accept` (object units).
bool Newton(const std::vector<LD>& net, int degreeU, int degreeV, LD accept, LD* s, LD* t) {
    LD a = *s, b = *t;
    for (int it = 0; it < 25; ++it) {
        const NetEval e = Evaluate(net, degreeU, degreeV, a, b);
        const LD det = e.fs[0] * e.ft[1] - e.ft[0] * e.fs[1];
        if (!(std::fabs(det) > 0) || !std::isfinite(det)) break;
        const LD da = (e.f[0] * e.ft[1] - e.ft[0] * e.f[1]) / det;
        const LD db = (e.fs[0] * e.f[1] - e.f[0] * e.fs[1]) / det;
        a -= da, b -= db;
        if (!std::isfinite(a) || !std::isfinite(b) || a < -0.5L || a > 1.5L || b < -0.5L ||
            b > 1.5L)
            return false;
        if (std::fabs(da) + std::fabs(db) < 1e-17L) break;
    }
    const NetEval e = Evaluate(net, degreeU, degreeV, a, b);
    if (!(e.f[3] > 0)) return false;
    const LD distance = std::sqrt(e.f[0] * e.f[0] + e.f[1] * e.f[1]) / e.f[3];
    if (!(distance <= accept)) return false;
    *s = a, *t = b;
    return true;
}

constexpr double kNewtonWidth = 1.0 / 16384;  ///< 2^-14 of the piece
constexpr double kMinWidth = 1e-9;
constexpr long kBoxBudget = 400000;  ///< per ray

struct LocalRoot {
    LD s, t;
    bool subdivisionOnly;
};

/// All roots of one piece with t > tMin; false when the budget ran out.
bool PieceRoots(const Piece& piece, const V3& n1, LD c1, const V3& n2, LD c2, const V3& d,
                LD dOrigin, LD dd, LD tMin, LD tLimit, LD accept, long* boxes,
                std::vector<LocalRoot>* roots) {
    const int count = piece.Count();
    std::vector<LD> original(size_t(count) * kComponents);
    LD scale = 0;
    for (int k = 0; k < count; ++k) {
        const V3 p{piece.hx[k], piece.hy[k], piece.hz[k]};
        const LD w = piece.hw[k];
        LD* q = &original[size_t(k) * kComponents];
        q[0] = Dot(n1, p) - w * c1;
        q[1] = Dot(n2, p) - w * c2;
        q[2] = (Dot(d, p) - w * dOrigin) / dd;
        q[3] = w;
        scale = std::max({scale, std::fabs(q[0]), std::fabs(q[1])});
    }
    // Rejection needs a margin above double's rounding in 60 levels of halving (each level
    // adds at most an ulp of the values, which never exceed `scale`).
    const double margin = 1e-13 * double(scale);
    Box whole;
    whole.net.assign(original.begin(), original.end());
    std::vector<Box> stack;
    stack.push_back(std::move(whole));
    Box lo, hi;
    while (!stack.empty()) {
        Box box = std::move(stack.back());
        stack.pop_back();
        if (++*boxes > kBoxBudget) return false;
        // Convex hull tests: both distances must change sign, some control t must pass tMin.
        bool reject = false;
        for (int c = 0; c < 2 && !reject; ++c) {
            double mn = box.net[c], mx = box.net[c];
            for (int k = 1; k < count; ++k) {
                mn = std::min(mn, box.net[size_t(k) * kComponents + c]);
                mx = std::max(mx, box.net[size_t(k) * kComponents + c]);
            }
            reject = mn > margin || mx < -margin;
        }
        if (reject) continue;
        double tMax = -INFINITY, tLow = INFINITY;
        for (int k = 0; k < count; ++k) {
            const double tk =
                box.net[size_t(k) * kComponents + 2] / box.net[size_t(k) * kComponents + 3];
            tMax = std::max(tMax, tk), tLow = std::min(tLow, tk);
        }
        if (!(tMax > double(tMin) - double(margin))) continue;
        if (!(tLow < double(tLimit) + double(margin))) continue;
        const double ws = box.s1 - box.s0, wt = box.t1 - box.t0;
        const double width = std::max(ws, wt);
        if (width <= kNewtonWidth) {
            LD s = 0.5L * (box.s0 + box.s1), t = 0.5L * (box.t0 + box.t1);
            const LD slack = 1e-12L;
            const bool converged = Newton(original, piece.degreeU, piece.degreeV, accept, &s, &t);
            if (converged && s >= box.s0 - slack && s <= box.s1 + slack && t >= box.t0 - slack &&
                t <= box.t1 + slack) {
                roots->push_back({std::clamp(s, 0.0L, 1.0L), std::clamp(t, 0.0L, 1.0L), false});
                continue;
            }
            if (width <= kMinWidth) {
                roots->push_back(
                    {0.5L * (LD(box.s0) + box.s1), 0.5L * (LD(box.t0) + box.t1), true});
                continue;
            }
        }
        Halve(box, piece.degreeU, piece.degreeV, ws >= wt, &lo, &hi);
        stack.push_back(std::move(hi));
        stack.push_back(std::move(lo));
    }
    return true;
}

glm::dvec3 ToDouble(const V3& v) {
    return {double(v.x), double(v.y), double(v.z)};
}

}  // namespace

glm::dvec3 DeBoorPoint(const scene::NurbsPatch& patch, double u, double v) {
    const int p = patch.orderU - 1, q = patch.orderV - 1;
    const LD uu = std::clamp<LD>(u, patch.knotsU[p], patch.knotsU[patch.countU]);
    const LD vv = std::clamp<LD>(v, patch.knotsV[q], patch.knotsV[patch.countV]);
    const int ku = FindSpan(patch.knotsU, patch.countU, p, uu);
    const int kv = FindSpan(patch.knotsV, patch.countV, q, vv);
    LD Nu[scene::NurbsPatch::kMaxOrder + 1], Nv[scene::NurbsPatch::kMaxOrder + 1];
    BasisFunctions(patch.knotsU, ku, p, uu, Nu);
    BasisFunctions(patch.knotsV, kv, q, vv, Nv);
    LD x = 0, y = 0, z = 0, w = 0;
    for (int b = 0; b <= q; ++b)
        for (int a = 0; a <= p; ++a) {
            const glm::dvec4& P = patch.points[(ku - p + a) + (kv - q + b) * patch.countU];
            const LD f = Nu[a] * Nv[b] * LD(P.w);
            x += f * P.x, y += f * P.y, z += f * P.z, w += f;
        }
    return {double(x / w), double(y / w), double(z / w)};
}

struct SubdivisionReference::Data {
    std::vector<PlacedPatch> patches;
};

namespace {

void Collect(const scene::Object& object, int objectIndex, std::vector<PlacedPatch>& out) {
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape)) {
        for (const scene::Object& child : csg->children) Collect(child, objectIndex, out);
        return;
    }
    const auto* patch = std::get_if<scene::NurbsPatch>(&object.shape);
    if (!patch) return;
    const double det = glm::determinant(object.worldFromObject);
    if (!std::isfinite(det) || std::abs(det) < 1e-300) return;
    PlacedPatch placed;
    try {
        placed.surface = std::make_unique<nurbs::Surface>(*patch);
    } catch (const std::exception&) {
        return;
    }
    placed.patch = *patch;
    placed.worldFromObject = object.worldFromObject;
    placed.objectFromWorld = glm::inverse(object.worldFromObject);
    placed.objectIndex = objectIndex;
    placed.hullDiagonal = std::max(glm::length(placed.surface->HullBounds().Diagonal()), 1e-300);
    // Only the rendered range: the pieces are cut to it.
    const glm::dvec2 ur = placed.surface->URange(), vr = placed.surface->VRange();
    for (const nurbs::BezierPatch& b : placed.surface->DecomposeBezier()) {
        const double ua = std::max(b.u0, ur.x), ub = std::min(b.u1, ur.y);
        const double va = std::max(b.v0, vr.x), vb = std::min(b.v1, vr.y);
        if (!(ua < ub && va < vb)) continue;
        const nurbs::BezierPatch cut = (ua > b.u0 || ub < b.u1 || va > b.v0 || vb < b.v1)
                                           ? nurbs::SubPatch(b, ua, ub, va, vb)
                                           : b;
        Piece piece;
        piece.degreeU = cut.degreeU, piece.degreeV = cut.degreeV;
        piece.u0 = cut.u0, piece.u1 = cut.u1, piece.v0 = cut.v0, piece.v1 = cut.v1;
        for (const glm::dvec4& h : cut.points) {
            piece.hx.push_back(h.x), piece.hy.push_back(h.y), piece.hz.push_back(h.z);
            piece.hw.push_back(h.w);
        }
        placed.pieces.push_back(std::move(piece));
    }
    out.push_back(std::move(placed));
}

}  // namespace

SubdivisionReference::SubdivisionReference(const scene::Description& scene)
    : data_(std::make_unique<Data>()) {
    for (size_t i = 0; i < scene.objects.size(); ++i)
        Collect(scene.objects[i], int(i), data_->patches);
    diagonal_ = NurbsDiagonal(scene);
}

SubdivisionReference::~SubdivisionReference() = default;

int SubdivisionReference::SurfaceCount() const {
    return int(data_->patches.size());
}

int SubdivisionReference::PieceCount() const {
    int n = 0;
    for (const PlacedPatch& p : data_->patches) n += int(p.pieces.size());
    return n;
}

ReferenceRay SubdivisionReference::Trace(const glm::dvec3& origin, const glm::dvec3& direction,
                                         double tMin, double tMax) const {
    ReferenceRay out;
    std::vector<LocalRoot> local;
    for (const PlacedPatch& placed : data_->patches) {
        const V3 o = Apply(placed.objectFromWorld, origin, 1);
        const V3 d = Apply(placed.objectFromWorld, direction, 0);
        const LD dd = Dot(d, d);
        if (!(dd > 0) || !std::isfinite(dd)) continue;
        // Two planes through the ray: normals perpendicular to d and to each other.
        const LD ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
        const V3 axis = ax <= ay && ax <= az ? V3{1, 0, 0} : (ay <= az ? V3{0, 1, 0} : V3{0, 0, 1});
        const V3 n1 = Normalized(Cross(d, axis));
        const V3 n2 = Normalized(Cross(d, n1));
        const LD accept = 1e-12L * placed.hullDiagonal;
        for (const Piece& piece : placed.pieces) {
            local.clear();
            if (!PieceRoots(piece, n1, Dot(n1, o), n2, Dot(n2, o), d, Dot(d, o), dd, tMin, tMax,
                            accept, &out.boxes, &local)) {
                out.unresolved = true;
                return out;
            }
            for (const LocalRoot& r : local) {
                ReferenceRoot root;
                root.objectIndex = placed.objectIndex;
                const double u = piece.u0 + double(r.s) * (piece.u1 - piece.u0);
                const double v = piece.v0 + double(r.t) * (piece.v1 - piece.v0);
                if (!placed.surface->InTrim(u, v)) continue;
                root.uv = {u, v};
                // The point and t in long double from the piece's own net.
                LD Bu[scene::NurbsPatch::kMaxOrder + 1], dBu[scene::NurbsPatch::kMaxOrder + 1];
                LD Bv[scene::NurbsPatch::kMaxOrder + 1], dBv[scene::NurbsPatch::kMaxOrder + 1];
                Bernstein(piece.degreeU, r.s, Bu, dBu);
                Bernstein(piece.degreeV, r.t, Bv, dBv);
                V3 p;
                LD w = 0;
                for (int j = 0; j <= piece.degreeV; ++j)
                    for (int i = 0; i <= piece.degreeU; ++i) {
                        const int k = i + j * (piece.degreeU + 1);
                        const LD f = Bu[i] * Bv[j];
                        p.x += f * piece.hx[k], p.y += f * piece.hy[k], p.z += f * piece.hz[k];
                        w += f * piece.hw[k];
                    }
                p = {p.x / w, p.y / w, p.z / w};
                const LD t = (Dot(d, p) - Dot(d, o)) / dd;
                if (!(t > LD(tMin)) || !(t < LD(tMax))) continue;
                root.t = double(t);
                root.point = ToDouble(Apply(placed.worldFromObject, ToDouble(p), 1));
                root.bySubdivisionOnly = r.subdivisionOnly;
                out.roots.push_back(root);
            }
        }
    }
    std::sort(out.roots.begin(), out.roots.end(),
              [](const ReferenceRoot& a, const ReferenceRoot& b) { return a.t < b.t; });
    // One root found twice (on a shared piece edge, or by neighbouring final boxes) is one.
    const double merge = 1e-9 * std::max(diagonal_, 1e-300);
    std::vector<ReferenceRoot> kept;
    for (const ReferenceRoot& r : out.roots) {
        bool duplicate = false;
        for (ReferenceRoot& k : kept)
            if (k.objectIndex == r.objectIndex && glm::length(k.point - r.point) <= merge) {
                if (k.bySubdivisionOnly && !r.bySubdivisionOnly) k = r;
                duplicate = true;
                break;
            }
        if (!duplicate) kept.push_back(r);
    }
    out.roots = std::move(kept);
    return out;
}

std::optional<glm::dvec3> SubdivisionReference::PointAt(int objectIndex, glm::dvec2 uv,
                                                        const glm::dvec3& near) const {
    std::optional<glm::dvec3> best;
    for (const PlacedPatch& p : data_->patches) {
        if (p.objectIndex != objectIndex) continue;
        const glm::dvec3 w =
            glm::dvec3(p.worldFromObject * glm::dvec4(DeBoorPoint(p.patch, uv.x, uv.y), 1.0));
        if (!best || glm::length(w - near) < glm::length(*best - near)) best = w;
    }
    return best;
}

std::vector<ReferenceRay> TraceCameraRays(const SubdivisionReference& reference,
                                          const scene::Camera& camera, int width, int height,
                                          int threads) {
    std::vector<ReferenceRay> rays(size_t(width) * size_t(height));
    const double tMin = 1e-9 * std::max(reference.Diagonal(), 1e-300);
    std::atomic<int> nextRow{0};
    auto work = [&] {
        for (int y; (y = nextRow++) < height;)
            for (int x = 0; x < width; ++x) {
                const math::Ray ray =
                    render::GenerateCameraRay(camera, width, height, x + 0.5, y + 0.5);
                rays[size_t(y) * width + x] = reference.Trace(ray.origin, ray.direction, tMin);
            }
    };
    const int n = threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int i = 1; i < n; ++i) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return rays;
}

}  // namespace nsc::accuracy
