// Options every scene-reading subcommand shares (-I, -D, size, frames, limits), and loading a
// scene through `lang` with its diagnostics on stderr.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lang/lang.h"
#include "renderer/cli/arguments.h"
#include "renderer/cli/povray_options.h"
#include "renderer/render/render.h"

namespace nsc::cli {

/// Options with values that every scene command accepts.
std::vector<std::string> SceneValuedOptions();
/// The flags every command that reads a scene takes (--strict).
std::vector<std::string> SceneFlagOptions();
/// Aliases: -I for --include-path, -D for --define, -o for --output, -h for --help.
std::map<std::string, std::string> SceneAliases();

/// The command's words with POV-Ray's switches, INI keys and INI files among them translated into
/// nsc's options (povray_options.h); prints a note on stderr for each key nsc ignores. Throws
/// UsageError and IniReadError.
Words TranslatedWords(const Words& words, const CommandOptions& command, CommandLine line);

/// \brief Frames to render, POV-Ray's +KFI/+KFF (initial/final) and +SF/+EF (subset).
struct FramePlan {
    int initialFrame = 1, finalFrame = 1;  ///< the whole shot; clock runs over it
    int firstFrame = 1, lastFrame = 1;     ///< what this run renders
    double initialClock = 0, finalClock = 1;
    bool animated = false;  ///< --frames or --frame was given
    bool numbered = false;  ///< --frames: file names carry the frame number
    double ClockOf(int frame) const;
    double ClockDelta() const;
};

FramePlan FramePlanFrom(const Arguments& args);

/// Language options from the command line; width and height fill image_width/image_height.
lang::Options LangOptionsFrom(const Arguments& args, int width, int height);

/// Sets the clock variables of `options` for `frame`.
void SetFrame(lang::Options& options, const FramePlan& plan, int frame);

/// Evaluates `path`; diagnostics go to stderr. Empty on errors (exit 65 follows). With
/// `readImages`, then reads the images the pigments use (image_read.h): a file that cannot be
/// read is reported and the result is empty with no scene error counted (exit 74 follows).
std::optional<scene::Description> LoadScene(const std::string& path, const lang::Options& options,
                                            lang::Result* result = nullptr, bool readImages = true);

/// Parses a method name (seedmap, clip, martin, mesh); throws UsageError otherwise.
/// Prints a render error: a scene over the memory budget as `file:line:col: error: ...`
/// (returns kExitSceneError), an image too large for it as a usage error (kExitUsage),
/// anything else as nsc's own error (kExitInternal).
int ReportRenderError(const render::RenderError& e);

scene::NurbsMethod ParseMethod(const std::string& option, const std::string& name);

}  // namespace nsc::cli
