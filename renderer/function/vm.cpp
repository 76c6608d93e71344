#include "renderer/function/vm.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "renderer/function/internal_functions.h"
#include "renderer/scene/description.h"
#include "renderer/texture/pattern_value.h"

namespace nsc::function {

using scene::FunctionProgram;
using scene::MathFunction;

namespace {

// POV-Ray's int(): toward zero.
double Truncate(double x) {
    return x < 0 ? std::ceil(x) : std::floor(x);
}

// select(a, b, c): b when a < 0, else c; select(a, b, c, d): b, c or d as a is <, =, > 0.
double Select(const double* args, int count) {
    if (args[0] < 0) return args[1];
    if (count == 3) return args[2];
    return args[0] == 0 ? args[2] : args[3];
}

constexpr int kFixedStack = 64;

// Set once, before rendering or parsing starts, by the library that can evaluate pigments.
std::atomic<PigmentColour> registeredPigmentColour{nullptr};

// `pigment`'s colour at `point` (r, g, b, filter, transmit; 0 without a registered
// evaluator), in single precision as POV-Ray's colours are.
void PigmentColourAt(const scene::Pigment& pigment, const glm::dvec3& point, int noiseGenerator,
                     double c[5]) {
    for (int i = 0; i < 5; ++i) c[i] = 0.0;
    if (const PigmentColour evaluate = registeredPigmentColour.load(std::memory_order_acquire))
        evaluate(pigment, point, noiseGenerator, c);
    for (int i = 0; i < 5; ++i) c[i] = static_cast<double>(static_cast<float>(c[i]));
}

// A member of the pigment function `callee`'s colour at `point`.
double PigmentMemberAt(const FunctionProgram& callee, FunctionProgram::PigmentMember member,
                       const glm::dvec3& point, int noiseGenerator) {
    using Member = FunctionProgram::PigmentMember;
    double c[5];
    PigmentColourAt(*callee.pigment, point, noiseGenerator, c);
    switch (member) {
        case Member::Gray:
            return scene::Greyscale(c[0], c[1], c[2]);  // as .gray of a colour in the language
        case Member::Hf:
            return (c[0] + c[1] * (1.0 / 255.0)) * 0.996093;
        default:
            return c[static_cast<int>(member)];
    }
}

// pigment_pattern { P } as a function's pattern: the greyscale of P at the pattern's warped
// point (single precision, not clamped: the frequency wraps it).
double PigmentPatternValue(const scene::Pattern& pattern, const glm::dvec3& point,
                           int noiseGenerator) {
    if (!pattern.pigment) return texture::ShapedValue(pattern, 0.0);
    double c[5];
    PigmentColourAt(*pattern.pigment, texture::PatternSpacePoint(pattern, point), noiseGenerator,
                    c);
    // POV-Ray's greyscale of a colour is itself a single-precision value.
    const double grey = scene::Greyscale(c[0], c[1], c[2]);
    return texture::ShapedValue(pattern, static_cast<double>(static_cast<float>(grey)));
}

}  // namespace

void RegisterPigmentColour(PigmentColour evaluate) {
    registeredPigmentColour.store(evaluate, std::memory_order_release);
}

bool HasPigmentColour() {
    return registeredPigmentColour.load(std::memory_order_acquire) != nullptr;
}

double EvaluateMath(MathFunction function, const double* args, int count) {
    const double a = args[0];
    switch (function) {
        case MathFunction::Abs:
            return std::fabs(a);
        case MathFunction::Acos:
            return std::acos(a);
        case MathFunction::Acosh:
            return std::acosh(a);
        case MathFunction::Asin:
            return std::asin(a);
        case MathFunction::Asinh:
            return std::asinh(a);
        case MathFunction::Atan:
            return std::atan(a);
        case MathFunction::Atan2:
            return std::atan2(a, args[1]);
        case MathFunction::Atanh:
            return std::atanh(a);
        case MathFunction::Ceil:
            return std::ceil(a);
        case MathFunction::Cos:
            return std::cos(a);
        case MathFunction::Cosh:
            return std::cosh(a);
        case MathFunction::Degrees:
            return a * 180.0 / M_PI;  // as the scene language computes them
        case MathFunction::Div:
            return Truncate(a / args[1]);
        case MathFunction::Exp:
            return std::exp(a);
        case MathFunction::Floor:
            return std::floor(a);
        case MathFunction::Int:
            return Truncate(a);
        case MathFunction::Ln:
            return std::log(a);
        case MathFunction::Log:
            return std::log10(a);
        case MathFunction::Max:
            return *std::max_element(args, args + count);
        case MathFunction::Min:
            return *std::min_element(args, args + count);
        case MathFunction::Mod:
            return std::fmod(a, args[1]);
        case MathFunction::Pow:
            return std::pow(a, args[1]);
        case MathFunction::Radians:
            return a * (M_PI / 180.0);
        case MathFunction::Select:
            return Select(args, count);
        case MathFunction::Sin:
            return std::sin(a);
        case MathFunction::Sinh:
            return std::sinh(a);
        case MathFunction::Sqr:
            return a * a;
        case MathFunction::Sqrt:
            return std::sqrt(a);
        case MathFunction::Tan:
            return std::tan(a);
        case MathFunction::Tanh:
            return std::tanh(a);
    }
    return 0;
}

double RunPatternFunction(const FunctionProgram& program, const glm::dvec3& point,
                          int noiseGenerator) {
    const double args[3] = {point.x, point.y, point.z};
    Context context;
    context.noiseGenerator = noiseGenerator;
    return Run(program, args, context);
}

double Run(const FunctionProgram& program, const double* args, const Context& context) {
    double fixed[kFixedStack];
    std::vector<double> grown;
    double* stack = fixed;
    if (program.maxStack > kFixedStack) {
        grown.resize(static_cast<std::size_t>(program.maxStack));
        stack = grown.data();
    }
    int top = 0;  // operands on the stack
    const auto& code = program.code;
    for (std::size_t pc = 0; pc < code.size(); ++pc) {
        const FunctionProgram::Instruction& in = code[pc];
        switch (in.op) {
            case FunctionProgram::Op::Constant:
                stack[top++] = program.constants[static_cast<std::size_t>(in.a)];
                break;
            case FunctionProgram::Op::Parameter:
                stack[top++] = args[in.a];
                break;
            case FunctionProgram::Op::Add:
                --top;
                stack[top - 1] += stack[top];
                break;
            case FunctionProgram::Op::Subtract:
                --top;
                stack[top - 1] -= stack[top];
                break;
            case FunctionProgram::Op::Multiply:
                --top;
                stack[top - 1] *= stack[top];
                break;
            case FunctionProgram::Op::Divide:
                --top;
                stack[top - 1] /= stack[top];
                break;
            case FunctionProgram::Op::Negate:
                stack[top - 1] = -stack[top - 1];
                break;
            case FunctionProgram::Op::Not:
                stack[top - 1] = stack[top - 1] == 0 ? 1 : 0;
                break;
            case FunctionProgram::Op::Less:
                --top;
                stack[top - 1] = stack[top - 1] < stack[top] ? 1 : 0;
                break;
            case FunctionProgram::Op::LessEqual:
                --top;
                stack[top - 1] = stack[top - 1] <= stack[top] ? 1 : 0;
                break;
            case FunctionProgram::Op::Greater:
                --top;
                stack[top - 1] = stack[top - 1] > stack[top] ? 1 : 0;
                break;
            case FunctionProgram::Op::GreaterEqual:
                --top;
                stack[top - 1] = stack[top - 1] >= stack[top] ? 1 : 0;
                break;
            case FunctionProgram::Op::Equal:
                --top;
                stack[top - 1] = stack[top - 1] == stack[top] ? 1 : 0;
                break;
            case FunctionProgram::Op::NotEqual:
                --top;
                stack[top - 1] = stack[top - 1] != stack[top] ? 1 : 0;
                break;
            case FunctionProgram::Op::And:
                --top;
                stack[top - 1] = stack[top - 1] != 0 && stack[top] != 0 ? 1 : 0;
                break;
            case FunctionProgram::Op::Or:
                --top;
                stack[top - 1] = stack[top - 1] != 0 || stack[top] != 0 ? 1 : 0;
                break;
            case FunctionProgram::Op::Math:
                top -= in.b;
                stack[top] = EvaluateMath(static_cast<MathFunction>(in.a), stack + top, in.b);
                ++top;
                break;
            case FunctionProgram::Op::Internal: {
                top -= in.b;
                const InternalFunction* f = FindInternalFunction(in.a);
                // The compiler emits Internal only for functions the table has.
                Context own = context;
                own.firstCall = program.firstCall.get();
                stack[top] = f ? f->evaluate(stack + top, own) : 0.0;
                ++top;
                break;
            }
            case FunctionProgram::Op::Call: {
                const FunctionProgram& callee = *program.callees[static_cast<std::size_t>(in.a)];
                top -= callee.parameterCount;
                stack[top] = Run(callee, stack + top, context);
                ++top;
                break;
            }
            case FunctionProgram::Op::Pattern: {
                top -= 3;
                const glm::dvec3 point(stack[top], stack[top + 1], stack[top + 2]);
                const scene::Pattern& pattern = *program.patterns[static_cast<std::size_t>(in.a)];
                stack[top] = pattern.kind == scene::Pattern::Kind::PigmentPattern
                                 ? PigmentPatternValue(pattern, point, context.noiseGenerator)
                                 : texture::PatternValue(pattern, point, context.noiseGenerator,
                                                         &RunPatternFunction);
                ++top;
                break;
            }
            case FunctionProgram::Op::PigmentMember: {
                top -= 3;
                const glm::dvec3 point(stack[top], stack[top + 1], stack[top + 2]);
                stack[top] = PigmentMemberAt(*program.callees[static_cast<std::size_t>(in.a)],
                                             static_cast<FunctionProgram::PigmentMember>(in.b),
                                             point, context.noiseGenerator);
                ++top;
                break;
            }
            case FunctionProgram::Op::JumpIfFalse:
                --top;
                if (stack[top] == 0) pc = static_cast<std::size_t>(in.a) - 1;
                break;
            case FunctionProgram::Op::Jump:
                pc = static_cast<std::size_t>(in.a) - 1;
                break;
        }
    }
    return top > 0 ? stack[top - 1] : 0.0;
}

}  // namespace nsc::function
