#include "lang/functions/function_compiler.h"

#include <algorithm>

#include "lang/eval/evaluator.h"
#include "lang/syntax/lexer.h"
#include "renderer/function/internal_functions.h"

namespace nsc::lang {

using scene::FunctionProgram;
using scene::MathFunction;
using Op = FunctionProgram::Op;

namespace {

// A function may call functions nested this deep (a chain of declarations, each calling the
// one before): deep enough for any real scene, and the interpreter's native stack stays small.
constexpr int kMaxCallDepth = 200;

struct MathRow {
    Builtin builtin;
    MathFunction function;
    int minArgs, maxArgs;
};

// The built-ins POV-Ray's function syntax has, with the arguments each takes.
constexpr MathRow kMathRows[] = {
    {Builtin::Abs, MathFunction::Abs, 1, 1},
    {Builtin::Acos, MathFunction::Acos, 1, 1},
    {Builtin::Acosh, MathFunction::Acosh, 1, 1},
    {Builtin::Asin, MathFunction::Asin, 1, 1},
    {Builtin::Asinh, MathFunction::Asinh, 1, 1},
    {Builtin::Atan, MathFunction::Atan, 1, 1},
    {Builtin::Atan2, MathFunction::Atan2, 2, 2},
    {Builtin::Atanh, MathFunction::Atanh, 1, 1},
    {Builtin::Ceil, MathFunction::Ceil, 1, 1},
    {Builtin::Cos, MathFunction::Cos, 1, 1},
    {Builtin::Cosh, MathFunction::Cosh, 1, 1},
    {Builtin::Degrees, MathFunction::Degrees, 1, 1},
    {Builtin::Div, MathFunction::Div, 2, 2},
    {Builtin::Exp, MathFunction::Exp, 1, 1},
    {Builtin::Floor, MathFunction::Floor, 1, 1},
    {Builtin::Int, MathFunction::Int, 1, 1},
    {Builtin::Ln, MathFunction::Ln, 1, 1},
    {Builtin::Log, MathFunction::Log, 1, 1},
    {Builtin::Max, MathFunction::Max, 1, 256},
    {Builtin::Min, MathFunction::Min, 1, 256},
    {Builtin::Mod, MathFunction::Mod, 2, 2},
    {Builtin::Pow, MathFunction::Pow, 2, 2},
    {Builtin::Radians, MathFunction::Radians, 1, 1},
    {Builtin::Select, MathFunction::Select, 3, 4},
    {Builtin::Sin, MathFunction::Sin, 1, 1},
    {Builtin::Sinh, MathFunction::Sinh, 1, 1},
    {Builtin::Sqr, MathFunction::Sqr, 1, 1},
    {Builtin::Sqrt, MathFunction::Sqrt, 1, 1},
    {Builtin::Tan, MathFunction::Tan, 1, 1},
    {Builtin::Tanh, MathFunction::Tanh, 1, 1},
};

const MathRow* FindMathRow(Builtin b) {
    for (const MathRow& row : kMathRows)
        if (row.builtin == b) return &row;
    return nullptr;
}

class Compiler {
  public:
    Compiler(Evaluator& evaluator, const Item& definition, const std::string& name)
        : ev_(evaluator), params_(definition.extra->params) {
        program_.name = name;
        program_.parameterCount = static_cast<int>(params_.size());
    }

    std::shared_ptr<const FunctionProgram> Compile(const Expr& body) {
        if (const int internal = InternalNumber(body); internal >= 0) {
            CompileInternalBody(body, internal);
        } else {
            Emit(body);
        }
        return std::make_shared<const FunctionProgram>(std::move(program_));
    }

