#include "lang/syntax/parser.h"

#include "lang/syntax/macro_tokens.h"
#include "lang/syntax/reserved_words.h"

#include <algorithm>
#include <iterator>
#include <span>
#include <string_view>
#include <unordered_set>

namespace nsc::lang {

Sym Interner::Intern(std::string_view name) {
    auto it = map_.find(name);
    if (it != map_.end()) return it->second;
    Sym s = static_cast<Sym>(names_.size());
    names_.emplace_back(name);
    map_.emplace(names_.back(), s);
    return s;
}

namespace {

struct BuiltinInfo {
    const char* name;
    Builtin id;
    int minArgs, maxArgs;  ///< -1,-1: a constant (no parentheses)
    /// POV-Ray reads this one's arguments with its optional comma: any comma between them may
    /// be left out, and one may trail the last. The others need their commas.
    bool optionalCommas = false;
};

const BuiltinInfo kBuiltins[] = {
    {"abs", Builtin::Abs, 1, 1},
    {"sqrt", Builtin::Sqrt, 1, 1},
    {"pow", Builtin::Pow, 2, 2},
    {"exp", Builtin::Exp, 1, 1},
    {"log", Builtin::Log, 1, 1},
    {"ln", Builtin::Ln, 1, 1},
    {"sin", Builtin::Sin, 1, 1},
    {"cos", Builtin::Cos, 1, 1},
    {"tan", Builtin::Tan, 1, 1},
    {"asin", Builtin::Asin, 1, 1},
    {"acos", Builtin::Acos, 1, 1},
    {"atan", Builtin::Atan, 1, 1},
    {"atan2", Builtin::Atan2, 2, 2},
    {"sinh", Builtin::Sinh, 1, 1},
    {"cosh", Builtin::Cosh, 1, 1},
    {"tanh", Builtin::Tanh, 1, 1},
    {"asinh", Builtin::Asinh, 1, 1},
    {"acosh", Builtin::Acosh, 1, 1},
    {"atanh", Builtin::Atanh, 1, 1},
    {"radians", Builtin::Radians, 1, 1},
    {"degrees", Builtin::Degrees, 1, 1},
    {"int", Builtin::Int, 1, 1},
    {"floor", Builtin::Floor, 1, 1},
    {"ceil", Builtin::Ceil, 1, 1},
    {"mod", Builtin::Mod, 2, 2},
    {"div", Builtin::Div, 2, 2},
    {"min", Builtin::Min, 1, 1000},
    {"max", Builtin::Max, 1, 1000},
    {"select", Builtin::Select, 3, 4},
    {"rand", Builtin::Rand, 1, 1},
    {"seed", Builtin::Seed, 1, 1},
    {"vlength", Builtin::Vlength, 1, 1},
    {"vnormalize", Builtin::Vnormalize, 1, 1},
    {"vdot", Builtin::Vdot, 2, 2},
    {"vcross", Builtin::Vcross, 2, 2},
    {"vrotate", Builtin::Vrotate, 2, 2},
    {"vaxis_rotate", Builtin::VaxisRotate, 3, 3},
    {"vturbulence", Builtin::Vturbulence, 4, 4, true},
    {"str", Builtin::Str, 3, 3},
    {"vstr", Builtin::Vstr, 5, 5},
    {"concat", Builtin::Concat, 1, 100000},
    {"chr", Builtin::Chr, 1, 1},
    {"strlen", Builtin::Strlen, 1, 1},
    {"substr", Builtin::Substr, 3, 3},
    {"strupr", Builtin::Strupr, 1, 1},
    {"strlwr", Builtin::Strlwr, 1, 1},
    {"val", Builtin::Val, 1, 1},
    {"asc", Builtin::Asc, 1, 1},
    {"strcmp", Builtin::Strcmp, 2, 2},
    {"datetime", Builtin::Datetime, 1, 2},
    {"defined", Builtin::Defined, 1, 1},
    {"dimension_size", Builtin::DimensionSize, 2, 2},
    {"dimensions", Builtin::Dimensions, 1, 1},
    {"file_exists", Builtin::FileExists, 1, 1},
    {"trace", Builtin::Trace, 3, 4},
    {"inside", Builtin::Inside, 2, 2},
    {"min_extent", Builtin::MinExtent, 1, 1},
    {"max_extent", Builtin::MaxExtent, 1, 1},
    {"bitwise_and", Builtin::Bitwise_And, 2, 1000},
    {"bitwise_or", Builtin::Bitwise_Or, 2, 1000},
    {"bitwise_xor", Builtin::Bitwise_Xor, 2, 1000},
    {"pi", Builtin::Pi, -1, -1},
    {"true", Builtin::True, -1, -1},
    {"false", Builtin::False, -1, -1},
    {"on", Builtin::On, -1, -1},
    {"off", Builtin::Off, -1, -1},
    {"yes", Builtin::Yes, -1, -1},
    {"no", Builtin::No, -1, -1},
    {"x", Builtin::X, -1, -1},
    {"y", Builtin::Y, -1, -1},
    {"z", Builtin::Z, -1, -1},
    {"t", Builtin::T, -1, -1},
    {"u", Builtin::U, -1, -1},
    {"v", Builtin::V, -1, -1},
    {"clock", Builtin::Clock, -1, -1},
    {"now", Builtin::Now, -1, -1},
    {"clock_delta", Builtin::ClockDelta, -1, -1},
    {"clock_on", Builtin::ClockOn, -1, -1},
    {"frame_number", Builtin::FrameNumber, -1, -1},
    {"initial_frame", Builtin::InitialFrame, -1, -1},
    {"final_frame", Builtin::FinalFrame, -1, -1},
    {"initial_clock", Builtin::InitialClock, -1, -1},
    {"final_clock", Builtin::FinalClock, -1, -1},
    {"image_width", Builtin::ImageWidth, -1, -1},
    {"image_height", Builtin::ImageHeight, -1, -1},
    {"version", Builtin::Version, -1, -1},
};

const std::unordered_map<std::string_view, const BuiltinInfo*>& BuiltinTable() {
    static const auto* table = [] {
        auto* m = new std::unordered_map<std::string_view, const BuiltinInfo*>();
        for (const BuiltinInfo& b : kBuiltins) (*m)[b.name] = &b;
        return m;
    }();
    return *table;
}

// Keywords that are object/texture/camera vocabulary rather than expressions. A block keyword
// followed by '{' becomes a Block item whatever the word; these also stand alone as Keyword
// items (`translate`, `no_shadow`, ...).
const std::unordered_set<std::string_view>& ItemKeywords() {
    // A table, kept dense.
    // clang-format off
    static const std::unordered_set<std::string_view> k = {
        "translate", "rotate", "scale", "matrix", "transform", "inverse", "no_shadow",
        "hollow", "open", "sturm", "smooth", "double_illuminate", "no_image", "no_reflection",
        "no_radiosity", "perspective", "orthographic", "fisheye", "ultra_wide_angle",
        "panoramic", "location", "look_at", "up", "right", "sky", "direction", "angle",
        "spotlight", "point_at", "radius", "falloff", "tightness", "shadowless",
        "fade_distance", "fade_power", "parallel", "area_light", "jitter", "adaptive",
        "circular", "orient", "media_interaction", "media_attenuation", "looks_like",
        "assumed_gamma", "max_trace_level", "ambient_light", "adc_bailout", "charset",
        "max_intersections", "noise_generator", "number_of_waves", "checker", "ambient",
        "diffuse", "brilliance", "specular", "roughness", "phong", "phong_size", "reflection",
        "metallic", "ior", "type", "flatness", "u_steps", "v_steps", "accuracy", "uv_vectors",
        "order", "size", "u_knots", "v_knots", "points", "u_range", "v_range",
        "nurbs_method", "secondary_method", "mesh", "sphere",
        "box", "plane", "cylinder", "cone", "torus", "triangle", "smooth_triangle",
        "bicubic_patch", "nurbs_patch", "union", "difference", "intersection", "merge",
        "object", "light_source", "camera", "texture", "pigment", "finish", "interior",
        "normal", "global_settings", "background", "red", "green", "blue", "filter",
        "transmit", "gray", "grey", "fresnel", "conserve_energy", "caustics", "dispersion",
        "fade_color", "fade_colour", "emission", "crand", "irid", "albedo", "subsurface",
        "inside_vector", "hierarchy", "bounded_by", "clipped_by", "photons", "media",
        "radiosity", "fog", "sky_sphere", "rainbow", "material", "uv_mapping",
        "split_union", "cutaway_textures", "brick", "hexagon", "gradient", "bozo", "agate",
        "marble", "wood", "granite", "spotted", "color_map", "colour_map", "pigment_map",
        "turbulence", "octaves", "omega", "lambda", "frequency", "phase", "warp", "quaternion",
        "mm_per_unit", "subsurface", "blur_samples", "aperture", "focal_point", "confidence",
        "variance", "interior_texture", "texture_list", "face_indices", "vertex_vectors",
        "normal_vectors", "mesh2", "lathe", "sor", "prism", "blob", "isosurface", "text",
        "height_field", "superellipsoid", "polygon", "disc", "quadric", "cubic", "quartic",
        "poly", "julia_fractal", "parametric", "sphere_sweep", "ovus", "lemon",
        // pattern words of POV-Ray pigments (nsc ignores patterns other than checker)
        "leopard", "onion", "ripples", "waves", "wrinkles", "dents", "bumps", "radial",
        "spiral1", "spiral2", "crackle", "cells", "ramp_wave", "sine_wave", "triangle_wave",
        "scallop_wave", "cubic_wave", "poly_wave", "mortar", "brick_size",
    };
    // clang-format on
    return k;
}

const std::unordered_map<std::string_view, int>& ColorKeywords() {
    static const std::unordered_map<std::string_view, int> k = {
        {"color", 0}, {"colour", 0}, {"rgb", 1},   {"rgbf", 2},  {"rgbt", 3},
        {"rgbft", 4}, {"srgb", 5},   {"srgbf", 6}, {"srgbt", 7}, {"srgbft", 8},
    };
    return k;
}

int ComponentIndex(std::string_view w) {
    if (w == "red") return 0;
    if (w == "green") return 1;
    if (w == "blue") return 2;
    if (w == "filter") return 3;
    if (w == "transmit") return 4;
    return -1;
}

struct ParseError {};
struct ParseStop {};  ///< the file cannot be read further (no recovery): the memory budget

/// What the parser needs to know about a word, computed once per distinct name and file
/// (the keyword tables are hashed once per name instead of several times per token).
struct WordInfo {
    bool computed = false;
    bool itemKeyword = false;
    std::int8_t colorKind = -1;  ///< ColorKeywords() value, -1 if not a colour keyword
    std::int8_t component = -1;  ///< ComponentIndex()
    const BuiltinInfo* builtin = nullptr;
};

class Parser {
  public:
    Parser(TokenStream& tokens, int file, Interner& names, Diagnostics& diags,
           bool included = false, const StackGuard* stack = nullptr, MemoryBudget* memory = nullptr)
        : ts_(&tokens),
          file_(file),
          included_(included),
          names_(names),
          diags_(diags),
          stack_(stack ? stack : &ownStack_),
          memory_(memory) {}

