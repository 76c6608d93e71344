// The tree-walking evaluator: runs a parsed Program and builds a scene::Description.
//
// Design note. Directives execute as the tree is walked; blocks (`sphere { ... }`) are first
// expanded into a flat stream of evaluated elements (keywords and values, with #if, #while and
// macro calls already run in place) and then read by the builder for their keyword, which is
// how POV-Ray lets a macro or an #if supply any part of an object. Symbol tables are a stack
// of hash maps over interned names (global, then one per include file and per macro call);
// lookup is dynamic, innermost first, as in POV-Ray. An error is reported where it happens
// (with the macro-call chain) and then unwinds the whole evaluation: like POV-Ray, evaluation
// stops at its first error, while the parser reports several syntax errors per file.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/eval/value.h"
#include "lang/io/file_access.h"
#include "lang/io/scene_file.h"
#include "lang/lang.h"
#include "lang/memory_budget.h"
#include "lang/stack_guard.h"
#include "lang/syntax/ast.h"
#include "lang/syntax/lexer.h"

namespace nsc::lang {

/// Thrown after an error has been reported, to unwind the evaluation.
struct EvalAbort {};

/// \brief One element of an expanded block: a keyword or an evaluated value.
struct Elem {
    bool isKeyword = false;
    Sym sym = 0;
    Value value;
    SourceLoc loc{};
};

class Evaluator {
  public:
    Evaluator(const Options& options, SourceManager& sources, Diagnostics& diags);

    /// Runs a file already loaded into the SourceManager.
    void RunFile(int file);
    /// Declares NAME = VALUE (a float, vector or string expression) before the scene runs.
    bool Define(const std::string& name, const std::string& valueText);
    scene::Description& Scene() { return scene_; }
    /// What the atmosphere takes from the whole scene once it is read (lang/build/atmosphere.cpp).
    void FinishAtmosphere();
    /// Once the scene is read: POV-Ray's legacy gamma mode (scene::Settings::legacyGamma).
    void FinishGamma();
    double parseSeconds = 0;

    // ---- used by the builders (objects.cpp) and built-ins (builtins.cpp) ----
    [[noreturn]] void Fail(SourceLoc loc, const std::string& message);
    void Warn(SourceLoc loc, const std::string& message);
    /// True the first time `key` is asked for in this evaluation: warnings given once per
    /// scene (an ignored keyword is named once, however often the scene uses it).
    bool FirstTime(const std::string& key) { return warnedOnce_.insert(key).second; }
    /// A construct POV-Ray has that nsc reads but does not draw: one warning per `key` per
    /// scene, naming it and the place; an error under --strict (Options::strict).
    void Unsupported(SourceLoc loc, const std::string& key, const std::string& message);
    const std::string& Name(Sym s) const { return names_.Name(s); }

  private:
    friend class BlockReader;
    enum class Flow { Normal, Break };
    struct Scope {
        std::unordered_map<Sym, Value> vars;
        std::unordered_map<Sym, SourceLoc> declaredAt;  ///< for unused-declaration warnings
        bool isMacro = false;
    };
    struct MacroCall;

    // statements
    Flow Expand(const ItemList& items, std::vector<Elem>* out);
    Flow ExpandItem(const Item& item, std::vector<Elem>* out);
    void TopLevel(std::vector<Elem>& elems);
    void Declare(const Item& item);
    void Include(const Item& item, std::vector<Elem>* out);
    Flow RunFor(const Item& item, std::vector<Elem>* out);
    Flow RunWhile(const Item& item, std::vector<Elem>* out);
    Flow RunSwitch(const Item& item, std::vector<Elem>* out);
    void CallMacro(const Expr& call, std::vector<Elem>* out);
    // ---- a macro body kept as tokens, spliced per call (spliced_macros.cpp) ----
    void ExpandSplicedMacro(const Item& macro, std::vector<Elem>* out);
    void SpliceTokens(const MacroTokens& body, std::size_t begin, std::size_t end,
                      std::vector<Token>* out, std::string* choices);
    bool SpliceCondition(const MacroTokens& body, std::size_t begin, std::size_t end,
                         bool definedTest);
    std::map<std::pair<const Item*, std::string>, std::unique_ptr<Program>> splicedMacros_;
    Value EvalMacroArgument(const Expr& a);
    std::vector<std::pair<const Expr*, Value>> SplitMacroArguments(const Expr& call,
                                                                   std::size_t wanted);

