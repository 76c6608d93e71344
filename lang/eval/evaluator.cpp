#include "lang/eval/evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/syntax/lexer.h"
#include "lang/syntax/parser.h"

namespace nsc::lang {

namespace fs = std::filesystem;

void FlattenObject(const ObjNode& node, scene::Object& out);
void PlaceObject(const ObjNode& node, const scene::Texture& defaultTexture, scene::Object& out);
void CollectLights(const ObjNode& node, scene::Description& out);
void EmitLight(const ObjNode& node, scene::Description& scene);  // build/lights.cpp
void LinkToFrame(scene::Object& o);                              // build/object_modifiers.cpp
constexpr double kEpsilon = 1e-10;  // POV-Ray 3.7's EPSILON for #for and #case
// Copies of arrays this large ask the memory budget first (smaller ones are covered by the
// budget's periodic checks).
constexpr std::size_t kLargeCopyElements = 1 << 16;

const char* KindName(ValueKind kind) {
    switch (kind) {
        case ValueKind::None:
            return "nothing";
        case ValueKind::Float:
            return "a float";
        case ValueKind::Vector:
            return "a vector";
        case ValueKind::Color:
            return "a colour";
        case ValueKind::String:
            return "a string";
        case ValueKind::Array:
            return "an array";
        case ValueKind::Object:
            return "an object";
        case ValueKind::Pigment:
            return "a pigment";
        case ValueKind::Finish:
            return "a finish";
        case ValueKind::Texture:
            return "a texture";
        case ValueKind::Interior:
            return "an interior";
        case ValueKind::Camera:
            return "a camera";
        case ValueKind::Transform:
            return "a transform";
        case ValueKind::Macro:
            return "a macro";
        case ValueKind::Ignored:
            return "an ignored block";
        case ValueKind::File:
            return "a file";
        case ValueKind::Spline:
            return "a spline";
        case ValueKind::Function:
            return "a function";
        case ValueKind::ColorMap:
            return "a color_map";
        case ValueKind::PigmentMap:
            return "a pigment_map";
        case ValueKind::TextureMap:
            return "a texture_map";
        case ValueKind::InteriorTexture:
            return "an interior_texture";
        case ValueKind::Material:
            return "a material";
        case ValueKind::Normal:
            return "a normal";
        case ValueKind::SlopeMap:
            return "a slope_map";
        case ValueKind::NormalMap:
            return "a normal_map";
        case ValueKind::SkySphere:
            return "a sky_sphere";
        case ValueKind::Fog:
            return "a fog";
        case ValueKind::Rainbow:
            return "a rainbow";
        case ValueKind::PigmentPattern:
            return "a pigment_pattern";
        case ValueKind::Warp:
            return "a warp";
        case ValueKind::ClipBound:
            return "a clipped_by or bounded_by";
    }
    return "a value";
}

Evaluator::Evaluator(const Options& options, SourceManager& sources, Diagnostics& diags)
    : options_(options), sources_(sources), diags_(diags), memory_(options.limits.maxMemoryBytes) {
    scopes_.emplace_back();
    diags_.callStack = &callStack_;
    scene_.camera = scene::Camera{};
}

void Evaluator::Fail(SourceLoc loc, const std::string& message) {
    diags_.Error(loc, message);
    throw EvalAbort{};
}

void Evaluator::Warn(SourceLoc loc, const std::string& message) {
    diags_.Warning(loc, message);
}

void Evaluator::CheckLength(std::size_t length, SourceLoc loc) {
    if (length >= (std::size_t(1) << 20))
        CheckMemory(loc, "a string of " + std::to_string(length) + " characters", length);
    if (static_cast<std::int64_t>(length) > options_.limits.maxStringLength)
        Fail(loc, "string of " + std::to_string(length) + " characters exceeds the limit of " +
                      std::to_string(options_.limits.maxStringLength) +
                      " (Limits::maxStringLength)");
}

// ---- symbols ----

Value* Evaluator::Lookup(Sym s) {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
        auto found = it->vars.find(s);
        if (found != it->vars.end()) {
            if (!it->declaredAt.empty()) it->declaredAt.erase(s);
            return &found->second;
        }
    }
    return nullptr;
}

