// spline { }: POV-Ray 3.7's splines, built from a block and called as functions of time.
//
// The four kinds interpolate as POV-Ray's do: linear between neighbours; quadratic through
// three points; cubic_spline as Catmull-Rom (defined from the second point to the one before
// last); natural_spline with zero second derivatives at both ends. Outside the times given,
// linear, quadratic and natural splines hold their end points, Catmull-Rom its inner ends.
#include <algorithm>
#include <string>
#include <vector>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

using Entries = std::vector<SplineValue::Entry>;

std::optional<SplineValue::Type> SplineTypeOf(const std::string& word) {
    if (word == "linear_spline") return SplineValue::Type::Linear;
    if (word == "quadratic_spline") return SplineValue::Type::Quadratic;
    if (word == "cubic_spline") return SplineValue::Type::Cubic;
    if (word == "natural_spline") return SplineValue::Type::Natural;
    return std::nullopt;
}

/// The entry at or after time t: 0 at or before the first, size() at or after the last.
std::size_t EntryAfter(const Entries& e, double t) {
    if (t <= e.front().time) return 0;
    if (t >= e.back().time) return e.size();
    auto it = std::upper_bound(e.begin(), e.end(), t,
                               [](double v, const SplineValue::Entry& x) { return v < x.time; });
    // POV-Ray's search stops at the first entry whose time is not below t.
    while (it != e.begin() && (it - 1)->time >= t) --it;
    return static_cast<std::size_t>(it - e.begin());
}

double Linear(const Entries& e, std::size_t i, int k, double p) {
    const double p1 = e[i].time, p2 = e[i + 1].time;
    return (p - p1) * (e[i + 1].point[k] - e[i].point[k]) / (p2 - p1) + e[i].point[k];
}

/// The parabola through entries i-1, i, i+1.
double Quadratic(const Entries& e, std::size_t i, int k, double p) {
    const double p1 = e[i - 1].time, p2 = e[i].time, p3 = e[i + 1].time;
    const double v1 = e[i - 1].point[k], v2 = e[i].point[k], v3 = e[i + 1].point[k];
    const double n = (p2 - p1) * (p3 - p1) * (p3 - p2);
    const double a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
    const double b =
        (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3 - p2 * p2 * v3) /
        n;
    const double c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2 -
                      p1 * p3 * p3 * v2 - p1 * p1 * p2 * v3 + p1 * p2 * p2 * v3) /
                     n;
    return (a * p + b) * p + c;
}

/// Hermite segment i..i+1 with Catmull-Rom tangents (averaged neighbouring slopes).
double CatmullRom(const Entries& e, std::size_t i, int k, double p) {
    const double dt = e[i + 1].time - e[i].time;
    const double u = (p - e[i].time) / dt;
    const double slope = (e[i + 1].point[k] - e[i].point[k]) / dt;
    const double d0 =
        ((e[i].point[k] - e[i - 1].point[k]) / (e[i].time - e[i - 1].time) + slope) / 2 * dt;
    const double d1 =
        ((e[i + 2].point[k] - e[i + 1].point[k]) / (e[i + 2].time - e[i + 1].time) + slope) / 2 *
        dt;
    return e[i].point[k] * (2 * u * u * u - 3 * u * u + 1) +
           e[i + 1].point[k] * (3 * u * u - 2 * u * u * u) + d0 * (u * u * u - 2 * u * u + u) +
           d1 * (u * u * u - u * u);
}

/// Second derivatives of the natural cubic spline through the entries, component k.
std::vector<double> NaturalCoefficients(const Entries& e, int k) {
    const std::size_t n = e.size();
    std::vector<double> m(n, 0.0);
    if (n < 3) return m;  // two points: a straight line
    std::vector<double> h(n), b(n), u(n), v(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        h[i] = e[i + 1].time - e[i].time;
        b[i] = (e[i + 1].point[k] - e[i].point[k]) / h[i];
    }
    u[1] = 2 * (h[0] + h[1]);
    v[1] = 6 * (b[1] - b[0]);
    for (std::size_t i = 2; i + 1 < n; ++i) {
        u[i] = 2 * (h[i] + h[i - 1]) - h[i - 1] * h[i - 1] / u[i - 1];
        v[i] = 6 * (b[i] - b[i - 1]) - h[i - 1] * v[i - 1] / u[i - 1];
    }
    for (std::size_t i = n - 2; i > 0; --i) m[i] = (v[i] - h[i] * m[i + 1]) / u[i];
    return m;
}