    // symbols
    Value* Lookup(Sym s);
    /// `#declare deprecated [once] "message" N`: uses of N warn (the first only, with once).
    struct Deprecation {
        std::string message;
        bool once = false, warned = false;
    };
    std::unordered_map<Sym, Deprecation> deprecated_;
    void NoteDeprecation(const Item& item);
    void Assign(Sym s, Value v, bool local, SourceLoc loc);
    void CheckUnused(Scope& scope);

  public:
    void WarnIfDeprecated(Sym s, SourceLoc at);
    // expressions
    Value Eval(const Expr& e);
    // Eval's cases with more than a line each (expr.cpp).
    Value EvalUnary(const Expr& e);
    Value EvalBinary(const Expr& e);
    Value EvalVector(const Expr& e);
    Value EvalMember(const Expr& e);
    Value EvalIndex(const Expr& e);
    Value EvalDirectivesValue(const Expr& e);
    double EvalFloat(const Expr& e);
    Value EvalBuiltin(const Expr& e);
    // EvalBuiltin's families (builtins.cpp), by the ranges of the Builtin enum (ast.h).
    Value EvalMathBuiltin(const Expr& e);
    Value EvalArithmeticBuiltin(const Expr& e);
    Value EvalVectorBuiltin(const Expr& e);
    Value EvalStringBuiltin(const Expr& e);
    Value EvalQueryBuiltin(const Expr& e);
    Value EvalConstantBuiltin(const Expr& e);
    Value EvalColor(const Expr& e);
    Value EvalBlock(const Item& block);
    Value EvalArrayDecl(const Expr& e);
    Value EvalMacroValue(const Expr& e);
    std::vector<Value> EvalDirectives(const Expr& e);
    void CheckMacroSplice(const Expr& binary);
    Value EvalSplicedVector(const Expr& e);
    double ToFloat(const Value& v, SourceLoc loc, const char* what = "a float");
    glm::dvec3 ToVec3(const Value& v, SourceLoc loc, const char* what = "a vector");
    scene::Color ToColor(const Value& v, SourceLoc loc);
    std::string ToStr(const Value& v, SourceLoc loc);
    void CheckLength(std::size_t length, SourceLoc loc);

