// The language front end's public interface: a scene file in, a scene description out.
//
// Design note. This is all the nsc executable (and any other client) sees of `lang`: the lexer,
// parser, AST and evaluator behind it are internal. Diagnostics go to a sink the caller owns;
// nothing here prints on its own or exits.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/scene/description.h"
#include "renderer/scene/queries.h"

namespace nsc::lang {

/// \brief Caps that turn runaway scenes into errors instead of hangs or crashes.
struct Limits {
    std::int64_t maxLoopIterations = 10'000'000;  ///< per #while / #for loop
    int maxMacroDepth = 200;                      ///< nested macro calls
    int maxIncludeDepth = 64;
    std::int64_t maxArraySize = 50'000'000;   ///< elements in one array
    std::int64_t maxStringLength = 64 << 20;  ///< characters in one string
    std::int64_t maxObjects = 20'000'000;
    std::int64_t maxFileBytes = std::int64_t(1) << 30;  ///< one scene or include file
    /// Resident memory the evaluation may bring the process to (memory_budget.h); 0: none.
    std::int64_t maxMemoryBytes = 0;
};

/// \brief What the command line can set before the scene is read.
struct Options {
    std::vector<std::string> includePaths;  ///< -I, searched after the including file's folder
    bool useEnvironmentIncludePath = true;  ///< NSC_INCLUDE_PATH, after includePaths
    std::string stdlibDir;                  ///< the model library, searched last; empty: none
    /// Folders a scene may read besides its own folder, the include path and the model library
    /// (--allow-read; POV-Ray's I/O restrictions).
    std::vector<std::string> allowRead;
    /// Folders a scene may write (#fopen ... write) besides its own folder: the output image's
    /// folder (set by the command) and those allowed with --allow-write.
    std::vector<std::string> writeFolders;
    std::vector<std::string> allowWrite;
    std::vector<std::pair<std::string, std::string>> defines;  ///< -D NAME=VALUE, in order
    int imageWidth = 800, imageHeight = 600;
    double clock = 0.0, clockDelta = 0.0;
    int frameNumber = 0, initialFrame = 0, finalFrame = 0;  // POV-Ray without animation
    double initialClock = 0.0, finalClock = 0.0;
    Limits limits{};
    bool warnUnused = true;
    /// --strict: a construct nsc reads but does not draw is an error, not a warning.
    bool strict = false;
    /// Makes what answers trace(), inside(), min_extent() and max_extent() (the renderer's
    /// geometry, scene/queries.h); called at the first such call. Empty: those calls are an
    /// error that says so (a front end without the renderer).
    std::function<std::unique_ptr<scene::SceneQueries>()> sceneQueries;
};

/// \brief One message for the user, already formatted as
/// `file:line:col: error: message`, the source line, a caret, and `note:` lines.
struct Diagnostic {
    enum class Severity { Note, Warning, Error, Debug };
    Severity severity = Severity::Error;
    std::string text;  ///< complete, ready to print (ends with a newline)
};

using DiagnosticSink = std::function<void(const Diagnostic&)>;

struct Result {
    std::optional<scene::Description> scene;  ///< set when there were no errors
    std::string inputError;  ///< the scene file could not be read: why (nothing was evaluated)
    std::vector<std::string> filesRead;  ///< the scene file and every file it included
    int errors = 0;
    int warnings = 0;
    double parseSeconds = 0, evaluateSeconds = 0;
};

/// Reads, parses and evaluates a scene file ("-": standard input). A file that cannot be read
/// (missing, a folder or a device, a FIFO without a writer) sets Result::inputError.
Result EvaluateFile(const std::string& path, const Options& options, const DiagnosticSink& sink);

/// The same for text held in memory (`name` is used in messages and to resolve includes).
Result EvaluateString(const std::string& text, const std::string& name, const Options& options,
                      const DiagnosticSink& sink);

/// Writes the evaluated scene as `nsc dump` shows it: stable order, one object per index.
std::string DumpScene(const scene::Description& scene, bool json);

/// What the language's tables hold, for `nsc --help` and the docs: the shapes it builds
/// (build/shape_table.cpp) and the directives it runs (syntax/parser.cpp), in table order.
std::vector<std::string_view> ShapeKeywords();
std::vector<std::string_view> DirectiveNames();

}  // namespace nsc::lang
