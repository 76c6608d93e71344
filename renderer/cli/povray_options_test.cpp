// POV-Ray's switches, INI keys and INI files translated into nsc's options.
#include <catch2/catch.hpp>

#include "renderer/cli/povray_options.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "renderer/cli/arguments.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using namespace nsc::cli;

namespace {

// nsc render's options, as far as the translator writes them.
CommandOptions Render() {
    return {"render",
            {"--include-path", "--define", "--width", "--height", "--frames", "--frame", "--clock",
             "--output", "--threads", "--spp", "--stats", "--aa", "--aa-method", "--aa-depth",
             "--jitter", "--aa-gamma", "--region", "--tile"},
            {"--quiet", "--help", "--strict"},
            {{"-I", "--include-path"},
             {"-D", "--define"},
             {"-o", "--output"},
             {"-h", "--help"},
             {"-W", "--width"},
             {"-H", "--height"}}};
}

CommandOptions Check() {
    return {"check",
            {"--include-path", "--define", "--width", "--height", "--frames", "--frame", "--clock"},
            {"--help", "--strict"},
            {{"-I", "--include-path"}, {"-D", "--define"}, {"-h", "--help"}}};
}

Translation Povray(const Words& args) {
    return TranslatePovray(args, Render(), CommandLine::kPovray);
}

// The value after `option` in `words`, or "" when the option is not there ("" and present for
// a flag).
std::string ValueOf(const Words& words, const std::string& option) {
    auto it = std::find(words.begin(), words.end(), option);
    if (it == words.end() || it + 1 == words.end()) return "";
    return *(it + 1);
}

bool HasWord(const Words& words, const std::string& word) {
    return std::find(words.begin(), words.end(), word) != words.end();
}

std::string Joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

// A folder of its own under the system's temporary folder, removed at the end of the test.
struct TempFolder {
    fs::path path;
    TempFolder() {
        path = fs::temp_directory_path() /
               ("nsc-povray-options-" + std::to_string(std::random_device{}()));
        fs::create_directories(path);
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string Write(const std::string& name, const std::string& text) const {
        const fs::path file = path / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file) << text;
        return file.string();
    }
};

}  // namespace

TEST_CASE("POV-Ray's basic switches become nsc's options", "[povray_options]") {
    const Translation t = Povray({"+Iscene.pov", "+Oout.png", "+W800", "+H600", "+WT2"});
    CHECK(HasWord(t.words, "scene.pov"));
    CHECK(ValueOf(t.words, "--output") == "out.png");
    CHECK(ValueOf(t.words, "--width") == "800");
    CHECK(ValueOf(t.words, "--height") == "600");
    CHECK(ValueOf(t.words, "--threads") == "2");
    CHECK(t.notes.empty());
    // The words are ones nsc render's parser takes.
    const CommandOptions r = Render();
    Arguments args(t.words, r.valued, r.flags, r.aliases);
    CHECK(args.Positionals() == Words{"scene.pov"});
}

TEST_CASE("Switches match case-insensitively, the longest spelling first", "[povray_options]") {
    const Translation t = Povray({"+iscene.pov", "+kfi2", "+KFF20", "+KI0.5", "+kf2", "+w10"});
    CHECK(ValueOf(t.words, "--frames") == "2:20");
    CHECK(ValueOf(t.words, "--clock") == "0.5:2");
    CHECK(ValueOf(t.words, "--width") == "10");
}