  private:
    // `internal(N)` alone: the function is internal function N, with its own parameters.
    int InternalNumber(const Expr& body) {
        if (body.kind != Expr::Kind::Call || body.builtin != Builtin::None ||
            ev_.Name(body.sym) != "internal")
            return -1;
        if (body.args.size() != 1) ev_.Fail(body.loc, "internal() takes one number");
        double n = ev_.EvalFloat(*body.args[0]);
        if (!(n >= 0 && n < 1000) || n != static_cast<int>(n))
            ev_.Fail(body.args[0]->loc,
                     "internal(" + std::to_string(n) + "): no internal function has that number");
        return static_cast<int>(n);
    }

    void CompileInternalBody(const Expr& body, int number) {
        const function::InternalFunction* f = function::FindInternalFunction(number);
        if (!f)
            ev_.Fail(body.loc, "internal(" + std::to_string(number) +
                                   "): POV-Ray 3.7 has no internal function of that number");
        program_.parameterCount = f->parameterCount;
        if (f->remembersFirstCall) program_.firstCall = std::make_shared<scene::FirstCallMemory>();
        for (int i = 0; i < f->parameterCount; ++i) Push(Op::Parameter, i);
        Pop(f->parameterCount);
        Push(Op::Internal, number, f->parameterCount);
    }

    void Push(Op op, int a = 0, int b = 0) {
        program_.code.push_back({op, a, b});
        if (op == Op::Constant || op == Op::Parameter) Grow(1);
        if (op == Op::Math || op == Op::Internal || op == Op::Call || op == Op::PigmentMember)
            Grow(1);
    }
    void Grow(int n) {
        height_ += n;
        program_.maxStack = std::max(program_.maxStack, height_);
    }
    void Pop(int n) { height_ -= n; }

    void Constant(double value) {
        program_.constants.push_back(value);
        Push(Op::Constant, static_cast<int>(program_.constants.size() - 1));
    }

    int ParameterIndex(Sym s) const {
        for (std::size_t i = 0; i < params_.size(); ++i)
            if (params_[i] == s) return static_cast<int>(i);
        return -1;
    }

    // Emits code that leaves the value of `e` on the stack.
    void Emit(const Expr& e) {
        switch (e.kind) {
            case Expr::Kind::Number:
                Constant(e.number);
                return;
            case Expr::Kind::Ident:
                EmitIdentifier(e);
                return;
            case Expr::Kind::Member:
                if (!e.args.empty() && e.args[0] && e.args[0]->kind == Expr::Kind::Call &&
                    e.args[0]->builtin == Builtin::None) {
                    EmitCallMember(e);
                    return;
                }
                // POV-Ray 3.7 refuses V.x in a function body too ("Expected 'operand'").
                ev_.Fail(e.loc,
                         "a function body cannot take a vector's component; declare "
                         "it as a float first ('#declare Vy = V.y;')");
            case Expr::Kind::Unary:
                EmitUnary(e);
                return;
            case Expr::Kind::Binary:
                EmitBinary(e);
                return;
            case Expr::Kind::Ternary: {
                Emit(*e.args[0]);
                Pop(1);
                const std::size_t toElse = program_.code.size();
                Push(Op::JumpIfFalse);
                Emit(*e.args[1]);
                Pop(1);
                const std::size_t toEnd = program_.code.size();
                Push(Op::Jump);
                program_.code[toElse].a = static_cast<int>(program_.code.size());
                Emit(*e.args[2]);
                program_.code[toEnd].a = static_cast<int>(program_.code.size());
                return;
            }
            case Expr::Kind::Call:
                if (e.builtin != Builtin::None) {
                    EmitBuiltin(e);
                } else {
                    EmitCall(e);
                }
                return;
            default:
                ev_.Fail(e.loc,
                         "this is not allowed in a function body (only numbers, "
                         "parameters, operators, math functions and function calls are)");
        }
    }

    void EmitIdentifier(const Expr& e) {
        if (const int p = ParameterIndex(e.sym); p >= 0) {
            Push(Op::Parameter, p);
            return;
        }
        Value v = ev_.Eval(e);
        if (v.kind == ValueKind::Function)
            ev_.Fail(e.loc, "function '" + ev_.Name(e.sym) + "' used without its arguments");
        if (v.kind != ValueKind::Float)
            ev_.Fail(e.loc,
                     "'" + ev_.Name(e.sym) + "' is " + KindName(v.kind) +
                         "; a function body takes floats (declare a component as a float first)");
        Constant(v.num[0]);
    }

