// The trim of a nurbs_patch: trimmed_by { loop { nurbs_curve { order K [knots {...}]
// points { <u,v> | <u,v,w> ... } } ... } ... }. Each block is read into a tagged array value
// (its tag, where it was written, its contents) so the patch can check it against its own
// parameter range and report each problem where it was written.
#include "lang/build/trim_builder.h"

#include <algorithm>
#include <cmath>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

// Tags no scene string can begin with (kListModifierMark is "\x01").
const std::string kTag = "\x02";
const std::string kCurveTag = kTag + "nurbs_curve";
const std::string kLoopTag = kTag + "loop";
const std::string kTrimTag = kTag + "trimmed_by";

constexpr int kHeader = 4;  // tag, file, line, column

Value Tagged(const std::string& tag, SourceLoc loc) {
    auto arr = std::make_shared<ArrayValue>();
    arr->elems.push_back(Value::String(tag));
    arr->elems.push_back(Value::Float(loc.file));
    arr->elems.push_back(Value::Float(loc.line));
    arr->elems.push_back(Value::Float(loc.column));
    Value v;
    v.kind = ValueKind::Array;
    v.ref = std::move(arr);
    return v;
}

void Close(Value& v) {
    v.Arr()->dims = {std::int64_t(v.Arr()->elems.size())};
}

bool HasTag(const Value& v, const std::string& tag) {
    if (v.kind != ValueKind::Array || !v.Arr() || v.Arr()->elems.size() < kHeader) return false;
    const Value& t = v.Arr()->elems[0];
    return t.kind == ValueKind::String && t.Str() == tag;
}

SourceLoc LocOf(const Value& v) {
    const auto& e = v.Arr()->elems;
    return {int(e[1].num[0]), int(e[2].num[0]), int(e[3].num[0])};
}

// The keyword's next value, which must be a list; its elements.
const std::vector<Value>& ListAfter(Evaluator& ev, BlockReader& r, const char* field) {
    SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue(std::string("the ") + field + " { ... }");
    if (v.kind != ValueKind::Array)
        ev.Fail(at, std::string("nurbs_curve: ") + field + " expects '{ ... }' or an array, got " +
                        KindName(v.kind));
    for (const Value& e : v.Arr()->elems)
        if (e.kind == ValueKind::None)
            ev.Fail(at, std::string("nurbs_curve: ") + field +
                            " uses an array with uninitialised elements");
    return v.Arr()->elems;
}