TEST_CASE("Antialias maps onto --aa and its options", "[povray_options]") {
    CHECK(ValueOf(Povray({"s.pov", "+A"}).words, "--aa") == "0.3");
    CHECK_FALSE(HasWord(Povray({"s.pov", "+A"}).words, "--spp"));
    const Translation t = Povray({"s.pov", "+A0.1", "+AM2", "+R4", "+J0.5", "+AG2.2"});
    CHECK(t.notes.empty());
    CHECK(ValueOf(t.words, "--aa") == "0.1");
    CHECK(ValueOf(t.words, "--aa-method") == "2");
    CHECK(ValueOf(t.words, "--aa-depth") == "4");
    CHECK(ValueOf(t.words, "--jitter") == "0.5");
    CHECK(ValueOf(t.words, "--aa-gamma") == "2.2");
    CHECK(ValueOf(Povray({"s.pov", "Antialias=on", "Antialias_Depth=2"}).words, "--aa-depth") ==
          "2");
    CHECK(ValueOf(Povray({"s.pov", "+A", "-J"}).words, "--jitter") == "0");
    // POV-Ray clips the threshold to [0, 1].
    CHECK(ValueOf(Povray({"s.pov", "+A1.5"}).words, "--aa") == "1");
    CHECK_FALSE(HasWord(Povray({"s.pov", "+A", "-A"}).words, "--aa"));
    // Without antialiasing POV-Ray does not use the threshold either: no note, no option.
    CHECK(Povray({"s.pov", "-A0.3"}).notes.empty());
    CHECK_FALSE(HasWord(Povray({"s.pov", "-A0.3", "+AM2"}).words, "--aa-method"));
    CHECK_THROWS_AS(Povray({"s.pov", "+A", "+R12"}), UsageError);
    CHECK_THROWS_AS(Povray({"s.pov", "+A", "+AM3"}), UsageError);
    // Method 0 is one sample a pixel, as without antialiasing.
    CHECK_FALSE(HasWord(Povray({"s.pov", "+A", "+AM0"}).words, "--aa"));
}

TEST_CASE("Boolean values", "[povray_options]") {
    for (const char* on : {"on", "On", "TRUE", "yes", "1"})
        CHECK(ValueOf(Povray({"s.pov", std::string("Antialias=") + on}).words, "--aa") == "0.3");
    for (const char* off : {"off", "false", "No", "0"})
        CHECK_FALSE(
            HasWord(Povray({"s.pov", "+A", std::string("Antialias=") + off}).words, "--aa"));
    CHECK_THROWS_AS(Povray({"s.pov", "Antialias=maybe"}), UsageError);
    CHECK_THROWS_AS(Povray({"s.pov", "Width=wide"}), UsageError);
    CHECK_THROWS_AS(Povray({"s.pov", "Initial_Clock=x"}), UsageError);
}

TEST_CASE("Unknown switches and keys are usage errors that name them", "[povray_options]") {
    try {
        Povray({"s.pov", "+Zap"});
        FAIL("no error");
    } catch (const UsageError& e) {
        CHECK_THAT(e.message, Contains("unknown POV-Ray switch '+Zap'"));
    }
    try {
        Povray({"s.pov", "Colour_Depth=8"});
        FAIL("no error");
    } catch (const UsageError& e) {
        CHECK_THAT(e.message, Contains("unknown INI key 'Colour_Depth'"));
    }
    CHECK_THROWS_AS(Povray({"+W100"}), UsageError);  // no scene
}

TEST_CASE("Display switches are not defines in POV-Ray's command line", "[povray_options]") {
    const Translation off = Povray({"s.pov", "-D"});
    CHECK_FALSE(HasWord(off.words, "--define"));
    CHECK(off.notes.empty());  // display off is what nsc does
    const Translation on = Povray({"s.pov", "+D"});
    REQUIRE(on.notes.size() == 1);
    CHECK_THAT(on.notes[0], Contains("INI key 'Display' (+D, command line) is ignored"));
    // One note per key, however often it is given.
    CHECK(Povray({"s.pov", "+D", "Display=on", "+P", "+P"}).notes.size() == 2);
    // nsc's own long options pass through.
    CHECK(HasWord(Povray({"s.pov", "--strict"}).words, "--strict"));
}

