#include "renderer/nurbs/trim.h"

#include <algorithm>
#include <cmath>

#include "renderer/nurbs/basis.h"

namespace nsc::nurbs {
namespace {

// A 2-D rational B-spline in homogeneous form (w·u, w·v, w).
struct Curve {
    int p = 1;  // degree
    std::vector<double> U;
    std::vector<glm::dvec3> P;
};

// A5.1 for curves, once: knot u into the span k with U[k] <= u < U[k+1] (k <= n).
void InsertOnce(Curve& c, double u) {
    const int n = int(c.P.size()) - 1, p = c.p;
    int k = p;
    for (int i = p; i <= n; ++i)
        if (c.U[i] <= u && c.U[i] < c.U[i + 1]) k = i;
    std::vector<glm::dvec3> Q(c.P.size() + 1);
    for (int i = 0; i <= k - p; ++i) Q[i] = c.P[i];
    for (int i = k - p + 1; i <= k; ++i) {
        const double den = c.U[i + p] - c.U[i];
        const double a = den > 0 ? (u - c.U[i]) / den : 0;
        Q[i] = a * c.P[i] + (1 - a) * c.P[i - 1];
    }
    for (int i = k + 1; i <= n + 1; ++i) Q[i] = c.P[i - 1];
    c.P = std::move(Q);
    c.U.insert(c.U.begin() + k + 1, u);
}

int Multiplicity(const Curve& c, double u) {
    return int(std::count(c.U.begin(), c.U.end(), u));
}

// Every distinct knot of the domain's left end up to the right end's last interior value gets
// multiplicity p, so each span's p + 1 points are its Bézier points.
void ClampFromLeft(Curve& c) {
    const int n = int(c.P.size()) - 1;
    const double hi = c.U[std::size_t(n + 1)];
    std::vector<double> values;
    for (int i = c.p; i <= n; ++i)
        if (values.empty() || c.U[i] != values.back()) values.push_back(c.U[i]);
    for (double u : values) {
        if (!(u < hi)) continue;
        for (int m = Multiplicity(c, u); m < c.p; ++m) InsertOnce(c, u);
    }
}

void Reverse(Curve& c) {
    std::reverse(c.P.begin(), c.P.end());
    std::reverse(c.U.begin(), c.U.end());
    for (double& u : c.U) u = -u;
}

// The Bézier segments of a curve, in order along it (degree + 1 points each).
std::vector<std::vector<glm::dvec3>> BezierSegments(const scene::NurbsPatch::TrimCurve& curve) {
    Curve c;
    c.p = curve.order - 1;
    c.U = curve.knots;
    for (const glm::dvec3& q : curve.points) c.P.push_back({q.x * q.z, q.y * q.z, q.z});
    std::vector<std::vector<glm::dvec3>> out;
    if (c.p < 1 || c.U.size() != c.P.size() + std::size_t(curve.order)) return out;
    ClampFromLeft(c);
    Reverse(c);  // the right end, clamped as the left one
    ClampFromLeft(c);
    Reverse(c);
    const int n = int(c.P.size()) - 1;
    for (int i = c.p; i <= n; ++i) {
        if (!(c.U[i] < c.U[i + 1])) continue;
        out.emplace_back(c.P.begin() + (i - c.p), c.P.begin() + i + 1);
    }
    return out;
}

glm::dvec2 Project(glm::dvec3 h) {
    return {h.x / h.z, h.y / h.z};
}

// de Casteljau at t: the left part into lo, the right part into hi (degree + 1 points each).
void Split(const glm::dvec3* p, int degree, double t, glm::dvec3* lo, glm::dvec3* hi) {
    glm::dvec3 q[kMaxOrder]{};
    for (int i = 0; i <= degree; ++i) q[i] = p[i];
    lo[0] = q[0];
    hi[degree] = q[degree];
    for (int k = 1; k <= degree; ++k) {
        for (int i = 0; i <= degree - k; ++i) q[i] = (1 - t) * q[i] + t * q[i + 1];
        lo[k] = q[0];
        hi[degree - k] = q[degree - k];
    }
}

double VAt(const glm::dvec3* p, int degree, double t) {
    glm::dvec3 q[kMaxOrder];
    for (int i = 0; i <= degree; ++i) q[i] = p[i];
    for (int k = 1; k <= degree; ++k)
        for (int i = 0; i <= degree - k; ++i) q[i] = (1 - t) * q[i] + t * q[i + 1];
    return q[0].y / q[0].z;
}

// Monotone in v up to round-off of the polygon's size (a wiggle below it changes crossings
// only within that distance of an extremum).
bool MonotoneV(const glm::dvec3* p, int degree) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i <= degree; ++i) {
        const double v = p[i].y / p[i].z;
        lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const double slack = 1e-13 * (std::abs(lo) + std::abs(hi) + (hi - lo));
    bool up = true, down = true;
    for (int i = 0; i < degree; ++i) {
        const double d = p[i + 1].y / p[i + 1].z - p[i].y / p[i].z;
        up = up && d >= -slack;
        down = down && d <= slack;
    }
    return up || down;
}

// Whether the curve of a piece may pass through the box: its control box does, at every
// halving down to a 1/1024 part (conservative: a part may only come near the box).
bool MeetsBox(const glm::dvec3* p, int degree, glm::dvec2 lo, glm::dvec2 hi, int depth) {
    glm::dvec2 a(HUGE_VAL), b(-HUGE_VAL);
    for (int i = 0; i <= degree; ++i) {
        const glm::dvec2 q = Project(p[i]);
        a = glm::min(a, q), b = glm::max(b, q);
    }
    if (b.x < lo.x || a.x > hi.x || b.y < lo.y || a.y > hi.y) return false;
    if (depth >= 10) return true;
    glm::dvec3 l[kMaxOrder], h[kMaxOrder];
    Split(p, degree, 0.5, l, h);
    return MeetsBox(l, degree, lo, hi, depth + 1) || MeetsBox(h, degree, lo, hi, depth + 1);
}

}  // namespace