    std::unique_ptr<Program> ParseProgram() {
        auto prog = std::make_unique<Program>();
        prog->file = file_;
        try {
            ParseItems(*prog);
        } catch (const ParseStop&) {
        }
        return prog;
    }

    void ParseItems(Program& program) {
        auto* prog = &program;
        while (!AtEnd()) {
            if (diags_.ErrorCount() >= diags_.maxErrors) break;
            if (IsPunct("}")) {
                ErrorAt(Peek(), "unbalanced '}'" + BraceHint(+1));
                Next();
                continue;
            }
            if (Peek().kind == TokenKind::Directive && IsBodyTerminator(Peek().text)) {
                ErrorAt(Peek(), "#" + Text(Peek()) + " without a matching opening directive");
                Next();
                continue;
            }
            ParseItemInto(prog->items);
        }
    }

    ExprPtr ParseLoneExpression() {
        try {
            ExprPtr e = ParseExpr();
            if (!AtEnd()) ErrorAt(Peek(), "unexpected '" + Describe(Peek()) + "' after value");
            return e;
        } catch (const ParseError&) {
            return nullptr;
        }
    }

  private:
    // ---- token helpers ----
    // Tokens come from the stream as they are needed and are released behind the parser
    // (Next), except from a pinned position on (Pin), which the parser may go back to.
    // References from Peek() stay valid until the parser moves kSlack tokens on: a token kept
    // longer is kept by value.
    const Token& Peek(std::size_t ahead = 0) const { return ts_->At(pos_ + ahead); }
    /// The interned name of the identifier token `ahead` tokens on (0 for other tokens).
    Sym SymAt(std::size_t ahead = 0) const { return ts_->SymAt(pos_ + ahead); }
    /// The token just consumed by Next() (for its interned name).
    Sym PrevSym() const { return pos_ > 0 ? ts_->SymAt(pos_ - 1) : 0; }
    static constexpr std::size_t kSlack = 64;
    /// Keeps the tokens from the current position on until it goes out of scope.
    struct Pin {
        Parser& p;
        const std::size_t at;
        explicit Pin(Parser& parser) : p(parser), at(parser.pos_) { p.pins_.push_back(at); }
        ~Pin() { p.pins_.pop_back(); }  // pins nest: the last made is the first to go
        Pin(const Pin&) = delete;
        Pin& operator=(const Pin&) = delete;
    };
    void ReleaseBehind() {
        std::size_t keep = pos_ > kSlack ? pos_ - kSlack : 0;
        if (!pins_.empty()) keep = std::min(keep, pins_.front());
        if (keep >= released_ + 4096) {
            ts_->Release(keep);
            released_ = keep;
        }
    }
    const WordInfo& Word(Sym s) {
        if (s >= words_.size()) words_.resize(std::max<std::size_t>(s + 1, words_.size() * 2));
        WordInfo& w = words_[s];
        if (!w.computed) {
            std::string_view name = names_.Name(s);
            w.computed = true;
            auto ck = ColorKeywords().find(name);
            if (ck != ColorKeywords().end()) w.colorKind = static_cast<std::int8_t>(ck->second);
            w.component = static_cast<std::int8_t>(ComponentIndex(name));
            auto bi = BuiltinTable().find(name);
            if (bi != BuiltinTable().end()) w.builtin = bi->second;
            // POV-Ray's other reserved words are block vocabulary too (built-ins and colour
            // keywords keep their own meaning).
            w.itemKeyword = ItemKeywords().count(name) > 0 ||
                            (IsPovrayBlockWord(name) && !w.builtin && w.colorKind < 0);
        }
        return w;
    }
    /// Word information of the token `ahead` on, or null when it is not an identifier.
    const WordInfo* PeekWord(std::size_t ahead = 0) {
        if (Peek(ahead).kind != TokenKind::Identifier) return nullptr;
        return &Word(SymAt(ahead));
    }
    bool AtEnd() const { return Peek().kind == TokenKind::End; }
    const Token& Next() {
        const Token& tok = Peek();  // ReleaseBehind keeps it: it is kSlack tokens from release
        if (tok.kind != TokenKind::End) ++pos_;
        ReleaseBehind();
        return tok;
    }
    bool IsPunct(std::string_view p, std::size_t ahead = 0) const {
        const Token& tok = Peek(ahead);
        return tok.kind == TokenKind::Punct && tok.punct == PunctCode(p);
    }
    bool IsIdent(std::string_view w) const {
        return Peek().kind == TokenKind::Identifier && Peek().text == w;
    }
    bool Accept(std::string_view p) {
        if (IsPunct(p)) {
            Next();
            return true;
        }
        return false;
    }
    static std::string Text(const Token& tok) { return std::string(tok.text); }
    static std::string Describe(const Token& tok) {
        switch (tok.kind) {
            case TokenKind::End:
                return "end of file";
            case TokenKind::String: {
                std::string r(1, '"');
                r.append(tok.text, 0, 30);
                r += '"';
                return r;
            }
            case TokenKind::Directive:
                return "#" + Text(tok);
            case TokenKind::Error:
                return Text(tok);
            default:
                return Text(tok);
        }
    }
    // Errors go to the sink, or, while a conditional body is parsed, to that body's list:
    // POV-Ray never parses a branch it does not take, so they count only if it runs.
    void Report(SourceLoc loc, const std::string& message) {
        if (capture_) {
            capture_->emplace_back(loc, message);
        } else {
            diags_.Error(loc, message);
        }
    }
    [[noreturn]] void Fail(const Token& tok, const std::string& message) {
        ErrorAt(tok, message);
        throw ParseError{};
    }
    void ErrorAt(const Token& tok, const std::string& message) {
        if (tok.kind == TokenKind::Error) {
            Report(tok.loc, Text(tok));
        } else {
            Report(tok.loc, message);
        }
    }
    void Expect(std::string_view p, const char* context) {
        if (!Accept(p))
            Fail(Peek(), std::string("expected '") + std::string(p) + "' " + context + ", found '" +
                             Describe(Peek()) + "'");
    }
    Sym ExpectIdent(const char* context) {
        if (Peek().kind != TokenKind::Identifier)
            Fail(Peek(), std::string("expected an identifier ") + context + ", found '" +
                             Describe(Peek()) + "'");
        Next();
        return PrevSym();
    }
    static bool IsBodyTerminator(std::string_view d) {
        return d == "end" || d == "else" || d == "elseif" || d == "case" || d == "range";
    }

    // Panic-mode recovery: skip to the next directive or to the end of the current block.
    void Synchronize() {
        int depth = 0;
        while (!AtEnd()) {
            const Token tok = Peek();
            if (tok.kind == TokenKind::Directive && depth == 0) return;
            if (tok.kind == TokenKind::Punct) {
                if (tok.text == "{") ++depth;
                if (tok.text == "}") {
                    if (depth == 0) return;
                    --depth;
                }
                if (tok.text == ";" && depth == 0) {
                    Next();
                    return;
                }
            }
            Next();
        }
    }

    // ---- items ----
    // Parses items until `closer` ('}' of a block, ']' of a map entry; none at top level), a
    // body-terminating directive, or end of file.
    void ParseItemsUntilTerminator(ItemList& out, std::string_view closer) {
        while (!AtEnd()) {
            if (diags_.ErrorCount() >= diags_.maxErrors) {
                while (!AtEnd()) Next();
                return;
            }
            if (!closer.empty() && IsPunct(closer)) return;
            if (closer == "]" && IsPunct("}")) return;  // the entry's caller reports it
            if (Peek().kind == TokenKind::Directive && IsBodyTerminator(Peek().text)) return;
            ParseItemInto(out);
        }
    }

    void ParseItemInto(ItemList& out) {
        std::size_t start = pos_;
        try {
            ItemPtr item = ParseItem();
            if (item) out.push_back(std::move(item));
        } catch (const ParseError&) {
            if (pos_ == start) Next();
            Synchronize();
        }
    }

    ItemPtr MakeItem(Item::Kind kind, SourceLoc loc) {
        // The whole file's tree is built before any of it runs: a huge file is stopped here,
        // at the memory budget, before it holds gigabytes (every few thousand items).
        if (memory_) {
            if (std::string why = memory_->Step("reading this file"); !why.empty()) {
                ErrorAt(Peek(), why);
                throw ParseStop{};
            }
        }
        auto item = std::make_unique<Item>();
        item->kind = kind;
        item->loc = loc;
        if (kind == Item::Kind::MacroDef || kind == Item::Kind::If || kind == Item::Kind::Ifdef ||
            kind == Item::Kind::Switch || kind == Item::Kind::Unparsed)
            item->extra = std::make_unique<ItemExtra>();
        return item;
    }

