// User functions as data: `function { ... }` compiled to a program for a small stack machine.
//
// Design note. POV-Ray compiles every function once, when it is declared, into code for its
// own virtual machine, and runs that code both while parsing (F(1, 2, 3) in a #declare) and
// while rendering (isosurfaces, function patterns). nsc does the same: the language compiles
// a function body into a FunctionProgram (lang/functions/), and the one interpreter both
// sides run (renderer/function/vm.h) executes it. A program holds everything it needs: its
// constants (identifiers of the scene are read when the function is declared, as POV-Ray
// reads them), the programs it calls (shared, never copied) and the internal functions of
// functions.inc by number. Programs form a DAG: a function can only call functions declared
// before it, so no call cycle exists and `depth` bounds how deep a call can nest.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "renderer/scene/pattern.h"

namespace nsc::scene {

/// The built-in functions a function body may call, as in POV-Ray's function syntax.
// clang-format off
enum class MathFunction : std::uint8_t {
    Abs, Acos, Acosh, Asin, Asinh, Atan, Atan2, Atanh, Ceil, Cos, Cosh, Degrees, Div, Exp, Floor,
    Int, Ln, Log, Max, Min, Mod, Pow, Radians, Select, Sin, Sinh, Sqr, Sqrt, Tan, Tanh,
};
// clang-format on

/// What an internal function keeps from the first call of its program for the calls after, as
/// POV-Ray keeps it with the function (f_ridged_mf's octave weights: see
/// renderer/function/internal/noise_functions.cpp). Every copy of the program shares it, as
/// every copy of a POV-Ray function shares its function's; the first call, from whichever thread,
/// fills it once.
struct FirstCallMemory {
    std::once_flag filled;
    std::array<double, 3> values{};  ///< what the internal function keeps; it says which
};

struct Pigment;  // description.h

struct FunctionProgram {
    enum class Op : std::uint8_t {
        Constant,   ///< push constants[a]
        Parameter,  ///< push argument a
        Add,
        Subtract,
        Multiply,
        Divide,
        Negate,
        Not,  ///< 1 when the operand is 0, else 0
        Less,
        LessEqual,
        Greater,
        GreaterEqual,
        Equal,
        NotEqual,
        And,
        Or,
        Math,      ///< a: MathFunction; pops b arguments (the last on top), pushes the result
        Internal,  ///< a: internal function number (internal(N)); pops b arguments
        Call,      ///< a: index into callees; pops that program's parameterCount arguments
        Pattern,   ///< a: index into patterns; pops z, y, x; pushes the pattern's value
        /// a: index into callees, a pigment function; b: a PigmentMember. Pops z, y, x; pushes
        /// that member of the pigment's colour there (`F(x, y, z).red`).
        PigmentMember,
        JumpIfFalse,  ///< pops; when it is 0 continues at instruction a
        Jump,         ///< continues at instruction a
    };
    /// What `F(x, y, z).m` takes of a pigment function's colour, as POV-Ray's function compiler
    /// reads m: x/u/red, y/v/green, z/blue, t/filter, transmit, gray/grey (its luminance
    /// weights) and hf (MegaPOV's height: (red + green / 255) * 0.996093).
    enum class PigmentMember : std::int32_t { Red, Green, Blue, Filter, Transmit, Gray, Hf };
    struct Instruction {
        Op op = Op::Constant;
        std::int32_t a = 0;
        std::int32_t b = 0;
    };

    std::string name;        ///< for messages: the declared name, or "function"
    int parameterCount = 3;  ///< x, y, z unless the declaration names its own
    std::vector<Instruction> code;
    std::vector<double> constants;
    std::vector<std::shared_ptr<const FunctionProgram>> callees;
    std::vector<std::shared_ptr<const Pattern>> patterns;  ///< of `function { pattern { } }`
    /// Not null: `function { pigment { ... } }`, a function of x, y, z whose value is the
    /// pigment's colour there (no code). The scene calls it (functions.inc's eval_pigment);
    /// a function body cannot, as its values are floats.
    std::shared_ptr<const Pigment> pigment;
    /// It, or a function it calls, reads a pigment function's colour (Op::PigmentMember), which
    /// needs the renderer's pigment evaluator (function::RegisterPigmentColour).
    bool readsPigments = false;
    int maxStack = 0;  ///< the deepest the operand stack gets while it runs
    int depth = 1;     ///< 1 + the deepest callee's depth: how deeply its calls nest
    /// Not empty: a part nsc does not compute yet (a pattern it lacks), named; the program
    /// gives 0 for it, and every use of the function is warned about.
    std::string unevaluated;
    /// The memory of an internal function that keeps something from its first call (POV-Ray's
    /// f_ridged_mf); null for every other program.
    std::shared_ptr<FirstCallMemory> firstCall;
};

}  // namespace nsc::scene