void Evaluator::Unsupported(SourceLoc loc, const std::string& key, const std::string& message) {
    if (options_.strict) Fail(loc, message + " (an error under --strict)");
    if (FirstTime(key)) Warn(loc, message);
}

void Evaluator::Undefine(Sym s) {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
        if (it->vars.erase(s)) {
            it->declaredAt.erase(s);
            return;
        }
}

void Evaluator::Assign(Sym s, Value v, bool local, SourceLoc loc) {
    Scope* target = &scopes_.front();
    if (local) {
        target = &scopes_.back();
    } else {
        // #declare changes the innermost existing identifier, else creates a global one.
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
            if (it->vars.count(s)) {
                target = &*it;
                break;
            }
    }
    auto [it, inserted] = target->vars.insert_or_assign(s, std::move(v));
    (void)it;
    if (inserted && options_.warnUnused && !target->isMacro && loc.file == 0 &&
        it->second.kind != ValueKind::Macro)
        target->declaredAt[s] = loc;
}

void Evaluator::CheckUnused(Scope& scope) {
    if (!options_.warnUnused) return;
    std::vector<std::pair<SourceLoc, Sym>> unused;
    for (auto& [sym, loc] : scope.declaredAt) unused.emplace_back(loc, sym);
    std::sort(unused.begin(), unused.end(), [](auto& a, auto& b) {
        return a.first.line != b.first.line ? a.first.line < b.first.line
                                            : a.first.column < b.first.column;
    });
    for (auto& [loc, sym] : unused) Warn(loc, "'" + Name(sym) + "' is declared but never used");
    scope.declaredAt.clear();
}

// ---- running files ----

void Evaluator::CheckStack(SourceLoc loc, const char* what, std::size_t depth) {
    if (stack_.Exhausted())
        Fail(loc, std::string(what) + " nested " + std::to_string(depth) +
                      " deep use more than half of the thread's stack (" +
                      std::to_string((stack_.StackBytes() + (1 << 19)) >> 20) +
                      " MiB): lower the limit");
}

std::string Evaluator::FolderOf(int file) const {
    if (file < 0 || file >= sources_.Count()) return ".";
    const SourceFile& f = sources_.File(file);
    fs::path p = f.path.empty() ? fs::path(f.name) : fs::path(f.path);
    return p.has_parent_path() ? p.parent_path().string() : ".";
}

std::string Evaluator::OutOfMemory(const std::string& doing) const {
    std::string budget =
        memory_.Limit() > 0
            ? "the budget is " + FormatBytes(double(memory_.Limit())) + ": --max-memory"
            : "--max-memory sets a budget";
    return "out of memory " + doing + " (" + FormatBytes(double(ResidentBytes())) + " in use; " +
           budget + ")";
}

void Evaluator::CheckMemory(SourceLoc loc, const std::string& what, std::size_t moreBytes) {
    if (std::string why = memory_.Check(what, moreBytes); !why.empty()) Fail(loc, why);
}

std::size_t Evaluator::MaxFileBytes() const {
    return static_cast<std::size_t>(std::max<std::int64_t>(0, options_.limits.maxFileBytes));
}

void Evaluator::RunFile(int file) {
    stack_ = StackGuard();
    if (!files_) files_.emplace(options_, FolderOf(file));
    if (!writes_) writes_.emplace(options_, FolderOf(file));
    auto t0 = std::chrono::steady_clock::now();
    int before = diags_.ErrorCount();
    std::unique_ptr<Program> program;
    try {
        TokenStream tokens(sources_.File(file).text, file, names_);
        program = Parse(tokens, file, names_, diags_, /*included=*/false, &stack_, &memory_);
    } catch (const std::bad_alloc&) {  // the tokens go before evaluation starts
        program.reset();
        diags_.Error(SourceLoc{file, 1, 1}, OutOfMemory("reading this file"));
        return;
    }
    parseSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (diags_.ErrorCount() > before) return;
    programs_.push_back(std::move(program));
    const Program& prog = *programs_.back();
    includeStack_.push_back(file);
    {
        const SourceFile& f = sources_.File(file);
        std::error_code ec;
        includeCanonical_.push_back(f.path.empty() ? std::string()
                                                   : fs::weakly_canonical(f.path, ec).string());
    }
    try {
        // Top-level items are handed to the scene as soon as each one is evaluated, so a big
        // scene never holds all its objects twice.
        std::vector<Elem> elems;
        const Item* current = nullptr;
        try {
            for (const ItemPtr& item : prog.items) {
                current = item.get();
                Flow flow = ExpandItem(*item, &elems);
                TopLevel(elems);
                elems.clear();
                if (flow == Flow::Break) break;
            }
        } catch (const std::bad_alloc&) {
            // The machine ran out before the budget did (or there is none): say where.
            elems = {};
            diags_.Error(current->loc, OutOfMemory("evaluating this"));
            throw EvalAbort{};
        }
        CheckUnused(scopes_.front());
    } catch (const EvalAbort&) {
    }
    includeStack_.pop_back();
    includeCanonical_.pop_back();
}

