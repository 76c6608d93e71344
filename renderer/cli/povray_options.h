// POV-Ray's switches and INI keys mapped onto nsc's options.
//
// Design note. POV-Ray users drive it with switches (+W800 +A0.3), INI keys (Width=800) and
// INI files; nsc has its own option words (--width 800 --spp 9). Rather than teach every
// command a second syntax, the translator reads POV-Ray's words into settings (one per INI key,
// the last one given winning, as in POV-Ray) and writes nsc's words from them, so the existing
// commands parse, check and run them as if the user had typed them. One table, a row per INI
// key, drives the reading (which switch sets which key), the mapping (which nsc option it
// becomes, or why nsc ignores it) and the documentation (docs/cli.md's table is generated from
// it and a unit test compares the two). A key nsc cannot honour is never dropped silently: it
// gives one note, unless its value asks for what nsc does anyway (Display=Off).
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "renderer/cli/commands.h"

namespace nsc::cli {

/// What a key's value is, as POV-Ray reads it.
enum class PovrayValue { kBool, kInt, kFloat, kText };

/// What nsc makes of a key.
enum class PovrayUse {
    kOption,   ///< becomes the nsc option `nsc` with the key's value
    kRule,     ///< read together with other keys (Antialias with Antialias_Depth, frames, ...)
    kIgnored,  ///< a note, unless the value is one of `same` or `quiet` holds
};

/// When an ignored key needs no note whatever its value: POV-Ray itself would not use it.
enum class PovrayQuiet {
    kNever,
    kAntialiasOff,     ///< antialiasing settings, without Antialias=On
    kDisplayOff,       ///< preview-window settings, without Display=On
    kTestAbortOff,     ///< Test_Abort_Count without Test_Abort=On
    kDitherOff,        ///< Dither_Method without Dither=On
    kNoRadiosityFile,  ///< Radiosity_File_Name without Radiosity_From_File or _To_File
    kExrOutput,        ///< Output_Alpha: nsc's .exr has an alpha channel
};

/// \brief One INI key of POV-Ray 3.7 and what nsc does with it (a row of the table).
struct PovrayKey {
    const char* ini;            ///< the INI key as POV-Ray's documentation spells it
    const char* flags = "";     ///< switches whose sign sets this boolean key ("A": +A, -A)
    const char* params = "";    ///< switches that carry this key's value ("W": +W800)
    const char* signSets = "";  ///< the boolean key a param switch's sign sets too (+A0.3)
    PovrayValue value = PovrayValue::kText;
    PovrayUse use = PovrayUse::kIgnored;
    const char* nsc = "";   ///< kOption: the nsc option; kRule: what the rule makes (docs)
    const char* same = "";  ///< kIgnored: values, '|'-separated, that nsc behaves as anyway
    PovrayQuiet quiet = PovrayQuiet::kNever;
    bool repeats = false;   ///< every value counts (Library_Path, Declare), not the last only
    bool inFolder = false;  ///< a file name, relative to the folder of the INI file giving it
    const char* arg = "";   ///< the docs' placeholder for a param switch's value
    const char* doc = "";   ///< one line; for kIgnored, the reason the note gives
};

/// The table: every INI key POV-Ray 3.7 reads.
std::span<const PovrayKey> PovrayKeys();

/// Which command line the words are.
enum class CommandLine {
    kPovray,  ///< `nsc +Iscene.pov ...`: every +X and -X is a POV-Ray switch
    kNsc,     ///< `nsc render scene.pov file.ini`: nsc's own options first, then POV-Ray's
};

/// \brief What the command that gets the words takes, as its Arguments are built.
struct CommandOptions {
    std::string name;  ///< "render", for notes
    std::vector<std::string> valued, flags;
    std::map<std::string, std::string> aliases;
};

/// \brief nsc's words for a command line, and the notes on keys nsc ignores.
struct Translation {
    Words words;
    std::vector<std::string> notes;  ///< "INI key 'X' (file.ini:3) is ignored: why"
};

/// Thrown when an INI file cannot be read (an input/output error, as an unreadable scene).
struct IniReadError {
    std::string message;
};

/// Translates POV-Ray's switches, INI keys and INI files among `args` into nsc's options for
/// `target`; nsc's own words are kept, after the translated ones. Words without anything of
/// POV-Ray's come back unchanged. Throws UsageError (an unknown switch or key, a bad value)
/// and IniReadError.
Translation TranslatePovray(const Words& args, const CommandOptions& target, CommandLine line);

/// True when `first`, the first word after `nsc`, starts POV-Ray's command line: a switch
/// (+W800, -D), an INI file (name.ini, name.ini[Section]), a .pov scene or Key=Value.
bool IsPovrayCommandLine(const std::string& first);

/// The table as Markdown, for docs/cli.md.
std::string PovrayKeysMarkdown();

}  // namespace nsc::cli
