// poly { ORDER, <coefficients> [sturm] }, cubic { <20> [sturm] } and quartic { <35> [sturm] }:
// POV-Ray's polynomial surfaces, their coefficients in POV-Ray's term order.
#include <string>
#include <variant>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

constexpr int kMinOrder = 2, kMaxOrder = 7;  // POV-Ray 3.7's range for poly

std::size_t TermCount(int order) {
    return static_cast<std::size_t>((order + 1) * (order + 2) * (order + 3) / 6);
}

// The coefficient vector: a `< ... >` of more than five floats is read as a list.
scene::Poly ReadCoefficients(Evaluator& ev, BlockReader& r, SourceLoc loc, const char* what,
                             int order) {
    scene::Poly p;
    p.order = order;
    const std::size_t expected = TermCount(order);
    const std::string prefix = std::string(what) + ": ";
    const std::string countText = std::to_string(expected) + " coefficients";
    if (r.AtEnd() || r.Peek().isKeyword)
        ev.Fail(r.AtEnd() ? loc : r.HereLoc(),
                prefix + "expected <" + countText + "> (order " + std::to_string(order) + ")");
    const SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue("the coefficients");
    std::size_t given = 0;
    if (v.kind == ValueKind::Object) {
        // `quartic { Lemniscate sturm }`, as POV-Ray allows: a declared poly of this order.
        const ObjNode& node = v.Obj();
        const auto* declared = std::get_if<scene::Poly>(&node.obj.shape);
        if (!declared || declared->order != order)
            ev.Fail(at, prefix + "the object given must be a declared " + what + " (order " +
                            std::to_string(order) + ")");
        if (node.obj.worldFromObject != glm::dmat4(1.0) || node.textured)
            ev.Warn(at, prefix +
                            "the declared object's transforms and texture are not copied "
                            "(object { ID ... } copies them)");
        p.coefficients = declared->coefficients;
        p.sturm = r.AcceptKeyword("sturm") || declared->sturm;
        return p;
    }
    if (v.kind == ValueKind::Array && v.Arr()->isList) {
        const std::vector<Value>& elems = v.Arr()->elems;
        given = elems.size();
        if (given == expected) {
            for (std::size_t i = 0; i < given; ++i) {
                if (elems[i].kind != ValueKind::Float)
                    ev.Fail(at, prefix + "coefficient " + std::to_string(i + 1) +
                                    " must be a float, got " + KindName(elems[i].kind));
                const double c = elems[i].num[0];
                CheckMagnitude(ev, at, prefix + "coefficient " + std::to_string(i + 1), c);
                p.coefficients.push_back(c);
            }
        }
    } else if (v.kind == ValueKind::Float) {
        given = 1;
    } else if (v.kind == ValueKind::Vector) {
        given = static_cast<std::size_t>(v.n);
    } else {
        ev.Fail(at, prefix + "the coefficients must be a vector of " + countText + ", got " +
                        KindName(v.kind));
    }
    if (given != expected)
        ev.Fail(at, prefix + "order " + std::to_string(order) + " takes " + countText + ", got " +
                        std::to_string(given));
    p.sturm = r.AcceptKeyword("sturm");
    return p;
}

}  // namespace

scene::Shape BuildPoly(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    if (r.PeekValue(ValueKind::Object)) {  // poly { ID }: a declared poly of any order
        const auto* declared = std::get_if<scene::Poly>(&r.Peek().value.Obj().obj.shape);
        if (!declared)
            ev.Fail(r.HereLoc(),
                    "poly: the object given must be a declared poly, cubic or quartic");
        return ReadCoefficients(ev, r, loc, "poly", declared->order);
    }
    const SourceLoc at = r.HereLoc();
    const double order = r.NextFloat("the order of the poly");
    if (!(order >= kMinOrder && order < kMaxOrder + 1))
        ev.Fail(at, "poly: the order must be 2 to 7, got " + Num(order));
    return ReadCoefficients(ev, r, loc, "poly", static_cast<int>(order));  // POV-Ray truncates
}

scene::Shape BuildCubic(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    return ReadCoefficients(ev, r, loc, "cubic", 3);
}

scene::Shape BuildQuartic(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    return ReadCoefficients(ev, r, loc, "quartic", 4);
}

}  // namespace nsc::lang