Value BuildCurve(Evaluator& ev, std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(ev, elems, loc, "nurbs_curve");
    double order = 0;
    bool haveOrder = false, haveKnots = false, havePoints = false;
    std::vector<double> knots;
    std::vector<glm::dvec3> points;
    SourceLoc knotsAt = loc, pointsAt = loc;
    while (!r.AtEnd()) {
        SourceLoc at = r.HereLoc();
        if (r.AcceptKeyword("order")) {
            at = r.HereLoc();
            order = r.NextFloat("the order");
            if (order != std::floor(order) || order < 2 || order > scene::NurbsPatch::kMaxOrder)
                ev.Fail(at, "nurbs_curve: order " + Num(order) + " out of range (a whole number " +
                                "from 2 to " + std::to_string(scene::NurbsPatch::kMaxOrder) + ")");
            haveOrder = true;
        } else if (r.AcceptKeyword("knots")) {
            knotsAt = r.HereLoc();
            for (const Value& e : ListAfter(ev, r, "knots")) {
                if (e.kind != ValueKind::Float)
                    ev.Fail(knotsAt, std::string("nurbs_curve: knots must be floats, got ") +
                                         KindName(e.kind));
                if (!std::isfinite(e.num[0]) || std::fabs(e.num[0]) > kMaxMagnitude)
                    ev.Fail(knotsAt, "nurbs_curve: knot " + std::to_string(knots.size() + 1) +
                                         " is " + Num(e.num[0]) +
                                         " (knots must be finite, within " + Num(kMaxMagnitude) +
                                         ")");
                knots.push_back(e.num[0]);
            }
            haveKnots = true;
        } else if (r.AcceptKeyword("points")) {
            pointsAt = r.HereLoc();
            for (const Value& e : ListAfter(ev, r, "points")) {
                const std::string which = "nurbs_curve: point " + std::to_string(points.size() + 1);
                if (e.kind != ValueKind::Vector || (e.n != 2 && e.n != 3))
                    ev.Fail(pointsAt, which + " must be <u, v> or <u, v, w>, got " +
                                          (e.kind == ValueKind::Vector
                                               ? std::to_string(e.n) + "-component vector"
                                               : std::string(KindName(e.kind))));
                const glm::dvec3 p(e.num[0], e.num[1], e.n == 3 ? e.num[2] : 1.0);
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
                    std::fabs(p.x) > kMaxMagnitude || std::fabs(p.y) > kMaxMagnitude)
                    ev.Fail(pointsAt, which + " is not finite or beyond " + Num(kMaxMagnitude));
                if (!(p.z > 0) || p.z > kMaxMagnitude || p.z < 1 / kMaxMagnitude)
                    ev.Fail(pointsAt, which + " has weight " + Num(p.z) +
                                          "; weights must be from " + Num(1 / kMaxMagnitude) +
                                          " to " + Num(kMaxMagnitude));
                points.push_back(p);
            }
            havePoints = true;
        } else {
            ev.Fail(at, r.Peek().isKeyword
                            ? "nurbs_curve: unexpected '" + ev.Name(r.Peek().sym) +
                                  "' (expected order, knots or points)"
                            : "nurbs_curve: unexpected value (expected order, knots or points)");
        }
    }
    if (!haveOrder) ev.Fail(loc, "nurbs_curve: 'order K' is required");
    if (!havePoints) ev.Fail(loc, "nurbs_curve: 'points { ... }' is required");
    const int k = int(order), n = int(points.size());
    if (n < k)
        ev.Fail(pointsAt, "nurbs_curve: " + std::to_string(n) + " points, but order " +
                              std::to_string(k) + " needs at least " + std::to_string(k));
    if (!haveKnots) {  // clamped uniform on [0, 1]
        for (int i = 0; i < k; ++i) knots.push_back(0);
        for (int i = 1; i <= n - k; ++i) knots.push_back(double(i) / (n - k + 1));
        for (int i = 0; i < k; ++i) knots.push_back(1);
    }
    if (int(knots.size()) != n + k)
        ev.Fail(knotsAt, "nurbs_curve: knots has " + std::to_string(knots.size()) +
                             " values, expected " + std::to_string(n + k) + " (points + order)");
    for (std::size_t i = 1; i < knots.size(); ++i)
        if (knots[i] < knots[i - 1])
            ev.Fail(knotsAt, "nurbs_curve: knots must be non-decreasing (value " +
                                 std::to_string(i + 1) + " is " + Num(knots[i]) + " after " +
                                 Num(knots[i - 1]) + ")");
    if (!(knots[std::size_t(n)] > knots[std::size_t(k - 1)]))
        ev.Fail(knotsAt, "nurbs_curve: knots give a domain of zero width");
    Value v = Tagged(kCurveTag, loc);
    auto& e = v.Arr()->elems;
    e.push_back(Value::Float(k));
    for (double x : knots) e.push_back(Value::Float(x));
    for (const glm::dvec3& p : points) e.push_back(Value::Vec3(p));
    Close(v);
    return v;
}

// A block of tagged children: a loop of curves, a trimmed_by of loops.
Value BuildGroup(Evaluator& ev, std::vector<Elem>& elems, SourceLoc loc, const char* what,
                 const std::string& tag, const std::string& childTag, const char* child) {
    Value v = Tagged(tag, loc);
    for (const Elem& el : elems) {
        if (el.isKeyword || !HasTag(el.value, childTag))
            ev.Fail(el.loc, std::string(what) + ": expected " + child + " { ... }, found " +
                                (el.isKeyword ? "'" + ev.Name(el.sym) + "'"
                                              : std::string(KindName(el.value.kind))));
        v.Arr()->elems.push_back(el.value);
    }
    if (v.Arr()->elems.size() == kHeader)
        ev.Fail(loc, std::string(what) + ": needs at least one " + child + " { ... }");
    Close(v);
    return v;
}

// A curve's point at parameter t, by de Boor on homogeneous points.
glm::dvec2 CurvePoint(const scene::NurbsPatch::TrimCurve& c, double t) {
    const int p = c.order - 1, n = int(c.points.size()) - 1;
    const std::vector<double>& U = c.knots;
    int s = p;
    while (s < n && !(t < U[std::size_t(s + 1)])) ++s;
    glm::dvec3 d[scene::NurbsPatch::kMaxOrder];
    for (int j = 0; j <= p; ++j) {
        const glm::dvec3& q = c.points[std::size_t(s - p + j)];
        d[j] = {q.x * q.z, q.y * q.z, q.z};
    }
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const int i = s - p + j;
            const double den = U[std::size_t(i + p - r + 1)] - U[std::size_t(i)];
            const double a = den > 0 ? (t - U[std::size_t(i)]) / den : 0;
            d[j] = (1 - a) * d[j - 1] + a * d[j];
        }
    return {d[p].x / d[p].z, d[p].y / d[p].z};
}

glm::dvec2 Start(const scene::NurbsPatch::TrimCurve& c) {
    return CurvePoint(c, c.knots[std::size_t(c.order - 1)]);
}
glm::dvec2 End(const scene::NurbsPatch::TrimCurve& c) {
    return CurvePoint(c, c.knots[c.points.size()]);
}

