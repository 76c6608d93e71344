// The abstract syntax tree the parser builds and the evaluator walks.
//
// Design note. POV-Ray's scene language mixes statements, object blocks and expressions
// freely (a macro body may be an expression, a list of object modifiers or whole objects), so
// the tree is built from two node types: Expr (values) and Item (anything that can appear in
// a block or at top level: a directive, a keyword, a nested `keyword { ... }` block or an
// expression). Blocks keep their items uninterpreted; the evaluator gives them meaning by
// their keyword. Loops and macros re-run subtrees; source text is never re-read.
// Identifiers are interned to small integers (Sym) so symbol tables hash integers.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/syntax/node_pool.h"

namespace nsc::lang {

using Sym = std::uint32_t;

class Interner {
  public:
    Sym Intern(std::string_view name);
    const std::string& Name(Sym s) const { return names_[s]; }

  private:
    struct Hash {
        using is_transparent = void;
        std::size_t operator()(std::string_view s) const noexcept {
            return std::hash<std::string_view>{}(s);
        }
    };
    std::unordered_map<std::string, Sym, Hash, std::equal_to<>> map_;
    std::deque<std::string> names_;  ///< a deque: Name() references stay valid as names are added
};

struct Item;
struct Expr;
using ExprPtr = std::unique_ptr<Expr>;
using ItemPtr = std::unique_ptr<Item>;
using ItemList = std::vector<ItemPtr>;

/// The keyword of a map entry's block: `[0.5 color Red]` in a color_map is a Block item with
/// this keyword (not a word a scene can write, so no name collides with it).
inline constexpr std::string_view kMapEntry = "[map entry]";

/// Built-in functions and constants, resolved by the parser. Each family is contiguous, ending
/// at its Last* alias: EvalBuiltin dispatches by range. (A table, kept dense.)
// clang-format off
enum class Builtin : std::int16_t {
    None = -1,
    // one or two numbers
    Abs, Sqrt, Sqr, Pow, Exp, Log, Ln, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sinh, Cosh, Tanh,
    Asinh, Acosh, Atanh, Radians, Degrees, Int, Floor, Ceil,
    LastMath = Ceil,
    // several numbers, random streams
    Mod, Div, Min, Max, Select, Bitwise_And, Bitwise_Or, Bitwise_Xor, Rand, Seed,
    LastNumber = Seed,
    // vectors
    Vlength, Vnormalize, Vdot, Vcross, Vrotate, VaxisRotate, Vturbulence,
    TransformPoint,  ///< the body of `function { transform { ... } }`: (block, x, y, z)
    LastVector = TransformPoint,
    // strings
    Str, Vstr, Concat, Chr, Strlen, Substr, Strupr, Strlwr, Val, Asc, Strcmp, Datetime,
    LastString = Datetime,
    // what the scene has
    Defined, DimensionSize, Dimensions, FileExists, Trace, Inside, MinExtent, MaxExtent,
    LastQuery = MaxExtent,
    // constants
    Pi, True, False, On, Off, Yes, No, X, Y, Z, T, U, V, Clock, ClockDelta, ClockOn,
    FrameNumber, InitialFrame, FinalFrame, InitialClock, FinalClock, ImageWidth, ImageHeight,
    Version, Now,
};
// clang-format on

/// Fields only strings, colours, blocks and arrays need, kept out of line so the common nodes
/// (numbers, names, operators) stay small: an Expr is 64 bytes.
struct ExprExtra {
    NSC_POOLED_NODE
    /// Color: 0 = plain colour keyword, 1 rgb, 2 rgbf, 3 rgbt, 4 rgbft, 5..8 the same with
    /// srgb (the red, green and blue are sRGB-encoded); args[0] (may be null)
    /// is the base; mods are (component 0..4, value).
    int colorKind = 0;
    std::vector<std::pair<int, ExprPtr>> mods;
    ItemPtr block;     ///< Block
    ItemList items;    ///< Directives: the directives (and the value after them) run in place
    ExprPtr init;      ///< ArrayDecl
    std::string text;  ///< String: the value
};

struct Expr {
    NSC_POOLED_NODE
    enum class Kind : std::uint8_t {
        Number,
        String,
        Ident,
        Unary,
        Binary,
        Ternary,
        Vector,
        Call,
        Member,
        Index,
        Color,       ///< rgb/rgbf/... or `color ...` with component modifiers
        Block,       ///< `sphere { ... }` and the like used as a value
        ArrayDecl,   ///< array[N]...[M] { initialiser }
        List,        ///< a `{ a, b, ... }` initialiser
        Directives,  ///< directives where a value is expected: `<1, #if (B) 2 #else 3 #end>`
        Function,    ///< an anonymous `function (x) { ... }` (a macro argument): extra->block
    };
    Kind kind = Kind::Number;
    bool parens = false;  ///< written inside ( ): `M((A))` passes A by value
    Builtin builtin = Builtin::None;
    std::uint16_t depth = 1;  ///< height of this subtree (the parser caps it)
    std::uint16_t op = 0;     ///< Unary/Binary: the operator's PunctCode (`'+'`, `'<' | 0x100`)
    Sym sym = 0;              ///< Ident, Call (macro or built-in name), Member (component name)
    SourceLoc loc{};
    double number = 0;
    std::vector<ExprPtr> args;
    std::unique_ptr<ExprExtra> extra;  ///< String, Color, Block, ArrayDecl, Directives only
};

struct SwitchCase {
    bool isRange = false;
    bool isElse = false;
    ExprPtr a, b;
    SourceLoc loc{};
    ItemList body;
};

struct ItemExtra;
struct MacroTokens;

/// Fields of #macro, #if, #ifdef, #switch, unparsed bodies and deprecated declarations, kept out of
/// line so the common items (values, keywords, blocks, declarations) stay small.
struct Item {
    NSC_POOLED_NODE
    enum class Kind : std::uint8_t {
        Expr,
        Keyword,
        Block,
        Declare,
        Undef,
        Include,
        MacroDef,
        While,
        For,
        If,
        Ifdef,
        Switch,
        Break,
        Version,
        Default,  ///< #default { texture/pigment/finish ... }: body holds them
        Debug,
        Warning,
        Error,
        Unparsed,  ///< a conditional body that did not parse: its errors count only if it runs
        Fopen,     ///< #fopen sym expr (name) fileMode
        Fclose,    ///< #fclose sym
        Read,      ///< #read (sym, exprs: the identifiers it declares)
        Write,     ///< #write (sym, exprs: the values)
    };
    Kind kind = Kind::Expr;
    bool isLocal = false;       ///< #local
    bool negate = false;        ///< #ifndef
    bool semicolon = false;     ///< #declare ... ; (required for float/vector/colour)
    bool hasElse = false;       ///< #if, #ifdef
    std::uint8_t fileMode = 0;  ///< #fopen: 0 read, 1 write, 2 append
    Sym sym = 0;                ///< keyword, block keyword, declared/undef'd/macro/loop name
    SourceLoc loc{};
    ExprPtr expr;  ///< value, condition, include name, message
    /// #declare indices; #for start,end,step; #if conditions; a Block's keyword condition
    std::vector<ExprPtr> exprs;
    ItemList body;                     ///< block content, loop and macro bodies
    std::unique_ptr<ItemExtra> extra;  ///< MacroDef, If, Ifdef, Switch, Unparsed only
};

struct ItemExtra {
    NSC_POOLED_NODE
    std::vector<Sym> params;       ///< #macro parameters
    std::vector<ItemList> bodies;  ///< #if branches (+ else), #ifdef then/else
    std::vector<SwitchCase> cases;
    std::vector<std::pair<SourceLoc, std::string>> deferredErrors;  ///< Unparsed
    /// #declare deprecated [once] "message" N = ...: the message a use of N warns with.
    ExprPtr deprecation;
    bool deprecationOnce = false;
    /// A block whose keyword a condition chooses (`#if (C) merge { #else union { #end ... }`,
    /// as shapes.inc writes it): the keyword when exprs[0] is false.
    Sym elseKeyword = 0;
    /// A MacroDef made by `function [(params)] { body }`: its value is a compiled function.
    bool isFunction = false;
    /// A #macro whose body parses only with its #if branches chosen: its tokens
    /// (lang/syntax/macro_tokens.h), spliced at each call.
    std::shared_ptr<const MacroTokens> tokens;
};

/// One parsed file.
struct Program {
    int file = -1;
    ItemList items;
};

}  // namespace nsc::lang
