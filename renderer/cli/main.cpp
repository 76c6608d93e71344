// nsc: the command-line front end. It wires the language (lang) to the renderer and owns the
// process: arguments, exit codes, files. Library code never exits or prints on its own.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "lang/lang.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/install_paths.h"
#include "renderer/cli/povray_options.h"
#include "renderer/image/image_io.h"

namespace nsc::cli {

int RunBench(const Words& args);  // bench_command.cpp
int RunMerge(const Words& args);  // merge_command.cpp
int RunFarm(const Words& args);   // farm_command.cpp

const std::vector<Command>& AllCommands() {
    static const std::vector<Command> commands = {
        {"render",
         "render SCENE -o OUT [--width N] [--height N] [--threads N] [--spp N] [--quiet]\n"
         "              [--aa THRESHOLD [--aa-method 1|2] [--aa-depth N] [--jitter S]]\n"
         "              [--stats FILE.json] [--aov FILE.exr] [--nurbs-method M]\n"
         "              [--secondary-method M] [-I DIR] [-D NAME=VALUE]\n"
         "              [--frames FIRST:LAST] [--frame N[:M]] [--clock START:END]\n"
         "              [--region X0,Y0,X1,Y1 | --tile I/N]",
         "render a scene to an image (.png, .exr, or any format OpenImageIO writes)", RunRender},
        {"merge", "merge PARTS... -o OUT [--aov OUT.exr] [--threads N] [--quiet]",
         "assemble the parts of nsc render --tile / --region into the whole image", RunMerge},
        {"farm",
         "farm SCENE -o OUT --engine slurm|local [--frames A:B] [--tiles N] [--chunk K]\n"
         "              [--sbatch ARGS] [--wait] [--resume] [--aov OUT.exr] [RENDER OPTIONS]",
         "render as a Slurm job array of frame-tiles (or locally), then merge", RunFarm},
        {"check", "check SCENE [-I DIR] [-D NAME=VALUE]",
         "parse and evaluate a scene; report errors (exit 65) or nothing (exit 0)", RunCheck},
        {"dump", "dump SCENE [--json] [-I DIR] [-D NAME=VALUE]",
         "print the evaluated scene description: camera, lights, objects by index", RunDump},
        {"test",
         "test DIR --golden GDIR [--update] [--fail F] [--failpercent P] [--hardfail H]\n"
         "              [--out DIR] [--threads N]",
         "render every scene in DIR and compare it with its golden image in GDIR", RunTest},
        {"validate", "validate SCENE [--level N] [--width N] [--height N] [-I DIR] [-D NAME=VALUE]",
         "compare the scene's NURBS with OpenSubdiv's limit surfaces and reference meshes",
         RunValidate},
        {"probe",
         "probe SCENE --pixel X,Y [--width N] [--height N] [--nurbs-method M] [-I DIR]\n"
         "              [-D NAME=VALUE]",
         "what the camera ray through one pixel hits: point, normal, (u,v), method, counters",
         RunProbe},
        {"bench",
         "bench SCENE... -o DIR [--methods LIST] [--runs N] [--width N] [--height N]\n"
         "              [--threads N] [--quick] [--sweep METHOD:PARAM=V1,V2,...]\n"
         "              [--secondary-method M] [--defaults-only] [--no-accuracy] [-I DIR]\n"
         "              [-D NAME=VALUE]\n"
         "       nsc bench --stability [ARGS...]",
         "speed against accuracy: each method across its parameter sweep, against a reference",
         RunBench},
        {"import",
         "import MODEL.step|.stp|.iges|.igs -o MODEL.inc [--scale S] [--name N] [--no-color]",
         "a STEP or IGES model as trimmed nurbs_patch objects (through OpenCASCADE)", RunImport},
    };
    return commands;
}

const char* PovrayUsage() {
    return "+ISCENE [+OOUT] [+Wn +Hn] [+A[n.n] +Rn] [+KFIn +KFFn] [SWITCH...] [KEY=VALUE...]\n"
           "              [FILE.ini[SECTION]...]";
}

int UsageFailure(const std::string& command, const std::string& message) {
    std::fprintf(stderr, "nsc: error: %s\n", message.c_str());
    if (command == "povray") std::fprintf(stderr, "usage: nsc %s\n", PovrayUsage());
    for (const Command& c : AllCommands())
        if (command == c.name) std::fprintf(stderr, "usage: nsc %s\n", c.usage);
    if (command.empty()) std::fprintf(stderr, "usage: nsc COMMAND [ARGS...]; see nsc --help\n");
    return kExitUsage;
}

namespace {

// A list under a heading, wrapped at 96 columns.
void PrintList(const char* heading, const std::vector<std::string>& items) {
    std::string line = std::string("  ") + heading;
    line.resize(std::max<std::size_t>(line.size() + 1, 18), ' ');
    const std::size_t indent = line.size();
    bool first = true;
    for (const std::string& item : items) {
        if (!first && line.size() + 1 + item.size() > 96) {
            std::printf("%s\n", line.c_str());
            line = std::string(indent, ' ');
            first = true;
        }
        line += (first ? "" : " ") + item;
        first = false;
    }
    std::printf("%s\n", line.c_str());
}

// What the extension tables hold: each list is read from its table, not written here.
void PrintTables() {
    std::printf("\nwhat this build knows:\n");
    std::vector<std::string> shapes, directives, methods, formats;
    for (std::string_view s : lang::ShapeKeywords()) shapes.emplace_back(s);
    PrintList("shapes", shapes);
    for (std::string_view d : lang::DirectiveNames())
        directives.push_back(std::string(1, '#').append(d));
    PrintList("directives", directives);
    for (const scene::NurbsMethodName& m : scene::kNurbsMethodNames) methods.emplace_back(m.name);
    PrintList("NURBS methods", methods);
    for (const image::BuiltinFormat& f : image::BuiltinFormats()) formats.emplace_back(f.extension);
    formats.emplace_back("(others through OpenImageIO)");
    PrintList("image formats", formats);
}

void PrintHelp() {
    std::printf(
        "nsc %s - a POV-Ray-style scene language and exact NURBS ray tracer\n\n"
        "usage: nsc COMMAND [ARGS...]\n\ncommands:\n",
        NSC_VERSION);
    for (const Command& c : AllCommands()) std::printf("  %-8s %s\n", c.name, c.summary);
    std::printf("\n");
    for (const Command& c : AllCommands()) std::printf("  nsc %s\n", c.usage);
    std::printf("  nsc %s\n", PovrayUsage());
    std::printf(
        "\nPOV-Ray's command line: a first word that is a POV-Ray switch (+W800, -D), an INI file\n"
        "(name.ini, name.ini[Section]) or a .pov scene renders as nsc render does. render, check\n"
        "and dump also read INI files and POV-Ray switches among their own options; a key nsc\n"
        "cannot honour gets a note (docs/cli.md has the table).\n");
    std::printf(
        "\nscene options (every command that reads a scene):\n"
        "  -I DIR, --include-path DIR   search DIR for #include files (also NSC_INCLUDE_PATH)\n"
        "  -D NAME=VALUE, --define      declare NAME before the scene is read\n"
        "  -W N, -H N                   image size, as --width and --height\n"
        "  --allow-read DIR             let the scene read files under DIR too\n"
        "  --allow-write DIR            let the scene write files (#fopen) under DIR too\n"
        "  --strict                     a construct nsc reads but does not draw is an error\n"
        "  --max-memory SIZE            memory budget, e.g. 2G (default: 3/4 of RAM or ulimit -v)\n"
        "  --max-loop-iterations N, --max-macro-depth N, --max-include-depth N,\n"
        "  --max-array-size N, --max-string-length N   limits on runaway scenes\n"
        "SCENE may be - (standard input)\n"
        "the model library (teapot.inc, nurbs_shapes.inc, ...) is searched last: %s\n",
        StdlibFolder().empty() ? "(not found)" : StdlibFolder().c_str());
    PrintTables();
    std::printf(
        "\nexit codes: 0 success, 1 golden test failed, 2 usage error, 65 error in the scene,\n"
        "            70 internal error, 74 input/output error\n");
}

// Leaves without running the process's exit handlers once the command is done and its output
// flushed: libLLVM's static destructors and Mesa's queue teardown, which a render that built a
// seed map has loaded, cost about 5 ms of wall time (strace: last output to exit_group) and are
// only memory the kernel frees anyway (as clang's -disable-free does). Every file is complete
// by then (atomic_file.h commits before the command returns). Sanitizer builds exit normally,
// so LeakSanitizer still checks.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(leak_sanitizer)
#define NSC_SANITIZER_BUILD 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define NSC_SANITIZER_BUILD 1
#endif

int Finish(int code) {
    // What a command printed (dump, probe, the tables) is its output: if it could not be
    // written (a full disk, /dev/full), the command failed.
    if ((std::fflush(stdout) != 0 || std::ferror(stdout)) && code == kExitOk) {
        std::fprintf(stderr, "nsc: error: cannot write the output: %s\n", std::strerror(errno));
        code = kExitIo;
    }
#ifdef NSC_SANITIZER_BUILD
    return code;
#else
    std::fflush(nullptr);
    std::_Exit(code);
#endif
}

// Runs a command; what it did not catch is nsc's own failure.
int Run(int (*command)(const Words&), const Words& args) {
    try {
        return Finish(command(args));
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "nsc: error: out of memory\n");
        return kExitInternal;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nsc: internal error: %s\n", e.what());
        return kExitInternal;
    }
}

}  // namespace
}  // namespace nsc::cli

int main(int argc, char** argv) {
    using namespace nsc::cli;
    // llvmpipe rasterises on threads of its own and waits forever for one it could not start
    // (thread exhaustion hangs the render inside libOSMesa). On its calling thread the seed map
    // is the same, at the same instruction count and time within noise (docs/profile.md): the
    // render's own threads are busy meanwhile. Set before any thread exists;
    // a user's own LP_NUM_THREADS is kept.
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    if (argc < 2) return UsageFailure("", "no command given");
    const std::string first = argv[1];
    if (first == "--help" || first == "-h" || first == "help") {
        PrintHelp();
        return kExitOk;
    }
    if (first == "--version") {
        std::printf("nsc %s\n", NSC_VERSION);
        return kExitOk;
    }
    // POV-Ray's command line has no command word: all of it is the render's.
    if (IsPovrayCommandLine(first)) return Run(RunPovray, Words(argv + 1, argv + argc));
    Words rest(argv + 2, argv + argc);
    for (const Command& c : AllCommands())
        if (first == c.name) return Run(c.run, rest);
    return UsageFailure("", "unknown command '" + first + "'");
}