double Natural(const Entries& e, const std::vector<double>& m, std::size_t i, int k, double p) {
    const double h = e[i + 1].time - e[i].time, d = p - e[i].time;
    double t = m[i] / 2.0 + d * (m[i + 1] - m[i]) / (6.0 * h);
    t = -(h / 6.0) * (m[i + 1] + 2.0 * m[i]) + (e[i + 1].point[k] - e[i].point[k]) / h + d * t;
    return e[i].point[k] + d * t;
}

/// Component k of the spline at time t.
double Interpolate(const Entries& e, SplineValue::Type type, int k, double t,
                   const std::vector<double>& natural) {
    if (e.size() == 1) return e[0].point[k];
    const std::size_t i = EntryAfter(e, t);
    if (type == SplineValue::Type::Cubic) {
        if (e.size() == 2) return (e[0].point[k] + e[1].point[k]) / 2.0;
        if (i < 2) return e[1].point[k];
        if (i >= e.size() - 1) return e[e.size() - 2].point[k];
        return CatmullRom(e, i - 1, k, t);
    }
    if (i == 0) return e.front().point[k];
    if (i >= e.size()) return e.back().point[k];
    switch (type) {
        case SplineValue::Type::Quadratic:
            if (e.size() == 2) return Linear(e, i - 1, k, t);
            return Quadratic(e, i > 1 ? i - 1 : i, k, t);
        case SplineValue::Type::Natural:
            return Natural(e, natural, i - 1, k, t);
        default:
            return Linear(e, i - 1, k, t);
    }
}

}  // namespace

Value Evaluator::BuildSpline(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "spline");
    auto spline = std::make_shared<SplineValue>();
    if (r.PeekValue(ValueKind::Spline))  // spline { S ... }: S's points, and more
        *spline = *std::get<std::shared_ptr<const SplineValue>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        if (r.Peek().isKeyword) {
            const std::optional<SplineValue::Type> type = SplineTypeOf(Name(r.Peek().sym));
            if (!type) r.Unexpected();
            spline->type = *type;
            r.Next();
            continue;
        }
        const SourceLoc at = r.HereLoc();
        const double time = r.NextFloat("the time of a spline point");
        if (!r.PeekNumeric())
            Fail(r.HereLoc(), "spline: expected the point after time " + Num(time));
        const Value point = r.Next().value;
        SplineValue::Entry entry;
        entry.time = time;
        for (int i = 0; i < point.n && i < 5; ++i) entry.point[i] = point.num[i];
        if (point.kind == ValueKind::Float)
            for (int i = 1; i < 5; ++i) entry.point[i] = point.num[0];
        for (double c : entry.point)
            if (!std::isfinite(c)) Fail(at, "spline: a point is not finite");
        spline->terms = std::max(spline->terms, point.kind == ValueKind::Float ? 1 : point.n);
        // Sorted by time; a time given again replaces its point, as in POV-Ray.
        auto it =
            std::lower_bound(spline->entries.begin(), spline->entries.end(), time,
                             [](const SplineValue::Entry& e, double t) { return e.time < t; });
        if (it != spline->entries.end() && it->time == time)
            *it = entry;
        else
            spline->entries.insert(it, entry);
        StepMemory(at, "in a spline");
    }
    if (spline->entries.empty()) Fail(loc, "spline: needs at least one point");
    Value v;
    v.kind = ValueKind::Spline;
    v.ref = std::shared_ptr<const SplineValue>(std::move(spline));
    return v;
}

Value Evaluator::CallSpline(const Expr& call, const SplineValue& spline) {
    if (call.args.empty() || call.args.size() > 2)
        Fail(call.loc, "spline '" + Name(call.sym) +
                           "' takes a time and, optionally, a spline "
                           "type: " +
                           Name(call.sym) + "(T [, linear_spline])");
    const double t = EvalFloat(*call.args[0]);
    SplineValue::Type type = spline.type;
    if (call.args.size() == 2) {
        const Expr& kind = *call.args[1];
        std::optional<SplineValue::Type> chosen;
        if (kind.kind == Expr::Kind::Ident) chosen = SplineTypeOf(Name(kind.sym));
        if (!chosen)
            Fail(kind.loc,
                 "a spline's second argument is its type: linear_spline, "
                 "quadratic_spline, cubic_spline or natural_spline");
        type = *chosen;
    }
    double c[5];
    for (int k = 0; k < 5; ++k) {
        const std::vector<double> natural = type == SplineValue::Type::Natural
                                                ? NaturalCoefficients(spline.entries, k)
                                                : std::vector<double>();
        c[k] = Interpolate(spline.entries, type, k, t, natural);
    }
    if (spline.terms == 1) return Value::Float(c[0]);
    return Value::Vector(spline.terms, c);
}

}  // namespace nsc::lang