    ItemPtr ParseItem() {
        DepthGuard guard(*this);
        const Token tok = Peek();
        if (tok.kind == TokenKind::Error) Fail(tok, Text(tok));
        if (tok.kind == TokenKind::Directive) return ParseDirective();
        if (tok.kind == TokenKind::Punct && (tok.text == "," || tok.text == ";")) {
            Next();
            return nullptr;
        }
        if (tok.kind == TokenKind::Identifier) {
            if (methodWordNext_) {
                // `nurbs_method NAME`: the method name is a word, not an identifier.
                methodWordNext_ = false;
                Next();
                auto item = MakeItem(Item::Kind::Keyword, tok.loc);
                item->sym = PrevSym();
                return item;
            }
            if (blockDepth_ > 0 && tok.text == "function" && !IsPunct("(", 1))
                return ParseFunctionInBlock();
            if (blockDepth_ > 0 && tok.text == "internal" && !IsPunct("(", 1)) {
                // `text { internal 1 ... }`: one of POV-Ray's built-in fonts (not the
                // internal(N) of a function body).
                Next();
                auto item = MakeItem(Item::Kind::Keyword, tok.loc);
                item->sym = PrevSym();
                return item;
            }
            if (tok.text == "function" && (IsPunct("{", 1) || IsPunct("(", 1))) {
                // A macro body that is a function (math.inc's fn_Gradient): its value.
                auto item = MakeItem(Item::Kind::Expr, tok.loc);
                item->expr = ParseAnonymousFunction();
                return item;
            }
            if (tok.text == "default" && IsPunct("{", 1)) {
                // POV-Ray's older `default { ... }`, the same as #default.
                Next();
                return ParseDefault(tok);
            }
            if (IsPunct("{", 1)) return ParseBlock();
            const WordInfo& w = Word(SymAt());
            if (inImageBlock_ && (tok.text == "filter" || tok.text == "transmit" ||
                                  tok.text == "alpha" || tok.text == "all" || tok.text == "srgb")) {
                // image_map { filter all 0.5 transmit 3, 0.2 gamma srgb }: words of the
                // image's options, not colour components.
                Next();
                auto item = MakeItem(Item::Kind::Keyword, tok.loc);
                item->sym = PrevSym();
                return item;
            }
            if (w.component >= 0 && blockDepth_ > 0) {
                // `pigment { red 0.7 green 0.7 blue 1 }`: a colour of components alone.
                auto item = MakeItem(Item::Kind::Expr, tok.loc);
                item->expr = ParseColorModifiers(nullptr, tok.loc);
                return item;
            }
            // julia_fractal { sqr }, { exp }, { sin }: a built-in function's name without its
            // arguments is the word of a block, as in POV-Ray.
            const bool bareBuiltin = (w.builtin ? w.builtin->minArgs >= 0 : tok.text == "sqr") &&
                                     blockDepth_ > 0 && !IsPunct("(", 1);
            if ((w.itemKeyword && w.colorKind < 0) || bareBuiltin) {
                Next();
                auto item = MakeItem(Item::Kind::Keyword, tok.loc);
                item->sym = PrevSym();
                methodWordNext_ = tok.text == "nurbs_method" || tok.text == "secondary_method";
                pairArgsNext_ = tok.text == "pwr" && IsPunct("(");
                return item;
            }
        }
        methodWordNext_ = false;
        if (pairArgsNext_ && tok.kind == TokenKind::Punct && tok.text == "(") {
            // julia_fractal's pwr(X, Y): the pair is read as the vector <X, Y>.
            pairArgsNext_ = false;
            Next();
            auto e = MakeExpr(Expr::Kind::Vector, tok.loc);
            const bool saved = inVector_;
            inVector_ = false;
            e->args.push_back(ParseExpr());
            Expect(",", "between pwr's two numbers");
            e->args.push_back(ParseExpr());
            inVector_ = saved;
            Expect(")", "to close pwr's '('");
            SetDepth(*e);
            auto item = MakeItem(Item::Kind::Expr, tok.loc);
            item->expr = std::move(e);
            return item;
        }
        pairArgsNext_ = false;
        if (tok.kind == TokenKind::Punct && tok.text == "[" && blockDepth_ > 0)
            return ParseMapEntry();
        if (tok.kind == TokenKind::Punct && tok.text == "{")
            Fail(tok, "unexpected '{' (a block needs a keyword before it)");
        if (tok.kind == TokenKind::Punct && tok.text == "}")
            Fail(tok, "unbalanced '}'" + BraceHint(+1));
        auto item = MakeItem(Item::Kind::Expr, tok.loc);
        item->expr = ParseExpr();
        // `pigment { White filter 0.9 }`, `Orange*0.8 filter 0.6`: as in POV-Ray, component
        // keywords after a value where a colour is read modify it.
        if (blockDepth_ > 0 && !inImageBlock_ && PeekWord() && PeekWord()->component >= 0)
            item->expr = ParseColorModifiers(std::move(item->expr), tok.loc);
        return item;
    }

    // A map entry `[0.5 color Red]`, `[0.2 pigment {Jade} finish {ambient .2}]` (color_map,
    // pigment_map, texture_map ...): a block whose keyword is kMapEntry and whose items are
    // the entry's value(s) and its content, read like any block's.
    ItemPtr ParseMapEntry() {
        const Token open = Next();  // '['
        auto item = MakeItem(Item::Kind::Block, open.loc);
        item->sym = names_.Intern(kMapEntry);
        if (Peek().kind == TokenKind::Number || IsPunct("-") || IsPunct("+") || IsPunct("(")) {
            // A value written as a number is the entry's value alone: `[0.5 blue 0.4]` is 0.5
            // and the colour `blue 0.4`, not 0.5 with its blue component set (as a value
            // before `blue` elsewhere in a block).
            auto value = MakeItem(Item::Kind::Expr, Peek().loc);
            value->expr = ParseExpr();
            item->body.push_back(std::move(value));
            Accept(",");
        }
        ParseItemsUntilTerminator(item->body, "]");
        methodWordNext_ = false;
        if (!Accept("]")) {
            if (AtEnd()) Fail(open, "'[' map entry is never closed (missing ']')");
            Fail(Peek(), "expected ']' to close the map entry started at " +
                             std::to_string(open.loc.line) + ":" + std::to_string(open.loc.column) +
                             ", found '" + Describe(Peek()) + "'");
        }
        return item;
    }

    /// Skips tokens, nested braces balanced, up to the '}' that closes the braces already open
    /// (left next), or to the end of the file.
    void SkipToClosingBrace() {
        int depth = 0;
        while (!AtEnd() && !(depth == 0 && IsPunct("}"))) {
            if (IsPunct("{")) ++depth;
            if (IsPunct("}")) --depth;
            Next();
        }
    }

    // A function inside a block: a pattern `pigment { function { x*x + y } }` or the image of
    // `height_field { function 300, 300 { ... } }`. Its body is kept unparsed (it is function
    // syntax, where comparisons stand outside parentheses); the sizes before it are items.
    ItemPtr ParseFunctionInBlock() {
        if (IsPunct("{", 1)) {
            // `pigment { function { x * y } }`: a function of x, y, z, compiled as a declared
            // one is (a body that does not parse is an error only where it is used).
            auto item = MakeItem(Item::Kind::Expr, Peek().loc);
            item->expr = ParseAnonymousFunction();
            return item;
        }
        const Token kw = Next();
        auto item = MakeItem(Item::Kind::Block, kw.loc);
        item->sym = PrevSym();
        while (!IsPunct("{") && !AtEnd()) {
            if (Accept(",")) continue;
            auto size = MakeItem(Item::Kind::Expr, Peek().loc);
            size->expr = ParseExpr();
            item->body.push_back(std::move(size));
        }
        // The body, a function of x, y, z as an anonymous one is: the block reads as the list
        // of the sizes and the function (the height_field builder takes it).
        if (!IsPunct("{")) Expect("{", "to open the function body");
        auto body = MakeItem(Item::Kind::Expr, Peek().loc);
        body->expr = MakeExpr(Expr::Kind::Function, Peek().loc);
        auto decl = MakeItem(Item::Kind::Declare, Peek().loc);
        decl->sym = names_.Intern("function");
        body->expr->extra = std::make_unique<ExprExtra>();
        body->expr->extra->block = ParseFunction(std::move(decl), /*keywordTaken=*/true);
        item->body.push_back(std::move(body));
        return item;
    }

    ItemPtr ParseBlock() {
        const Token kw = Next();
        auto item = MakeItem(Item::Kind::Block, kw.loc);
        item->sym = PrevSym();
        const Token open = Next();  // '{'
        {
            BlockDepth inBlock(blockDepth_);
            struct Restore {
                bool& flag;
                bool was;
                ~Restore() { flag = was; }
            } restore{inImageBlock_, inImageBlock_};
            inImageBlock_ =
                kw.text == "image_map" || kw.text == "image_pattern" || kw.text == "bump_map";
            ParseItemsUntilTerminator(item->body, "}");
        }
        methodWordNext_ = false;
        if (!Accept("}")) {
            if (AtEnd())
                Fail(open, "'" + Text(kw) + " {' is never closed (missing '}')" +
                               (included_ ? kIncludeHint : BraceHint(-1)));
            Fail(Peek(), "expected '}' to close '" + Text(kw) + "', found '" + Describe(Peek()) +
                             "'" + BraceHint(-1));
        }
        return item;
    }

