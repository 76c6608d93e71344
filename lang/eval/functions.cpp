// function { }: declaring a function compiles it (lang/functions/); calling one runs its
// program on the interpreter the renderer runs too (renderer/function/vm.h).
#include <cmath>

#include "lang/eval/evaluator.h"
#include "lang/functions/function_compiler.h"
#include "renderer/function/vm.h"

namespace nsc::lang {

Value Evaluator::FunctionValue(const Item& definition, const std::string& name) {
    const Item& body = *definition.body.front();
    const bool keptAsMacro =
        body.kind != Item::Kind::Expr ||
        (body.expr->kind == Expr::Kind::Call && body.expr->builtin == Builtin::TransformPoint);
    Value v;
    if (keptAsMacro) {
        // A body that did not parse reports its errors when it is called; a transform
        // function gives a vector, which function programs do not.
        v.kind = ValueKind::Macro;
        v.ref = &definition;
        return v;
    }
    v.kind = ValueKind::Function;
    v.ref = CompileFunction(*this, definition, name);
    return v;
}

Value Evaluator::CallFunction(const Expr& call, const scene::FunctionProgram& program) {
    if (!program.unavailable.empty()) Fail(call.loc, program.unavailable);
    const int n = static_cast<int>(call.args.size());
    if (n != program.parameterCount)
        Fail(call.loc, "function '" + Name(call.sym) + "' takes " +
                           std::to_string(program.parameterCount) + " argument(s), " +
                           std::to_string(n) + " given");
    std::vector<double> args;
    args.reserve(static_cast<std::size_t>(n));
    for (const ExprPtr& a : call.args) args.push_back(EvalFloat(*a));
    function::Context context;
    context.noiseGenerator = scene_.settings.noiseGenerator;
    return Value::Float(function::Run(program, args.data(), context));
}

}  // namespace nsc::lang