void Evaluator::TopLevel(std::vector<Elem>& elems) {
    for (Elem& el : elems) {
        if (el.isKeyword) Fail(el.loc, "unexpected keyword '" + Name(el.sym) + "' at top level");
        Value& v = el.value;
        switch (v.kind) {
            case ValueKind::None:
                break;
            case ValueKind::Object: {
                const ObjNode& node = v.Obj();
                if (node.isLight) {
                    EmitLight(node, scene_);
                } else {
                    StepMemory(el.loc, "with the scene's objects so far");
                    scene::Object obj;
                    CollectLights(node, scene_);
                    // POV-Ray gives an object without a texture the #default one in force
                    // where the object is placed in the scene, not where it was declared.
                    PlaceObject(node, defaultTexture_, obj);
                    LinkToFrame(obj);
                    scene_.objects.push_back(std::move(obj));
                }
                break;
            }
            case ValueKind::Camera: {
                const auto& cam = std::get<std::shared_ptr<const CameraValue>>(v.ref);
                scene_.camera = cam->camera;
                cameraSet_ = true;
                break;
            }
            case ValueKind::SkySphere:
            case ValueKind::Fog:
            case ValueKind::Rainbow:
                AddAtmosphere(el);
                break;
            default:
                Fail(el.loc, std::string(KindName(v.kind)) +
                                 " is not allowed at top level (expected an object, light, "
                                 "camera or directive)");
        }
    }
}

Evaluator::Flow Evaluator::Expand(const ItemList& items, std::vector<Elem>* out) {
    for (const ItemPtr& item : items)
        if (ExpandItem(*item, out) == Flow::Break) return Flow::Break;
    return Flow::Normal;
}

