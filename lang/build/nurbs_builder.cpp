// nurbs_patch and bicubic_patch: read and validated here, so nothing invalid reaches the renderer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"
#include "lang/build/trim_builder.h"

namespace nsc::lang {

namespace {

bool AllFinite(glm::dvec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The flat list of values a points/knots field was given (a `{...}` list or a declared array).
const std::vector<Value>& ListOf(Evaluator& ev, const Value& v, SourceLoc at, const char* field) {
    if (v.kind != ValueKind::Array)
        ev.Fail(at, std::string("nurbs_patch: ") + field + " expects '{ ... }' or an array, got " +
                        KindName(v.kind));
    for (const Value& e : v.Arr()->elems)
        if (e.kind == ValueKind::None)
            ev.Fail(at, std::string("nurbs_patch: ") + field +
                            " uses an array with uninitialised elements");
    return v.Arr()->elems;
}

void ReadKnots(Evaluator& ev, BlockReader& r, std::vector<double>& knots, const char* field) {
    SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue(std::string("the ") + field + " values");
    knots.clear();
    for (const Value& e : ListOf(ev, v, at, field)) {
        if (e.kind != ValueKind::Float)
            ev.Fail(at, std::string("nurbs_patch: ") + field + " values must be floats, got " +
                            KindName(e.kind));
        // Non-finite values are reported by ValidateKnots. Within the limit a knot span (a
        // difference of two knots) is finite and so is its square.
        if (std::isfinite(e.num[0]) && std::fabs(e.num[0]) > kMaxMagnitude)
            FailTooLarge(
                ev, at,
                std::string("nurbs_patch: ") + field + " value " + std::to_string(knots.size() + 1),
                e.num[0]);
        knots.push_back(e.num[0]);
    }
}

void ValidateKnots(Evaluator& ev, SourceLoc loc, const char* field, std::vector<double>& knots,
                   int count, int order, glm::dvec2& range, bool rangeGiven,
                   const char* rangeField) {
    std::size_t want = static_cast<std::size_t>(count + order);
    if (knots.empty()) {
        // Default: clamped uniform on [0,1].
        for (int i = 0; i < order; ++i) knots.push_back(0);
        int interior = count - order;
        for (int i = 1; i <= interior; ++i) knots.push_back(double(i) / (interior + 1));
        for (int i = 0; i < order; ++i) knots.push_back(1);
    }
    if (knots.size() != want)
        ev.Fail(loc, std::string("nurbs_patch: ") + field + " has " + std::to_string(knots.size()) +
                         " values, expected " + std::to_string(want) + " (size + order)");
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i]))
            ev.Fail(loc, std::string("nurbs_patch: ") + field + " value " + std::to_string(i + 1) +
                             " is not a finite number");
        if (i > 0 && knots[i] < knots[i - 1])
            ev.Fail(loc, std::string("nurbs_patch: ") + field + " must be non-decreasing (value " +
                             std::to_string(i + 1) + " is " + Num(knots[i]) + " after " +
                             Num(knots[i - 1]) + ")");
    }
    double lo = knots[static_cast<std::size_t>(order - 1)];
    double hi = knots[static_cast<std::size_t>(count)];
    if (!(hi > lo))
        ev.Fail(loc, std::string("nurbs_patch: ") + field + " give a domain of zero width [" +
                         Num(lo) + ", " + Num(hi) + "]");
    if (!rangeGiven) {
        range = {lo, hi};
        return;
    }
    if (!std::isfinite(range.x) || !std::isfinite(range.y))
        ev.Fail(loc, std::string("nurbs_patch: ") + rangeField + " is not finite");
    if (!(range.x < range.y))
        ev.Fail(loc, std::string("nurbs_patch: ") + rangeField + " <" + Num(range.x) + ", " +
                         Num(range.y) + "> is empty or inverted (expected u0 < u1)");
    if (range.x < lo || range.y > hi)
        ev.Fail(loc, std::string("nurbs_patch: ") + rangeField + " <" + Num(range.x) + ", " +
                         Num(range.y) + "> lies outside the knot domain [" + Num(lo) + ", " +
                         Num(hi) + "]");
}