    // ---- partial items ----
    // POV-Ray pastes a macro's tokens where it is called, so a macro may open a block that
    // its caller closes (`#macro Open() sphere { 0, 1 #end  Open() }`) or close one the caller
    // opened. nsc parses each macro body and include file as complete items, so such a
    // scene is an error; these hints make the error say why instead of only "unbalanced".
    static constexpr const char* kIncludeHint =
        " (nsc needs an include file to hold complete items: a block it opens must close in "
        "it, unlike POV-Ray)";

    /// Macros whose body opens more blocks than it closes (balance > 0) or the reverse.
    struct UnbalancedMacro {
        Sym name;
        SourceLoc loc;
        int balance;
    };
    void NoteMacroBalance(Item& macro, std::size_t begin, std::size_t end) {
        int balance = 0;
        for (std::size_t i = begin; i < end; ++i) {
            const Token& t = ts_->At(i);
            if (t.kind == TokenKind::Punct) balance += t.punct == '{' ? 1 : t.punct == '}' ? -1 : 0;
        }
        if (balance == 0) return;
        unbalancedMacros_.push_back({macro.sym, macro.loc, balance});
        // A call that reaches the broken body reports its deferred error: say why there too.
        if (macro.body.size() == 1 && macro.body[0]->kind == Item::Kind::Unparsed)
            macro.body[0]->extra->deferredErrors.back().second +=
                MacroHint(unbalancedMacros_.back());
    }
    std::string MacroHint(const UnbalancedMacro& m) const {
        return std::string(" (macro '") + names_.Name(m.name) + "' (" + diags_.Where(m.loc) + ") " +
               (m.balance > 0 ? "opens a block it does not close"
                              : "closes a block it did not open") +
               ": nsc needs a macro body to be complete items, unlike POV-Ray, which lets the "
               "caller " +
               (m.balance > 0 ? "close" : "open") + " it)";
    }
    /// A hint for a brace error here: +1 for a '}' too many (a macro may have opened its
    /// block), -1 for a '}' missing (a macro may have closed it).
    std::string BraceHint(int sign) const {
        if (macroBodyDepth_ > 0) return "";  // the macro's own hint follows (NoteMacroBalance)
        for (const UnbalancedMacro& m : unbalancedMacros_)
            if ((m.balance > 0) == (sign > 0)) return MacroHint(m);
        if (sawInclude_)
            return std::string(" (if an included file was to ") + (sign > 0 ? "open" : "close") +
                   " it: nsc needs an include file to hold complete items, unlike POV-Ray)";
        return "";
    }

    // ---- directives ----
    void ParseBodyUntil(ItemList& body) { ParseItemsUntilTerminator(body, {}); }

    // A body that runs only if a condition holds (#if branches, #ifdef, #switch cases,
    // #while). If it does not parse, it becomes one Unparsed item holding the errors, which the
    // evaluator reports only when the body runs; the tokens up to the body's terminator are
    // skipped with #if/#end nesting balanced, as POV-Ray skips a branch it does not take.
    void ParseConditionalBody(ItemList& body) {
        Pin pin(*this);
        std::size_t start = pos_;
        std::vector<std::pair<SourceLoc, std::string>> captured;
        auto* saved = capture_;
        capture_ = &captured;
        try {
            ParseBodyUntil(body);
        } catch (const ParseError&) {
            if (captured.empty()) captured.emplace_back(Peek().loc, "syntax error");
        }
        capture_ = saved;
        if (captured.empty()) return;
        body.clear();
        pos_ = start;
        SkipToBodyEnd();
        auto item = MakeItem(Item::Kind::Unparsed, ts_->At(start).loc);
        item->extra->deferredErrors = std::move(captured);
        body.push_back(std::move(item));
        ++unparsedBodies_;
    }

    // Skips to the #end/#else/#elseif/#case/#range/#break-free terminator at nesting 0.
    void SkipToBodyEnd() {
        int depth = 0;
        while (!AtEnd()) {
            const Token tok = Peek();
            if (tok.kind == TokenKind::Directive) {
                std::string_view d = tok.text;
                if (const DirectiveRow* row = FindDirective(d); row && row->opensBody) {
                    ++depth;
                } else if (d == "end") {
                    if (depth == 0) return;
                    --depth;
                } else if (depth == 0 && IsBodyTerminator(d)) {
                    return;
                }
            }
            Next();
        }
    }

    void ExpectEnd(const Token& opener) {
        if (Peek().kind == TokenKind::Directive && Peek().text == "end") {
            Next();
            return;
        }
        if (AtEnd()) Fail(opener, "#" + Text(opener) + " is never closed (missing #end)");
        Fail(Peek(), "expected #end for #" + Text(opener) + ", found '" + Describe(Peek()) + "'");
    }

    // ---- directives: one row each in Directives(), one method each ----
  public:  // the table, for DirectiveNames()
    using DirectiveParser = ItemPtr (Parser::*)(const Token& d);
    struct DirectiveRow {
        std::string_view name;
        DirectiveParser parse;
        bool opensBody;  ///< closed by #end: SkipToBodyEnd counts it as nesting
    };
    /// The directives nsc runs. A new directive is a row here, its method below, its
    /// Item::Kind (ast.h) and its case in Evaluator::ExpandItem.
    static std::span<const DirectiveRow> Directives() {
        static constexpr DirectiveRow kRows[] = {
            {"declare", &Parser::ParseDeclare, false}, {"local", &Parser::ParseDeclare, false},
            {"undef", &Parser::ParseUndef, false},     {"include", &Parser::ParseInclude, false},
            {"macro", &Parser::ParseMacro, true},      {"while", &Parser::ParseWhile, true},
            {"for", &Parser::ParseFor, true},          {"if", &Parser::ParseIf, true},
            {"ifdef", &Parser::ParseIfdef, true},      {"ifndef", &Parser::ParseIfdef, true},
            {"switch", &Parser::ParseSwitch, true},    {"break", &Parser::ParseBreak, false},
            {"version", &Parser::ParseVersion, false}, {"default", &Parser::ParseDefault, false},
            {"debug", &Parser::ParseMessage, false},   {"warning", &Parser::ParseMessage, false},
            {"error", &Parser::ParseMessage, false},   {"fopen", &Parser::ParseFopen, false},
            {"fclose", &Parser::ParseFclose, false},   {"read", &Parser::ParseReadWrite, false},
            {"write", &Parser::ParseReadWrite, false},
        };
        return kRows;
    }

  private:
    static const DirectiveRow* FindDirective(std::string_view name) {
        for (const DirectiveRow& row : Directives())
            if (row.name == name) return &row;
        return nullptr;
    }
    /// POV-Ray's directives that nsc does not run (an error that says so, not "unknown").
    static bool IsUnsupportedDirective(std::string_view name) {
        static constexpr std::string_view kNames[] = {"render", "statistics"};
        return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
    }

    ItemPtr ParseDirective() {
        const Token d = Next();
        if (const DirectiveRow* row = FindDirective(d.text)) return (this->*row->parse)(d);
        const std::string name(d.text);
        if (IsBodyTerminator(name)) Fail(d, "#" + name + " without a matching opening directive");
        if (IsUnsupportedDirective(name))
            Fail(d, "the directive #" + name + " is not supported by nsc");
        Fail(d, "unknown directive #" + name);
    }

    ItemPtr ParseDeclare(const Token& d) {
        const std::string name(d.text);
        auto item = MakeItem(Item::Kind::Declare, d.loc);
        item->isLocal = name == "local";
        // POV-Ray's `#declare deprecated [once] "message" N = ...` (glass_old.inc).
        if (IsIdent("deprecated") && Peek(1).kind != TokenKind::Punct) {
            Next();
            item->extra = std::make_unique<ItemExtra>();
            if (IsIdent("once")) {
                Next();
                item->extra->deprecationOnce = true;
            }
            item->extra->deprecation = ParsePrimary();
        }
        // The NURBS method names are not keywords (the word after nurbs_method is read as a
        // name, methodWordNext_): math.inc declares `clip`.
        if (Peek().kind == TokenKind::Identifier && IsReservedWord(Peek().text))
            Fail(Peek(), "'" + Text(Peek()) + "' is a keyword and cannot be declared");
        item->sym = ExpectIdent("after #declare");
        while (Accept("[")) {
            item->exprs.push_back(ParseExpr());
            Expect("]", "after array index");
        }
        Expect("=", "in #declare");
        if (IsIdent("function") && item->exprs.empty()) return ParseFunction(std::move(item));
        item->expr = ParseDeclValue();
        item->semicolon = Accept(";");
        // After a block (`#local TO = text { ... }`) the next item may start with any token:
        // shapes.inc's Text_Width follows one with its value, `(max_extent(TO).x - ...)`.
        if (!item->semicolon && item->expr->kind != Expr::Kind::Block &&
            Peek().kind == TokenKind::Punct && Peek().text != "}")
            Fail(Peek(), "expected ';' at the end of #declare, found '" + Text(Peek()) +
                             "' (comparisons, & | and ?: need parentheses)");
        return item;
    }

    ItemPtr ParseUndef(const Token& d) {
        auto item = MakeItem(Item::Kind::Undef, d.loc);
        item->sym = ExpectIdent("after #undef");
        return item;
    }

    ItemPtr ParseInclude(const Token& d) {
        sawInclude_ = true;
        auto item = MakeItem(Item::Kind::Include, d.loc);
        item->expr = ParseExpr();
        return item;
    }