Evaluator::Flow Evaluator::ExpandItem(const Item& item, std::vector<Elem>* out) {
    switch (item.kind) {
        case Item::Kind::Expr: {
            const Expr& e = *item.expr;
            if (e.kind == Expr::Kind::Call && e.builtin == Builtin::None) {
                CallMacro(e, out);
                return Flow::Normal;
            }
            Elem el;
            el.loc = item.loc;
            el.value = Eval(e);
            if (el.value.kind != ValueKind::Ignored) out->push_back(std::move(el));
            return Flow::Normal;
        }
        case Item::Kind::Keyword: {
            Elem el;
            el.isKeyword = true;
            el.sym = item.sym;
            el.loc = item.loc;
            out->push_back(std::move(el));
            return Flow::Normal;
        }
        case Item::Kind::Block: {
            const BlockClass c = ClassifyBlock(item.sym);
            // A list block reads as its keyword followed by the list, so `points Array` and
            // `points { ... }` look the same to the builder. A keyword-only block is its keyword
            // alone: `camera { mesh_camera { ... } }` names the camera type (its mesh is not
            // used while the type is not drawn).
            if (c == BlockClass::List || c == BlockClass::KeywordOnly ||
                c == BlockClass::LightPart) {
                Elem key;
                key.isKeyword = true;
                key.sym = item.sym;
                key.loc = item.loc;
                out->push_back(std::move(key));
                if (c == BlockClass::KeywordOnly) return Flow::Normal;
            }
            Elem el;
            el.loc = item.loc;
            el.value = EvalBlock(item);
            if (el.value.kind != ValueKind::None) out->push_back(std::move(el));
            return Flow::Normal;
        }
        case Item::Kind::Declare:
            Declare(item);
            return Flow::Normal;
        case Item::Kind::Undef:
            Undefine(item.sym);
            return Flow::Normal;
        case Item::Kind::Fopen:
            RunFopen(item);
            return Flow::Normal;
        case Item::Kind::Fclose:
            RunFclose(item);
            return Flow::Normal;
        case Item::Kind::Read:
            RunRead(item);
            return Flow::Normal;
        case Item::Kind::Write:
            RunWrite(item);
            return Flow::Normal;
        case Item::Kind::Include:
            Include(item, out);
            return Flow::Normal;
        case Item::Kind::MacroDef:
            if (item.extra->isFunction) {
                Assign(item.sym, FunctionValue(item, Name(item.sym)), item.isLocal, item.loc);
            } else {
                Value m;
                m.kind = ValueKind::Macro;
                m.ref = &item;
                Assign(item.sym, std::move(m), false, item.loc);
            }
            return Flow::Normal;
        case Item::Kind::While:
            return RunWhile(item, out);
        case Item::Kind::For:
            return RunFor(item, out);
        case Item::Kind::If: {
            for (std::size_t i = 0; i < item.exprs.size(); ++i)
                if (IsTrue(EvalFloat(*item.exprs[i]))) return Expand(item.extra->bodies[i], out);
            if (item.hasElse) return Expand(item.extra->bodies.back(), out);
            return Flow::Normal;
        }
        case Item::Kind::Ifdef: {
            bool defined = Lookup(item.sym) != nullptr;
            if (defined && !item.exprs.empty()) {
                // #ifdef (A[i]): the element must exist and be initialised.
                Value a = *Lookup(item.sym);  // a copy: evaluating indices may add names
                if (a.kind != ValueKind::Array) {
                    defined = false;
                } else {
                    const ArrayValue& arr = *a.Arr();
                    std::int64_t flat = 0;
                    bool ok = item.exprs.size() == arr.dims.size();
                    for (std::size_t d = 0; ok && d < item.exprs.size(); ++d) {
                        double f = EvalFloat(*item.exprs[d]);
                        auto ix = static_cast<std::int64_t>(f);
                        if (!(f >= 0) || ix >= arr.dims[d])
                            ok = false;
                        else
                            flat = flat * arr.dims[d] + ix;
                    }
                    defined =
                        ok && arr.elems[static_cast<std::size_t>(flat)].kind != ValueKind::None;
                }
            }
            if (defined != item.negate) return Expand(item.extra->bodies[0], out);
            if (item.hasElse) return Expand(item.extra->bodies[1], out);
            return Flow::Normal;
        }
        case Item::Kind::Switch:
            return RunSwitch(item, out);
        case Item::Kind::Break:
            return Flow::Break;
        case Item::Kind::Default:
            RunDefault(item);
            return Flow::Normal;
        case Item::Kind::Version: {
            languageVersion_ = EvalFloat(*item.expr);
            versionGiven_ = true;
            return Flow::Normal;
        }
        case Item::Kind::Debug: {
            Value v = Eval(*item.expr);
            diags_.Debug(ToStr(v, item.expr->loc));
            return Flow::Normal;
        }
        case Item::Kind::Warning: {
            Value v = Eval(*item.expr);
            diags_.UserWarning(item.loc, ToStr(v, item.expr->loc));
            return Flow::Normal;
        }
        case Item::Kind::Error: {
            Value v = Eval(*item.expr);
            Fail(item.loc, "#error: " + ToStr(v, item.expr->loc));
        }
        case Item::Kind::Unparsed: {
            // A branch that did not parse is now taken: its syntax errors are real.
            for (std::size_t i = 0; i + 1 < item.extra->deferredErrors.size(); ++i)
                diags_.Error(item.extra->deferredErrors[i].first,
                             item.extra->deferredErrors[i].second);
            Fail(item.extra->deferredErrors.back().first, item.extra->deferredErrors.back().second);
        }
    }
    return Flow::Normal;
}

