// Expression evaluation: arithmetic with POV-Ray's promotion rules, colours, arrays, members.
#include <cmath>

#include "lang/build/builders.h"
#include "lang/eval/evaluator.h"
#include "lang/syntax/lexer.h"
#include "lang/syntax/parser.h"
#include "renderer/scene/description.h"

namespace nsc::lang {

namespace {

// POV-Ray promotes a float to every component; a shorter vector is padded with zeros.
void Promote(const Value& a, int n, double* out) {
    if (a.n == 1) {
        for (int i = 0; i < n; ++i) out[i] = a.num[0];
    } else {
        for (int i = 0; i < n; ++i) out[i] = i < a.n ? a.num[i] : 0.0;
    }
}

// POV-Ray's absolute comparison tolerance (EPSILON in its parser): `=` and truth tests use it.
constexpr double kEpsilon = 1e-10;

// What x / 0 gives, with a warning: POV-Ray's parser sets HUGE_VAL whatever x is, so -1/0 is
// +inf and 0/0 is +inf, not NaN (checked against povray 3.7).
constexpr double kDivisionByZero = HUGE_VAL;

int MemberIndex(const std::string& m) {
    if (m == "x" || m == "u" || m == "red") return 0;
    if (m == "y" || m == "v" || m == "green") return 1;
    if (m == "z" || m == "blue") return 2;
    if (m == "t" || m == "filter") return 3;
    if (m == "transmit") return 4;
    return -1;
}

}  // namespace

double Evaluator::ToFloat(const Value& v, SourceLoc loc, const char* what) {
    if (v.kind == ValueKind::Float) return v.num[0];
    Fail(loc, std::string("expected ") + what + ", got " + KindName(v.kind));
}

double Evaluator::EvalFloat(const Expr& e) {
    return ToFloat(Eval(e), e.loc);
}

glm::dvec3 Evaluator::ToVec3(const Value& v, SourceLoc loc, const char* what) {
    if (v.kind == ValueKind::Float) return glm::dvec3(v.num[0]);
    if (v.kind == ValueKind::Vector || v.kind == ValueKind::Color) {
        double c[3];
        Promote(v, 3, c);
        return {c[0], c[1], c[2]};
    }
    Fail(loc, std::string("expected ") + what + ", got " + KindName(v.kind));
}

scene::Color Evaluator::ToColor(const Value& v, SourceLoc loc) {
    double c[5] = {0, 0, 0, 0, 0};
    if (v.kind == ValueKind::Float) {
        for (double& x : c) x = v.num[0];
    } else if (v.kind == ValueKind::Vector || v.kind == ValueKind::Color) {
        Promote(v, 5, c);
    } else {
        Fail(loc, std::string("expected a colour, got ") + KindName(v.kind));
    }
    for (double x : c) {
        if (!std::isfinite(x)) Fail(loc, "colour component is not a finite number");
        // A colour is multiplied by lights, finishes and other colours along a ray.
        if (!(std::fabs(x) <= kMaxMagnitude))
            Fail(loc, "a colour component is " + Num(x) +
                          ", too large: nsc limits colours to "
                          "magnitudes of " +
                          Num(kMaxMagnitude) + " (larger ones overflow the shading)");
    }
    return scene::Color{c[0], c[1], c[2], c[3], c[4]};
}

std::string Evaluator::ToStr(const Value& v, SourceLoc loc) {
    if (v.kind == ValueKind::String) return v.Str();
    Fail(loc, std::string("expected a string, got ") + KindName(v.kind));
}

namespace {

// The sRGB transfer function's inverse, an sRGB-encoded component to its linear value, as
// POV-Ray 3.7 computes it: in single precision, the threshold the encoding's 0.0031308 * 12.92
// (so 0.04045 itself takes the power branch; measured, tests/parity/84_srgb_colours.pov).
float DecodeSrgb(float c) {
    return c <= 0.0031308f * 12.92f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Value Evaluator::EvalColor(const Expr& e) {
    double c[5] = {0, 0, 0, 0, 0};
    const bool srgb = e.extra->colorKind >= 5;
    const int kind = srgb ? e.extra->colorKind - 4 : e.extra->colorKind;
    if (srgb && !scene_.settings.assumedGammaSet)
        Fail(e.loc,
             "an sRGB colour (srgb...) needs assumed_gamma to be set before it, in "
             "global_settings (POV-Ray stops here too)");
    if (e.args[0]) {
        Value base = Eval(*e.args[0]);
        if (!base.IsNumeric())
            Fail(e.args[0]->loc, std::string("expected a colour, got ") + KindName(base.kind));
        if (kind == 0) {
            Promote(base, 5, c);  // `color 0.5` sets all five components, as in POV-Ray
        } else if (base.n == 1) {
            double f = base.num[0];
            c[0] = c[1] = c[2] = f;
            if (kind == 2) c[3] = f;
            if (kind == 3) c[4] = f;
            if (kind == 4) c[3] = c[4] = f;
        } else {
            double w[5];
            Promote(base, 5, w);
            c[0] = w[0];
            c[1] = w[1];
            c[2] = w[2];
            if (kind == 2) c[3] = w[3];
            if (kind == 3) c[4] = w[3];
            if (kind == 4) {
                c[3] = w[3];
                c[4] = w[4];
            }
        }
    }
    if (srgb) {
        // As POV-Ray: decoded to linear light, then encoded for the scene's assumed_gamma.
        // POV-Ray keeps the gamma and its reciprocal in single precision too (measured).
        const float inverseGamma = 1.0f / static_cast<float>(scene_.settings.assumedGamma);
        for (int i = 0; i < 3; ++i) {
            const float linear = DecodeSrgb(static_cast<float>(c[i]));
            const double encoded = std::pow(double{linear}, double{inverseGamma});
            // A negative component to a fractional power has no value: POV-Ray gives 0.
            c[i] = std::isnan(encoded) ? 0.0 : static_cast<float>(encoded);
        }
    }
    for (const auto& [comp, valueExpr] : e.extra->mods) c[comp] = EvalFloat(*valueExpr);
    // POV-Ray keeps a colour's components in single precision (`srgbt 0.35` has a transmit of
    // 0.349999994). nsc keeps other colours in double: their printed digits past the 7th
    // differ from POV-Ray's [diff].
    if (srgb)
        for (double& component : c) component = static_cast<float>(component);
    return Value::Color(c);
}

Value Evaluator::EvalArrayDecl(const Expr& e) {
    auto arr = std::make_shared<ArrayValue>();
    std::int64_t total = 1;
    for (const ExprPtr& d : e.args) {
        double f = EvalFloat(*d);
        if (!(f >= 1) || f > 1e15)
            Fail(d->loc, "array size must be at least 1, got " + std::to_string(f));
        auto n = static_cast<std::int64_t>(f);
        arr->dims.push_back(n);
        if (total > options_.limits.maxArraySize / n) {
            total = options_.limits.maxArraySize + 1;
        } else {
            total *= n;
        }
        if (total > options_.limits.maxArraySize)
            Fail(d->loc, "array of more than " + std::to_string(options_.limits.maxArraySize) +
                             " elements (Limits::maxArraySize)");
    }
    CheckMemory(e.loc, "an array of " + std::to_string(total) + " elements",
                static_cast<std::size_t>(total) * sizeof(Value));
    arr->elems.resize(static_cast<std::size_t>(total));
    if (e.extra && e.extra->init) {
        // Walk the nested initialiser: each level must match its dimension exactly.
        std::size_t next = 0;
        std::function<void(const Expr&, std::size_t)> fill = [&](const Expr& list,
                                                                 std::size_t dim) {
            if (list.kind != Expr::Kind::List)
                Fail(list.loc, "expected a '{ ... }' initialiser for array dimension " +
                                   std::to_string(dim + 1));
            if (static_cast<std::int64_t>(list.args.size()) != arr->dims[dim])
                Fail(list.loc, "array initialiser for dimension " + std::to_string(dim + 1) +
                                   " has " + std::to_string(list.args.size()) +
                                   " element(s), the array declares " +
                                   std::to_string(arr->dims[dim]));
            // Each element is one value: POV-Ray 3.7 does not paste a macro's several values
            // (or a #for's) into an initialiser either ("Insufficient number of initializers").
            for (const ExprPtr& a : list.args) {
                if (dim + 1 < arr->dims.size()) {
                    fill(*a, dim + 1);
                } else {
                    if (a->kind == Expr::Kind::List)
                        Fail(a->loc, "too many levels of '{' in the array initialiser");
                    arr->elems[next++] = Eval(*a);
                }
            }
        };
        fill(*e.extra->init, 0);
    }
    Value v;
    v.kind = ValueKind::Array;
    v.ref = std::move(arr);
    return v;
}

Value Evaluator::Eval(const Expr& e) {
    // Parsing bounds the depth of an expression; this bounds the stack its evaluation takes
    // where the language could not have a stack of its own (stack_guard.h). A little above the
    // share where macro calls and includes stop, so that those are named when they are why.
    if (stack_.Exhausted(0.5625)) Fail(e.loc, "expression nested too deep for the thread's stack");
    switch (e.kind) {
        case Expr::Kind::Number:
            return Value::Float(e.number);
        case Expr::Kind::String:
            return Value::String(e.extra->text);
        case Expr::Kind::Ident: {  // the commonest expression: kept inline
            Value* v = Lookup(e.sym);
            if (!v) Fail(e.loc, "undefined identifier '" + Name(e.sym) + "'");
            if (v->kind == ValueKind::Macro)
                Fail(e.loc, "macro '" + Name(e.sym) + "' used without an argument list '()'");
            if (!deprecated_.empty()) WarnIfDeprecated(e.sym, e.loc);
            return *v;
        }
        case Expr::Kind::Function:
            if (e.extra->block->kind != Item::Kind::MacroDef)
                Fail(e.loc,
                     "a spline function cannot be passed as a macro argument; declare "
                     "it and pass its name");
            return FunctionValue(*e.extra->block, "function");
        case Expr::Kind::Unary:
            return EvalUnary(e);
        case Expr::Kind::Binary:
            return EvalBinary(e);
        case Expr::Kind::Ternary: {
            double c = EvalFloat(*e.args[0]);
            return Eval(*e.args[IsTrue(c) ? 1 : 2]);
        }
        case Expr::Kind::Vector:
            return EvalVector(e);
        case Expr::Kind::Call:
            if (e.builtin != Builtin::None) return EvalBuiltin(e);
            return EvalMacroValue(e);
        case Expr::Kind::Member:
            return EvalMember(e);
        case Expr::Kind::Index:
            return EvalIndex(e);
        case Expr::Kind::Color:
            return EvalColor(e);
        case Expr::Kind::Block:
            return EvalBlock(*e.extra->block);
        case Expr::Kind::ArrayDecl:
            return EvalArrayDecl(e);
        case Expr::Kind::List:
            Fail(e.loc,
                 "a '{ ... }' list is only allowed in an array "
                 "initialiser");
        case Expr::Kind::Directives:
            return EvalDirectivesValue(e);
    }
    Fail(e.loc, "internal error: unknown expression");
}

Value Evaluator::EvalUnary(const Expr& e) {
    Value a = Eval(*e.args[0]);
    if (!a.IsNumeric())
        Fail(e.loc, "operator '" + PunctText(e.op) + "' needs a number, got " + KindName(a.kind));
    if (e.op == '-') {
        for (int i = 0; i < a.n; ++i) a.num[i] = -a.num[i];
    } else if (e.op == '!') {
        if (a.kind != ValueKind::Float)
            Fail(e.loc, std::string("operator '!' needs a float, got ") + KindName(a.kind));
        a.num[0] = IsTrue(a.num[0]) ? 0 : 1;
    }
    return a;
}

Value Evaluator::EvalBinary(const Expr& e) {
    const std::uint16_t op = e.op;
    constexpr std::uint16_t kLe = PunctCode("<="), kGe = PunctCode(">="), kNe = PunctCode("!=");
    if (op == '&' || op == '|') {
        // POV-Ray evaluates both sides; so do we (side effects like rand() count).
        double a = EvalFloat(*e.args[0]);
        double b = EvalFloat(*e.args[1]);
        return Value::Float(op == '&' ? (IsTrue(a) && IsTrue(b)) : (IsTrue(a) || IsTrue(b)));
    }
    if (e.args[0]->kind == Expr::Kind::Call || e.args[1]->kind == Expr::Kind::Call)
        CheckMacroSplice(e);
    Value a = Eval(*e.args[0]);
    Value b = Eval(*e.args[1]);
    const bool comparison =
        op == '<' || op == kLe || op == '>' || op == kGe || op == '=' || op == kNe;
    if (comparison && a.kind == ValueKind::String) {
        // POV-Ray 3.7 compares strings byte by byte, case-sensitively (strcmp).
        if (b.kind != ValueKind::String)
            Fail(e.loc, "comparison '" + PunctText(e.op) + "' of a string needs a string, got " +
                            KindName(b.kind));
        const int c = a.Str().compare(b.Str());
        bool r = op == '<'   ? c < 0
                 : op == kLe ? c <= 0
                 : op == '>' ? c > 0
                 : op == kGe ? c >= 0
                 : op == '=' ? c == 0
                             : c != 0;
        return Value::Float(r ? 1 : 0);
    }
    if (!a.IsNumeric() || !b.IsNumeric()) {
        const Value& bad = a.IsNumeric() ? b : a;
        Fail(e.loc, "operator '" + PunctText(e.op) + "' needs numbers, got " + KindName(bad.kind));
    }
    if (comparison) {
        if (a.kind != ValueKind::Float || b.kind != ValueKind::Float)
            Fail(e.loc, "comparison '" + PunctText(e.op) + "' needs floats, got " +
                            KindName(a.kind == ValueKind::Float ? b.kind : a.kind));
        double x = a.num[0], y = b.num[0];
        // As POV-Ray: `=` within 1e-10, `<=`/`>=` with the same tolerance, `<`/`>`
        // exact.
        bool r = op == '<'   ? x < y
                 : op == kLe ? x <= y + kEpsilon
                 : op == '>' ? x > y
                 : op == kGe ? x >= y - kEpsilon
                 : op == '=' ? std::fabs(x - y) < kEpsilon
                             : !(std::fabs(x - y) < kEpsilon);
        return Value::Float(r ? 1 : 0);
    }
    if (a.kind == ValueKind::Float && b.kind == ValueKind::Float) {
        double x = a.num[0], y = b.num[0];
        switch (op) {
            case '+':
                return Value::Float(x + y);
            case '-':
                return Value::Float(x - y);
            case '*':
                return Value::Float(x * y);
            default:
                if (y == 0) {
                    Warn(e.loc, "division by zero");
                    return Value::Float(kDivisionByZero);
                }
                return Value::Float(x / y);
        }
    }
    int n = std::max(a.n, b.n);
    ValueKind kind = (a.kind == ValueKind::Color || b.kind == ValueKind::Color) ? ValueKind::Color
                     : n > 1                                                    ? ValueKind::Vector
                                                                                : ValueKind::Float;
    if (kind == ValueKind::Color) n = 5;
    double x[5], y[5];
    Promote(a, n, x);
    Promote(b, n, y);
    Value r;
    r.kind = kind;
    r.n = n;
    for (int i = 0; i < n; ++i) {
        switch (op) {
            case '+':
                r.num[i] = x[i] + y[i];
                break;
            case '-':
                r.num[i] = x[i] - y[i];
                break;
            case '*':
                r.num[i] = x[i] * y[i];
                break;
            case '/':
                if (y[i] == 0) Warn(e.loc, "division by zero");
                r.num[i] = y[i] == 0 ? kDivisionByZero : x[i] / y[i];
                break;
        }
    }
    return r;
}

Value Evaluator::EvalVector(const Expr& e) {
    std::size_t n = e.args.size();
    if (n > 5) {
        // A long vector is only meaningful to `matrix`; it becomes a list of floats.
        auto arr = std::make_shared<ArrayValue>();
        arr->isList = true;
        arr->dims.push_back(static_cast<std::int64_t>(n));
        for (const ExprPtr& a : e.args) arr->elems.push_back(Value::Float(EvalFloat(*a)));
        Value v;
        v.kind = ValueKind::Array;
        v.ref = std::move(arr);
        return v;
    }
    double c[5];
    bool spliced = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (e.args[i]->kind == Expr::Kind::Directives ||
            (e.args[i]->kind == Expr::Kind::Call && e.args[i]->builtin == Builtin::None)) {
            spliced = true;
            break;
        }
        Value a = Eval(*e.args[i]);
        if (a.kind != ValueKind::Float)
            Fail(e.args[i]->loc,
                 std::string("vector components must be floats, got ") + KindName(a.kind));
        c[i] = a.num[0];
    }
    if (spliced) return EvalSplicedVector(e);
    if (n == 1) return Value::Float(c[0]);
    return Value::Vector(static_cast<int>(n), c);
}

Value Evaluator::EvalMember(const Expr& e) {
    Value a = Eval(*e.args[0]);
    const std::string& m = Name(e.sym);
    if (m == "gray") {
        // POV-Ray 3.7's luminance weights (GREY_SCALE in its colour code).
        if (a.kind != ValueKind::Vector && a.kind != ValueKind::Color)
            Fail(e.loc, "'." + m + "' needs a colour, got " + KindName(a.kind));
        double c[3];
        Promote(a, 3, c);
        return Value::Float(scene::Greyscale(c[0], c[1], c[2]));
    }
    int idx = MemberIndex(m);
    if (idx < 0) Fail(e.loc, "unknown component '." + m + "'");
    if (a.kind != ValueKind::Vector && a.kind != ValueKind::Color)
        Fail(e.loc, "'." + m + "' needs a vector or colour, got " + KindName(a.kind));
    if (idx >= a.n)
        Fail(e.loc, "a " + std::to_string(a.n) + "-component vector has no '." + m + "' component");
    return Value::Float(a.num[idx]);
}

Value Evaluator::EvalIndex(const Expr& e) {
    // A[i][j] indexes a 2-D array, or an element of an array of arrays.
    Value cur = Eval(*e.args[0]);
    const std::string& name = Name(e.args[0]->sym);
    std::size_t next = 1;
    while (next < e.args.size()) {
        if (cur.kind != ValueKind::Array)
            Fail(e.loc, "'" + name + "' is " + KindName(cur.kind) + ", not an array");
        std::shared_ptr<ArrayValue> arr = cur.Arr();
        std::size_t nIdx = arr->dims.size();
        if (e.args.size() - next < nIdx)
            Fail(e.loc, "array '" + name + "' has " + std::to_string(nIdx) + " dimension(s), " +
                            std::to_string(e.args.size() - next) + " index(es) given");
        std::int64_t flat = 0;
        for (std::size_t d = 0; d < nIdx; ++d) {
            const Expr& ixExpr = *e.args[next + d];
            double f = EvalFloat(ixExpr);
            std::int64_t ix = std::isfinite(f)
                                  ? static_cast<std::int64_t>(std::max(-1.0, std::min(f, 9e18)))
                                  : -1;
            if (ix < 0 || ix >= arr->dims[d])
                Fail(ixExpr.loc, "array index " + std::to_string(ix) + " out of range 0.." +
                                     std::to_string(arr->dims[d] - 1));
            flat = flat * arr->dims[d] + ix;
        }
        next += nIdx;
        const Value& el = arr->elems[static_cast<std::size_t>(flat)];
        if (el.kind == ValueKind::None)
            Fail(e.loc, "array element of '" + name + "' is used before it is initialised");
        cur = el;
    }
    return cur;
}

Value Evaluator::EvalDirectivesValue(const Expr& e) {
    std::vector<Value> values = EvalDirectives(e);
    if (values.size() != 1)
        Fail(e.loc, "the directives here produce " + std::to_string(values.size()) +
                        " values where one value is expected (only a vector's "
                        "components can come several at a time)");
    return std::move(values[0]);
}

namespace {
int Precedence(std::uint16_t op) {
    if (op == '*' || op == '/') return 3;
    if (op == '+' || op == '-') return 2;
    return 1;  // comparisons, & and |
}
}  // namespace

// POV-Ray pastes a macro's tokens into the expression that calls it, so with
// `#macro Sum(A, B) A + B #end`, `2 * Sum(1, 2)` is `2 * 1 + 2` (4) there; nsc evaluates the
// macro to a value first (6). Where the two readings differ (the body is a bare operator
// expression binding looser than the operator around the call), the user is warned once per
// place.
void Evaluator::CheckMacroSplice(const Expr& e) {
    for (int side = 0; side < 2; ++side) {
        const Expr& call = *e.args[static_cast<std::size_t>(side)];
        if (call.kind != Expr::Kind::Call || call.builtin != Builtin::None) continue;
        Value* mv = Lookup(call.sym);
        if (!mv || mv->kind != ValueKind::Macro) continue;
        const Item& macro = *std::get<const Item*>(mv->ref);
        if (macro.body.size() != 1 || macro.body[0]->kind != Item::Kind::Expr) continue;
        const Expr& body = *macro.body[0]->expr;
        if (body.kind != Expr::Kind::Binary || body.parens) continue;
        int inner = Precedence(body.op), outer = Precedence(e.op);
        // On the right of the operator an equal precedence also differs (left to right).
        bool differs = side == 0 ? inner < outer : inner <= outer;
        if (!differs) continue;
        std::string key = "splice:" + std::to_string(call.loc.file) + ":" +
                          std::to_string(call.loc.line) + ":" + std::to_string(call.loc.column);
        if (!FirstTime(key)) continue;
        Warn(call.loc, "macro '" + Name(call.sym) + "' is a bare '" + PunctText(body.op) +
                           "' expression used as an operand of '" + PunctText(e.op) +
                           "': nsc uses its value, POV-Ray pastes its tokens and groups "
                           "them differently (write parentheses in the macro body)");
    }
}

std::vector<Value> Evaluator::EvalDirectives(const Expr& e) {
    std::vector<Elem> elems;
    Expand(e.extra->items, &elems);  // a #break here has nothing to leave: the values stand
    std::vector<Value> values;
    for (Elem& el : elems) {
        if (el.isKeyword)
            Fail(el.loc, "unexpected keyword '" + Name(el.sym) + "' inside an expression");
        if (el.value.kind != ValueKind::None && el.value.kind != ValueKind::Ignored)
            values.push_back(std::move(el.value));
    }
    return values;
}

// A vector with directives or macro calls among its components: `<#for (I, 1, 3) I, #end 0>`,
// `<XY(), 0>` with `#macro XY() 1, 2 #end`. Each may give any number of components, as the
// tokens they stand for would in POV-Ray.
Value Evaluator::EvalSplicedVector(const Expr& e) {
    std::vector<std::pair<Value, SourceLoc>> comps;
    for (const ExprPtr& a : e.args) {
        if (a->kind == Expr::Kind::Directives) {
            for (Value& v : EvalDirectives(*a)) comps.emplace_back(std::move(v), a->loc);
        } else if (a->kind == Expr::Kind::Call && a->builtin == Builtin::None) {
            std::vector<Elem> elems;
            CallMacro(*a, &elems);
            for (Elem& el : elems) {
                if (el.isKeyword)
                    Fail(el.loc, "macro '" + Name(a->sym) +
                                     "' used in a vector produced the "
                                     "keyword '" +
                                     Name(el.sym) + "'");
                if (el.value.kind != ValueKind::None)
                    comps.emplace_back(std::move(el.value), a->loc);
            }
        } else {
            comps.emplace_back(Eval(*a), a->loc);
        }
    }
    for (auto& [v, loc] : comps)
        if (v.kind != ValueKind::Float)
            Fail(loc, std::string("vector components must be floats, got ") + KindName(v.kind));
    if (comps.empty()) Fail(e.loc, "the vector has no components");
    if (comps.size() > 5) {
        auto arr = std::make_shared<ArrayValue>();
        arr->isList = true;
        arr->dims.push_back(static_cast<std::int64_t>(comps.size()));
        for (auto& c : comps) arr->elems.push_back(std::move(c.first));
        Value v;
        v.kind = ValueKind::Array;
        v.ref = std::move(arr);
        return v;
    }
    double c[5];
    for (std::size_t i = 0; i < comps.size(); ++i) c[i] = comps[i].first.num[0];
    if (comps.size() == 1) return Value::Float(c[0]);
    return Value::Vector(static_cast<int>(comps.size()), c);
}

bool Evaluator::Define(const std::string& name, const std::string& valueText) {
    int file = sources_.Add("<-D " + name + ">", "", valueText, SourceLoc{});
    Tokens tokens = Tokenize(sources_.File(file).text, file);
    int before = diags_.ErrorCount();
    ExprPtr e = ParseExpression(tokens.list, names_, diags_);
    if (!e || diags_.ErrorCount() > before) return false;
    if (name.empty() || IsReservedWord(name)) {
        diags_.Error(SourceLoc{}, "-D: '" + name + "' is not a valid identifier");
        return false;
    }
    try {
        Value v = Eval(*e);
        if (!v.IsNumeric() && v.kind != ValueKind::String)
            Fail(e->loc, "-D " + name + ": the value must be a float, vector or string");
        scopes_.front().vars[names_.Intern(name)] = std::move(v);
    } catch (const EvalAbort&) {
        return false;
    }
    programs_.push_back(std::make_unique<Program>());
    programs_.back()->items.clear();
    keepAlive_.push_back(std::move(e));
    return true;
}

}  // namespace nsc::lang