TEST_CASE("The image's name follows POV-Ray's rules", "[povray_options]") {
    CHECK(ValueOf(Povray({"dir/scene.pov"}).words, "--output") == "dir/scene.png");
    CHECK(ValueOf(Povray({"scene.pov", "+Oimage"}).words, "--output") == "image.png");
    CHECK(ValueOf(Povray({"scene.pov", "+Oimage", "+FE"}).words, "--output") == "image.exr");
    CHECK(ValueOf(Povray({"scene.pov", "+FN16"}).words, "--output") == "scene.png");
    CHECK(ValueOf(Povray({"scene.pov", "Output_File_Type=t"}).words, "--output") == "scene.tga");
    CHECK(ValueOf(Povray({"scene.pov", "+Orender.v2"}).words, "--output") == "render.v2.png");
    CHECK(ValueOf(Povray({"scene.pov", "+Oout/"}).words, "--output") == "out/scene.png");
    // An image extension chooses the format; a type that disagrees gets a note.
    const Translation t = Povray({"scene.pov", "+Oimage.exr", "+FN"});
    CHECK(ValueOf(t.words, "--output") == "image.exr");
    REQUIRE(t.notes.size() == 1);
    CHECK_THAT(t.notes[0], Contains("'Output_File_Type'"));
    CHECK_THROWS_AS(Povray({"scene.pov", "+FQ"}), UsageError);
    CHECK_THROWS_AS(Povray({"scene.pov", "+O-"}), UsageError);
    // 16 bits per colour: nsc's PNG has 8.
    CHECK(Povray({"scene.pov", "+FN16"}).notes.size() == 1);
}

TEST_CASE("Frames, subsets and clocks", "[povray_options]") {
    const Translation t = Povray({"s.pov", "+KFI1", "+KFF30"});
    CHECK(ValueOf(t.words, "--frames") == "1:30");
    CHECK_FALSE(HasWord(t.words, "--frame"));
    CHECK_FALSE(HasWord(t.words, "--clock"));
    CHECK(ValueOf(Povray({"s.pov", "+KFF30", "+SF5", "+EF10"}).words, "--frame") == "5:10");
    CHECK(ValueOf(Povray({"s.pov", "+KFF30", "+SF5", "+EF5"}).words, "--frame") == "5");
    // Below 1, a fraction of the frame count (POV-Ray 3.7: 0.5 of 1..10 starts at 5).
    CHECK(ValueOf(Povray({"s.pov", "+KFF10", "+SF0.5"}).words, "--frame") == "5:10");
    CHECK(ValueOf(Povray({"s.pov", "+KFI5", "+KFF14", "+SF0.25", "+EF0.75"}).words, "--frame") ==
          "5:7");
    CHECK_THROWS_AS(Povray({"s.pov", "+KFF3", "+SF5"}), UsageError);
    // Cyclic: the clock runs over one frame more, which is not rendered.
    const Translation cyclic = Povray({"s.pov", "+KFF9", "+KC"});
    CHECK(ValueOf(cyclic.words, "--frames") == "1:10");
    CHECK(ValueOf(cyclic.words, "--frame") == "1:9");
    // Frames 1 to 1 are no animation; a final frame before the first is the first.
    CHECK_FALSE(HasWord(Povray({"s.pov", "+KFI1", "+KFF1", "+KI0", "+KF1"}).words, "--frames"));
    CHECK(ValueOf(Povray({"s.pov", "+KFI3", "+KFF1"}).words, "--frames") == "3:3");
    CHECK(ValueOf(Povray({"s.pov", "+KFF4", "Initial_Clock=2"}).words, "--clock") == "2:1");
    // A still image's clock.
    const Translation still = Povray({"s.pov", "+K0.5"});
    CHECK(ValueOf(still.words, "--frame") == "0");
    CHECK(ValueOf(still.words, "--clock") == "0.5:0.5");
    CHECK_FALSE(HasWord(Povray({"s.pov", "+K0.5", "+KFF3"}).words, "--frame"));
}