void Evaluator::NoteDeprecation(const Item& item) {
    if (item.extra && item.extra->deprecation) {
        const Expr& message = *item.extra->deprecation;
        deprecated_[item.sym] = {ToStr(Eval(message), message.loc), item.extra->deprecationOnce,
                                 false};
    } else if (!deprecated_.empty()) {
        deprecated_.erase(item.sym);  // declared again without the mark
    }
}

void Evaluator::WarnIfDeprecated(Sym s, SourceLoc at) {
    auto it = deprecated_.find(s);
    if (it == deprecated_.end() || (it->second.once && it->second.warned)) return;
    it->second.warned = true;
    Warn(at, it->second.message);
}

void Evaluator::Declare(const Item& item) {
    Value v = Eval(*item.expr);
    if (v.kind == ValueKind::None && item.expr->kind == Expr::Kind::Block &&
        ClassifyBlock(item.expr->extra->block->sym) == BlockClass::Ignored)
        v.kind = ValueKind::Ignored;  // `#declare N = normal { ... }` as in textures.inc
    if (v.kind == ValueKind::None)
        Fail(item.expr->loc, "the right side of #declare gives no value");
    // A macro's value may end with its own `;` (`#local V = F(1)` with F's body ending in
    // `Q;`, as POV-Ray splices it): a value from a macro call is not held to the rule.
    const bool fromMacro =
        item.expr->kind == Expr::Kind::Call && item.expr->builtin == Builtin::None;
    if (!item.semicolon && v.IsNumeric() && languageVersion_ >= 3.5 && !fromMacro)
        Fail(item.expr->loc,
             "a #declare of a float, vector or colour needs a ';' at its end "
             "(required since language version 3.5)");
    if (item.exprs.empty()) {
        Assign(item.sym, std::move(v), item.isLocal, item.loc);
        NoteDeprecation(item);
        return;
    }
    Value* a = Lookup(item.sym);
    if (!a) Fail(item.loc, "undefined array '" + Name(item.sym) + "'");
    if (a->kind != ValueKind::Array)
        Fail(item.loc, "'" + Name(item.sym) + "' is " + KindName(a->kind) + ", not an array");
    std::vector<std::int64_t> idx;
    for (const ExprPtr& ix : item.exprs) {
        double f = EvalFloat(*ix);
        idx.push_back(
            std::isfinite(f) ? static_cast<std::int64_t>(std::max(-1.0, std::min(f, 9e18))) : -1);
    }
    a = Lookup(item.sym);  // evaluation may have rehashed the table
    std::shared_ptr<ArrayValue>& arr = std::get<std::shared_ptr<ArrayValue>>(a->ref);
    if (idx.size() != arr->dims.size())
        Fail(item.loc, "array '" + Name(item.sym) + "' has " + std::to_string(arr->dims.size()) +
                           " dimension(s), " + std::to_string(idx.size()) + " index(es) given");
    std::int64_t flat = 0;
    for (std::size_t d = 0; d < idx.size(); ++d) {
        if (idx[d] < 0 || idx[d] >= arr->dims[d])
            Fail(item.exprs[d]->loc, "array index " + std::to_string(idx[d]) + " out of range 0.." +
                                         std::to_string(arr->dims[d] - 1));
        flat = flat * arr->dims[d] + idx[d];
    }
    if (arr.use_count() > 1) {  // copy on write
        if (arr->elems.size() >= kLargeCopyElements)
            CheckMemory(item.loc,
                        "copying array '" + Name(item.sym) + "' of " +
                            std::to_string(arr->elems.size()) + " elements",
                        arr->elems.size() * sizeof(Value));
        arr = std::make_shared<ArrayValue>(*arr);
    }
    arr->elems[static_cast<std::size_t>(flat)] = std::move(v);
}

Evaluator::Flow Evaluator::RunWhile(const Item& item, std::vector<Elem>* out) {
    std::int64_t n = 0;
    while (IsTrue(EvalFloat(*item.expr))) {
        StepMemory(item.loc, "in this #while loop");
        if (++n > options_.limits.maxLoopIterations)
            Fail(item.loc, "#while loop exceeded " +
                               std::to_string(options_.limits.maxLoopIterations) +
                               " iterations (Limits::maxLoopIterations; raise it with "
                               "--max-loop-iterations)");
        if (Expand(item.body, out) == Flow::Break) break;
    }
    return Flow::Normal;
}