void Reverse(scene::NurbsPatch::TrimCurve& c) {
    std::reverse(c.points.begin(), c.points.end());
    const double a = c.knots.front(), b = c.knots.back();
    std::reverse(c.knots.begin(), c.knots.end());
    for (double& k : c.knots) k = a + b - k;
}

// Built by appending: GCC 12's -Wrestrict misreads `"<" + std::string` (GCC bug 105329).
std::string Pt(glm::dvec2 p) {
    std::string s(1, '<');
    s += Num(p.x);
    s += ", ";
    s += Num(p.y);
    s += '>';
    return s;
}

}  // namespace

bool IsTrimBlock(const std::string& keyword) {
    return keyword == "trimmed_by" || keyword == "loop" || keyword == "nurbs_curve";
}

Value BuildTrimBlock(Evaluator& ev, const std::string& keyword, std::vector<Elem>& elems,
                     SourceLoc loc) {
    if (keyword == "nurbs_curve") return BuildCurve(ev, elems, loc);
    if (keyword == "loop")
        return BuildGroup(ev, elems, loc, "loop", kLoopTag, kCurveTag, "nurbs_curve");
    return BuildGroup(ev, elems, loc, "trimmed_by", kTrimTag, kLoopTag, "loop");
}

bool IsTrimmedBy(const Value& v) {
    return HasTag(v, kTrimTag);
}

void ReadTrimLoops(Evaluator& ev, const Value& trimmedBy, scene::NurbsPatch& patch) {
    const glm::dvec2 ur = patch.uRange, vr = patch.vRange;
    const double tol = kTrimTolerance * std::max(ur.y - ur.x, vr.y - vr.x);
    std::string rangeText(1, '[');
    rangeText += Num(ur.x) + ", " + Num(ur.y);
    rangeText += "] x [";
    rangeText += Num(vr.x) + ", " + Num(vr.y);
    rangeText += ']';
    const auto& loops = trimmedBy.Arr()->elems;
    for (std::size_t l = kHeader; l < loops.size(); ++l) {
        const SourceLoc loopAt = LocOf(loops[l]);
        scene::NurbsPatch::TrimLoop loop;
        std::vector<SourceLoc> at;
        const auto& curves = loops[l].Arr()->elems;
        for (std::size_t c = kHeader; c < curves.size(); ++c) {
            const auto& e = curves[c].Arr()->elems;
            scene::NurbsPatch::TrimCurve curve;
            curve.order = int(e[kHeader].num[0]);
            std::size_t i = kHeader + 1;
            for (; i < e.size() && e[i].kind == ValueKind::Float; ++i)
                curve.knots.push_back(e[i].num[0]);
            for (; i < e.size(); ++i)
                curve.points.push_back({e[i].num[0], e[i].num[1], e[i].num[2]});
            for (std::size_t k = 0; k < curve.points.size(); ++k) {
                const glm::dvec3& p = curve.points[k];
                if (p.x < ur.x - tol || p.x > ur.y + tol || p.y < vr.x - tol || p.y > vr.y + tol)
                    ev.Fail(LocOf(curves[c]), "nurbs_curve: point " + std::to_string(k + 1) + " " +
                                                  Pt(p) + " lies outside the patch's parameters " +
                                                  rangeText + " (tolerance " + Num(tol) + ")");
            }
            loop.curves.push_back(std::move(curve));
            at.push_back(LocOf(curves[c]));
        }
        // Head to tail: each curve may run either way; the first is turned to meet the second.
        auto& cs = loop.curves;
        auto near = [&](glm::dvec2 a, glm::dvec2 b) { return glm::length(a - b) <= tol; };
        if (cs.size() > 1 && !near(End(cs[0]), Start(cs[1])) && !near(End(cs[0]), End(cs[1])) &&
            (near(Start(cs[0]), Start(cs[1])) || near(Start(cs[0]), End(cs[1]))))
            Reverse(cs[0]);
        for (std::size_t c = 1; c < cs.size(); ++c) {
            const glm::dvec2 prev = End(cs[c - 1]);
            if (near(prev, Start(cs[c]))) continue;
            if (near(prev, End(cs[c]))) {
                Reverse(cs[c]);
                continue;
            }
            ev.Fail(at[c], "nurbs_curve: does not meet the previous curve of its loop (it runs " +
                               Pt(Start(cs[c])) + " to " + Pt(End(cs[c])) +
                               ", the previous one ends at " + Pt(prev) + "; tolerance " +
                               Num(tol) + ")");
        }
        const glm::dvec2 first = Start(cs.front()), last = End(cs.back());
        if (!near(first, last))
            ev.Fail(loopAt, "loop: not closed: it starts at " + Pt(first) + " and ends at " +
                                Pt(last) + " (gap " + Num(glm::length(first - last)) +
                                ", tolerance " + Num(tol) + ", " + Num(kTrimTolerance) +
                                " of the patch's larger parameter range)");
        patch.trimLoops.push_back(std::move(loop));
    }
}

}  // namespace nsc::lang
