// Every INI file of POV-Ray's example scenes (Debian: povray-examples) reads through the
// translator without a usage error, and names a scene that is there.
// ctest-requires: povray-examples
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "renderer/cli/arguments.h"
#include "renderer/cli/povray_options.h"

namespace fs = std::filesystem;
using namespace nsc::cli;

namespace {

const char* const kExamples = "/usr/share/doc/povray/examples";

CommandOptions Render() {
    return {"render",
            {"--include-path", "--define", "--width", "--height", "--frames", "--frame", "--clock",
             "--output", "--threads", "--spp", "--aa", "--aa-method", "--aa-depth", "--jitter",
             "--aa-gamma"},
            {"--quiet", "--help", "--strict"},
            {{"-I", "--include-path"}, {"-D", "--define"}, {"-o", "--output"}}};
}

std::vector<fs::path> ExampleInis() {
    std::vector<fs::path> inis;
    for (const auto& e : fs::recursive_directory_iterator(kExamples))
        if (e.is_regular_file() && e.path().extension() == ".ini") inis.push_back(e.path());
    std::sort(inis.begin(), inis.end());
    return inis;
}

}  // namespace

TEST_CASE("POV-Ray's example INI files translate", "[povray_examples]") {
    const std::vector<fs::path> inis = ExampleInis();
    REQUIRE(inis.size() >= 41);
    for (const fs::path& ini : inis) {
        INFO(ini.string());
        Translation t;
        try {
            t = TranslatePovray({ini.string()}, Render(), CommandLine::kPovray);
        } catch (const UsageError& e) {
            FAIL(e.message);
        } catch (const IniReadError& e) {
            FAIL(e.message);
        }
        const CommandOptions r = Render();
        Arguments args(t.words, r.valued, r.flags, r.aliases);
        REQUIRE(args.Positionals().size() == 1);
        REQUIRE(args.Value("--output"));
        // Two name a scene that is not there, in POV-Ray's own reading too: the portfolio's
        // template (its scene is "... .pov") and reflection.ini (reflect.pov, for
        // reflection.pov). Should a later povray-examples mend them, this says so.
        const bool broken = ini.filename() == "__empty.ini" || ini.filename() == "reflection.ini";
        CHECK(fs::is_regular_file(args.Positionals()[0]) != broken);
    }
}

TEST_CASE("allpatterns.ini: what it asks for and what nsc notes", "[povray_examples]") {
    const std::string ini = std::string(kExamples) + "/portfolio/allpatterns.ini";
    const Translation t = TranslatePovray({ini}, Render(), CommandLine::kPovray);
    const Words want = {std::string(kExamples) + "/portfolio/allpatterns.pov",
                        "--output",
                        "allpatterns.png",
                        "--width",
                        "200",
                        "--height",
                        "200",
                        "--aa",
                        "0.3",
                        "--aa-depth",
                        "3",
                        "--frames",
                        "1:32",
                        "--clock",
                        "0:1"};
    CHECK(t.words == want);
    CHECK(t.notes.empty());
}
