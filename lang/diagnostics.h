// Source locations and the one diagnostics path of the language front end.
//
// Design note. Every token, AST node and value carries a SourceLoc (file index, line, column).
// The SourceManager owns the text of every file read so a message can quote its line and
// name the include chain; the Diagnostics object formats `file:line:col: error: message`, the
// source line, a caret and `note:` lines (include chain, then the macro-call chain the
// evaluator reports through a callback) and hands the text to the caller's sink. Nothing here
// prints or exits.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/lang.h"

namespace nsc::lang {

/// \brief A position in a source file; file < 0 means "no location" (command line, built-in).
struct SourceLoc {
    int file = -1;
    int line = 0;
    int column = 0;
};

/// \brief One file's text, with where it was included from.
struct SourceFile {
    std::string name;  ///< as shown in messages
    std::string path;  ///< resolved path on disk (empty for in-memory text)
    std::string text;
    std::vector<std::size_t> lineStarts;
    SourceLoc includedFrom{};
};

class SourceManager {
  public:
    int Add(std::string name, std::string path, std::string text, SourceLoc includedFrom);
    const SourceFile& File(int index) const { return files_[static_cast<std::size_t>(index)]; }
    int Count() const { return static_cast<int>(files_.size()); }
    std::string_view Line(int file, int line) const;

  private:
    std::deque<SourceFile> files_;  ///< a deque: File() references survive later Add()s
};

/// \brief One frame of the macro-call chain, for `note:` lines.
struct CallFrame {
    std::string macroName;
    SourceLoc callLoc;
};

class Diagnostics {
  public:
    Diagnostics(const SourceManager& sources, const DiagnosticSink& sink)
        : sources_(sources), sink_(sink) {}

    void Error(SourceLoc loc, const std::string& message);
    void Warning(SourceLoc loc, const std::string& message);
    /// `#debug` text: wrapped at 80 columns across calls, as POV-Ray's console does.
    void Debug(std::string_view text);
    /// `#warning` text, printed the way POV-Ray prints it.
    void UserWarning(SourceLoc loc, const std::string& message);
    /// Forgets an unfinished #debug line at the end of a run, as POV-Ray's console does.
    void DropPartialDebugLine();

    int ErrorCount() const { return errors_; }
    int WarningCount() const { return warnings_; }
    std::string Where(SourceLoc loc) const;  ///< "file:line:col"

    /// The evaluator's live macro-call stack, read when a message is formatted.
    const std::vector<CallFrame>* callStack = nullptr;
    int maxErrors = 50;

  private:
    struct Note {
        std::string where, message;
    };
    void AppendChain(std::string& text, const std::vector<Note>& notes, std::size_t begin,
                     std::size_t end, const char* what);
    void Emit(Diagnostic::Severity severity, const char* label, SourceLoc loc,
              const std::string& message);

    const SourceManager& sources_;
    const DiagnosticSink& sink_;
    int errors_ = 0, warnings_ = 0;
    std::string pendingDebug_;  ///< #debug text after the last newline, not yet printed
};

}  // namespace nsc::lang
