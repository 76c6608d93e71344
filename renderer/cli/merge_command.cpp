// nsc merge: the parts of a partial render (nsc render --tile / --region) into the whole image.
#include <cstdio>
#include <thread>

#include "renderer/cli/arguments.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/farm/merge.h"
#include "renderer/image/atomic_file.h"

namespace nsc::cli {

int RunMerge(const Words& words) {
    farm::MergeRequest request;
    bool quiet = false;
    try {
        Arguments args(words, {"--output", "--aov", "--threads"}, {"--quiet", "--help"},
                       {{"-o", "--output"}, {"-h", "--help"}});
        if (args.Has("--help")) {
            for (const Command& c : AllCommands())
                if (std::string(c.name) == "merge") std::printf("usage: nsc %s\n", c.usage);
            return kExitOk;
        }
        request.parts = args.Positionals();
        if (request.parts.empty()) throw UsageError{"no parts given"};
        const auto out = args.Value("--output");
        if (!out || out->empty()) throw UsageError{"no output file given (-o FILE)"};
        request.output = *out;
        request.aov = args.Value("--aov").value_or("");
        const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
        request.threads = args.Int("--threads", 1, 1024).value_or(cores);
        quiet = args.Has("--quiet");
    } catch (const UsageError& e) {
        return UsageFailure("merge", e.message);
    }
    image::InstallInterruptCleanup();
    const farm::MergeOutcome outcome = farm::MergeParts(request);
    if (outcome.status != farm::MergeOutcome::Status::Ok) {
        std::fprintf(stderr, "nsc: error: %s\n", outcome.message.c_str());
        return outcome.status == farm::MergeOutcome::Status::Io ? kExitIo : kExitSceneError;
    }
    if (!quiet) std::fprintf(stderr, "nsc: wrote %s\n", request.output.c_str());
    return kExitOk;
}

}  // namespace nsc::cli