// Checked against povray +W8 +H8 writing a white background: +SR3 +ER5 +SC0.25 +EC0.75 renders
// rows 2..4 and columns 2..5 (from 0), +SC0.3 +EC0.6 columns 2..3, +SC2 +EC2 column 1.
TEST_CASE("Start_Row, End_Row, Start_Column, End_Column become --region", "[povray_options]") {
    auto region = [](const Words& words) { return ValueOf(Povray(words).words, "--region"); };
    CHECK(region({"s.pov", "+W8", "+H8", "+SR3", "+ER5", "+SC0.25", "+EC0.75"}) == "2,2,6,5");
    CHECK(region({"s.pov", "+W8", "+H8", "+SC0.3", "+EC0.6"}) == "2,0,4,8");
    CHECK(region({"s.pov", "+W8", "+H8", "+SC2", "+EC2"}) == "1,0,2,8");
    // Without Width and Height, nsc's size (800 x 600); the last value given wins.
    CHECK(region({"s.pov", "+SR0.5", "+ER1"}) == "0,300,800,600");
    CHECK(region({"s.pov", "Start_Row=0.2", "Start_Row=0.5"}) == "0,300,800,600");
    CHECK(region({"s.pov", "+W100", "+H80", "Start_Column=11", "End_Column=50", "End_Row=40"}) ==
          "10,0,50,40");
    // Past the image it is clipped; the whole image is no region at all, and no note.
    CHECK(region({"s.pov", "+W100", "+H80", "+SR41", "+EC1000"}) == "0,40,100,80");
    for (const Words& whole :
         {Words{"s.pov", "+SR0", "+SC1", "+ER1", "+EC1"},
          Words{"s.pov", "+W100", "+H80", "+ER80", "+EC100"}, Words{"s.pov", "+W100", "+ER5000"}}) {
        const Translation t = Povray(whole);
        CHECK_FALSE(HasWord(t.words, "--region"));
        CHECK(t.notes.empty());
    }
    // nsc's own --width counts, as POV-Ray's +W would.
    CHECK(ValueOf(TranslatePovray({"s.pov", "+SC0.5", "--width", "40"}, Render(), CommandLine::kNsc)
                      .words,
                  "--region") == "20,0,40,600");
    // Nothing left to render is an error that names the keys.
    try {
        Povray({"s.pov", "+W8", "+H8", "+SR6", "+ER3"});
        FAIL("no error");
    } catch (const UsageError& e) {
        CHECK_THAT(e.message, Contains("leave no pixel of the 8 x 8 image"));
        CHECK_THAT(e.message, Contains("+SR6, command line"));
    }
    // nsc's --tile chooses the part instead; a note says so.
    const Translation tile =
        TranslatePovray({"s.pov", "+SR0.5", "--tile", "1/4"}, Render(), CommandLine::kNsc);
    CHECK_FALSE(HasWord(tile.words, "--region"));
    CHECK_THAT(Joined(tile.notes), Contains("the command line's --tile chooses the part"));
    // The words are ones nsc render's parser takes.
    const Translation t = Povray({"s.pov", "+SR0.5"});
    const CommandOptions r = Render();
    Arguments args(t.words, r.valued, r.flags, r.aliases);
    CHECK(*args.Value("--region") == "0,300,800,600");
}

TEST_CASE("Library paths and declarations accumulate", "[povray_options]") {
    const Translation t =
        Povray({"s.pov", "+L/a", "Library_Path=/b", "Declare=N=2", "Declare=S=\"x\"", "lib/"});
    Words includes, defines;
    for (std::size_t i = 0; i + 1 < t.words.size(); ++i) {
        if (t.words[i] == "--include-path") includes.push_back(t.words[i + 1]);
        if (t.words[i] == "--define") defines.push_back(t.words[i + 1]);
    }
    CHECK(includes == Words{"/a", "/b", "lib/"});
    CHECK(defines == Words{"N=2", "S=\"x\""});
}