    void EmitUnary(const Expr& e) {
        Emit(*e.args[0]);
        if (e.op == '-') Push(Op::Negate);
        if (e.op == '!') Push(Op::Not);
    }

    void EmitBinary(const Expr& e) {
        Emit(*e.args[0]);
        Emit(*e.args[1]);
        Pop(1);
        switch (e.op) {
            case '+':
                return Push(Op::Add);
            case '-':
                return Push(Op::Subtract);
            case '*':
                return Push(Op::Multiply);
            case '/':
                return Push(Op::Divide);
            case '<':
                return Push(Op::Less);
            case '>':
                return Push(Op::Greater);
            case '=':
                return Push(Op::Equal);
            case '&':
                return Push(Op::And);
            case '|':
                return Push(Op::Or);
            case PunctCode("<="):
                return Push(Op::LessEqual);
            case PunctCode(">="):
                return Push(Op::GreaterEqual);
            case PunctCode("!="):
                return Push(Op::NotEqual);
            default:
                ev_.Fail(e.loc, "this operator is not allowed in a function body");
        }
    }

    void EmitBuiltin(const Expr& e) {
        const MathRow* row = FindMathRow(e.builtin);
        if (!row) {
            // A constant (pi, clock, image_width, true ...) is read now; anything else (vector
            // and string built-ins, rand) is not function syntax.
            if (e.args.empty()) {
                Value v = ev_.Eval(e);
                if (v.kind == ValueKind::Float) {
                    Constant(v.num[0]);
                    return;
                }
            }
            ev_.Fail(e.loc, "'" + ev_.Name(e.sym) + "' is not available in a function body");
        }
        const int n = static_cast<int>(e.args.size());
        if (n < row->minArgs || n > row->maxArgs)
            ev_.Fail(e.loc, "'" + ev_.Name(e.sym) + "' takes " + std::to_string(row->minArgs) +
                                (row->maxArgs > row->minArgs ? " or more" : "") + " arguments");
        for (const ExprPtr& a : e.args) Emit(*a);
        Pop(n);
        Push(Op::Math, static_cast<int>(row->function), n);
    }

    // The function a call in a body names, checked: declared, a function, not a parameter.
    // With `vectorValued` (F(...).x), a function whose value is a vector and that nsc does not
    // compile (a transform function, kept as a macro; a spline function) gives null.
    std::shared_ptr<const FunctionProgram> Callee(const Expr& e, bool vectorValued) {
        const std::string& name = ev_.Name(e.sym);
        if (name == "internal") ev_.Fail(e.loc, "internal(N) must be the whole body of a function");
        if ((name == "sum" || name == "prod") && !ev_.LookupForFunction(e.sym))
            ev_.Fail(e.loc,
                     "POV-Ray's " + name +
                         "(I, FROM, TO, EXPR) in a function body is not supported by nsc yet");
        if (ParameterIndex(e.sym) >= 0)
            ev_.Fail(e.loc, "'" + name + "' is a parameter of this function, not a function");
        const Value* v = ev_.LookupForFunction(e.sym);
        if (!v) ev_.Fail(e.loc, "undefined function '" + name + "'");
        if (vectorValued && (v->kind == ValueKind::Macro || v->kind == ValueKind::Spline))
            return nullptr;
        if (v->kind != ValueKind::Function)
            ev_.Fail(e.loc, "'" + name + "' is " + KindName(v->kind) +
                                ", not a function a function body can call");
        return std::get<std::shared_ptr<const FunctionProgram>>(v->ref);
    }

