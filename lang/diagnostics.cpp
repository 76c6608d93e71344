#include "lang/diagnostics.h"

namespace nsc::lang {

int SourceManager::Add(std::string name, std::string path, std::string text,
                       SourceLoc includedFrom) {
    SourceFile f;
    f.name = std::move(name);
    f.path = std::move(path);
    f.text = std::move(text);
    f.includedFrom = includedFrom;
    f.lineStarts.push_back(0);
    for (std::size_t i = 0; i < f.text.size(); ++i)
        if (f.text[i] == '\n') f.lineStarts.push_back(i + 1);
    files_.push_back(std::move(f));
    return static_cast<int>(files_.size()) - 1;
}

std::string_view SourceManager::Line(int file, int line) const {
    if (file < 0 || file >= Count()) return {};
    const SourceFile& f = File(file);
    if (line < 1 || static_cast<std::size_t>(line) > f.lineStarts.size()) return {};
    std::size_t begin = f.lineStarts[static_cast<std::size_t>(line - 1)];
    std::size_t end = f.text.find('\n', begin);
    if (end == std::string::npos) end = f.text.size();
    if (end > begin && f.text[end - 1] == '\r') --end;
    return std::string_view(f.text).substr(begin, end - begin);
}

std::string Diagnostics::Where(SourceLoc loc) const {
    if (loc.file < 0 || loc.file >= sources_.Count()) return "<command line>";
    return sources_.File(loc.file).name + ":" + std::to_string(loc.line) + ":" +
           std::to_string(loc.column);
}

// A runaway recursion (200 macro calls, 64 includes) would bury the message under hundreds of
// identical notes: long chains show their innermost and outermost links only.
void Diagnostics::AppendChain(std::string& text, const std::vector<Note>& notes, std::size_t begin,
                              std::size_t end, const char* what) {
    constexpr std::size_t kKeep = 6;  // at each end
    for (std::size_t i = begin; i < end; ++i) {
        if (end - begin > 2 * kKeep + 1 && i == begin + kKeep) {
            std::size_t skipped = end - begin - 2 * kKeep;
            text += notes[i].where + ": note: ... and " + std::to_string(skipped) + " more " +
                    what + " ...\n";
            i = end - kKeep - 1;
            continue;
        }
        text += notes[i].where + ": note: " + notes[i].message + "\n";
    }
}

namespace {
// A message may carry a scene's strings (#error, a file name): their control bytes (a NUL would
// end the message where it is printed) are shown as escapes, newlines and tabs kept.
std::string Printable(const std::string& message) {
    std::string out;
    for (char c : message) {
        unsigned char u = static_cast<unsigned char>(c);
        if (u < 32 && c != '\n' && c != '\t') {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", u);
            out += buf;
        } else {
            out += c;
        }
    }
    return out;
}
}  // namespace

void Diagnostics::Emit(Diagnostic::Severity severity, const char* label, SourceLoc loc,
                       const std::string& message) {
    std::string text = Where(loc) + ": " + label + ": " + Printable(message) + "\n";
    std::string_view line = sources_.Line(loc.file, loc.line);
    if (!line.empty() || loc.file >= 0) {
        // Quote the line with non-printable bytes replaced so binary junk cannot garble a
        // terminal; the caret lines up because the replacement is one byte per byte.
        std::string quoted;
        for (char c : line) {
            unsigned char u = static_cast<unsigned char>(c);
            quoted += (u == '\t') ? ' ' : (u < 32 || u == 127) ? '?' : c;
        }
        if (loc.file >= 0) {
            // Very long lines (generated or binary files) are shown as a window around the
            // column so one message stays readable.
            std::size_t col = static_cast<std::size_t>(std::max(1, loc.column));
            std::string prefix;
            if (quoted.size() > 160) {
                std::size_t start = col > 80 ? col - 80 : 0;
                quoted = quoted.substr(start, 160);
                if (start > 0) {
                    prefix = "...";
                    col = col - start + 3;
                }
            }
            text += "  " + prefix + quoted + "\n  ";
            text += std::string(col - 1, ' ') + "^\n";
        }
    }
    // Macro-call chain, innermost first, then the include chain.
    std::vector<Note> notes;
    if (callStack) {
        for (auto it = callStack->rbegin(); it != callStack->rend(); ++it)
            notes.push_back({Where(it->callLoc), "in macro '" + it->macroName + "' called here"});
    }
    std::size_t macroNotes = notes.size();
    int file = loc.file;
    int guard = 0;
    while (file >= 0 && file < sources_.Count() && guard++ < 100000) {
        SourceLoc from = sources_.File(file).includedFrom;
        if (from.file < 0) break;
        notes.push_back({Where(from), "in file included from here"});
        file = from.file;
    }
    AppendChain(text, notes, 0, macroNotes, "macro calls");
    AppendChain(text, notes, macroNotes, notes.size(), "included files");
    sink_(Diagnostic{severity, text});
}

void Diagnostics::Error(SourceLoc loc, const std::string& message) {
    ++errors_;
    if (errors_ > maxErrors) return;
    Emit(Diagnostic::Severity::Error, "error", loc, message);
    if (errors_ == maxErrors)
        sink_(Diagnostic{Diagnostic::Severity::Note, "note: too many errors, stopping\n"});
}

void Diagnostics::Warning(SourceLoc loc, const std::string& message) {
    ++warnings_;
    if (warnings_ > 200) return;
    Emit(Diagnostic::Severity::Warning, "warning", loc, message);
}

void Diagnostics::UserWarning(SourceLoc loc, const std::string& message) {
    ++warnings_;
    std::string name = loc.file >= 0 ? sources_.File(loc.file).name : "<command line>";
    sink_(Diagnostic{Diagnostic::Severity::Warning, "File '" + name + "' line " +
                                                        std::to_string(loc.line) +
                                                        ": Parse Warning: " + message + "\n"});
}

void Diagnostics::Debug(std::string_view text) {
    // POV-Ray's console wraps at 80 columns. When a character would be the 81st, the line
    // breaks at its last space (the space starts the next line), whichever #debug wrote it,
    // when that space stands past column 60 (within the last 19 columns); else hard at 80.
    // pendingDebug_ holds the line being written (POV-Ray's debug stream prints whole lines
    // only: a partial line waits for its newline, and one still open when parsing ends is lost).
    for (char c : text) {
        if (c == '\n' || c == '\r') {
            pendingDebug_ += '\n';
            continue;
        }
        const std::size_t lineStart = pendingDebug_.rfind('\n') + 1;  // npos + 1 == 0
        if (pendingDebug_.size() - lineStart >= 80) {
            // The last space past column 60 of this line: only its last 19 columns are searched.
            std::size_t sp = pendingDebug_.size();
            while (sp > lineStart + 61 && pendingDebug_[sp - 1] != ' ') --sp;
            if (sp > lineStart + 61)
                pendingDebug_.insert(sp - 1, 1, '\n');
            else
                pendingDebug_ += '\n';
        }
        pendingDebug_ += c;
    }
    std::size_t lastNewline = pendingDebug_.rfind('\n');
    if (lastNewline == std::string::npos) return;
    sink_(Diagnostic{Diagnostic::Severity::Debug, pendingDebug_.substr(0, lastNewline + 1)});
    pendingDebug_.erase(0, lastNewline + 1);
}

void Diagnostics::DropPartialDebugLine() {
    pendingDebug_.clear();
}

}  // namespace nsc::lang