    ItemPtr ParseMacro(const Token& d) {
        const std::string name(d.text);
        auto item = MakeItem(Item::Kind::MacroDef, d.loc);
        item->sym = ExpectIdent("after #macro");
        Expect("(", "after the macro name");
        if (!IsPunct(")")) {
            do {
                item->extra->params.push_back(ExpectIdent("as a macro parameter"));
            } while (Accept(","));
        }
        Expect(")", "after macro parameters");
        // POV-Ray replays a macro's tokens when it is called, so a body that only makes sense
        // with its #if branches spliced (a block closed in two branches) is legal until
        // a call actually reaches the broken part: the body is deferred like a branch.
        Pin pin(*this);  // NoteMacroBalance reads the body's tokens again
        std::size_t bodyStart = pos_;
        const std::size_t unparsedBefore = unparsedBodies_;
        ++macroBodyDepth_;
        ParseConditionalBody(item->body);
        --macroBodyDepth_;
        NoteMacroBalance(*item, bodyStart, pos_);
        if (unparsedBodies_ > unparsedBefore) {
            // Some part did not parse: if an #if branch opens or closes a block, POV-Ray
            // splices it at the call, and so does nsc (lang/eval/spliced_macros.cpp).
            auto kept = KeepTokens(bodyStart, pos_);
            if (HasUnbalancedGroup(kept->tokens)) item->extra->tokens = std::move(kept);
        }
        ExpectEnd(d);
        return item;
    }

    // A copy of tokens [begin, end), owning the decoded strings they view.
    std::shared_ptr<const MacroTokens> KeepTokens(std::size_t begin, std::size_t end) {
        auto kept = std::make_shared<MacroTokens>();
        kept->file = file_;
        for (std::size_t i = begin; i < end; ++i) {
            Token t = ts_->At(i);
            if (t.kind == TokenKind::String || t.kind == TokenKind::Error)
                t.text = kept->strings.emplace_back(t.text);
            kept->tokens.push_back(t);
        }
        return kept;
    }

    ItemPtr ParseWhile(const Token& d) {
        auto item = MakeItem(Item::Kind::While, d.loc);
        item->expr = ParseExpr();
        ParseConditionalBody(item->body);
        ExpectEnd(d);
        return item;
    }

    ItemPtr ParseFor(const Token& d) {
        auto item = MakeItem(Item::Kind::For, d.loc);
        Expect("(", "after #for");
        item->sym = ExpectIdent("as the #for loop variable");
        Expect(",", "after the #for loop variable");
        item->exprs.push_back(ParseExpr());
        Expect(",", "after the #for start value");
        item->exprs.push_back(ParseExpr());
        if (Accept(",")) item->exprs.push_back(ParseExpr());
        Expect(")", "to close #for");
        ParseBodyUntil(item->body);
        ExpectEnd(d);
        return item;
    }

    // `#if (C) merge { #else union { #end ITEMS }`: POV-Ray splices tokens, so a condition may
    // choose a block's keyword, as shapes.inc's Round_Box and Bevelled_Text do. nsc reads the
    // whole as one block whose keyword the condition picks when it runs.
    ItemPtr TryParseChosenBlock(const Token& d) {
        if (!IsPunct("(")) return nullptr;
        std::size_t k = 0;  // tokens ahead: past the condition's parentheses
        for (int depth = 0;; ++k) {
            const Token& t = Peek(k);
            if (t.kind == TokenKind::End) return nullptr;
            if (t.kind == TokenKind::Punct) depth += t.punct == '(' ? 1 : t.punct == ')' ? -1 : 0;
            if (depth == 0) break;
        }
        ++k;
        auto isDirective = [&](std::size_t at, std::string_view name) {
            return Peek(at).kind == TokenKind::Directive && Peek(at).text == name;
        };
        if (Peek(k).kind != TokenKind::Identifier || !IsPunct("{", k + 1) ||
            !isDirective(k + 2, "else") || Peek(k + 3).kind != TokenKind::Identifier ||
            !IsPunct("{", k + 4) || !isDirective(k + 5, "end"))
            return nullptr;
        ExprPtr condition = ParseExpr();
        const Token kw = Next();
        auto item = MakeItem(Item::Kind::Block, kw.loc);
        item->sym = PrevSym();
        item->exprs.push_back(std::move(condition));
        item->extra = std::make_unique<ItemExtra>();
        const Token open = Next();  // '{'
        Next();                     // #else
        Next();
        item->extra->elseKeyword = PrevSym();
        Next();  // '{'
        Next();  // #end
        {
            BlockDepth inBlock(blockDepth_);
            ParseItemsUntilTerminator(item->body, "}");
        }
        if (!Accept("}"))
            Fail(AtEnd() ? open : Peek(),
                 "'" + Text(kw) + " {' chosen by #if at " + std::to_string(d.loc.line) + ":" +
                     std::to_string(d.loc.column) + " is never closed (missing '}')");
        return item;
    }

    ItemPtr ParseIf(const Token& d) {
        if (ItemPtr chosen = TryParseChosenBlock(d)) return chosen;
        auto item = MakeItem(Item::Kind::If, d.loc);
        item->exprs.push_back(ParseExpr());
        item->extra->bodies.emplace_back();
        ParseConditionalBody(item->extra->bodies.back());
        while (Peek().kind == TokenKind::Directive) {
            if (Peek().text == "elseif") {
                Next();
                item->exprs.push_back(ParseExpr());
                item->extra->bodies.emplace_back();
                ParseConditionalBody(item->extra->bodies.back());
            } else if (Peek().text == "else" && !item->hasElse) {
                Next();
                item->hasElse = true;
                item->extra->bodies.emplace_back();
                ParseConditionalBody(item->extra->bodies.back());
            } else {
                break;
            }
        }
        ExpectEnd(d);
        return item;
    }

    ItemPtr ParseIfdef(const Token& d) {
        const std::string name(d.text);
        auto item = MakeItem(Item::Kind::Ifdef, d.loc);
        item->negate = name == "ifndef";
        Expect("(", ("after #" + name).c_str());
        item->sym = ExpectIdent(("in #" + name).c_str());
        // POV-Ray also accepts an array element here; we test the array's existence.
        while (Accept("[")) {
            item->exprs.push_back(ParseExpr());
            Expect("]", "after array index");
        }
        Expect(")", ("to close #" + name).c_str());
        item->extra->bodies.emplace_back();
        ParseConditionalBody(item->extra->bodies.back());
        if (Peek().kind == TokenKind::Directive && Peek().text == "else") {
            Next();
            item->hasElse = true;
            item->extra->bodies.emplace_back();
            ParseConditionalBody(item->extra->bodies.back());
        }
        ExpectEnd(d);
        return item;
    }

    ItemPtr ParseSwitch(const Token& d) {
        auto item = MakeItem(Item::Kind::Switch, d.loc);
        item->expr = ParseExpr();
        // Anything before the first #case is ignored by POV-Ray; we require nothing there.
        while (Peek().kind == TokenKind::Directive &&
               (Peek().text == "case" || Peek().text == "range" || Peek().text == "else")) {
            const Token c = Next();
            SwitchCase sc;
            sc.loc = c.loc;
            if (c.text == "case") {
                sc.a = ParseExpr();
            } else if (c.text == "range") {
                Expect("(", "after #range");
                sc.isRange = true;
                sc.a = ParseExpr();
                Expect(",", "between the #range bounds");
                sc.b = ParseExpr();
                Expect(")", "to close #range");
            } else {
                sc.isElse = true;
            }
            ParseConditionalBody(sc.body);
            item->extra->cases.push_back(std::move(sc));
        }
        ExpectEnd(d);
        return item;
    }

    ItemPtr ParseVersion(const Token& d) {
        auto item = MakeItem(Item::Kind::Version, d.loc);
        item->expr = ParseExpr();
        Accept(";");
        return item;
    }

    ItemPtr ParseMessage(const Token& d) {
        const std::string name(d.text);
        auto item = MakeItem(name == "debug"     ? Item::Kind::Debug
                             : name == "warning" ? Item::Kind::Warning
                                                 : Item::Kind::Error,
                             d.loc);
        item->expr = ParseExpr();
        return item;
    }

    ItemPtr ParseBreak(const Token& d) { return MakeItem(Item::Kind::Break, d.loc); }

    // #fopen ID "name" read|write|append
    ItemPtr ParseFopen(const Token& d) {
        auto item = MakeItem(Item::Kind::Fopen, d.loc);
        item->sym = ExpectIdent("after #fopen (the file's identifier)");
        item->expr = ParseExpr();
        const Token mode = Peek();
        if (mode.kind == TokenKind::Identifier &&
            (mode.text == "read" || mode.text == "write" || mode.text == "append")) {
            Next();
            item->fileMode = mode.text == "read" ? 0 : mode.text == "write" ? 1 : 2;
        } else {
            Fail(mode, "expected read, write or append after the file name of #fopen, found '" +
                           Describe(mode) + "'");
        }
        return item;
    }

    // #fclose ID
    ItemPtr ParseFclose(const Token& d) {
        auto item = MakeItem(Item::Kind::Fclose, d.loc);
        item->sym = ExpectIdent("after #fclose (the file's identifier)");
        return item;
    }

    // #read (ID, A, B, ...) declares A, B ... from the file; #write (ID, V, ...) writes the
    // values. The identifiers of #read are exprs of kind Ident.
    ItemPtr ParseReadWrite(const Token& d) {
        const bool read = d.text == "read";
        auto item = MakeItem(read ? Item::Kind::Read : Item::Kind::Write, d.loc);
        Expect("(", read ? "after #read" : "after #write");
        item->sym = ExpectIdent("as the file's identifier");
        // As elsewhere in POV-Ray, the commas are optional: `#write (F Header)`.
        while (Accept(","), !IsPunct(")") && !AtEnd()) {
            if (read) {
                auto target = MakeExpr(Expr::Kind::Ident, Peek().loc);
                target->sym = ExpectIdent("as an identifier #read declares");
                item->exprs.push_back(std::move(target));
            } else {
                item->exprs.push_back(ParseExpr());
            }
        }
        Expect(")", read ? "to close #read (" : "to close #write (");
        return item;
    }

