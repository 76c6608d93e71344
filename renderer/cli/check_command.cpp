// nsc check: parse and evaluate only; nsc dump: print the evaluated scene description.
#include <cstdio>

#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/scene_options.h"

namespace nsc::cli {
namespace {

struct Loaded {
    int code = kExitOk;
    std::optional<scene::Description> scene;
};

// check and dump read INI files and POV-Ray's switches too; the keys only rendering uses get
// their notes (nsc check does not take --output).
Loaded LoadFromWords(const Words& given, bool* json) {
    CommandOptions command{
        json ? "dump" : "check", SceneValuedOptions(), {"--help", "--strict"}, SceneAliases()};
    if (json) command.flags.push_back("--json");
    const Words words = TranslatedWords(given, command, CommandLine::kNsc);
    Arguments args(words, command.valued, command.flags, command.aliases);
    if (args.Positionals().size() != 1)
        throw UsageError{args.Positionals().empty() ? "no scene file given"
                                                    : "more than one scene file given"};
    if (json) *json = args.Has("--json");
    FramePlan plan = FramePlanFrom(args);
    lang::Options options = LangOptionsFrom(args, args.Int("--width", 1, 16384).value_or(800),
                                            args.Int("--height", 1, 16384).value_or(600));
    SetFrame(options, plan, plan.firstFrame);
    Loaded l;
    lang::Result r;
    l.scene = LoadScene(args.Positionals()[0], options, &r, /*readImages=*/false);
    if (!l.scene) l.code = r.errors > 0 ? kExitSceneError : kExitIo;
    return l;
}

int ReportIniError(const IniReadError& e) {
    std::fprintf(stderr, "nsc: error: %s\n", e.message.c_str());
    return kExitIo;
}

}  // namespace

int RunCheck(const Words& words) {
    try {
        return LoadFromWords(words, nullptr).code;
    } catch (const UsageError& e) {
        return UsageFailure("check", e.message);
    } catch (const IniReadError& e) {
        return ReportIniError(e);
    }
}

int RunDump(const Words& words) {
    try {
        bool json = false;
        Loaded l = LoadFromWords(words, &json);
        if (l.code != kExitOk) return l.code;
        std::fputs(lang::DumpScene(*l.scene, json).c_str(), stdout);
        return kExitOk;
    } catch (const UsageError& e) {
        return UsageFailure("dump", e.message);
    } catch (const IniReadError& e) {
        return ReportIniError(e);
    }
}

}  // namespace nsc::cli