TEST_CASE("INI files: comments, switches, sections, includes", "[povray_options]") {
    TempFolder dir;
    dir.Write("scenes/anim.ini",
              "; an animation\n"
              "# also a comment\n"
              "Input_File_Name = anim.pov   ; beside this file\n"
              "Output_File_Name=frames/f\n"
              "+w320 +h240  +kff20 +kc declare=fp=0\n"
              "Antialias=Off\n"
              "Library_Path=\"inc dir\", other\n"
              "Include_INI=more.ini\n"
              "[Big]\n"
              "Width=1600\n"
              "[Small]\n"
              "width=80\n");
    dir.Write("scenes/more.ini", "Height=200\nPause_When_Done=on\n");
    const std::string ini = (dir.path / "scenes/anim.ini").string();
    const std::string folder = (dir.path / "scenes").string();

    const Translation t = Povray({ini});
    CHECK(HasWord(t.words, folder + "/anim.pov"));          // relative to the INI file
    CHECK(ValueOf(t.words, "--output") == "frames/f.png");  // relative to the current folder
    CHECK(ValueOf(t.words, "--width") == "320");
    CHECK(ValueOf(t.words, "--height") == "200");  // more.ini came later
    CHECK(ValueOf(t.words, "--frames") == "1:21");
    CHECK(ValueOf(t.words, "--define") == "fp=0");
    CHECK(ValueOf(t.words, "--include-path") == folder + "/inc dir");
    CHECK(HasWord(t.words, folder + "/other"));
    REQUIRE(t.notes.size() == 1);
    CHECK_THAT(t.notes[0],
               Contains("INI key 'Pause_When_Done' (" + folder + "/more.ini:2) is ignored"));

    // A named section counts only when asked for, after the lines before any section.
    CHECK(ValueOf(Povray({ini + "[small]"}).words, "--width") == "80");
    CHECK(ValueOf(Povray({ini + "[Big]", "+W10"}).words, "--width") == "10");
    CHECK_THROWS_AS(Povray({ini + "[Huge]"}), UsageError);
    // A bare INI name inside an INI file, and an INI file that includes itself.
    dir.Write("scenes/outer.ini", "anim.ini\n");
    CHECK(ValueOf(Povray({(dir.path / "scenes/outer.ini").string()}).words, "--width") == "320");
    dir.Write("loop.ini", "s.pov\nInclude_Ini=loop.ini\n");
    CHECK_THROWS_AS(Povray({(dir.path / "loop.ini").string()}), UsageError);
    CHECK_THROWS_AS(Povray({(dir.path / "missing.ini").string()}), IniReadError);
    dir.Write("bad.ini", "s.pov\nFrobnicate=3\n");
    try {
        Povray({(dir.path / "bad.ini").string()});
        FAIL("no error");
    } catch (const UsageError& e) {
        CHECK_THAT(e.message, Contains("unknown INI key 'Frobnicate' (" +
                                       (dir.path / "bad.ini").string() + ":2)"));
    }
}

TEST_CASE("nsc's own command line keeps its options and takes INI files", "[povray_options]") {
    // Without anything of POV-Ray's the words are untouched.
    const Words plain = {"s.nsc", "-o", "x.png", "-D", "N=1", "-W", "30", "--spp", "4"};
    CHECK(TranslatePovray(plain, Render(), CommandLine::kNsc).words == plain);

    TempFolder dir;
    const std::string ini = dir.Write(
        "r.ini", "Input_File_Name=other.pov\nWidth=640\nAntialias=on\nOutput_File_Type=E\n");
    const Translation t =
        TranslatePovray({"s.pov", ini, "-W", "30", "-DX=1", "-A"}, Render(), CommandLine::kNsc);
    // -W, -D are nsc's (width, define); -A is POV-Ray's (antialiasing off).
    CHECK(ValueOf(t.words, "-W") == "30");
    CHECK(HasWord(t.words, "-DX=1"));
    CHECK_FALSE(HasWord(t.words, "--width"));
    CHECK_FALSE(HasWord(t.words, "--aa"));
    CHECK(ValueOf(t.words, "--output") == "s.exr");  // named after the command line's scene
    const CommandOptions r = Render();
    Arguments args(t.words, r.valued, r.flags, r.aliases);
    CHECK(args.Positionals() == Words{"s.pov"});
    CHECK(*args.Value("--width") == "30");
    const std::string notes = Joined(t.notes);
    CHECK_THAT(notes, Contains("'Input_File_Name'"));
    CHECK_THAT(notes, Contains("the command line names the scene"));
    CHECK_THAT(notes, Contains("'Width'"));
    CHECK_THAT(notes, Contains("the command line's --width overrides it"));

    // nsc check takes no image options: each such key gets its note.
    const Translation c = TranslatePovray({ini}, Check(), CommandLine::kNsc);
    CHECK(HasWord(c.words, (dir.path / "other.pov").string()));
    CHECK(ValueOf(c.words, "--width") == "640");
    CHECK_THAT(Joined(c.notes), Contains("nsc check does not take --aa"));
    CHECK_THAT(Joined(c.notes), Contains("nsc check does not take --output"));
}