Trim::Trim(const std::vector<scene::NurbsPatch::TrimLoop>& loops) {
    for (const scene::NurbsPatch::TrimLoop& loop : loops) {
        bool haveFirst = false;
        glm::dvec2 first{0}, last{0};
        for (const scene::NurbsPatch::TrimCurve& curve : loop.curves) {
            const auto segments = BezierSegments(curve);
            if (segments.empty()) continue;
            const glm::dvec2 start = Project(segments.front().front());
            if (!haveFirst)
                first = start, haveFirst = true;
            else if (start != last)
                AddSegment(last, start);  // the gap the evaluator's tolerance allowed
            for (const auto& s : segments) {
                const int degree = int(s.size()) - 1;
                if (degree == 1 || curve.order == 2)
                    AddSegment(Project(s.front()), Project(s.back()));
                else
                    AddBezier(s.data(), degree, 0);
            }
            last = Project(segments.back().back());
        }
        if (haveFirst && last != first) AddSegment(last, first);
    }
    if (pieces_.empty()) return;
    lo_ = glm::dvec2(HUGE_VAL), hi_ = glm::dvec2(-HUGE_VAL);
    for (const Piece& p : pieces_) {
        lo_ = glm::min(lo_, glm::dvec2(p.uLo, p.vLo));
        hi_ = glm::max(hi_, glm::dvec2(p.uHi, p.vHi));
    }
    bands_ = int(std::clamp<std::size_t>(pieces_.size(), 1, 1024));
    bandScale_ = hi_.y > lo_.y ? bands_ / (hi_.y - lo_.y) : 0;
    auto band = [&](double v) { return std::clamp(int((v - lo_.y) * bandScale_), 0, bands_ - 1); };
    std::vector<int> count(std::size_t(bands_) + 1, 0);
    for (const Piece& p : pieces_)
        for (int b = band(p.vLo); b <= band(p.vHi); ++b) ++count[std::size_t(b) + 1];
    bandStart_.assign(std::size_t(bands_) + 1, 0);
    for (int b = 0; b < bands_; ++b) bandStart_[b + 1] = bandStart_[b] + count[b + 1];
    bandPieces_.resize(std::size_t(bandStart_.back()));
    std::vector<int> fill(bandStart_.begin(), bandStart_.end() - 1);
    for (int k = 0; k < int(pieces_.size()); ++k)
        for (int b = band(pieces_[k].vLo); b <= band(pieces_[k].vHi); ++b)
            bandPieces_[std::size_t(fill[b]++)] = k;
}

void Trim::AddSegment(glm::dvec2 a, glm::dvec2 b) {
    if (a.y == b.y) {  // a horizontal ray never crosses a horizontal segment once
        flat_.push_back({std::min(a.x, b.x), a.y, std::max(a.x, b.x), a.y});
        return;
    }
    Piece piece;
    piece.degree = 1;
    piece.first = int(points_.size());
    points_.push_back({a, 1.0});
    points_.push_back({b, 1.0});
    piece.vLo = std::min(a.y, b.y), piece.vHi = std::max(a.y, b.y);
    piece.uLo = std::min(a.x, b.x), piece.uHi = std::max(a.x, b.x);
    pieces_.push_back(piece);
}

