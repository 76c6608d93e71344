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
    if (body.expr->kind == Expr::Kind::Block) {
        const Item& block = *body.expr->extra->block;
        v.ref = Name(block.sym) == "pigment" ? PigmentFunction(block, name)
                                             : PatternFunction(block, name);
        return v;
    }
    v.ref = CompileFunction(*this, definition, name);
    return v;
}

// function { pattern { ... } }: x, y, z to the pattern's value (0 for a pattern nsc lacks).
std::shared_ptr<const scene::FunctionProgram> Evaluator::PatternFunction(const Item& block,
                                                                         const std::string& name) {
    using Op = scene::FunctionProgram::Op;
    std::vector<Elem> elems;
    {
        // Its blocks are a pattern's (an `object { }` there is the object pattern).
        struct Restore {
            BlockClass& of;
            BlockClass value;
            ~Restore() { of = value; }
        } restore{mapEntryOf_, mapEntryOf_};
        mapEntryOf_ = BlockClass::PigmentPattern;
        Expand(block.body, &elems);
    }
    std::string unevaluated;
    scene::Pattern pattern = BuildPattern(elems, block.loc, &unevaluated);
    auto program = std::make_shared<scene::FunctionProgram>();
    program->name = name;
    program->parameterCount = 3;
    if (!unevaluated.empty()) {
        program->unevaluated = unevaluated;
        program->constants.push_back(0.0);
        program->code.push_back({Op::Constant, 0, 0});
        program->maxStack = 1;
        return program;
    }
    // pigment_pattern { } reads a pigment, which the renderer's evaluator computes.
    program->readsPigments = pattern.kind == scene::Pattern::Kind::PigmentPattern;
    program->patterns.push_back(std::make_shared<const scene::Pattern>(pattern));
    for (int i = 0; i < 3; ++i) program->code.push_back({Op::Parameter, i, 0});
    program->code.push_back({Op::Pattern, 0, 0});
    program->maxStack = 3;
    return program;
}

// function { pigment { ... } }: x, y, z to the pigment's colour, which the renderer computes
// (SceneQueries::EvalPigment) when the function is called.
std::shared_ptr<const scene::FunctionProgram> Evaluator::PigmentFunction(const Item& block,
                                                                         const std::string& name) {
    const Value pigment = EvalBlock(block);
    if (pigment.kind != ValueKind::Pigment)
        Fail(block.loc, "function { pigment { } }: the block gives no pigment");
    auto program = std::make_shared<scene::FunctionProgram>();
    program->name = name;
    program->parameterCount = 3;
    program->pigment = std::get<std::shared_ptr<const scene::Pigment>>(pigment.ref);
    return program;
}

Value Evaluator::CallPigmentFunction(const Expr& call, const scene::FunctionProgram& program) {
    glm::dvec3 point;
    for (int i = 0; i < 3; ++i) point[i] = EvalFloat(*call.args[static_cast<std::size_t>(i)]);
    scene::Pigment pigment = *program.pigment;
    if (pigment.pattern.noiseGenerator == 0)
        pigment.pattern.noiseGenerator = scene_.settings.noiseGenerator;
    const scene::Color c = Queries(call.loc, "a pigment function").EvalPigment(pigment, point);
    const double components[5] = {c.r, c.g, c.b, c.filter, c.transmit};
    return Value::Color(components);
}

Value Evaluator::CallFunction(const Expr& call, const scene::FunctionProgram& program) {
    if (!program.unevaluated.empty())
        Unsupported(call.loc, program.unevaluated + "{function}",
                    program.unevaluated + " is not evaluated by nsc yet: function '" +
                        Name(call.sym) + "' gives 0");
    const int n = static_cast<int>(call.args.size());
    if (n != program.parameterCount)
        Fail(call.loc, "function '" + Name(call.sym) + "' takes " +
                           std::to_string(program.parameterCount) + " argument(s), " +
                           std::to_string(n) + " given");
    std::vector<double> args;
    args.reserve(static_cast<std::size_t>(n));
    if (program.pigment) return CallPigmentFunction(call, program);
    for (const ExprPtr& a : call.args) args.push_back(EvalFloat(*a));
    // The renderer's pigment evaluator registers itself when its scene queries are made.
    if (program.readsPigments) Queries(call.loc, "a function that reads a pigment function");
    function::Context context;
    context.noiseGenerator = scene_.settings.noiseGenerator;
    return Value::Float(function::Run(program, args.data(), context));
}

}  // namespace nsc::lang