    // #default { texture { ... } pigment { ... } finish { ... } }: a body of block items.
    ItemPtr ParseDefault(const Token& d) {
        auto item = MakeItem(Item::Kind::Default, d.loc);
        const Token open = Peek();
        Expect("{", "after #default");
        {
            BlockDepth inBlock(blockDepth_);
            ParseItemsUntilTerminator(item->body, "}");
        }
        if (!Accept("}")) {
            if (AtEnd()) Fail(open, "'#default {' is never closed (missing '}')");
            Fail(Peek(), "expected '}' to close '#default', found '" + Describe(Peek()) + "'");
        }
        return item;
    }

    // `function (x) { ... }` where a value is expected: a macro argument or a macro's value.
    ExprPtr ParseAnonymousFunction() {
        auto f = MakeExpr(Expr::Kind::Function, Peek().loc);
        auto decl = MakeItem(Item::Kind::Declare, Peek().loc);
        decl->sym = names_.Intern("function");
        f->extra = std::make_unique<ExprExtra>();
        f->extra->block = ParseFunction(std::move(decl));
        return f;
    }

    // `#declare F = function (a, b) { expr }` becomes a macro whose body is the expression,
    // so F(1, 2) evaluates it (default parameters x, y, z, as in POV-Ray). A body that is not
    // a plain expression (pattern functions, internal f_* functions' special syntax) is kept
    // unparsed and is an error only if F is called.
    ItemPtr ParseFunction(ItemPtr decl, bool keywordTaken = false) {
        if (!keywordTaken) Next();  // function
        if (IsPunct("{") && Peek(1).kind == TokenKind::Identifier && Peek(1).text == "spline" &&
            IsPunct("{", 2)) {
            // `function { spline { ... } }`: a function of one time, the spline itself.
            const Token open = Next();
            auto e = MakeExpr(Expr::Kind::Block, Peek().loc);
            e->extra = std::make_unique<ExprExtra>();
            e->extra->block = ParseBlock();
            decl->expr = std::move(e);
            if (!Accept("}")) Fail(open, "'function {' is never closed (missing '}')");
            decl->semicolon = Accept(";");
            return decl;
        }
        auto item = MakeItem(Item::Kind::MacroDef, decl->loc);
        item->sym = decl->sym;
        item->isLocal = decl->isLocal;
        item->extra->isFunction = true;
        if (IsPunct("{") && Peek(1).kind == TokenKind::Identifier &&
            (Peek(1).text == "pattern" || Peek(1).text == "pigment") && IsPunct("{", 2)) {
            // `function { pattern { agate scale 2 } }`: the pattern's value at (x, y, z);
            // `function { pigment { ... } }`: the pigment's colour there.
            const Token open = Next();
            for (const char* p : {"x", "y", "z"}) item->extra->params.push_back(names_.Intern(p));
            auto body = MakeItem(Item::Kind::Expr, Peek().loc);
            body->expr = MakeExpr(Expr::Kind::Block, Peek().loc);
            body->expr->extra = std::make_unique<ExprExtra>();
            body->expr->extra->block = ParseBlock();
            item->body.push_back(std::move(body));
            if (!Accept("}")) Fail(open, "'function {' is never closed (missing '}')");
            Accept(";");
            return item;
        }
        const bool explicitParams = IsPunct("(");
        if (Accept("(")) {
            if (!IsPunct(")")) {
                do {
                    item->extra->params.push_back(ExpectIdent("as a function parameter"));
                } while (Accept(","));
            }
            Expect(")", "after function parameters");
        } else {
            for (const char* p : {"x", "y", "z"}) item->extra->params.push_back(names_.Intern(p));
        }
        const Token open = Peek();
        Expect("{", "to open the function body");
        Pin pin(*this);
        std::size_t start = pos_;
        std::vector<std::pair<SourceLoc, std::string>> captured;
        auto* savedCapture = capture_;
        capture_ = &captured;
        std::vector<Sym> savedParams = functionParams_;
        for (Sym p : item->extra->params) functionParams_.push_back(p);
        // With the default parameters, u and v name x and y (as POV-Ray's function syntax
        // has them: a parametric's functions are written in u and v).
        const bool savedUv = uvAreXY_;
        uvAreXY_ = !explicitParams;
        bool savedRel = relationalOk_;
        relationalOk_ = true;
        try {
            auto body = MakeItem(Item::Kind::Expr, Peek().loc);
            if (IsIdent("transform") && IsPunct("{", 1) && item->extra->params.size() == 3)
                body->expr = ParseTransformFunctionBody(item->extra->params);
            else
                body->expr = ParseExpr();
            if (!IsPunct("}"))
                Fail(Peek(), "nsc supports only a plain expression as a function body, found '" +
                                 Describe(Peek()) + "'");
            item->body.push_back(std::move(body));
        } catch (const ParseError&) {
        }
        relationalOk_ = savedRel;
        functionParams_ = std::move(savedParams);
        uvAreXY_ = savedUv;
        capture_ = savedCapture;
        if (!captured.empty()) {
            item->body.clear();
            pos_ = start;
            SkipToClosingBrace();
            auto bad = MakeItem(Item::Kind::Unparsed, open.loc);
            bad->extra->deferredErrors = std::move(captured);
            item->body.push_back(std::move(bad));
        }
        if (!Accept("}")) Fail(open, "'function {' is never closed (missing '}')");
        Accept(";");
        return item;
    }

    // `function { transform { ... } }`: the point (x, y, z) moved by the transform.
    ExprPtr ParseTransformFunctionBody(const std::vector<Sym>& params) {
        auto e = MakeExpr(Expr::Kind::Call, Peek().loc);
        e->builtin = Builtin::TransformPoint;
        e->sym = names_.Intern("function");
        auto block = MakeExpr(Expr::Kind::Block, Peek().loc);
        block->extra = std::make_unique<ExprExtra>();
        block->extra->block = ParseBlock();
        e->args.push_back(std::move(block));
        for (Sym p : params) {
            auto id = MakeExpr(Expr::Kind::Ident, e->loc);
            id->sym = p;
            e->args.push_back(std::move(id));
        }
        SetDepth(*e);
        return e;
    }

    ExprPtr ParseDeclValue() {
        const Token tok = Peek();
        if (tok.kind == TokenKind::Identifier && tok.text == "array") return ParseArrayDecl();
        if (tok.kind == TokenKind::Identifier && IsPunct("{", 1)) {
            auto e = MakeExpr(Expr::Kind::Block, tok.loc);
            e->extra = std::make_unique<ExprExtra>();
            e->extra->block = ParseBlock();
            if (tok.text == "texture" && IsIdent("texture") && IsPunct("{", 1)) {
                // A layered texture (`texture {...} texture {...}`, as in textures.inc): one
                // texture block holding the layers, bottom first, which the texture builder
                // stacks (a texture value after the first is a layer on top).
                auto layers = MakeItem(Item::Kind::Block, tok.loc);
                layers->sym = e->extra->block->sym;
                layers->body.push_back(std::move(e->extra->block));
                while (IsIdent("texture") && IsPunct("{", 1)) layers->body.push_back(ParseBlock());
                e->extra->block = std::move(layers);
            }
            return e;
        }
        return ParseExpr();
    }

    ExprPtr ParseArrayDecl() {
        const Token kw = Next();
        auto e = MakeExpr(Expr::Kind::ArrayDecl, kw.loc);
        while (Accept("[")) {
            e->args.push_back(ParseExpr());
            Expect("]", "after array size");
        }
        if (e->args.empty()) Fail(Peek(), "expected '[' size ']' after 'array'");
        if (IsPunct("{")) {
            e->extra = std::make_unique<ExprExtra>();
            e->extra->init = ParseInitList();
        }
        return e;
    }

    ExprPtr ParseInitList() {
        const Token open = Next();
        auto e = MakeExpr(Expr::Kind::List, open.loc);
        while (!IsPunct("}")) {
            if (AtEnd()) Fail(open, "array initialiser is never closed (missing '}')");
            if (IsPunct("{")) {
                e->args.push_back(ParseInitList());
            } else if (IsIdent("array")) {
                e->args.push_back(ParseArrayDecl());  // an array of arrays
            } else if (Peek().kind == TokenKind::Identifier && IsPunct("{", 1)) {
                auto b = MakeExpr(Expr::Kind::Block, Peek().loc);
                b->extra = std::make_unique<ExprExtra>();
                b->extra->block = ParseBlock();
                e->args.push_back(std::move(b));
            } else {
                e->args.push_back(ParseExpr());
            }
            // Commas between the entries are optional and one may trail, as in POV-Ray.
            if (Accept(",")) continue;
            if (!StartsOperand() && !IsPunct("{") &&
                !(Peek().kind == TokenKind::Identifier && IsPunct("{", 1)))
                break;
        }
        Expect("}", "to close the array initialiser");
        return e;
    }

    // ---- expressions ----
    ExprPtr MakeExpr(Expr::Kind kind, SourceLoc loc) {
        auto e = std::make_unique<Expr>();
        e->kind = kind;
        e->loc = loc;
        return e;
    }
    ExprPtr MakeBinary(std::string_view op, ExprPtr a, ExprPtr b, SourceLoc loc) {
        auto e = MakeExpr(Expr::Kind::Binary, loc);
        e->op = PunctCode(op);
        e->args.reserve(2);
        e->args.push_back(std::move(a));
        e->args.push_back(std::move(b));
        SetDepth(*e);
        return e;
    }
    // Long operator chains build deep trees without nesting the parser; capping the height
    // keeps evaluation (and destruction) of any tree within the stack.
    static constexpr int kMaxExprDepth = 1000;
    void SetDepth(Expr& e) {
        int d = 0;
        for (const ExprPtr& a : e.args)
            if (a) d = std::max(d, int(a->depth));
        if (e.extra)
            for (const auto& m : e.extra->mods) d = std::max(d, int(m.second->depth));
        if (d + 1 > kMaxExprDepth) {
            Report(e.loc, "expression too long or nested too deeply (limit " +
                              std::to_string(kMaxExprDepth) + " levels)");
            throw ParseError{};
        }
        e.depth = static_cast<std::uint16_t>(d + 1);
    }