Evaluator::Flow Evaluator::RunFor(const Item& item, std::vector<Elem>* out) {
    double start = EvalFloat(*item.exprs[0]);
    double end = EvalFloat(*item.exprs[1]);
    double step = item.exprs.size() > 2 ? EvalFloat(*item.exprs[2]) : 1.0;
    if (step == 0 || !std::isfinite(step))
        Fail(item.exprs.size() > 2 ? item.exprs[2]->loc : item.loc,
             "#for step must be a non-zero finite number");
    Assign(item.sym, Value::Float(start), false, item.loc);
    Lookup(item.sym);  // a loop variable need not be used: no unused-declaration warning
    std::int64_t n = 0;
    while (true) {
        Value* var = Lookup(item.sym);
        if (!var || var->kind != ValueKind::Float)
            Fail(item.loc, "#for loop variable '" + Name(item.sym) + "' is no longer a float");
        double i = var->num[0];
        if (step > 0 ? !(i <= end + kEpsilon) : !(i >= end - kEpsilon)) break;
        StepMemory(item.loc, "in this #for loop");
        if (++n > options_.limits.maxLoopIterations)
            Fail(item.loc, "#for loop exceeded " +
                               std::to_string(options_.limits.maxLoopIterations) +
                               " iterations (Limits::maxLoopIterations; raise it with "
                               "--max-loop-iterations)");
        if (Expand(item.body, out) == Flow::Break) break;
        var = Lookup(item.sym);
        if (!var || var->kind != ValueKind::Float)
            Fail(item.loc, "#for loop variable '" + Name(item.sym) + "' is no longer a float");
        var->num[0] += step;
    }
    return Flow::Normal;
}

Evaluator::Flow Evaluator::RunSwitch(const Item& item, std::vector<Elem>* out) {
    double v = EvalFloat(*item.expr);
    bool running = false;
    for (const SwitchCase& c : item.extra->cases) {
        if (!running) {
            if (c.isElse) {
                running = true;
            } else if (c.isRange) {
                double lo = EvalFloat(*c.a), hi = EvalFloat(*c.b);
                running = v >= lo && v <= hi;
            } else {
                running = std::fabs(v - EvalFloat(*c.a)) < kEpsilon;
            }
        }
        if (running && Expand(c.body, out) == Flow::Break) return Flow::Normal;
    }
    return Flow::Normal;
}

