#include "renderer/shapes/text.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

namespace {

// POV-Ray widens each glyph's box along z by this much (its TTF_Tolerance).
constexpr double kBoxTolerance = 1e-6;

glm::dvec2 Lerp(glm::dvec2 a, glm::dvec2 b, double s) {
    return a + s * (b - a);
}

// The root in [0, 1] of a s^2 + b s + c when the polynomial changes sign over [0, 1] once (a
// y-monotone piece), clamped into [0, 1] against rounding.
double MonotoneRoot(double a, double b, double c) {
    double s;
    if (std::fabs(a) <= 1e-12 * (std::fabs(b) + std::fabs(c))) {
        s = b != 0 ? -c / b : 0.0;
    } else {
        const double disc = std::max(0.0, b * b - 4 * a * c);
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        const double r1 = q / a, r2 = q != 0 ? c / q : r1;
        // The root nearer to [0, 1].
        auto off = [](double r) { return r < 0 ? -r : r > 1 ? r - 1 : 0.0; };
        s = off(r1) <= off(r2) ? r1 : r2;
    }
    return std::clamp(s, 0.0, 1.0);
}

}  // namespace

std::unique_ptr<Shape> TextShape::Create(const scene::Text& s) {
    return std::make_unique<TextShape>(s);
}

TextShape::TextShape(const scene::Text& s)
    : zLo_(std::min(0.0, s.thickness)), zHi_(std::max(0.0, s.thickness)) {
    for (const scene::Text::Glyph& in : s.glyphs) {
        Glyph g;
        g.box = Bounds3(glm::dvec3(in.boxMin, zLo_ - kBoxTolerance),
                        glm::dvec3(in.boxMax, zHi_ + kBoxTolerance));
        bounds_.Extend(g.box);
        g.lo = glm::dvec2(math::kInfinity);
        g.hi = glm::dvec2(-math::kInfinity);
        auto add = [&](glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2, bool curved) {
            Piece p;
            p.from = p0;
            p.to = p2;
            if (curved) {
                p.a = p0 - 2.0 * p1 + p2;
                p.b = 2.0 * (p1 - p0);
            } else {
                p.a = glm::dvec2(0);
                p.b = p2 - p0;
            }
            p.c = p0;
            if (p.a == glm::dvec2(0) && p.b == glm::dvec2(0)) return;  // a point
            g.lo = glm::min(g.lo, glm::min(p0, glm::min(p1, p2)));
            g.hi = glm::max(g.hi, glm::max(p0, glm::max(p1, p2)));
            g.pieces.push_back(p);
        };
        for (const scene::Text::Segment& seg : in.segments) {
            if (!seg.curved) {
                add(seg.from, seg.from, seg.to, false);
                continue;
            }
            // Split where y turns: every piece monotone in y.
            const glm::dvec2 p0 = seg.from, p1 = seg.control, p2 = seg.to;
            const double denom = p0.y - 2 * p1.y + p2.y;
            const double turn = denom != 0 ? (p0.y - p1.y) / denom : -1;
            if (turn > 0 && turn < 1) {
                const glm::dvec2 q0 = Lerp(p0, p1, turn), q1 = Lerp(p1, p2, turn);
                const glm::dvec2 m = Lerp(q0, q1, turn);
                add(p0, q0, m, true);
                add(m, q1, p2, true);
            } else {
                add(p0, p1, p2, true);
            }
        }
        glyphs_.push_back(std::move(g));
    }
    // Which side of each piece is the glyph's: probe just off its middle, both ways.
    for (Glyph& g : glyphs_) {
        const double eps = 1e-7 * (1 + std::max(g.hi.x - g.lo.x, g.hi.y - g.lo.y));
        for (Piece& p : g.pieces) {
            const glm::dvec2 m = (0.25 * p.a + 0.5 * p.b) + p.c;
            const glm::dvec2 tangent = p.a + p.b;  // P'(1/2)
            const double len = glm::length(tangent);
            if (!(len > 0)) continue;
            const glm::dvec2 n = glm::dvec2(tangent.y, -tangent.x) / len;
            const bool ahead = InsideGlyph(g, m + eps * n), behind = InsideGlyph(g, m - eps * n);
            p.side = ahead && !behind ? -1.0 : 1.0;
        }
    }
}