    /// Counts a `keyword { ... }` block being parsed (blockDepth_) while it lives.
    struct BlockDepth {
        int& depth;
        explicit BlockDepth(int& d) : depth(d) { ++depth; }
        ~BlockDepth() { --depth; }
    };

    struct DepthGuard {
        Parser& p;
        explicit DepthGuard(Parser& parser) : p(parser) {
            if (++p.depth_ > 400) {
                --p.depth_;
                p.Fail(p.Peek(),
                       "nesting too deep (limit 400 levels of blocks, directives "
                       "and parentheses)");
            }
            if (p.stack_->Exhausted(0.625)) {
                --p.depth_;
                p.Fail(p.Peek(),
                       "nesting too deep: with the includes and macro calls around "
                       "them, these " +
                           std::to_string(p.depth_) +
                           " levels of blocks, directives and parentheses use more than "
                           "half of the thread's stack");
            }
        }
        ~DepthGuard() { --p.depth_; }
    };

  public:
    // POV-Ray parses comparisons, & | and ?: only directly inside parentheses; elsewhere an
    // expression stops at them, which is also why `u_steps 3 <0,0,0>` and `<1,0,0> <0,1,0>`
    // read as separate values.
    ExprPtr ParseExpr() {
        DepthGuard guard(*this);
        if (!relationalOk_) return ParseAdd();
        bool saved = relationalOk_;
        relationalOk_ = false;  // nested function arguments and vectors start plain again
        ExprPtr e = ParseOr();
        relationalOk_ = saved;
        return e;
    }

  private:
    // POV-Ray gives `&` and `|` the same precedence, left to right: `1|0&0` is 0.
    ExprPtr ParseOr() {
        ExprPtr a = ParseRel();
        while (IsPunct("|") || IsPunct("&")) {
            const Token tok = Next();
            a = MakeBinary(tok.text, std::move(a), ParseRel(), tok.loc);
        }
        return a;
    }
    ExprPtr ParseRel() {
        ExprPtr a = ParseAdd();
        while (true) {
            const Token tok = Peek();
            if (tok.kind != TokenKind::Punct) break;
            std::string_view op = tok.text;
            bool rel = op == "<" || op == "<=" || op == "=" || op == "!=" || op == ">=" ||
                       (op == ">" && !inVector_);
            if (!rel) break;
            SourceLoc loc = Next().loc;
            a = MakeBinary(op, std::move(a), ParseAdd(), loc);
        }
        return a;
    }
    ExprPtr ParseAdd() {
        ExprPtr a = ParseMul();
        while (IsPunct("+") || IsPunct("-")) {
            const Token tok = Next();
            a = MakeBinary(tok.text, std::move(a), ParseMul(), tok.loc);
        }
        return a;
    }
    ExprPtr ParseMul() {
        ExprPtr a = ParseUnary();
        while (IsPunct("*") || IsPunct("/")) {
            const Token tok = Next();
            a = MakeBinary(tok.text, std::move(a), ParseUnary(), tok.loc);
        }
        return a;
    }
    ExprPtr ParseUnary() {
        if (IsPunct("-") || IsPunct("+") || IsPunct("!")) {
            DepthGuard guard(*this);
            const Token tok = Next();
            auto e = MakeExpr(Expr::Kind::Unary, tok.loc);
            e->op = tok.punct;
            e->args.push_back(ParseUnary());
            SetDepth(*e);
            return e;
        }
        return ParsePostfix();
    }
    ExprPtr ParsePostfix() {
        ExprPtr e = ParsePrimary();
        while (true) {
            if (IsPunct(".") && Peek(1).kind == TokenKind::Identifier) {
                SourceLoc loc = Next().loc;
                auto m = MakeExpr(Expr::Kind::Member, loc);
                Next();
                m->sym = PrevSym();
                m->args.push_back(std::move(e));
                SetDepth(*m);
                e = std::move(m);
            } else if (IsPunct("[") && e->kind == Expr::Kind::Ident) {
                auto ix = MakeExpr(Expr::Kind::Index, e->loc);
                ix->args.push_back(std::move(e));
                while (Accept("[")) {
                    bool saved = inVector_;
                    inVector_ = false;
                    ix->args.push_back(ParseExpr());
                    inVector_ = saved;
                    Expect("]", "after array index");
                }
                SetDepth(*ix);
                e = std::move(ix);
            } else {
                return e;
            }
        }
    }

    /// A plain colour (`color` kind 0) of `base` (null: black) and the component keywords next.
    ExprPtr ParseColorModifiers(ExprPtr base, SourceLoc loc) {
        auto e = MakeExpr(Expr::Kind::Color, loc);
        e->extra = std::make_unique<ExprExtra>();
        e->extra->colorKind = 0;
        e->args.push_back(std::move(base));
        while (PeekWord() && PeekWord()->component >= 0) {
            int comp = PeekWord()->component;
            Next();
            e->extra->mods.emplace_back(comp, ParseExpr());
        }
        SetDepth(*e);
        return e;
    }

    ExprPtr ParseColor(const Token& kw, int colorKind) {
        auto e = MakeExpr(Expr::Kind::Color, kw.loc);
        e->extra = std::make_unique<ExprExtra>();
        e->extra->colorKind = colorKind;
        if (colorKind == 0) {
            // `color` may be followed by rgb..., by component keywords, or by a value.
            const WordInfo* w = PeekWord();
            if (w && w->colorKind > 0) {
                Next();
                e->extra->colorKind = w->colorKind;
                e->args.push_back(ParseExpr());
            } else if (w && w->component >= 0) {
                e->args.push_back(nullptr);
            } else {
                e->args.push_back(ParseExpr());
            }
        } else {
            e->args.push_back(ParseExpr());
        }
        while (PeekWord() && PeekWord()->component >= 0) {
            int comp = PeekWord()->component;
            Next();
            e->extra->mods.emplace_back(comp, ParseExpr());
        }
        SetDepth(*e);
        return e;
    }

    ExprPtr ParsePrimary() {
        const Token tok = Peek();
        switch (tok.kind) {
            case TokenKind::Number: {
                Next();
                auto e = MakeExpr(Expr::Kind::Number, tok.loc);
                e->number = tok.number;
                return e;
            }
            case TokenKind::String: {
                Next();
                auto e = MakeExpr(Expr::Kind::String, tok.loc);
                e->extra = std::make_unique<ExprExtra>();
                e->extra->text = tok.text;
                return e;
            }
            case TokenKind::Error:
                Fail(tok, Text(tok));
            case TokenKind::End:
                Fail(tok, "unexpected end of file, expected a value");
            case TokenKind::Directive:
                if (IsBodyTerminator(tok.text) || tok.text == "break")
                    Fail(tok, "expected a value, found directive #" + Text(tok));
                return ParseDirectiveOperand();
            case TokenKind::Punct:
                break;
            case TokenKind::Identifier:
                return ParseIdentifierPrimary();
        }
        if (tok.text == "(") {
            Next();
            bool saved = inVector_;
            inVector_ = false;
            ++parenDepth_;
            bool savedRel = relationalOk_;
            relationalOk_ = true;
            ExprPtr e = ParseExpr();
            relationalOk_ = true;
            // As in POV-Ray, `c ? a : b` exists only directly inside parentheses.
            if (IsPunct("?")) {
                SourceLoc loc = Next().loc;
                auto t = MakeExpr(Expr::Kind::Ternary, loc);
                t->args.push_back(std::move(e));
                t->args.push_back(ParseExpr());
                Expect(":", "in a ( ? : ) expression");
                t->args.push_back(ParseExpr());
                SetDepth(*t);
                e = std::move(t);
            }
            relationalOk_ = savedRel;
            --parenDepth_;
            inVector_ = saved;
            Expect(")", "to close '('");
            e->parens = true;
            return e;
        }
        if (tok.text == "<") {
            Next();
            auto e = MakeExpr(Expr::Kind::Vector, tok.loc);
            e->args.reserve(3);
            bool saved = inVector_;
            inVector_ = true;
            // As in POV-Ray, the commas between components are optional (`<1 0 0>`; a sign
            // joins the component before it, so `<1 -1 0>` is <0, 0>) and one may trail.
            do {
                e->args.push_back(ParseExpr());
            } while ((Accept(",") && !IsPunct(">")) || StartsOperand());
            inVector_ = saved;
            if (!Accept(">"))
                Fail(Peek(), "expected '>' to close the vector started at " +
                                 std::to_string(tok.loc.line) + ":" +
                                 std::to_string(tok.loc.column) + ", found '" + Describe(Peek()) +
                                 "'");
            SetDepth(*e);
            return e;
        }
        Fail(tok, "expected a value, found '" + Describe(tok) + "'");
    }