void Trim::AddBezier(const glm::dvec3* p, int degree, int depth) {
    glm::dvec3 lo[kMaxOrder], hi[kMaxOrder];
    if (!MonotoneV(p, degree) && depth < 40) {
        double t = 0.5;
        if (depth >= 8) {
            // Still not monotone this small: an extremum of v lies inside. Split at it (found by
            // ternary search in the first bracket where sampled v turns) so the halves are
            // monotone rather than halving towards it forever.
            constexpr int kSamples = 16;
            double s[kSamples + 1];
            for (int i = 0; i <= kSamples; ++i) s[i] = VAt(p, degree, double(i) / kSamples);
            int turn = 1;
            while (turn < kSamples && (s[turn] - s[turn - 1]) * (s[turn + 1] - s[turn]) > 0) ++turn;
            double a = double(turn - 1) / kSamples, b = double(turn + 1) / kSamples;
            const bool isMax = s[turn] >= s[turn - 1];
            for (int it = 0; it < 100 && b - a > 1e-14; ++it) {
                const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
                const double f1 = VAt(p, degree, m1), f2 = VAt(p, degree, m2);
                if ((f1 < f2) == isMax)
                    a = m1;
                else
                    b = m2;
            }
            t = std::clamp(0.5 * (a + b), 1e-9, 1 - 1e-9);
        }
        Split(p, degree, t, lo, hi);
        AddBezier(lo, degree, depth + 1);
        AddBezier(hi, degree, depth + 1);
        return;
    }
    const glm::dvec2 a = Project(p[0]), b = Project(p[degree]);
    if (a.y == b.y) {  // flat in v (monotone): never crossed once
        glm::dvec4 f(HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
        for (int i = 0; i <= degree; ++i) {
            const glm::dvec2 q = Project(p[i]);
            f = {std::min(f.x, q.x), std::min(f.y, q.y), std::max(f.z, q.x), std::max(f.w, q.y)};
        }
        flat_.push_back(f);
        return;
    }
    Piece piece;
    piece.degree = degree;
    piece.first = int(points_.size());
    piece.vLo = std::min(a.y, b.y), piece.vHi = std::max(a.y, b.y);
    piece.uLo = HUGE_VAL, piece.uHi = -HUGE_VAL;
    for (int i = 0; i <= degree; ++i) {
        points_.push_back(p[i]);
        const double u = p[i].x / p[i].z;
        piece.uLo = std::min(piece.uLo, u), piece.uHi = std::max(piece.uHi, u);
    }
    pieces_.push_back(piece);
}

bool Trim::PieceCrosses(const Piece& piece, double u, double v) const {
    // The caller checked v in [vLo, vHi) and uLo <= u < uHi.
    const glm::dvec3* src = &points_[std::size_t(piece.first)];
    if (piece.degree == 1) {
        const glm::dvec2 a = Project(src[0]), b = Project(src[1]);
        const double uAt = a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x);
        return uAt > u;
    }
    const int degree = piece.degree;
    glm::dvec3 cur[kMaxOrder], lo[kMaxOrder], hi[kMaxOrder];
    for (int i = 0; i <= degree; ++i) cur[i] = src[i];
    for (int depth = 0; depth < kMaxDepth; ++depth) {
        double uMin = HUGE_VAL, uMax = -HUGE_VAL;
        for (int i = 0; i <= degree; ++i) {
            const double x = cur[i].x / cur[i].z;
            uMin = std::min(uMin, x), uMax = std::max(uMax, x);
        }
        // The curve lies in its control points' hull: wholly right or left of the point.
        if (u < uMin) return true;
        if (u >= uMax) return false;
        Split(cur, degree, 0.5, lo, hi);
        const double vs = cur[0].y / cur[0].z, vm = lo[degree].y / lo[degree].z;
        const bool left = (v - vs) * (v - vm) <= 0;
        for (int i = 0; i <= degree; ++i) cur[i] = left ? lo[i] : hi[i];
    }
    const glm::dvec2 a = Project(cur[0]), b = Project(cur[degree]);
    const double uAt = b.y != a.y ? a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x) : a.x;
    return uAt > u;
}

int Trim::Crossings(double u, double v) const {
    if (pieces_.empty() || !(v >= lo_.y && v < hi_.y) || !(u < hi_.x)) return 0;
    const int b = std::clamp(int((v - lo_.y) * bandScale_), 0, bands_ - 1);
    int crossings = 0;
    for (int i = bandStart_[b]; i < bandStart_[b + 1]; ++i) {
        const Piece& p = pieces_[std::size_t(bandPieces_[std::size_t(i)])];
        if (!(v >= p.vLo && v < p.vHi) || u >= p.uHi) continue;
        if (u < p.uLo || PieceCrosses(p, u, v)) ++crossings;
    }
    return crossings;
}

bool Trim::BoxOutside(glm::dvec2 lo, glm::dvec2 hi) const {
    if (pieces_.empty() || hi.x < lo_.x || lo.x > hi_.x || hi.y < lo_.y || lo.y > hi_.y)
        return true;
    const int b0 = std::clamp(int((lo.y - lo_.y) * bandScale_), 0, bands_ - 1);
    const int b1 = std::clamp(int((hi.y - lo_.y) * bandScale_), 0, bands_ - 1);
    for (int b = b0; b <= b1; ++b)
        for (int i = bandStart_[b]; i < bandStart_[b + 1]; ++i) {
            const Piece& p = pieces_[std::size_t(bandPieces_[std::size_t(i)])];
            if (!(p.uHi < lo.x || p.uLo > hi.x || p.vHi < lo.y || p.vLo > hi.y) &&
                MeetsBox(&points_[std::size_t(p.first)], p.degree, lo, hi, 0))
                return false;
        }
    for (const glm::dvec4& f : flat_)
        if (!(f.z < lo.x || f.x > hi.x || f.w < lo.y || f.y > hi.y)) return false;
    return !Inside(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
}

bool Trim::Inside(double u, double v) const {
    return (Crossings(u, v) & 1) != 0;
}

}  // namespace nsc::nurbs