bool TextShape::InsideGlyph(const Glyph& g, glm::dvec2 p) {
    if (!(p.x >= g.lo.x && p.x <= g.hi.x && p.y >= g.lo.y && p.y <= g.hi.y)) return false;
    bool inside = false;
    for (const Piece& piece : g.pieces) {
        // Half-open in y: a piece's end is counted by one of the two pieces that share it.
        if ((piece.from.y > p.y) == (piece.to.y > p.y)) continue;
        double x;
        if (piece.a == glm::dvec2(0)) {
            x = piece.from.x +
                (p.y - piece.from.y) * (piece.to.x - piece.from.x) / (piece.to.y - piece.from.y);
        } else {
            const double s = MonotoneRoot(piece.a.y, piece.b.y, piece.c.y - p.y);
            x = (piece.a.x * s + piece.b.x) * s + piece.c.x;
        }
        if (x > p.x) inside = !inside;
    }
    return inside;
}

bool TextShape::Inside(const glm::dvec3& p) const {
    if (!(p.z >= zLo_ && p.z <= zHi_)) return false;
    for (const Glyph& g : glyphs_)
        if (InsideGlyph(g, glm::dvec2(p))) return true;
    return false;
}

template <class Visit>
void TextShape::Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    const glm::dvec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
    const glm::dvec2 dxy(d);
    const double dxy2 = glm::dot(dxy, dxy);
    // A ray (nearly) along z runs parallel to every wall: it meets the caps only.
    const bool walls = dxy2 > 1e-24 * glm::dot(d, d);
    const glm::dvec2 n(d.y, -d.x);  // across the ray's xy projection
    // The caps: where the ray meets z = zLo and z = zHi, once each however many glyphs overlap.
    double capT[2] = {-1, -1};
    bool capDone[2] = {true, true};
    if (d.z != 0)
        for (int k = 0; k < 2; ++k) {
            capT[k] = ((k == 0 ? zLo_ : zHi_) - o.z) / d.z;
            capDone[k] = !(capT[k] > tMin && capT[k] < tMax);
        }
    for (const Glyph& g : glyphs_) {
        const Bounds3 hull(glm::dvec3(g.lo, zLo_), glm::dvec3(g.hi, zHi_));
        if (g.pieces.empty() || !hull.IntersectP(o, inv, tMin, tMax)) continue;
        for (int k = 0; k < 2; ++k) {
            if (capDone[k]) continue;
            const glm::dvec3 p = o + capT[k] * d;
            if (InsideGlyph(g, glm::dvec2(p))) {
                visit(capT[k], glm::dvec3(0, 0, k == 0 ? -1 : 1));
                capDone[k] = true;
            }
        }
        if (!walls) continue;
        for (const Piece& piece : g.pieces) {
            // n . (P(s) - o) = 0: A s^2 + B s + C.
            const glm::dvec2 c = piece.c - glm::dvec2(o);
            const double A = glm::dot(n, piece.a), B = glm::dot(n, piece.b), C = glm::dot(n, c);
            double roots[2];
            int count = 0;
            if (A != 0 && std::fabs(A) > 1e-12 * (std::fabs(B) + std::fabs(C))) {
                const double disc = B * B - 4 * A * C;
                if (disc < 0) continue;
                const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
                roots[count++] = q / A;
                if (q != 0) roots[count++] = C / q;
            } else if (B != 0) {
                roots[count++] = -C / B;
            }
            for (int r = 0; r < count; ++r) {
                const double s = roots[r];
                if (!(s >= 0 && s < 1)) continue;
                const glm::dvec2 p = (piece.a * s + piece.b) * s + c;
                const double t = glm::dot(p, dxy) / dxy2;
                if (!(t > tMin && t < tMax)) continue;
                const double z = o.z + t * d.z;
                if (!(z >= zLo_ && z <= zHi_)) continue;
                const glm::dvec2 tangent = 2.0 * s * piece.a + piece.b;
                visit(t, piece.side * glm::dvec3(tangent.y, -tangent.x, 0));
            }
        }
    }
}

int TextShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    int n = 0;
    // More crossings than room: keep the nearest.
    Crossings(ray, tMin, tMax, [&](double t, const glm::dvec3& normal) {
        if (n < maxHits) {
            PushHit(out, n, maxHits, t, normal);
            return;
        }
        int far = 0;
        for (int i = 1; i < n; ++i)
            if (out[i].t > out[far].t) far = i;
        if (n > 0 && t < out[far].t) out[far] = LocalHit{t, normal, glm::dvec3(0.0), glm::dvec2(0)};
    });
    return n;
}

bool TextShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    bool found = false;
    Crossings(ray, tMin, tMax, [&](double t, const glm::dvec3& normal) {
        if (!found || t < hit->t) *hit = LocalHit{t, normal, glm::dvec3(0.0), glm::dvec2(0)};
        found = true;
    });
    return found;
}

}  // namespace nsc::shapes