    // builders (objects.cpp); each reads the expanded block content
    Value BuildObject(Sym keyword, std::vector<Elem>& elems, SourceLoc loc);
    Value BuildPigment(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildColorMap(std::vector<Elem>& elems, SourceLoc loc);
    /// pigment_map and texture_map (lang/build/texture_maps.cpp): `isTexture` picks which.
    Value BuildBlendMap(std::vector<Elem>& elems, SourceLoc loc, bool isTexture);
    /// One `[value BODY]` of a pigment_map or texture_map: [value, pigment or texture].
    Value BuildMapEntry(std::vector<Elem>& elems, SourceLoc loc, bool isTexture);
    /// material { texture {...} interior_texture {...} interior {...} } (texture_maps.cpp).
    Value BuildMaterial(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildClipBound(Sym keyword, std::vector<Elem>& elems, SourceLoc loc);
    Value BuildWarp(std::vector<Elem>& elems, SourceLoc loc);  // lang/build/warps.cpp
    Value BuildFinish(std::vector<Elem>& elems, SourceLoc loc);
    /// normal { }, slope_map { }, normal_map { } (normals.cpp). `droppedBlock`: the block held
    /// one nsc ignores (it may have been the pattern).
    Value BuildNormal(std::vector<Elem>& elems, SourceLoc loc, bool droppedBlock = false);
    Value BuildSlopeMap(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildNormalMap(std::vector<Elem>& elems, SourceLoc loc);
    /// `[value normal body]` of a normal_map: a list of the value and the normal.
    Value BuildNormalMapEntry(std::vector<Elem>& elems, SourceLoc loc);
    bool normalMapEntries_ = false;  ///< expanding a normal_map's body
    bool blobBody_ = false;        ///< expanding a blob's body (its sphere and cylinder components)
    bool readingDefault_ = false;  ///< expanding #default's body
    /// `#default { normal { bump_size 2 } }`: a normal without a pattern, which later normals
    /// start from (POV-Ray keeps it as the default texture's normal, unfinished).
    std::optional<scene::Normal> defaultNormalTemplate_;
    Value BuildTexture(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildTiles(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildInterior(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildCamera(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildTransform(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildList(std::vector<Elem>& elems, SourceLoc loc);
    /// pattern { } (patterns.cpp). What nsc cannot compute yet (a pattern or modifier) is named
    /// in `unevaluated`; the function then gives 0, with a warning where it is called.
    scene::Pattern BuildPattern(std::vector<Elem>& elems, SourceLoc loc, std::string* unevaluated);
    void BuildGlobalSettings(std::vector<Elem>& elems, SourceLoc loc);
    void BuildBackground(std::vector<Elem>& elems, SourceLoc loc);
    // sky_sphere, fog and rainbow (lang/build/atmosphere.cpp); AddAtmosphere puts one, given
    // at top level, into the scene.
    Value BuildSkySphere(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildFog(std::vector<Elem>& elems, SourceLoc loc);
    Value BuildRainbow(std::vector<Elem>& elems, SourceLoc loc);
    void AddAtmosphere(const Elem& el);
    /// image_map { }, image_pattern { }, bump_map { }, material_map { } (image_maps.cpp): a
    /// pigment of the image; bump_map a normal (marked n = 1), material_map a texture.
    Value BuildImageBlock(Sym keyword, std::vector<Elem>& elems, SourceLoc loc);
    /// #default: the texture, pigment or finish later textures and objects start from.
    void RunDefault(const Item& item);
    // ---- #fopen, #fclose, #read, #write (file_directives.cpp) ----
    void RunFopen(const Item& item);
    void RunFclose(const Item& item);
    void RunRead(const Item& item);
    void RunWrite(const Item& item);
    /// The file #read or #write names, open in the right direction, else an error.
    std::shared_ptr<SceneFile> OpenFile(const Item& item, SceneFile::Mode mode);
    /// Removes `s` from the innermost scope that has it (#undef, a file read to its end).
    void Undefine(Sym s);
    // ---- spline { } and S(t) (splines.cpp) ----
    Value BuildSpline(std::vector<Elem>& elems, SourceLoc loc);
    /// Marks the identifiers of items nsc does not run as used (blocks.cpp).
    void MarkUsed(const ItemList& items);
    void MarkUsed(const Expr& e);
    Value CallSpline(const Expr& call, const SplineValue& spline);
    // ---- function { } (functions.cpp) ----
    /// The value a function declaration gives: its compiled program, or (for the bodies nsc
    /// keeps as macros: transform functions, bodies that did not parse) the macro itself.
    Value FunctionValue(const Item& definition, const std::string& name);
    std::shared_ptr<const scene::FunctionProgram> PatternFunction(const Item& block,
                                                                  const std::string& name);
    std::shared_ptr<const scene::FunctionProgram> PigmentFunction(const Item& block,
                                                                  const std::string& name);
    /// F(x, y, z) of `function { pigment { } }`: the pigment's colour, from the renderer.
    Value CallPigmentFunction(const Expr& call, const scene::FunctionProgram& program);
    /// The renderer's answers (Options::sceneQueries), made at the first question; without
    /// them, an error that says `asker` needs them.
    scene::SceneQueries& Queries(SourceLoc at, const std::string& asker);
    /// F(a, b, c) of a compiled function, run now.
    Value CallFunction(const Expr& call, const scene::FunctionProgram& program);
    /// An identifier as a function body names it (the compiler's view of the symbol table).
    const Value* LookupForFunction(Sym s) { return Lookup(s); }
    // ---- trace(), inside(), min_extent(), max_extent() (scene_queries.cpp) ----
    Value EvalSceneQuery(const Expr& e);
    /// The renderer's handle of the object `arg` gives, added at its first query.
    scene::SceneQueries::Handle QueryObject(const Expr& arg, const std::string& function);
    scene::Texture defaultTexture_;
    bool IsIgnoredBlock(const std::string& keyword) const;
    enum class BlockClass : std::uint8_t {
        Unknown,
        Ignored,
        KeywordOnly,  ///< read as its keyword alone, the content unused (mesh_camera { })
        Spline,
        Unsupported,
        Pigment,
        ColorMap,         ///< color_map / colour_map
        PigmentMap,       ///< pigment_map: entries are pigment bodies
        TextureMap,       ///< texture_map: entries are texture bodies
        Tiles,            ///< tiles { T... tile2 T... }: a checker of two textures
        InteriorTexture,  ///< interior_texture: a texture block, for the inside
        PigmentPattern,   ///< pigment_pattern: a pigment block, as a pattern
        Material,
        Warp,       ///< warp { } in a pattern
        ClipBound,  ///< clipped_by { }, bounded_by { }
        MapEntry,   ///< `[0.5 color Red]` in a map: a list of its values
        Finish,
        Normal,
        SlopeMap,
        NormalMap,
        Texture,
        Interior,
        Camera,
        Transform,
        GlobalSettings,
        Background,
        SkySphere,
        Fog,
        Rainbow,
        ImageBlock,  ///< image_map, image_pattern, bump_map
        List,
        LightPart,  ///< looks_like, projected_through: read as its keyword, then its object
        TrimPart,   ///< a nurbs_patch's trimmed_by, loop, nurbs_curve (build/trim_builder.cpp)
        Object,
        Bad,
    };
    /// object { O c1, c2 } in a pigment, pattern, texture or normal (`in`, object_pattern.cpp):
    /// a pigment, texture or normal of the object pattern, marked n = 2.
    Value BuildObjectPattern(std::vector<Elem>& elems, SourceLoc loc, BlockClass in);
    Value BuildLightPart(std::vector<Elem>& elems, SourceLoc loc);  ///< build/lights.cpp
    /// The object pattern's answer to "inside", from the scene queries (object_pattern.cpp).
    std::shared_ptr<const scene::PatternObject> AnswerInside(
        SourceLoc objectAt, const std::shared_ptr<const ObjNode>& node);
    /// Which map the `[ ... ]` entries being expanded belong to: their bodies are read as
    /// pigments or textures there, as lists of values elsewhere.
    BlockClass mapEntryOf_{};
    /// The texture or object block being expanded and its elements read so far: a pigment,
    /// normal or finish block right inside it starts from the texture's (or the object's
    /// texture's) own (texture_channel_base.cpp).
    struct ChannelParent {
        const std::vector<Elem>* elems = nullptr;
        bool isTexture = false;     ///< a texture block (else an object)
        bool copiesObject = false;  ///< `object { O ... }`: its first element is the copied object
    };
    ChannelParent channelParent_;
    void StartFromTextureChannel(BlockClass c, const ChannelParent& parent,
                                 std::vector<Elem>& elems, SourceLoc at);
    BlockClass ClassifyBlock(Sym keyword);
    std::vector<BlockClass> blockClass_;  ///< by keyword Sym; Unknown until first classified

    const Options& options_;
    SourceManager& sources_;
    Diagnostics& diags_;
    Interner names_;
    bool placeholderObject_ = false;  ///< building the empty stand-in for an unsupported object
    scene::Description scene_;
    bool cameraSet_ = false;

  private:
    std::vector<std::unique_ptr<Program>> programs_;  ///< kept alive: macros point into them
    std::vector<ExprPtr> keepAlive_;
    std::vector<Scope> scopes_;
    std::vector<CallFrame> callStack_;
    std::vector<int> includeStack_;              ///< file indices being evaluated
    std::vector<std::string> includeCanonical_;  ///< their canonical paths ("" for text)
    StackGuard stack_;                           ///< from where RunFile started
    void CheckStack(SourceLoc loc, const char* what, std::size_t depth);
    std::optional<FileAccess> files_;    ///< set by the first RunFile, from the scene's folder
    std::optional<WriteAccess> writes_;  ///< likewise: the folders #fopen may write
    /// Made at the first trace() and the like; shared with the object patterns that ask it.
    std::shared_ptr<scene::SceneQueries> queries_;
    /// Objects already handed to queries_, kept alive so that their address stays theirs.
    std::unordered_map<const ObjNode*,
                       std::pair<std::shared_ptr<const ObjNode>, scene::SceneQueries::Handle>>
        queried_;
    MemoryBudget memory_{0};
    std::unordered_set<std::string> warnedOnce_;

  public:
    // ---- files the scene reads (file_access.h) ----
    FileAccess& Files() { return *files_; }
    /// The folder of source file `file`: where its relative names are looked up first.
    std::string FolderOf(int file) const;
    std::size_t MaxFileBytes() const;
    /// The message for a failed allocation while `doing` something.
    std::string OutOfMemory(const std::string& doing) const;
    /// Copying an object value deep-copies its CSG tree: the memory budget is asked first.
    void CheckCopy(SourceLoc loc, const ObjNode& object) {
        if (object.parts >= 256)
            CheckMemory(loc, "a copy of an object of " + std::to_string(object.parts) + " parts",
                        object.parts * sizeof(ObjNode));
    }
    /// Fails at `loc` when `moreBytes` for `what` do not fit in the memory budget.
    void CheckMemory(SourceLoc loc, const std::string& what, std::size_t moreBytes);
    /// One step of growth of `what` (an object, a loop iteration): checked now and then.
    void StepMemory(SourceLoc loc, const char* what) {
        if (std::string why = memory_.Step(what); !why.empty()) Fail(loc, why);
    }

  private:
    double languageVersion_ = 3.7;
    bool versionGiven_ = false;  ///< a #version was run (POV-Ray assumes 3.62 without one)

  public:
    // random streams (POV-Ray 3.7's generator)
    std::vector<std::uint32_t> randStreams_;
    std::int64_t objectCount_ = 0;
};

}  // namespace nsc::lang