TEST_CASE("What starts POV-Ray's command line", "[povray_options]") {
    for (const char* yes : {"+Iscene.pov", "-D", "+W800", "-A0.3", "scene.pov", "x.INI",
                            "quickres.ini[320x240, AA 0.3]", "Width=320"})
        CHECK(IsPovrayCommandLine(yes));
    for (const char* no : {"render", "check", "--help", "-", "scene.nsc", "+", "+Zz", "Frob=1"})
        CHECK_FALSE(IsPovrayCommandLine(no));
}

TEST_CASE("The table is consistent", "[povray_options]") {
    std::set<std::string> names, flags, params;
    for (const PovrayKey& k : PovrayKeys()) {
        INFO(k.ini);
        CHECK(names.insert(k.ini).second);
        CHECK(std::string(k.doc).size() > 0);
        if (k.use == PovrayUse::kOption) CHECK(std::string(k.nsc).rfind("--", 0) == 0);
        std::istringstream f(k.flags), p(k.params);
        for (std::string s; f >> s;) {
            CHECK(k.value == PovrayValue::kBool);
            CHECK(flags.insert(s).second);
        }
        for (std::string s; p >> s;) CHECK(params.insert(s).second);
        if (*k.signSets) {
            const auto set =
                std::find_if(PovrayKeys().begin(), PovrayKeys().end(),
                             [&](const PovrayKey& o) { return std::string(o.ini) == k.signSets; });
            REQUIRE(set != PovrayKeys().end());
            CHECK(set->value == PovrayValue::kBool);
        }
    }
    // The keys the brief of this translator names, at least.
    for (const char* key : {"Input_File_Name",
                            "Output_File_Name",
                            "Width",
                            "Height",
                            "Antialias",
                            "Antialias_Threshold",
                            "Antialias_Depth",
                            "Sampling_Method",
                            "Jitter",
                            "Initial_Frame",
                            "Final_Frame",
                            "Initial_Clock",
                            "Final_Clock",
                            "Subset_Start_Frame",
                            "Subset_End_Frame",
                            "Start_Row",
                            "End_Row",
                            "Start_Column",
                            "End_Column",
                            "Library_Path",
                            "Declare",
                            "Output_File_Type",
                            "Verbose",
                            "Display",
                            "Work_Threads",
                            "Output_Alpha",
                            "Pause_When_Done",
                            "Test_Abort",
                            "Quality",
                            "Bounding",
                            "Radiosity_From_File",
                            "Include_Ini"})
        CHECK(names.count(key));
}

// docs/cli.md shows the table between two markers; NSC_UPDATE_DOCS=1 rewrites it from the code.
TEST_CASE("docs/cli.md has the table as the code has it", "[povray_options]") {
    const std::string path = std::string(NSC_SOURCE_DIR) + "/docs/cli.md";
    std::ifstream in(path);
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = text.str();
    const std::string begin = "<!-- povray-keys: begin -->\n", end = "<!-- povray-keys: end -->";
    const auto from = doc.find(begin), to = doc.find(end);
    REQUIRE(from != std::string::npos);
    REQUIRE(to != std::string::npos);
    const std::string shown = doc.substr(from + begin.size(), to - from - begin.size());
    const std::string wanted = PovrayKeysMarkdown();
    if (shown != wanted && std::getenv("NSC_UPDATE_DOCS")) {
        std::ofstream(path) << doc.substr(0, from + begin.size()) + wanted + doc.substr(to);
        SUCCEED("rewrote " + path);
        return;
    }
    INFO("run NSC_UPDATE_DOCS=1 build/tests/nsc_cli_tests to rewrite the table in " + path);
    CHECK(shown == wanted);
}