glm::dvec4 PointOf(Evaluator& ev, const Value& e, SourceLoc at, std::size_t index) {
    if (e.kind != ValueKind::Vector || (e.n != 3 && e.n != 4))
        ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) +
                        " must be <x, y, z> or <x, y, z, w>, got " +
                        (e.kind == ValueKind::Vector ? std::to_string(e.n) + "-component vector"
                                                     : std::string(KindName(e.kind))));
    glm::dvec4 p(e.num[0], e.num[1], e.num[2], e.n == 4 ? e.num[3] : 1.0);
    for (int c = 0; c < 4; ++c)
        if (!std::isfinite(p[c]))
            ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) + " is not finite");
    if (!(p.w > 0))
        ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) + " has weight " + Num(p.w) +
                        "; weights must be > 0");
    CheckPoint(ev, at, "nurbs_patch: ", "point", glm::dvec3(p), index + 1);
    if (p.w > kMaxMagnitude || p.w < 1 / kMaxMagnitude)
        ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) + " has weight " + Num(p.w) +
                        "; weights must be from " + Num(1 / kMaxMagnitude) + " to " +
                        Num(kMaxMagnitude) +
                        " (products of weighted values beyond them overflow or underflow the "
                        "renderer's arithmetic)");
    return p;
}

// A whole number as written ("2000000000", not "2e+09"); others as Num() prints them.
std::string Whole(double d) {
    if (!(std::fabs(d) < 1e15)) return Num(d);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", d);
    return buf;
}

// "<u, v>" of two whole numbers. Built by appending: GCC 12's -Wrestrict misreads
// `"<" + std::string` here (a false positive, GCC bug 105329).
std::string Pair(glm::dvec2 v) {
    std::string s(1, '<');
    s += Whole(v.x);
    s += ", ";
    s += Whole(v.y);
    s += '>';
    return s;
}

// order and size: two whole numbers. Their ranges are the caller's, which names the limit.
glm::dvec2 ReadOrderLike(Evaluator& ev, BlockReader& r, const char* field) {
    SourceLoc at = r.HereLoc();
    glm::dvec2 v = r.NextVec2(std::string("the ") + field + " <u, v>");
    for (double c : {v.x, v.y})
        if (!std::isfinite(c) || c != std::floor(c))
            ev.Fail(at, std::string("nurbs_patch: ") + field +
                            " values must be whole numbers, got <" + Num(v.x) + ", " + Num(v.y) +
                            ">");
    return v;
}

// The most control points one nurbs_patch may have (NU*NV): some 2.5 GB of points, tessellation
// and Bezier pieces in the renderer; also keeps every count and index within an int.
constexpr double kMaxNurbsPoints = 4e7;

}  // namespace

scene::Shape BuildNurbs(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::NurbsPatch p;
    glm::dvec2 order(0), size(0);
    bool haveOrder = false, haveSize = false, havePoints = false;
    bool haveURange = false, haveVRange = false;
    std::vector<double> uk, vk;
    Value pointsValue;
    SourceLoc pointsLoc = loc;
    Value trimValue;
    while (!r.AtEnd() && (r.Peek().isKeyword || IsTrimmedBy(r.Peek().value))) {
        if (!r.Peek().isKeyword) {
            if (trimValue.kind != ValueKind::None)
                ev.Fail(r.HereLoc(), "nurbs_patch: 'trimmed_by { ... }' given twice");
            trimValue = r.Next().value;
            continue;
        }
        const std::string& kw = ev.Name(r.Peek().sym);
        if (kw == "order") {
            r.Next();
            order = ReadOrderLike(ev, r, "order");
            haveOrder = true;
        } else if (kw == "size") {
            r.Next();
            size = ReadOrderLike(ev, r, "size");
            haveSize = true;
        } else if (kw == "u_knots") {
            r.Next();
            ReadKnots(ev, r, uk, "u_knots");
        } else if (kw == "v_knots") {
            r.Next();
            ReadKnots(ev, r, vk, "v_knots");
        } else if (kw == "points") {
            r.Next();
            pointsLoc = r.HereLoc();
            pointsValue = r.NextValue("the control points");
            havePoints = true;
        } else if (kw == "u_range") {
            r.Next();
            p.uRange = r.NextVec2("the u_range <u0, u1>");
            haveURange = true;
        } else if (kw == "v_range") {
            r.Next();
            p.vRange = r.NextVec2("the v_range <v0, v1>");
            haveVRange = true;
        } else {
            break;
        }
    }
    if (!haveOrder) ev.Fail(loc, "nurbs_patch: 'order <OU, OV>' is required");
    if (!haveSize) ev.Fail(loc, "nurbs_patch: 'size <NU, NV>' is required");
    if (!havePoints) ev.Fail(loc, "nurbs_patch: 'points { ... }' is required");
    constexpr int kMaxOrder = scene::NurbsPatch::kMaxOrder;
    const std::string orderText = Pair(order), sizeText = Pair(size);
    if (order.x < 2 || order.y < 2 || order.x > kMaxOrder || order.y > kMaxOrder)
        ev.Fail(loc, "nurbs_patch: order " + orderText + " out of range (each must be 2 to " +
                         std::to_string(kMaxOrder) + ")");
    if (size.x < order.x || size.y < order.y)
        ev.Fail(loc, "nurbs_patch: size " + sizeText + " must be at least the order " + orderText);
    if (size.x * size.y > kMaxNurbsPoints)
        ev.Fail(loc, "nurbs_patch: size " + sizeText + " is too large: a patch may have at most " +
                         Whole(kMaxNurbsPoints) + " control points (NU*NV)");
    // Each factor is at least 2 (the order), so each is at most kMaxNurbsPoints / 2: an int.
    p.orderU = static_cast<int>(order.x);
    p.orderV = static_cast<int>(order.y);
    p.countU = static_cast<int>(size.x);
    p.countV = static_cast<int>(size.y);
    ValidateKnots(ev, loc, "u_knots", uk, p.countU, p.orderU, p.uRange, haveURange, "u_range");
    ValidateKnots(ev, loc, "v_knots", vk, p.countV, p.orderV, p.vRange, haveVRange, "v_range");
    p.knotsU = std::move(uk);
    p.knotsV = std::move(vk);
    const std::vector<Value>& pts = ListOf(ev, pointsValue, pointsLoc, "points");
    std::vector<const Value*> flat;
    const ArrayValue& arr = *pointsValue.Arr();
    if (arr.dims.size() == 2 && !arr.isList && (arr.dims[0] != p.countV || arr.dims[1] != p.countU))
        ev.Fail(pointsLoc, "nurbs_patch: points array is [" + std::to_string(arr.dims[0]) + "][" +
                               std::to_string(arr.dims[1]) + "], expected [" +
                               std::to_string(p.countV) + "][" + std::to_string(p.countU) +
                               "] ([NV][NU])");
    std::size_t want = static_cast<std::size_t>(p.countU) * static_cast<std::size_t>(p.countV);
    if (pts.size() != want)
        ev.Fail(pointsLoc, "nurbs_patch: points has " + std::to_string(pts.size()) +
                               " entries, expected " + std::to_string(want) + " (" +
                               std::to_string(p.countU) + " x " + std::to_string(p.countV) + ")");
    p.points.reserve(want);
    for (std::size_t i = 0; i < pts.size(); ++i)
        p.points.push_back(PointOf(ev, pts[i], pointsLoc, i));
    if (trimValue.kind != ValueKind::None) ReadTrimLoops(ev, trimValue, p);
    return p;
}