    // Emits the arguments of a call to `callee` and returns its index among the callees.
    int EmitArguments(const Expr& e, const std::shared_ptr<const FunctionProgram>& callee) {
        const std::string& name = ev_.Name(e.sym);
        const int n = static_cast<int>(e.args.size());
        if (program_.unevaluated.empty()) program_.unevaluated = callee->unevaluated;
        program_.readsPigments = program_.readsPigments || callee->readsPigments;
        if (n != callee->parameterCount)
            ev_.Fail(e.loc, "function '" + name + "' takes " +
                                std::to_string(callee->parameterCount) + " argument(s), " +
                                std::to_string(n) + " given");
        if (callee->depth + 1 > kMaxCallDepth)
            ev_.Fail(e.loc, "functions calling functions nested deeper than " +
                                std::to_string(kMaxCallDepth));
        for (const ExprPtr& a : e.args) Emit(*a);
        Pop(n);
        std::size_t index = 0;
        while (index < program_.callees.size() && program_.callees[index] != callee) ++index;
        if (index == program_.callees.size()) program_.callees.push_back(callee);
        program_.depth = std::max(program_.depth, callee->depth + 1);
        return static_cast<int>(index);
    }

    void EmitCall(const Expr& e) {
        auto callee = Callee(e, false);
        const std::string& name = ev_.Name(e.sym);
        if (callee->pigment)
            ev_.Fail(e.loc, "'" + name +
                                "' is a pigment function, whose value is a colour: take one of "
                                "its components ('" +
                                name + "(x, y, z).red', .gray, ...)");
        Push(Op::Call, EmitArguments(e, callee));
    }

    // F(...).m: a component of a function whose value is a colour or a vector.
    void EmitCallMember(const Expr& e) {
        const Expr& call = *e.args[0];
        auto callee = Callee(call, true);
        if (!callee) {
            // A transform or spline function's component: POV-Ray computes it; nsc does not yet,
            // and says so where the program runs (FunctionProgram::unevaluated).
            if (program_.unevaluated.empty())
                program_.unevaluated = "a component of a function call ('F(x,y,z).x')";
            Constant(0.0);
            return;
        }
        if (!callee->pigment)
            ev_.Fail(e.loc, "'" + ev_.Name(call.sym) +
                                "' gives a float, which has no components ('." + ev_.Name(e.sym) +
                                "')");
        const int member = PigmentMemberOf(ev_.Name(e.sym));
        if (member < 0)
            ev_.Fail(e.loc, "'." + ev_.Name(e.sym) +
                                "' is not a component of a colour: take x, y, z, t, u, v, red, "
                                "green, blue, filter, transmit, gray or hf");
        Push(Op::PigmentMember, EmitArguments(call, callee), member);
        program_.readsPigments = true;
    }

    static int PigmentMemberOf(const std::string& m) {
        using Member = FunctionProgram::PigmentMember;
        static const std::pair<const char*, Member> kMembers[] = {{"x", Member::Red},
                                                                  {"u", Member::Red},
                                                                  {"red", Member::Red},
                                                                  {"y", Member::Green},
                                                                  {"v", Member::Green},
                                                                  {"green", Member::Green},
                                                                  {"z", Member::Blue},
                                                                  {"blue", Member::Blue},
                                                                  {"t", Member::Filter},
                                                                  {"filter", Member::Filter},
                                                                  {"transmit", Member::Transmit},
                                                                  {"gray", Member::Gray},
                                                                  {"grey", Member::Gray},
                                                                  {"hf", Member::Hf}};
        for (const auto& [name, member] : kMembers)
            if (m == name) return static_cast<int>(member);
        return -1;
    }

    Evaluator& ev_;
    const std::vector<Sym>& params_;
    FunctionProgram program_;
    int height_ = 0;  ///< operands on the stack at this point of the code
};

}  // namespace

std::shared_ptr<const FunctionProgram> CompileFunction(Evaluator& evaluator, const Item& definition,
                                                       const std::string& name) {
    return Compiler(evaluator, definition, name).Compile(*definition.body.front()->expr);
}

}  // namespace nsc::lang