    // POV-Ray runs directives wherever its tokenizer meets them, so they may stand where a
    // value is expected: `<1, #if (B) 2 #else 3 #end, 4>`, `(#local Z = 5; Z + 1)`,
    // `max(1, #if (B) 5 #else 0 #end)`. Here they become one Directives node holding the
    // directives as items; their branches are ordinary item lists, so a branch holds complete
    // values (`#if (B) 2 #else 3 #end`), not fragments like `#if (B) 2 + #end`. Declarations
    // and messages produce no value, so a value must follow them (`#local Z = 5; Z`): it is
    // parsed as a unary operand and joins the node; binary operators around the node apply
    // to its value. In a vector, several values from one node become several components.
    ExprPtr ParseDirectiveOperand() {
        DepthGuard guard(*this);
        auto e = MakeExpr(Expr::Kind::Directives, Peek().loc);
        e->extra = std::make_unique<ExprExtra>();
        bool producesValues = false;
        while (Peek().kind == TokenKind::Directive && !IsBodyTerminator(Peek().text) &&
               Peek().text != "break") {
            std::string_view d = Peek().text;
            if (d != "declare" && d != "local" && d != "undef" && d != "debug" && d != "warning" &&
                d != "version" && d != "macro" && d != "fopen" && d != "fclose" && d != "read" &&
                d != "write")
                producesValues = true;
            // The directive is parsed in statement context (its own rules for `;` and
            // comparisons), then the expression context is restored.
            bool savedVec = inVector_, savedRel = relationalOk_;
            inVector_ = false;
            relationalOk_ = false;
            ItemPtr item = ParseDirective();
            inVector_ = savedVec;
            relationalOk_ = savedRel;
            if (item) e->extra->items.push_back(std::move(item));
            if (producesValues) break;
        }
        // A value may follow the directives, as a token would in POV-Ray: after declarations
        // it must (`#local Z = 5; Z`); after a loop or conditional it may
        // (`(#while (C) ... #end 0)`, `<#for (I, 1, 3) I, #end 0>`), where a sign is the
        // binary operator, not the start of a value.
        if (!producesValues || StartsOperand()) {
            auto value = MakeItem(Item::Kind::Expr, Peek().loc);
            value->expr = ParseUnary();
            e->extra->items.push_back(std::move(value));
        }
        return e;
    }
    bool IsSplineTypeWord() const {
        if (Peek().kind != TokenKind::Identifier) return false;
        const std::string_view w = Peek().text;
        return w == "linear_spline" || w == "quadratic_spline" || w == "cubic_spline" ||
               w == "natural_spline";
    }
    bool StartsOperand() {
        const Token tok = Peek();
        switch (tok.kind) {
            case TokenKind::Number:
            case TokenKind::String:
                return true;
            case TokenKind::Identifier: {
                if (IsPunct("{", 1)) return false;  // a block (`default { ... }`), not a value
                const WordInfo& w = Word(SymAt());
                return !w.itemKeyword || w.colorKind >= 0;
            }
            case TokenKind::Punct:
                return tok.punct == '(' || tok.punct == '<' || tok.punct == '!';
            default:
                return false;
        }
    }

    ExprPtr ParseIdentifierPrimary() {
        const Token tok = Next();
        Sym s = PrevSym();
        if (uvAreXY_ && (tok.text == "u" || tok.text == "v")) {
            auto e = MakeExpr(Expr::Kind::Ident, tok.loc);
            e->sym = names_.Intern(tok.text == "u" ? "x" : "y");
            return e;
        }
        for (Sym p : functionParams_) {
            if (p == s) {  // a function parameter shadows x, y, z and the like
                auto e = MakeExpr(Expr::Kind::Ident, tok.loc);
                e->sym = s;
                return e;
            }
        }
        const WordInfo& word = Word(s);
        if (word.colorKind >= 0) return ParseColor(tok, word.colorKind);
        if (word.builtin) {
            const BuiltinInfo& info = *word.builtin;
            if (info.minArgs < 0) {
                auto e = MakeExpr(Expr::Kind::Call, tok.loc);
                e->builtin = info.id;
                return e;
            }
            auto e = MakeExpr(Expr::Kind::Call, tok.loc);
            e->builtin = info.id;
            e->sym = s;  // the name, for messages
            Expect("(", ("after '" + Text(tok) + "'").c_str());
            bool saved = inVector_;
            inVector_ = false;
            if (info.id == Builtin::Defined) {
                // defined(Name) takes an identifier, not a value.
                auto id = MakeExpr(Expr::Kind::Ident, Peek().loc);
                if (Peek().kind != TokenKind::Identifier)
                    Fail(Peek(), "defined() expects an identifier");
                Next();
                id->sym = PrevSym();
                if (IsPunct("[")) {
                    // defined(A[I]): is this array element initialised?
                    auto ix = MakeExpr(Expr::Kind::Index, id->loc);
                    ix->args.push_back(std::move(id));
                    while (Accept("[")) {
                        ix->args.push_back(ParseExpr());
                        Expect("]", "after array index");
                    }
                    SetDepth(*ix);
                    e->args.push_back(std::move(ix));
                } else {
                    e->args.push_back(std::move(id));
                }
            } else if (!IsPunct(")")) {
                ++parenDepth_;
                const auto another = [&] {
                    if (!info.optionalCommas) return Accept(",");
                    return (Accept(",") && !IsPunct(")")) || StartsOperand();
                };
                do {
                    e->args.push_back(ParseExpr());
                } while (another());
                --parenDepth_;
            }
            inVector_ = saved;
            Expect(")", ("to close '" + Text(tok) + "('").c_str());
            int n = static_cast<int>(e->args.size());
            if (n < info.minArgs || n > info.maxArgs) {
                std::string want = info.minArgs == info.maxArgs
                                       ? std::to_string(info.minArgs)
                                       : std::to_string(info.minArgs) + " or more";
                if (info.maxArgs < 100 && info.maxArgs != info.minArgs)
                    want = std::to_string(info.minArgs) + " to " + std::to_string(info.maxArgs);
                SetDepth(*e);
                Report(tok.loc, "'" + Text(tok) + "' takes " + want + " argument" +
                                    (want == "1" ? "" : "s") + ", got " + std::to_string(n));
                throw ParseError{};
            }
            SetDepth(*e);
            return e;
        }
        if (word.itemKeyword) Fail(tok, "expected a value, found keyword '" + Text(tok) + "'");
        if (tok.text == "array") Fail(tok, "'array' is only allowed on the right of #declare");
        if (IsPunct("(")) {
            auto e = MakeExpr(Expr::Kind::Call, tok.loc);
            e->sym = s;
            Next();
            bool saved = inVector_;
            inVector_ = false;
            if (!IsPunct(")")) {
                ++parenDepth_;
                do {
                    // A macro argument may be a block: M(transform { ... }) as in POV-Ray.
                    if (IsIdent("function") && (IsPunct("(", 1) || IsPunct("{", 1))) {
                        // Graph(function (x) { sgn(x) }, 300, Red): an anonymous function.
                        e->args.push_back(ParseAnonymousFunction());
                    } else if (Peek().kind == TokenKind::Identifier && Peek().text != "array" &&
                               IsPunct("{", 1)) {
                        e->args.push_back(ParseDeclValue());
                    } else if (IsSplineTypeWord()) {
                        // S(T, linear_spline): a spline called with another type.
                        auto type = MakeExpr(Expr::Kind::Ident, Peek().loc);
                        Next();
                        type->sym = PrevSym();
                        e->args.push_back(std::move(type));
                    } else {
                        e->args.push_back(ParseExpr());
                    }
                    // POV-Ray reads `M(1 2)` as two arguments: the commas are optional.
                } while (Accept(",") || StartsOperand() ||
                         (Peek().kind == TokenKind::Identifier && IsPunct("{", 1)));
                --parenDepth_;
            }
            inVector_ = saved;
            Expect(")", ("to close the call of macro '" + Text(tok) + "'").c_str());
            SetDepth(*e);
            return e;
        }
        auto e = MakeExpr(Expr::Kind::Ident, tok.loc);
        e->sym = s;
        return e;
    }

    TokenStream* ts_;
    std::size_t pos_ = 0;
    std::vector<std::size_t> pins_;  ///< positions the parser may go back to (Pin)
    std::size_t released_ = 0;       ///< tokens before this were released
    int file_;
    bool included_;                                  ///< an #include'd file, not the scene itself
    std::vector<UnbalancedMacro> unbalancedMacros_;  ///< see NoteMacroBalance
    bool sawInclude_ = false;         ///< an #include came before: a brace error may be its doing
    int macroBodyDepth_ = 0;          ///< parsing a #macro body
    std::size_t unparsedBodies_ = 0;  ///< Unparsed items made so far
    Interner& names_;
    Diagnostics& diags_;
    std::vector<std::pair<SourceLoc, std::string>>* capture_ = nullptr;
    std::vector<WordInfo> words_;  ///< by Sym, filled on first use
    std::vector<Sym> functionParams_;
    bool uvAreXY_ = false;       ///< in a body with the default parameters x, y, z
    bool inImageBlock_ = false;  ///< directly inside image_map / image_pattern / bump_map
    int blockDepth_ = 0;  ///< nesting of `keyword { ... }` blocks being parsed  ///< names bound
                          ///< inside a function body
    bool inVector_ = false;
    int depth_ = 0;
    int parenDepth_ = 0;
    bool relationalOk_ = false;
    bool methodWordNext_ = false;
    bool pairArgsNext_ = false;  ///< after `pwr`: its `(X, Y)` follows
    StackGuard ownStack_;
    const StackGuard* stack_;
    MemoryBudget* memory_;
};

}  // namespace

std::vector<std::string_view> DirectiveNames() {
    std::vector<std::string_view> names;
    for (const auto& row : Parser::Directives()) names.push_back(row.name);
    return names;
}

bool DirectiveOpensBody(std::string_view name) {
    for (const auto& row : Parser::Directives())
        if (row.name == name) return row.opensBody;
    return false;
}

bool IsReservedWord(std::string_view word) {
    return ItemKeywords().count(word) || BuiltinTable().count(word) ||
           ColorKeywords().count(word) || IsPovrayBlockWord(word) || word == "array";
}

std::unique_ptr<Program> Parse(TokenStream& tokens, int file, Interner& names, Diagnostics& diags,
                               bool included, const StackGuard* stack, MemoryBudget* memory) {
    return Parser(tokens, file, names, diags, included, stack, memory).ParseProgram();
}

ExprPtr ParseExpression(const std::vector<Token>& tokens, Interner& names, Diagnostics& diags) {
    TokenStream stream(tokens, names);
    return Parser(stream, -1, names, diags).ParseLoneExpression();
}

}  // namespace nsc::lang