scene::Shape BuildBicubic(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    bool haveType = false;
    while (!r.AtEnd() && r.Peek().isKeyword) {
        const std::string& kw = ev.Name(r.Peek().sym);
        if (kw == "type") {
            r.Next();
            double t = r.NextFloat("the patch type");
            if (t != 0 && t != 1) ev.Fail(loc, "bicubic_patch: type must be 0 or 1");
            haveType = true;
        } else if (kw == "flatness" || kw == "accuracy") {
            r.Next();
            r.NextFloat("the " + kw + " value");
        } else if (kw == "u_steps" || kw == "v_steps") {
            r.Next();
            r.NextFloat("the " + kw + " value");
        } else if (kw == "uv_vectors") {
            r.Next();
            for (int i = 0; i < 4; ++i) r.NextVec2("a uv_vectors corner");
        } else {
            break;
        }
    }
    if (!haveType) ev.Fail(loc, "bicubic_patch: 'type 0|1' is required");
    scene::NurbsPatch p;
    p.orderU = p.orderV = 4;
    p.countU = p.countV = 4;
    p.knotsU = {0, 0, 0, 0, 1, 1, 1, 1};
    p.knotsV = p.knotsU;
    p.points.resize(16);
    // POV-Ray stores P1..P16 as Control_Points[i][j] (i = k / 4, j = k % 4) and evaluates
    // sum B_i(u) B_j(v) P[i][j]; so u runs down the rows: P(i, j) = P_{4i+j+1}.
    for (int k = 0; k < 16; ++k) {
        SourceLoc at = r.HereLoc();
        if (r.AtEnd() || !r.PeekNumeric())
            ev.Fail(r.AtEnd() ? loc : at,
                    "bicubic_patch: expected 16 control points, got " + std::to_string(k));
        glm::dvec3 q = r.NextVec3("control point " + std::to_string(k + 1));
        if (!AllFinite(q))
            ev.Fail(at, "bicubic_patch: control point " + std::to_string(k + 1) + " is not finite");
        CheckPoint(ev, at, "bicubic_patch: ", "control point", q, static_cast<std::size_t>(k + 1));
        int i = k / 4, j = k % 4;
        p.points[static_cast<std::size_t>(i + 4 * j)] = glm::dvec4(q, 1.0);
    }
    return p;
}

}  // namespace nsc::lang