void Evaluator::CallMacro(const Expr& call, std::vector<Elem>* out) {
    Value* mv = Lookup(call.sym);
    if (!mv) Fail(call.loc, "undefined macro '" + Name(call.sym) + "'");
    if (mv->kind == ValueKind::Spline) {
        Elem el;
        el.loc = call.loc;
        el.value = CallSpline(call, *std::get<std::shared_ptr<const SplineValue>>(mv->ref));
        out->push_back(std::move(el));
        return;
    }
    if (mv->kind == ValueKind::Function) {
        Elem el;
        el.loc = call.loc;
        el.value =
            CallFunction(call, *std::get<std::shared_ptr<const scene::FunctionProgram>>(mv->ref));
        out->push_back(std::move(el));
        return;
    }
    if (mv->kind != ValueKind::Macro)
        Fail(call.loc, "'" + Name(call.sym) + "' is " + KindName(mv->kind) + ", not a macro");
    const Item& macro = *std::get<const Item*>(mv->ref);
    std::vector<std::pair<const Expr*, Value>> split;  // arguments the count made us re-read
    if (macro.extra->params.size() != call.args.size()) {
        split = SplitMacroArguments(call, macro.extra->params.size());
        if (split.size() != macro.extra->params.size())
            Fail(call.loc, "macro '" + Name(call.sym) + "' takes " +
                               std::to_string(macro.extra->params.size()) + " argument(s), " +
                               std::to_string(call.args.size()) + " given");
    }
    CheckStack(call.loc, "macro calls", callStack_.size());
    StepMemory(call.loc, "in macro calls");
    if (static_cast<int>(callStack_.size()) >= options_.limits.maxMacroDepth)
        Fail(call.loc,
             "macro calls nested deeper than " + std::to_string(options_.limits.maxMacroDepth) +
                 " (Limits::maxMacroDepth; runaway recursion in '" + Name(call.sym) + "'?)");
    Scope scope;
    scope.isMacro = true;
    std::vector<std::pair<Sym, Sym>> byReference;  // parameter -> caller identifier
    for (std::size_t i = 0; i < split.size(); ++i) {
        const Expr& a = *split[i].first;
        if (a.kind == Expr::Kind::Ident && !a.parens)
            byReference.emplace_back(macro.extra->params[i], a.sym);
        scope.vars[macro.extra->params[i]] = std::move(split[i].second);
    }
    for (std::size_t i = 0; split.empty() && i < call.args.size(); ++i) {
        Value arg = EvalMacroArgument(*call.args[i]);
        if (arg.kind == ValueKind::None) Fail(call.args[i]->loc, "macro argument gives no value");
        if (call.args[i]->kind == Expr::Kind::Ident && !call.args[i]->parens)
            byReference.emplace_back(macro.extra->params[i], call.args[i]->sym);
        scope.vars[macro.extra->params[i]] = std::move(arg);
    }
    scopes_.push_back(std::move(scope));
    callStack_.push_back(CallFrame{Name(call.sym), call.loc});
    if (macro.extra->tokens) {
        ExpandSplicedMacro(macro, out);
    } else {
        Expand(macro.body, out);
    }
    callStack_.pop_back();
    // POV-Ray passes identifiers by reference: a #declare to the parameter reaches the caller.
    std::vector<std::pair<Sym, Value>> results;
    for (auto& [param, callerSym] : byReference) {
        auto it = scopes_.back().vars.find(param);
        if (it != scopes_.back().vars.end()) results.emplace_back(callerSym, it->second);
    }
    scopes_.pop_back();
    for (auto& [sym, value] : results)
        if (Value* target = Lookup(sym)) *target = std::move(value);
}

Value Evaluator::EvalMacroArgument(const Expr& a) {
    // A function (or macro) passed by name, `fn_Gradient(fn_test)`, as POV-Ray allows: the
    // parameter then names it, and the body calls it.
    const Value* named = a.kind == Expr::Kind::Ident && !a.parens ? Lookup(a.sym) : nullptr;
    if (named && (named->kind == ValueKind::Macro || named->kind == ValueKind::Function))
        return *named;
    return Eval(a);
}

// POV-Ray reads a macro argument by the type of its value: in `Align_Object(Center_Object(O,
// x) -y, <0, 0, 0>)` (incdemo/shapes.pov) the object ends the first argument, and `-y` is the
// second, though the commas are optional. nsc's parser cannot know the type, so `M(...) -y`
// becomes one subtraction; when a call has too few arguments, such a subtraction (or sum)
// whose left side gives no number is read as two. Every argument is evaluated once, in order.
std::vector<std::pair<const Expr*, Value>> Evaluator::SplitMacroArguments(const Expr& call,
                                                                          std::size_t wanted) {
    std::vector<std::pair<const Expr*, Value>> args;
    std::size_t missing = wanted > call.args.size() ? wanted - call.args.size() : 0;
    for (const ExprPtr& a : call.args) {
        const bool candidate = missing > 0 && a->kind == Expr::Kind::Binary && !a->parens &&
                               (a->op == '-' || a->op == '+') &&
                               a->args[0]->kind == Expr::Kind::Call &&
                               a->args[0]->builtin == Builtin::None;
        if (!candidate) {
            args.emplace_back(a.get(), EvalMacroArgument(*a));
            continue;
        }
        Value left = Eval(*a->args[0]);
        if (left.IsNumeric() || left.kind == ValueKind::None) return {};  // a real subtraction
        Value right = Eval(*a->args[1]);
        if (a->op == '-') {
            if (!right.IsNumeric())
                Fail(a->args[1]->loc,
                     std::string("operator '-' needs a number, got ") + KindName(right.kind));
            for (int i = 0; i < right.n; ++i) right.num[i] = -right.num[i];
        }
        args.emplace_back(a->args[0].get(), std::move(left));
        args.emplace_back(a->args[1].get(), std::move(right));
        --missing;
    }
    return args;
}

Value Evaluator::EvalMacroValue(const Expr& e) {
    std::vector<Elem> elems;
    CallMacro(e, &elems);
    const Elem* found = nullptr;
    for (const Elem& el : elems) {
        if (el.isKeyword)
            Fail(el.loc, "macro '" + Name(e.sym) + "' used as a value produced the keyword '" +
                             Name(el.sym) + "'");
        if (el.value.kind == ValueKind::None) continue;
        if (found)
            Fail(e.loc, "macro '" + Name(e.sym) +
                            "' used as a value produced more than one "
                            "value");
        found = &el;
    }
    if (!found) Fail(e.loc, "macro '" + Name(e.sym) + "' used as a value produced no value");
    return found->value;
}

// ---- include ----

void Evaluator::Include(const Item& item, std::vector<Elem>* out) {
    Value nameValue = Eval(*item.expr);
    if (nameValue.kind != ValueKind::String)
        Fail(item.expr->loc,
             std::string("#include expects a file name string, got ") + KindName(nameValue.kind));
    const std::string& name = nameValue.Str();
    FileRead read = Files().Find(name, FolderOf(item.loc.file), MaxFileBytes());
    if (read.status != FileRead::Status::Ok) {
        std::string message = FileReadMessage(read, "include file", name, Files());
        if (read.status == FileRead::Status::NotFound) {
            std::string searched;
            for (const std::string& d : Files().SearchFolders(FolderOf(item.loc.file)))
                searched += (searched.empty() ? "" : ", ") + d;
            message += " (searched " + searched + ")";
        }
        Fail(item.expr->loc, message);
    }
    const std::string found = read.path;
    std::string text = std::move(read.text);
    std::error_code ec;
    std::string canonical = fs::weakly_canonical(found, ec).string();
    // As in POV-Ray, a file may include itself, directly or through others: an #ifndef guard
    // or a counter stops the recursion. Only recursion that never stops is an error, caught
    // by the depth limit; when the file is already open that is an include cycle, and the
    // message names it.
    if (static_cast<int>(includeStack_.size()) >= options_.limits.maxIncludeDepth) {
        std::string limit = std::to_string(options_.limits.maxIncludeDepth) +
                            " files (Limits::maxIncludeDepth; raise it with --max-include-depth";
        if (std::find(includeCanonical_.begin(), includeCanonical_.end(), canonical) ==
            includeCanonical_.end())
            Fail(item.loc, "#include nested deeper than " + limit + ")");
        // Name the chain from the main file to the first file that comes round again.
        std::string chain;
        std::vector<std::string_view> seen;
        bool repeated = false;
        for (std::size_t i = 0; i < includeStack_.size() && !repeated; ++i) {
            const std::string& c = includeCanonical_[i];
            repeated = !c.empty() && std::find(seen.begin(), seen.end(), c) != seen.end();
            seen.push_back(c);
            chain += sources_.File(includeStack_[i]).name + " -> ";
        }
        if (!repeated) chain += name + " -> ";
        Fail(item.loc, "include cycle: " + chain + "... reached the include depth limit of " +
                           limit + "; a file meant to be read once needs an #ifndef guard)");
    }
    CheckStack(item.loc, "#include files", includeStack_.size());
    CheckMemory(item.loc, "include file '" + name + "'", text.size());
    int file = sources_.Add(name, found, std::move(text), item.loc);
    auto t0 = std::chrono::steady_clock::now();
    int before = diags_.ErrorCount();
    std::unique_ptr<Program> program;
    {
        TokenStream tokens(sources_.File(file).text, file, names_);
        program = Parse(tokens, file, names_, diags_, /*included=*/true, &stack_, &memory_);
    }  // the tokens go before evaluation starts
    parseSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (diags_.ErrorCount() > before) throw EvalAbort{};
    programs_.push_back(std::move(program));
    const Program& prog = *programs_.back();
    includeStack_.push_back(file);
    includeCanonical_.push_back(std::move(canonical));
    scopes_.emplace_back();
    // An include is not a statement list of its own: what it produces joins the includer's
    // block (POV-Ray allows #include inside an object).
    Expand(prog.items, out);
    scopes_.pop_back();
    includeStack_.pop_back();
    includeCanonical_.pop_back();
}

}  // namespace nsc::lang
