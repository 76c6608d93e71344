#include "renderer/cli/povray_options.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include "renderer/cli/arguments.h"

namespace nsc::cli {
namespace {

namespace fs = std::filesystem;
using V = PovrayValue;
using U = PovrayUse;
using Q = PovrayQuiet;

// Reasons several keys share.
constexpr const char* kSpeedOnly =
    "it changes only POV-Ray's speed (nsc bounds objects with its own BVH); the image is the same";
constexpr const char* kTiles = "nsc's threads render tiles of their own; the image is the same";
constexpr const char* kConsole = "nsc prints its errors, warnings and notes on stderr always";
constexpr const char* kLogFile = "nsc writes no log files: redirect stderr to keep its messages";
constexpr const char* kNoShell = "nsc runs no shell commands: run them around nsc";
constexpr const char* kNoPreview = "nsc has no preview window; it writes the image file";
constexpr const char* kObsolete = "POV-Ray 3.7 does not use it either";
constexpr const char* kNoRadiosity = "nsc reads radiosity {} but renders without radiosity";
// Start_Row, End_Row, Start_Column, End_Column: a part of the image (MapRegion).
constexpr const char* kPartStart =
    "the part's first row or column: below 1 a fraction of the size, else a pixel number from 1; "
    "nsc writes the part alone with a sidecar for `nsc merge` (docs/farm.md)";
constexpr const char* kPartEnd =
    "the part's last row or column: up to 1 a fraction of the size, else a pixel number from 1; "
    "nsc writes the part alone with a sidecar for `nsc merge` (docs/farm.md)";
constexpr const char* kFields = "nsc renders whole frames, not interlaced fields";

// Designated initializers keep each row readable; a field left out has its default.
constexpr PovrayKey kKeys[] = {
    // The scene, the image and how nsc runs.
    {.ini = "Input_File_Name",
     .params = "I",
     .use = U::kRule,
     .nsc = "SCENE",
     .inFolder = true,
     .arg = "file",
     .doc = "the scene file (a bare `scene.pov` or `scene.nsc` word names it too)"},
    {.ini = "Output_File_Name",
     .params = "O",
     .use = U::kRule,
     .nsc = "`-o`",
     .arg = "file",
     .doc = "the image; without an extension Output_File_Type's is added, a folder gets the "
            "scene's name, and by default it is the scene's name beside the scene"},
    {.ini = "Output_File_Type",
     .params = "F",
     .signSets = "Output_To_File",
     .use = U::kRule,
     .nsc = "`-o` extension",
     .arg = "t",
     .doc = "N .png, E .exr, T .tga, C .tga, J .jpg, P .ppm, B .bmp, H .hdr, S .png; a digit "
            "suffix sets Bits_Per_Color, g Grayscale_Output"},
    {.ini = "Output_To_File",
     .flags = "F",
     .value = V::kBool,
     .same = "on",
     .doc = "nsc always writes the image file"},
    {.ini = "Width",
     .params = "W",
     .value = V::kInt,
     .use = U::kOption,
     .nsc = "--width",
     .doc = "image width in pixels"},
    {.ini = "Height",
     .params = "H",
     .value = V::kInt,
     .use = U::kOption,
     .nsc = "--height",
     .doc = "image height in pixels"},
    {.ini = "Work_Threads",
     .params = "WT",
     .value = V::kInt,
     .use = U::kOption,
     .nsc = "--threads",
     .doc = "render threads"},
    {.ini = "Library_Path",
     .params = "L",
     .use = U::kOption,
     .nsc = "--include-path",
     .repeats = true,
     .inFolder = true,
     .arg = "dir",
     .doc = "a folder searched for #include files and INI files (a bare `dir/` word too)"},
    {.ini = "Declare",
     .use = U::kOption,
     .nsc = "--define",
     .repeats = true,
     .doc = "`Declare=NAME=VALUE` declares NAME before the scene is read"},
    {.ini = "Include_Ini",
     .use = U::kRule,
     .nsc = "read where it stands",
     .inFolder = true,
     .doc = "reads another INI file (`file.ini[Section]` for one section; a bare `file.ini` word "
            "too)"},
    {.ini = "Verbose",
     .flags = "V",
     .value = V::kBool,
     .use = U::kRule,
     .nsc = "`--quiet` when Off",
     .doc = "Off: no progress line and no 'wrote' line"},

    // Antialiasing: nsc's --aa, POV-Ray's adaptive methods 1 and 2 (renderer/render/antialias.h).
    {.ini = "Antialias",
     .flags = "A",
     .value = V::kBool,
     .use = U::kRule,
     .nsc = "`--aa` THRESHOLD",
     .doc = "On: supersamples the pixels that differ from a neighbour (docs/antialiasing.md)"},
    {.ini = "Antialias_Depth",
     .params = "R",
     .value = V::kInt,
     .use = U::kRule,
     .nsc = "`--aa-depth`",
     .doc = "method 1: a depth×depth grid; method 2: depth - 1 subdivisions (1 to 9, default 3)"},
    {.ini = "Antialias_Threshold",
     .params = "A",
     .signSets = "Antialias",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--aa`",
     .doc = "the colour difference that triggers supersampling (0 to 1, default 0.3)"},
    {.ini = "Antialias_Gamma",
     .params = "AG",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--aa-gamma`",
     .doc = "the gamma colours are encoded with before they are compared (default 2.5)"},
    {.ini = "Sampling_Method",
     .params = "AM",
     .value = V::kInt,
     .use = U::kRule,
     .nsc = "`--aa-method`",
     .doc = "1: adaptive, non-recursive; 2: recursive, corners shared; 0: one sample (default 1)"},
    {.ini = "Jitter",
     .flags = "J",
     .value = V::kBool,
     .use = U::kRule,
     .nsc = "`--jitter 0` when Off",
     .doc = "On (the default): the supersamples are jittered, deterministically"},
    {.ini = "Jitter_Amount",
     .params = "J",
     .signSets = "Jitter",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--jitter`",
     .doc = "the jitter in units of the sample spacing (0 to 1, default 1)"},

    // Animation: nsc's --frames, --frame and --clock.
    {.ini = "Initial_Frame",
     .params = "KFI",
     .value = V::kInt,
     .use = U::kRule,
     .nsc = "`--frames` F:L",
     .doc = "the first frame of the animation (default 1)"},
    {.ini = "Final_Frame",
     .params = "KFF",
     .value = V::kInt,
     .use = U::kRule,
     .nsc = "`--frames` F:L",
     .doc = "the last frame (default 1; frames 1 to 1 are no animation)"},
    {.ini = "Initial_Clock",
     .params = "KI",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--clock` A:B",
     .doc = "the clock at the first frame (default 0)"},
    {.ini = "Final_Clock",
     .params = "KF",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--clock` A:B",
     .doc = "the clock at the last frame (default 1)"},
    {.ini = "Subset_Start_Frame",
     .params = "SF",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--frame` F:L",
     .doc = "the first frame to render; below 1, a fraction of the frames"},
    {.ini = "Subset_End_Frame",
     .params = "EF",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--frame` F:L",
     .doc = "the last frame to render; below 1, a fraction of the frames"},
    {.ini = "Cyclic_Animation",
     .flags = "KC",
     .value = V::kBool,
     .use = U::kRule,
     .nsc = "`--frames` F:L+1 `--frame` F:L",
     .doc = "the clock runs as over one frame more, so that the last frame is not the first"},
    {.ini = "Clock",
     .params = "K",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--frame 0 --clock` K:K",
     .doc = "the clock of a still image (an animation's frames set their own, as in POV-Ray)"},
    {.ini = "Frame_Step",
     .params = "STP",
     .value = V::kInt,
     .same = "1",
     .doc = "nsc renders every frame of the subset"},
    {.ini = "Clockless_Animation",
     .flags = "KLA",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc's clock always runs over the frames"},

    // Preview window and keyboard.
    {.ini = "Display", .flags = "D", .value = V::kBool, .same = "off", .doc = kNoPreview},
    {.ini = "Video_Mode",
     .params = "D",
     .signSets = "Display",
     .quiet = Q::kDisplayOff,
     .arg = "m",
     .doc = kNoPreview},
    {.ini = "Palette", .quiet = Q::kDisplayOff, .doc = kNoPreview},
    {.ini = "Display_Gamma", .quiet = Q::kDisplayOff, .doc = kNoPreview},
    {.ini = "Preview_Start_Size",
     .params = "SP",
     .value = V::kInt,
     .quiet = Q::kDisplayOff,
     .doc = kNoPreview},
    {.ini = "Preview_End_Size",
     .params = "EP",
     .value = V::kInt,
     .quiet = Q::kDisplayOff,
     .doc = kNoPreview},
    {.ini = "Draw_Vistas", .flags = "UD", .value = V::kBool, .same = "off", .doc = kNoPreview},
    {.ini = "Pause_When_Done",
     .flags = "P",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc does not wait for a key when done"},
    {.ini = "Test_Abort",
     .flags = "X",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc reads no keys; Ctrl-C stops it at any time and leaves no partial file"},
    {.ini = "Test_Abort_Count",
     .params = "X",
     .signSets = "Test_Abort",
     .value = V::kInt,
     .quiet = Q::kTestAbortOff,
     .doc = "nsc reads no keys; Ctrl-C stops it at any time and leaves no partial file"},

    // Part of the image.
    {.ini = "Start_Row",
     .params = "SR",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--region` (its Y0)",
     .doc = kPartStart},
    {.ini = "End_Row",
     .params = "ER",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--region` (its Y1), 1: the last row",
     .doc = kPartEnd},
    {.ini = "Start_Column",
     .params = "SC",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--region` (its X0)",
     .doc = kPartStart},
    {.ini = "End_Column",
     .params = "EC",
     .value = V::kFloat,
     .use = U::kRule,
     .nsc = "`--region` (its X1), 1: the last column",
     .doc = kPartEnd},

    // The image file's format.
    {.ini = "Output_Alpha",
     .flags = "UA",
     .value = V::kBool,
     .same = "off",
     .quiet = Q::kExrOutput,
     .doc = "nsc's .png has no alpha channel; its .exr has one"},
    {.ini = "Bits_Per_Color",
     .value = V::kInt,
     .same = "8",
     .doc = "nsc's .png has 8 bits per channel, its .exr 32-bit floats"},
    {.ini = "Bits_Per_Colour",
     .value = V::kInt,
     .same = "8",
     .doc = "nsc's .png has 8 bits per channel, its .exr 32-bit floats"},
    {.ini = "Grayscale_Output",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc writes colour images"},
    {.ini = "Compression",
     .value = V::kInt,
     .doc = "nsc compresses as it always does (PNG: zlib level 3; others: OpenImageIO's default)"},
    {.ini = "Dither",
     .flags = "TH",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc does not dither its 8-bit output"},
    {.ini = "Dither_Method",
     .params = "TH",
     .signSets = "Dither",
     .quiet = Q::kDitherOff,
     .doc = "nsc does not dither its 8-bit output"},
    {.ini = "File_Gamma",
     .same = "sRGB",
     .doc = "nsc's 8-bit output is sRGB-encoded and its .exr linear"},
    {.ini = "High_Reproducibility",
     .flags = "HR",
     .value = V::kBool,
     .same = "on|off",
     .doc = "nsc's renders are always reproducible"},

    // Quality and the tracer's machinery.
    {.ini = "Quality",
     .params = "Q",
     .value = V::kInt,
     .same = "9|10|11",
     .doc = "nsc renders everything it draws, as at POV-Ray's quality 9"},
    {.ini = "Bounding",
     .flags = "B MB",
     .value = V::kBool,
     .same = "on",
     .doc = "nsc always bounds objects with its BVH"},
    {.ini = "Bounding_Method", .params = "BM", .value = V::kInt, .doc = kSpeedOnly},
    {.ini = "Bounding_Threshold",
     .params = "MB",
     .signSets = "Bounding",
     .value = V::kInt,
     .doc = kSpeedOnly},
    {.ini = "BSP_BaseAccessCost", .value = V::kFloat, .doc = kSpeedOnly},
    {.ini = "BSP_ChildAccessCost", .value = V::kFloat, .doc = kSpeedOnly},
    {.ini = "BSP_ISectCost", .value = V::kFloat, .doc = kSpeedOnly},
    {.ini = "BSP_MaxDepth", .value = V::kInt, .doc = kSpeedOnly},
    {.ini = "BSP_MissChance", .value = V::kFloat, .doc = kSpeedOnly},
    {.ini = "Remove_Bounds", .flags = "UR", .value = V::kBool, .doc = kSpeedOnly},
    {.ini = "Split_Unions", .flags = "SU", .value = V::kBool, .doc = kSpeedOnly},
    {.ini = "Light_Buffer", .flags = "UL", .value = V::kBool, .doc = kSpeedOnly},
    {.ini = "Vista_Buffer", .flags = "UV", .value = V::kBool, .doc = kSpeedOnly},
    {.ini = "Max_Image_Buffer_Memory",
     .params = "MI",
     .value = V::kInt,
     .doc = "nsc keeps the image in memory, within --max-memory"},
    {.ini = "Render_Block_Size", .params = "BS", .value = V::kInt, .doc = kTiles},
    {.ini = "Render_Block_Step", .params = "RS", .value = V::kInt, .doc = kTiles},
    {.ini = "Render_Pattern", .params = "RP", .value = V::kInt, .doc = kTiles},
    {.ini = "Continue_Trace",
     .flags = "C",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc renders the whole image every time"},
    {.ini = "Create_Continue_Trace_Log",
     .flags = "CC",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc renders the whole image every time"},
    {.ini = "Field_Render", .flags = "UF", .value = V::kBool, .same = "off", .doc = kFields},
    {.ini = "Odd_Field", .flags = "UO", .value = V::kBool, .same = "off", .doc = kFields},
    {.ini = "Real_Time_Raytracing",
     .flags = "RTR",
     .value = V::kBool,
     .same = "off",
     .doc = "nsc renders each frame once, to a file"},
    {.ini = "Radiosity_From_File",
     .flags = "RFI",
     .value = V::kBool,
     .same = "off",
     .doc = kNoRadiosity},
    {.ini = "Radiosity_To_File",
     .flags = "RFO",
     .value = V::kBool,
     .same = "off",
     .doc = kNoRadiosity},
    {.ini = "Radiosity_File_Name",
     .params = "RF",
     .quiet = Q::kNoRadiosityFile,
     .arg = "file",
     .doc = kNoRadiosity},
    {.ini = "Radiosity_Vain_Pretrace",
     .flags = "RVP",
     .value = V::kBool,
     .same = "on",
     .doc = kNoRadiosity},
    {.ini = "Include_Header",
     .params = "HI",
     .arg = "file",
     .doc = "nsc has no header option: #include the file at the top of the scene"},
    {.ini = "Version",
     .params = "MV",
     .value = V::kFloat,
     .same = "3.7",
     .doc = "nsc starts every scene as POV-Ray 3.7 does"},
    {.ini = "Create_Ini", .params = "GI", .arg = "file", .doc = "nsc does not write INI files"},
    {.ini = "Warning_Level",
     .params = "WL",
     .value = V::kInt,
     .same = "10",
     .doc = "nsc prints every warning"},

    // Messages and their log files.
    {.ini = "All_Console", .flags = "GA", .value = V::kBool, .same = "on", .doc = kConsole},
    {.ini = "All_File", .params = "GA", .signSets = "All_Console", .arg = "file", .doc = kLogFile},
    {.ini = "Debug_Console", .flags = "GD", .value = V::kBool, .same = "on", .doc = kConsole},
    {.ini = "Debug_File",
     .params = "GD",
     .signSets = "Debug_Console",
     .arg = "file",
     .doc = kLogFile},
    {.ini = "Fatal_Console", .flags = "GF", .value = V::kBool, .same = "on", .doc = kConsole},
    {.ini = "Fatal_File",
     .params = "GF",
     .signSets = "Fatal_Console",
     .arg = "file",
     .doc = kLogFile},
    {.ini = "Render_Console", .flags = "GR", .value = V::kBool, .same = "on", .doc = kConsole},
    {.ini = "Render_File",
     .params = "GR",
     .signSets = "Render_Console",
     .arg = "file",
     .doc = kLogFile},
    {.ini = "Statistic_Console",
     .flags = "GS",
     .value = V::kBool,
     .same = "on",
     .doc = "nsc prints no statistics; --stats FILE.json writes its own"},
    {.ini = "Statistic_File",
     .params = "GS",
     .signSets = "Statistic_Console",
     .arg = "file",
     .doc = "nsc prints no statistics; --stats FILE.json writes its own"},
    {.ini = "Warning_Console", .flags = "GW", .value = V::kBool, .same = "on", .doc = kConsole},
    {.ini = "Warning_File",
     .params = "GW",
     .signSets = "Warning_Console",
     .arg = "file",
     .doc = kLogFile},
    {.ini = "Append_File", .flags = "GP", .value = V::kBool, .same = "off", .doc = kLogFile},

    // Shell commands around the render.
    {.ini = "Pre_Scene_Command", .doc = kNoShell},
    {.ini = "Pre_Frame_Command", .doc = kNoShell},
    {.ini = "Post_Frame_Command", .doc = kNoShell},
    {.ini = "Post_Scene_Command", .doc = kNoShell},
    {.ini = "User_Abort_Command", .doc = kNoShell},
    {.ini = "Fatal_Error_Command", .doc = kNoShell},
    {.ini = "Pre_Scene_Return", .same = "i", .doc = kNoShell},
    {.ini = "Pre_Frame_Return", .same = "i", .doc = kNoShell},
    {.ini = "Post_Frame_Return", .same = "i", .doc = kNoShell},
    {.ini = "Post_Scene_Return", .same = "i", .doc = kNoShell},
    {.ini = "User_Abort_Return", .same = "i", .doc = kNoShell},
    {.ini = "Fatal_Error_Return", .same = "i", .doc = kNoShell},

    // Keys POV-Ray 3.7 still reads and no longer uses.
    {.ini = "Buffer_Output", .doc = kObsolete},
    {.ini = "Buffer_Size", .doc = kObsolete},
    {.ini = "Create_Histogram", .doc = kObsolete},
    {.ini = "Histogram_Name", .doc = kObsolete},
    {.ini = "Histogram_Grid_Size", .doc = kObsolete},
    {.ini = "Histogram_Type", .doc = kObsolete},
};

// ---------------------------------------------------------------------------------------------
// Words and values.

std::string Lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool IEquals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && Lower(a) == Lower(b);
}

bool IStartsWith(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && IEquals(s.substr(0, prefix.size()), prefix);
}

bool IEndsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && IEquals(s.substr(s.size() - suffix.size()), suffix);
}

std::string Trim(std::string_view s) {
    const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!s.empty() && space(s.front())) s.remove_prefix(1);
    while (!s.empty() && space(s.back())) s.remove_suffix(1);
    return std::string(s);
}

// The items of a table field: spellings separated by blanks ("B MB"), values by '|' ("0|1").
std::vector<std::string> Items(const char* field, char separator) {
    std::vector<std::string> items;
    std::string item;
    for (const char* c = field; *c; ++c) {
        if (*c != separator) {
            item += *c;
            continue;
        }
        items.push_back(item);
        item.clear();
    }
    if (!item.empty() || *field) items.push_back(item);
    return items;
}

std::string Unquote(const std::string& s) {
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
        return s.substr(1, s.size() - 2);
    return s;
}

std::optional<bool> ParseBool(const std::string& s) {
    const std::string v = Lower(s);
    if (v == "on" || v == "true" || v == "yes" || v == "1") return true;
    if (v == "off" || v == "false" || v == "no" || v == "0") return false;
    return std::nullopt;
}

std::optional<long long> ParseWhole(const std::string& s) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const long long n = std::strtoll(s.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE || n < INT_MIN || n > INT_MAX) return std::nullopt;
    return n;
}

std::optional<double> ParseNumber(const std::string& s) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return std::nullopt;
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (*end != '\0' || !std::isfinite(d)) return std::nullopt;
    return d;
}

// An INI key name at the start of `word`, before '=' ("Width=800" -> "Width").
std::optional<std::string> KeyBeforeEquals(const std::string& word) {
    const auto eq = word.find('=');
    if (eq == 0 || eq == std::string::npos) return std::nullopt;
    const bool identifier =
        std::all_of(word.begin(), word.begin() + static_cast<long>(eq),
                    [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    if (!identifier) return std::nullopt;
    return word.substr(0, eq);
}

bool IsSwitchWord(const std::string& word) {
    return word.size() >= 2 && (word[0] == '+' || word[0] == '-') &&
           std::isalpha(static_cast<unsigned char>(word[1]));
}

// "file.ini[Section]" -> ("file.ini", "Section"); no section -> ("file.ini", "").
std::pair<std::string, std::string> SplitSection(const std::string& spec) {
    const auto open = spec.find('[');
    if (open == std::string::npos) return {spec, ""};
    const auto close = spec.find(']', open);
    if (close == std::string::npos)
        throw UsageError{"INI file name '" + spec + "' has a '[' without its ']'"};
    return {spec.substr(0, open), spec.substr(open + 1, close - open - 1)};
}

bool IsIniName(const std::string& word) {
    return IEndsWith(word.substr(0, word.find('[')), ".ini");
}

bool IsSceneName(const std::string& word) {
    return word == "-" || IEndsWith(word, ".pov") || IEndsWith(word, ".nsc");
}

// ---------------------------------------------------------------------------------------------
// The table.

const PovrayKey* FindKey(std::string_view name) {
    for (const PovrayKey& k : kKeys)
        if (IEquals(k.ini, name)) return &k;
    return nullptr;
}

const PovrayKey& Key(std::string_view name) {
    const PovrayKey* k = FindKey(name);
    if (!k) throw std::logic_error("povray_options: no key " + std::string(name));
    return *k;
}

struct SwitchMatch {
    const PovrayKey* key = nullptr;
    bool flag = false;  ///< +X / -X alone, not +Xvalue
    std::string value;
};

// As POV-Ray matches switches: case-insensitively, the longest spelling that fits (KFF before
// KF before K); a flag must be the whole word and a parameter switch must have a value after
// it, so +A is Antialias and +A0.3 Antialias_Threshold.
SwitchMatch MatchSwitch(const std::string& body) {
    SwitchMatch best;
    std::size_t bestLength = 0;
    for (const PovrayKey& k : kKeys) {
        for (const std::string& s : Items(k.flags, ' '))
            if (!s.empty() && IEquals(body, s) && s.size() > bestLength) {
                best = {&k, true, ""};
                bestLength = s.size();
            }
        for (const std::string& s : Items(k.params, ' '))
            if (!s.empty() && body.size() > s.size() && IStartsWith(body, s) &&
                s.size() > bestLength) {
                best = {&k, false, body.substr(s.size())};
                bestLength = s.size();
            }
    }
    return best;
}

// ---------------------------------------------------------------------------------------------
// Settings: what POV-Ray's words asked for, in order.

struct Setting {
    const PovrayKey* key = nullptr;
    std::string value;   ///< booleans as "on"/"off"; file names resolved against their INI file
    std::string origin;  ///< "file.ini:3", "+A0.3, command line"
    int order = 0;       ///< when it was given: notes come in this order
};

class Settings {
  public:
    void Add(Setting s) {
        s.order = static_cast<int>(all_.size());
        all_.push_back(std::move(s));
    }
    /// The value that counts (the last one); none for a key not given, or given empty (an empty
    /// file name is POV-Ray's default).
    const Setting* Last(std::string_view ini) const {
        for (auto it = all_.rbegin(); it != all_.rend(); ++it)
            if (IEquals(it->key->ini, ini)) return it->value.empty() ? nullptr : &*it;
        return nullptr;
    }
    std::vector<const Setting*> All(std::string_view ini) const {
        std::vector<const Setting*> out;
        for (const Setting& s : all_)
            if (IEquals(s.key->ini, ini) && !s.value.empty()) out.push_back(&s);
        return out;
    }
    bool IsOn(std::string_view ini) const {
        const Setting* s = Last(ini);
        return s && s->value == "on";
    }

  private:
    std::vector<Setting> all_;
};

std::string Describe(const PovrayKey& key, const std::string& origin) {
    return "INI key '" + std::string(key.ini) + "' (" + origin + ")";
}

// ---------------------------------------------------------------------------------------------
// Output_File_Type's letters.

struct FileType {
    char letter;
    const char* extension;
};
constexpr FileType kFileTypes[] = {{'N', ".png"}, {'E', ".exr"}, {'T', ".tga"},
                                   {'C', ".tga"}, {'J', ".jpg"}, {'P', ".ppm"},
                                   {'B', ".bmp"}, {'H', ".hdr"}, {'S', ".png"}};

const char* TypeExtension(const std::string& letter) {
    for (const FileType& t : kFileTypes)
        if (letter.size() == 1 && std::toupper(static_cast<unsigned char>(letter[0])) == t.letter)
            return t.extension;
    return nullptr;
}

// Extensions that name an image format: a name ending in anything else gets the type's one
// appended, as POV-Ray does ("render.v2" -> "render.v2.png").
bool HasImageExtension(const std::string& name) {
    static const char* const kKnown[] = {".png", ".exr", ".tga", ".jpg", ".jpeg", ".ppm", ".pgm",
                                         ".pnm", ".bmp", ".hdr", ".tif", ".tiff", ".webp"};
    const std::string ext = Lower(fs::path(name).extension().string());
    return std::any_of(std::begin(kKnown), std::end(kKnown),
                       [&](const char* k) { return ext == k; });
}

// ---------------------------------------------------------------------------------------------
// Reading POV-Ray's words and INI files into settings.

class Reader {
  public:
    explicit Reader(Settings& settings) : settings_(settings) {}

    /// A command-line word or a word of an INI line: a switch, Key=Value or a file name.
    void Word(const std::string& word, const std::string& where, const fs::path& folder) {
        if (IsSwitchWord(word))
            Switch(word, where, folder);
        else if (auto key = KeyBeforeEquals(word))
            Option(*key, word.substr(key->size() + 1), where, folder);
        else
            Name(Unquote(word), where, folder);
    }

    void IniFile(const std::string& spec, const std::string& where, const fs::path& folder);

  private:
    void Switch(const std::string& word, const std::string& where, const fs::path& folder);
    void Option(const std::string& key, const std::string& value, const std::string& where,
                const fs::path& folder) {
        const PovrayKey* k = FindKey(key);
        if (!k) throw UsageError{"unknown INI key '" + key + "' (" + where + ")"};
        Set(*k, value, where, folder);
    }
    void Name(const std::string& name, const std::string& where, const fs::path& folder);
    void Set(const PovrayKey& key, const std::string& raw, const std::string& origin,
             const fs::path& folder);
    std::string Checked(const PovrayKey& key, const std::string& value, const std::string& origin);
    void FileType(const std::string& value, const std::string& origin);
    void ReadIni(std::istream& in, const std::string& name, const std::string& section,
                 const fs::path& folder);
    void IniLine(const std::string& line, const std::string& where, const fs::path& folder);
    fs::path FindIni(const std::string& file, const fs::path& folder) const;

    Settings& settings_;
    std::vector<std::string> open_;  ///< the INI files being read, to refuse a loop
};

void Reader::Switch(const std::string& word, const std::string& where, const fs::path& folder) {
    const SwitchMatch m = MatchSwitch(word.substr(1));
    if (!m.key && MatchSwitch(word.substr(1) + "0").key)
        throw UsageError{"POV-Ray switch '" + word + "' needs a value, as in " + word + "1 (" +
                         where + ")"};
    if (!m.key) throw UsageError{"unknown POV-Ray switch '" + word + "' (" + where + ")"};
    const std::string origin = word + ", " + where;
    const std::string sign = word[0] == '+' ? "on" : "off";
    if (m.flag) {
        Set(*m.key, sign, origin, folder);
        return;
    }
    Set(*m.key, m.value, origin, folder);
    if (*m.key->signSets) Set(Key(m.key->signSets), sign, origin, folder);
}

// POV-Ray's rule for a word that is neither a switch nor Key=Value: a .pov file is the scene,
// a name ending in '/' a library folder, anything else an INI file. nsc scenes (.nsc) and
// standard input (-) are scenes too.
void Reader::Name(const std::string& name, const std::string& where, const fs::path& folder) {
    if (name.empty()) return;
    if (name.back() == '/')
        Set(Key("Library_Path"), name, where, folder);
    else if (IsSceneName(name))
        Set(Key("Input_File_Name"), name, where, folder);
    else
        IniFile(name, where, folder);
}

// An empty value is the key's default, whatever its type (the example __empty.ini has
// "Final_Frame="); any other value must be of the key's type.
std::string Reader::Checked(const PovrayKey& key, const std::string& value,
                            const std::string& origin) {
    if (value.empty()) return value;
    switch (key.value) {
        case V::kBool:
            if (auto b = ParseBool(value)) return *b ? "on" : "off";
            throw UsageError{Describe(key, origin) + " needs On or Off, not '" + value + "'"};
        case V::kInt:
            if (!ParseWhole(value))
                throw UsageError{Describe(key, origin) + " needs a whole number, not '" + value +
                                 "'"};
            return value;
        case V::kFloat:
            if (!ParseNumber(value))
                throw UsageError{Describe(key, origin) + " needs a number, not '" + value + "'"};
            return value;
        case V::kText:
            return value;
    }
    return value;
}

// Output_File_Type is a letter with an optional bit depth or 'g' (grayscale): "N", "N16", "Ng".
void Reader::FileType(const std::string& value, const std::string& origin) {
    const PovrayKey& key = Key("Output_File_Type");
    const std::string letter = value.substr(0, 1);
    const std::string rest = value.substr(1);
    const bool digits = !rest.empty() && std::all_of(rest.begin(), rest.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
    });
    if (!TypeExtension(letter) || !(rest.empty() || digits || IEquals(rest, "g")))
        throw UsageError{Describe(key, origin) +
                         " takes N, E, T, C, J, P, B, H or S, then bits per colour or g, not '" +
                         value + "'"};
    settings_.Add(
        {&key, std::string(1, char(std::toupper(static_cast<unsigned char>(letter[0])))), origin});
    if (digits) settings_.Add({&Key("Bits_Per_Color"), rest, origin});
    if (IEquals(rest, "g")) settings_.Add({&Key("Grayscale_Output"), "on", origin});
}

void Reader::Set(const PovrayKey& key, const std::string& raw, const std::string& origin,
                 const fs::path& folder) {
    const std::string value = Checked(key, Unquote(Trim(raw)), origin);
    if (IEquals(key.ini, "Include_Ini")) {
        if (!value.empty()) IniFile(value, origin, folder);
        return;
    }
    if (IEquals(key.ini, "Output_File_Type") && !value.empty()) {
        FileType(value, origin);
        return;
    }
    std::string stored = value;
    if (key.inFolder && !value.empty() && value != "-" && fs::path(value).is_relative() &&
        !folder.empty())
        stored = (folder / value).string();
    settings_.Add({&key, stored, origin});
}

// An INI file named relatively is looked for beside the file naming it (the current folder on
// the command line), then in each Library_Path given so far, as POV-Ray looks for it; a name
// without an extension also as NAME.ini.
fs::path Reader::FindIni(const std::string& file, const fs::path& folder) const {
    const fs::path name(file);
    std::vector<fs::path> places = {name.is_absolute() || folder.empty() ? name : folder / name};
    if (name.is_relative())
        for (const Setting* lib : settings_.All("Library_Path"))
            places.push_back(fs::path(lib->value) / name);
    std::error_code ec;
    for (const fs::path& p : places) {
        if (fs::is_regular_file(p, ec)) return p;
        if (!p.has_extension() && fs::is_regular_file(fs::path(p).concat(".ini"), ec))
            return fs::path(p).concat(".ini");
    }
    return places.front();  // opening it reports why it cannot be read
}

void Reader::IniFile(const std::string& spec, const std::string& where, const fs::path& folder) {
    const auto [file, section] = SplitSection(spec);
    const fs::path path = FindIni(file, folder);
    std::error_code ec;
    const std::string id = fs::weakly_canonical(path, ec).string() + "[" + Lower(section) + "]";
    if (std::find(open_.begin(), open_.end(), id) != open_.end())
        throw UsageError{"INI file '" + path.string() + "' includes itself (" + where + ")"};
    if (open_.size() >= 32)
        throw UsageError{"INI files include each other more than 32 deep (" + where + ")"};
    if (fs::is_directory(path, ec))
        throw IniReadError{"cannot read INI file '" + path.string() + "': it is a folder"};
    std::ifstream in(path);
    if (!in)
        throw IniReadError{"cannot read INI file '" + path.string() + "': " + std::strerror(errno)};
    open_.push_back(id);
    ReadIni(in, path.string(), section, path.parent_path());
    open_.pop_back();
}

// As POV-Ray reads an INI file: the lines before any [Section] always count; those of a named
// section only when the INI file was given as file.ini[Section].
void Reader::ReadIni(std::istream& in, const std::string& name, const std::string& section,
                     const fs::path& folder) {
    bool active = true, found = section.empty();
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string text = Trim(line);
        if (text.empty() || text[0] == ';' || text[0] == '#') continue;
        if (text[0] == '[') {
            const auto close = text.find(']');
            if (close == std::string::npos)
                throw UsageError{"INI file '" + name + "' line " + std::to_string(number) +
                                 ": a section name without its ']'"};
            active = !section.empty() && IEquals(Trim(text.substr(1, close - 1)), Trim(section));
            found = found || active;
            continue;
        }
        if (active) IniLine(text, name + ":" + std::to_string(number), folder);
    }
    if (in.bad())
        throw IniReadError{"cannot read INI file '" + name + "': " + std::strerror(errno)};
    if (!found) throw UsageError{"INI file '" + name + "' has no section [" + section + "]"};
}

// The text before an unquoted ';' or '#', POV-Ray's comment characters.
std::string StripComment(const std::string& text) {
    char quote = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == ';' || c == '#') {
            return Trim(text.substr(0, i));
        }
    }
    return Trim(text);
}

// Splits at unquoted `separator`s, or at blanks when it is ' '.
std::vector<std::string> SplitUnquoted(const std::string& text, char separator) {
    std::vector<std::string> parts(1);
    char quote = 0;
    for (char c : text) {
        const bool splits =
            separator == ' ' ? std::isspace(static_cast<unsigned char>(c)) != 0 : c == separator;
        if (quote && c == quote)
            quote = 0;
        else if (!quote && (c == '"' || c == '\''))
            quote = c;
        else if (!quote && splits) {
            if (!parts.back().empty() || separator != ' ') parts.emplace_back();
            continue;
        }
        parts.back() += c;
    }
    if (separator == ' ' && parts.back().empty()) parts.pop_back();
    for (std::string& p : parts) p = Trim(p);
    return parts;
}

// One line of an INI file: `Key = Value` (POV-Ray allows one a line, with blanks in an unquoted
// value and a comma-separated list of values), or switches and file names separated by blanks
// ("+kf0.1666 +kff20 +kc declare=fp=0" in the splinefollow example).
void Reader::IniLine(const std::string& line, const std::string& where, const fs::path& folder) {
    const std::string text = StripComment(line);
    if (text.empty()) return;
    std::size_t keyEnd = 0;
    while (keyEnd < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[keyEnd])) || text[keyEnd] == '_'))
        ++keyEnd;
    std::size_t eq = keyEnd;
    while (eq < text.size() && (text[eq] == ' ' || text[eq] == '\t')) ++eq;
    if (keyEnd > 0 && eq < text.size() && text[eq] == '=') {
        const std::string key = text.substr(0, keyEnd);
        const std::string value = Trim(text.substr(eq + 1));
        // Declare's value may hold commas of its own (a vector, which nsc's -D reads).
        if (IEquals(key, "Declare")) {
            Option(key, value, where, folder);
            return;
        }
        for (const std::string& v : SplitUnquoted(value, ',')) Option(key, v, where, folder);
        return;
    }
    if (!(keyEnd > 0 || text[0] == '+' || text[0] == '-' || text[0] == '"' || text[0] == '\'' ||
          text[0] == '/' || text[0] == '.'))
        throw UsageError{"cannot read '" + line + "' (" + where + "): not a key, switch or file"};
    for (const std::string& word : SplitUnquoted(text, ' ')) Word(word, where, folder);
}

// ---------------------------------------------------------------------------------------------
// The command line: which words are POV-Ray's and which are nsc's own.

struct UserWords {
    Words povray, nsc;
    std::map<std::string, std::string> given;  ///< nsc options the user gave (long name: value)
    std::string scene;                         ///< the user's own SCENE
};

bool Contains(const std::vector<std::string>& list, const std::string& s) {
    return std::find(list.begin(), list.end(), s) != list.end();
}

bool IsPovrayWord(const std::string& w, CommandLine line) {
    if (IsSwitchWord(w))
        return line == CommandLine::kPovray || w[0] == '+' || MatchSwitch(w.substr(1)).key;
    if (IsIniName(w)) return true;
    if (auto key = KeyBeforeEquals(w)) return line == CommandLine::kPovray || FindKey(*key);
    return line == CommandLine::kPovray;
}

// nsc's own option at args[i] (advancing i past its value): a long option (--width 800,
// --width=800) on either command line, a short one (-o, -W800, -DX=1) on nsc's. Records it.
bool TakeNscOption(const Words& args, std::size_t& i, const CommandOptions& target,
                   CommandLine line, UserWords& user) {
    const std::string& w = args[i];
    std::string name, value;
    bool inlineValue = false;
    if (w.rfind("--", 0) == 0 && w.size() > 2) {
        name = w.substr(0, w.find('='));
        inlineValue = w.find('=') != std::string::npos;
        if (inlineValue) value = w.substr(w.find('=') + 1);
    } else if (line == CommandLine::kNsc && w.size() >= 2 && w[0] == '-' &&
               target.aliases.count(w.substr(0, 2))) {
        name = target.aliases.at(w.substr(0, 2));
        inlineValue = w.size() > 2;
        if (inlineValue && !Contains(target.valued, name)) return false;  // -hx: not -h
        value = w.substr(std::min<std::size_t>(2, w.size()));
    } else {
        return false;
    }
    user.nsc.push_back(w);
    if (Contains(target.valued, name) && !inlineValue && i + 1 < args.size()) {
        value = args[++i];
        user.nsc.push_back(value);
    }
    user.given[name] = value;
    return true;
}

UserWords SplitWords(const Words& args, const CommandOptions& target, CommandLine line) {
    UserWords user;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& w = args[i];
        if (w == "--") {  // the rest are nsc's positionals, as Arguments reads them
            if (i + 1 < args.size() && user.scene.empty()) user.scene = args[i + 1];
            user.nsc.insert(user.nsc.end(), args.begin() + static_cast<long>(i), args.end());
            break;
        }
        if (TakeNscOption(args, i, target, line, user)) continue;
        if (IsPovrayWord(w, line)) {
            user.povray.push_back(w);
            continue;
        }
        user.nsc.push_back(w);
        if (user.scene.empty() && (w == "-" || w[0] != '-')) user.scene = w;
    }
    return user;
}

// ---------------------------------------------------------------------------------------------
// From settings to nsc's words.

class Notes {
  public:
    /// One note per key, however many times it was given.
    void Add(const Setting* s, const std::string& why) {
        if (!s || !noted_.insert(s->key).second) return;
        notes_.emplace_back(s->order, Describe(*s->key, s->origin) + " is ignored: " + why);
    }
    std::vector<std::string> InOrder() {
        std::stable_sort(notes_.begin(), notes_.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<std::string> out;
        for (auto& n : notes_) out.push_back(std::move(n.second));
        return out;
    }

  private:
    std::set<const PovrayKey*> noted_;
    std::vector<std::pair<int, std::string>> notes_;
};

class Emitter {
  public:
    Emitter(const CommandOptions& target, const UserWords& user, Notes& notes)
        : target_(target), user_(user), notes_(notes) {}

    /// `option [value]` for the settings that ask for it, unless the command does not take the
    /// option or the user's own words give it (then each of those settings gets its note).
    void Option(std::initializer_list<const Setting*> from, const std::string& option,
                std::optional<std::string> value, bool repeats = false) {
        std::string why;
        if (!Contains(target_.valued, option) && !Contains(target_.flags, option))
            why = "nsc " + target_.name + " does not take " + option;
        else if (!repeats && user_.given.count(option))
            why = "the command line's " + option + " overrides it";
        if (!why.empty()) {
            for (const Setting* s : from) notes_.Add(s, why);
            return;
        }
        words.push_back(option);
        if (value) words.push_back(*value);
    }
    void Scene(const Setting& from) {
        if (!user_.scene.empty()) {
            notes_.Add(&from, "the command line names the scene ('" + user_.scene + "')");
            return;
        }
        // A scene named like an option would be read as one.
        const std::string& path = from.value;
        words.push_back(path.size() > 1 && path[0] == '-' ? "./" + path : path);
    }
    Notes& notes() { return notes_; }

    Words words;

  private:
    const CommandOptions& target_;
    const UserWords& user_;
    Notes& notes_;
};

// What the mapping found out that the ignored keys' notes depend on.
struct Facts {
    std::string output;  ///< the image file, if known
    long long width = 800, height = 600;
};

std::string MapScene(const Settings& s, Emitter& emit, const UserWords& user, CommandLine line) {
    const Setting* in = s.Last("Input_File_Name");
    if (in) emit.Scene(*in);
    if (!user.scene.empty()) return user.scene;
    if (!in && line == CommandLine::kPovray)
        throw UsageError{
            "no scene file given (+Iscene.pov, Input_File_Name=scene.pov or a bare "
            "scene.pov)"};
    return in ? in->value : "";
}

// POV-Ray's name for the image: Output_File_Name as given when it has an image extension, the
// type's extension added when not, the scene's name in a folder, or beside the scene by default.
std::string OutputPath(const std::string& name, const std::string& scene, const std::string& ext) {
    const std::string stem = scene == "-" ? "stdin" : fs::path(scene).stem().string();
    if (name.empty())
        return (fs::path(scene == "-" ? "" : scene).parent_path() / (stem + ext)).string();
    if (name == "-")
        throw UsageError{"nsc cannot write the image to standard output (Output_File_Name -)"};
    std::error_code ec;
    if (name.back() == '/' || fs::is_directory(name, ec))
        return (fs::path(name) / (stem + ext)).string();
    return HasImageExtension(name) ? name : name + ext;
}

void MapOutput(const Settings& s, Emitter& emit, const std::string& scene, CommandLine line,
               Facts& facts) {
    const Setting* name = s.Last("Output_File_Name");
    const Setting* type = s.Last("Output_File_Type");
    if (line == CommandLine::kNsc && !name && !type) return;
    const std::string ext = type ? TypeExtension(type->value) : ".png";
    std::error_code ec;
    // Without a scene there is no name to give the image: render reports the missing scene.
    if (scene.empty() && (!name || name->value.back() == '/' || fs::is_directory(name->value, ec)))
        return;
    const std::string path = OutputPath(name ? name->value : "", scene, ext);
    if (name && type && HasImageExtension(name->value) &&
        Lower(fs::path(name->value).extension().string()) != ext)
        emit.notes().Add(type, "the extension of '" + name->value + "' chooses the format");
    else if (type && type->value == "C")
        emit.notes().Add(type, "nsc writes .tga files uncompressed");
    emit.Option({name, type}, "--output", path);
    facts.output = path;
}

void MapOptions(const Settings& s, Emitter& emit, Facts& facts) {
    for (const PovrayKey& k : kKeys) {
        if (k.use != U::kOption) continue;
        if (k.repeats) {
            for (const Setting* each : s.All(k.ini)) emit.Option({each}, k.nsc, each->value, true);
        } else if (const Setting* last = s.Last(k.ini)) {
            emit.Option({last}, k.nsc, last->value);
        }
    }
    if (const Setting* w = s.Last("Width")) facts.width = *ParseWhole(w->value);
    if (const Setting* h = s.Last("Height")) facts.height = *ParseWhole(h->value);
}

// POV-Ray clips the threshold and the jitter to [0, 1]; nsc's options take only that range.
std::string Clipped01(const std::string& value) {
    const double v = *ParseNumber(value);
    return v < 0 ? "0" : v > 1 ? "1" : value;
}

void MapAntialias(const Settings& s, Emitter& emit) {
    const Setting* aa = s.Last("Antialias");
    if (!aa || aa->value != "on") return;  // nsc's default is POV-Ray's -A: one sample
    const Setting* method = s.Last("Sampling_Method");
    // POV-Ray's method 0 traces one sample a pixel, as without Antialias.
    if (method && ParseWhole(method->value) == 0) return;
    const Setting* threshold = s.Last("Antialias_Threshold");
    emit.Option({aa, threshold}, "--aa", threshold ? Clipped01(threshold->value) : "0.3");
    if (method) {
        const long long m = *ParseWhole(method->value);
        if (m != 1 && m != 2)
            throw UsageError{Describe(*method->key, method->origin) +
                             " must be 0, 1 or 2 (POV-Ray 3.7's methods), not " + method->value};
        emit.Option({method}, "--aa-method", std::to_string(m));
    }
    if (const Setting* depth = s.Last("Antialias_Depth")) {
        const long long n = *ParseWhole(depth->value);
        if (n < 1 || n > 9)
            throw UsageError{Describe(*depth->key, depth->origin) +
                             " must be between 1 and 9, not " + depth->value};
        emit.Option({depth}, "--aa-depth", std::to_string(n));
    }
    const Setting* jitter = s.Last("Jitter");
    const Setting* amount = s.Last("Jitter_Amount");
    if (jitter && jitter->value != "on")
        emit.Option({jitter}, "--jitter", "0");
    else if (amount)
        emit.Option({amount}, "--jitter", Clipped01(amount->value));
    if (const Setting* gamma = s.Last("Antialias_Gamma"))
        emit.Option({gamma}, "--aa-gamma", gamma->value);
}

// Start_Row/Start_Column as POV-Ray 3.7 reads them: below 1 a fraction of the size, else a
// pixel number counted from 1. The answer is the first pixel, counted from 0.
long long PartStart(double v, long long size) {
    if (v >= 0 && v < 1) return static_cast<long long>(double(size) * v);
    return static_cast<long long>(std::clamp(v, -9e18, 9e18)) - 1;
}

// End_Row/End_Column: up to 1 a fraction (1: the last pixel), else a pixel number counted from
// 1; both inclusive. The answer is the pixel after the last, counted from 0.
long long PartEnd(double v, long long size) {
    if (v >= 0 && v <= 1) return static_cast<long long>(double(size) * v);
    return static_cast<long long>(std::clamp(v - 1, -9e18, 9e18)) + 1;
}

// Start_Row, End_Row, Start_Column, End_Column: the part of the image POV-Ray renders, as
// nsc's --region (end exclusive), clipped to the image; nothing when it is the whole image.
void MapRegion(const Settings& s, Emitter& emit, const UserWords& user, const Facts& facts) {
    const Setting* top = s.Last("Start_Row");
    const Setting* bottom = s.Last("End_Row");
    const Setting* left = s.Last("Start_Column");
    const Setting* right = s.Last("End_Column");
    if (!top && !bottom && !left && !right) return;
    const long long w = facts.width, h = facts.height;
    auto edge = [](const Setting* k, long long size, bool start) {
        if (!k) return start ? 0 : size;
        const double v = *ParseNumber(k->value);
        return std::clamp(start ? PartStart(v, size) : PartEnd(v, size), 0LL, size);
    };
    const long long x0 = edge(left, w, true), x1 = edge(right, w, false);
    const long long y0 = edge(top, h, true), y1 = edge(bottom, h, false);
    const Setting* any = top ? top : bottom ? bottom : left ? left : right;
    if (x0 >= x1 || y0 >= y1)
        throw UsageError{"Start_Row, End_Row, Start_Column and End_Column (" + any->origin +
                         ") leave no pixel of the " + std::to_string(w) + " x " +
                         std::to_string(h) + " image to render"};
    if (x0 == 0 && y0 == 0 && x1 == w && y1 == h) return;  // the whole image, as without them
    if (user.given.count("--tile")) {
        for (const Setting* k : {top, bottom, left, right})
            if (k) emit.notes().Add(k, "the command line's --tile chooses the part");
        return;
    }
    emit.Option({top, bottom, left, right}, "--region",
                std::to_string(x0) + "," + std::to_string(y0) + "," + std::to_string(x1) + "," +
                    std::to_string(y1));
}

// Subset_Start_Frame/Subset_End_Frame: a frame number, or below 1 a fraction of the frame
// count (POV-Ray 3.7: 0.5 of frames 1..10 is frame 5, 0.25 of 5..14 frame 2, then clamped).
long long SubsetFrame(const Setting& s, long long first, long long last) {
    const double v = *ParseNumber(s.value);
    if (v > 0 && v < 1) return static_cast<long long>(v * double(last - first + 1));
    return static_cast<long long>(std::clamp(v, -9e18, 9e18));
}

void MapStillClock(const Settings& s, Emitter& emit, const UserWords& user) {
    const Setting* k = s.Last("Clock");
    if (!k) return;
    if (user.given.count("--frames")) {
        emit.notes().Add(k, "the command line's --frames animates the scene");
        return;
    }
    emit.Option({k}, "--frame", "0");
    emit.Option({k}, "--clock", k->value + ":" + k->value);
}

void MapFrames(const Settings& s, Emitter& emit, const UserWords& user) {
    const Setting* initial = s.Last("Initial_Frame");
    const Setting* final = s.Last("Final_Frame");
    const long long first = initial ? *ParseWhole(initial->value) : 1;
    // As POV-Ray: a final frame before the initial one is the initial one.
    const long long last = std::max(first, final ? *ParseWhole(final->value) : 1);
    if (first == 1 && last == 1) {  // POV-Ray's still image: clock 0 (or Clock), no number
        MapStillClock(s, emit, user);
        return;
    }
    const Setting* cyclic = s.Last("Cyclic_Animation");
    const long long shotLast = cyclic && cyclic->value == "on" ? last + 1 : last;
    if (shotLast > INT_MAX)
        throw UsageError{Describe(*cyclic->key, cyclic->origin) + " needs a last frame below " +
                         std::to_string(INT_MAX)};
    emit.Option({initial, final, cyclic}, "--frames",
                std::to_string(first) + ":" + std::to_string(shotLast));
    const Setting* start = s.Last("Subset_Start_Frame");
    const Setting* end = s.Last("Subset_End_Frame");
    const long long from = start ? std::max(first, SubsetFrame(*start, first, last)) : first;
    const long long to = end ? std::min(last, SubsetFrame(*end, first, last)) : last;
    if (from > to)
        throw UsageError{"Subset_Start_Frame and Subset_End_Frame (" +
                         (start ? start->origin : end->origin) + ") leave no frame of " +
                         std::to_string(first) + " to " + std::to_string(last) + " to render"};
    if (from != first || to != shotLast)
        emit.Option(
            {start, end, cyclic}, "--frame",
            from == to ? std::to_string(from) : std::to_string(from) + ":" + std::to_string(to));
    const Setting* clock0 = s.Last("Initial_Clock");
    const Setting* clock1 = s.Last("Final_Clock");
    if (clock0 || clock1)
        emit.Option({clock0, clock1}, "--clock",
                    (clock0 ? clock0->value : "0") + ":" + (clock1 ? clock1->value : "1"));
}

void MapVerbose(const Settings& s, Emitter& emit) {
    if (const Setting* v = s.Last("Verbose"); v && v->value == "off")
        emit.Option({v}, "--quiet", std::nullopt);
}

bool SameValue(const std::string& a, const std::string& b) {
    const auto x = ParseNumber(a), y = ParseNumber(b);
    return x && y ? *x == *y : IEquals(a, b);
}

bool Quiet(PovrayQuiet q, const Settings& s, const Facts& facts) {
    switch (q) {
        case Q::kNever:
            return false;
        case Q::kAntialiasOff:
            return !s.IsOn("Antialias");
        case Q::kDisplayOff:
            return !s.IsOn("Display");
        case Q::kTestAbortOff:
            return !s.IsOn("Test_Abort");
        case Q::kDitherOff:
            return !s.IsOn("Dither");
        case Q::kNoRadiosityFile:
            return !s.IsOn("Radiosity_From_File") && !s.IsOn("Radiosity_To_File");
        case Q::kExrOutput:
            return Lower(fs::path(facts.output).extension().string()) == ".exr";
    }
    return false;
}

void NoteIgnored(const Settings& s, Notes& notes, const Facts& facts) {
    for (const PovrayKey& k : kKeys) {
        if (k.use != U::kIgnored) continue;
        const Setting* given = s.Last(k.ini);
        if (!given) continue;
        const std::vector<std::string> same = Items(k.same, '|');
        if (std::any_of(same.begin(), same.end(),
                        [&](const std::string& v) { return SameValue(v, given->value); }))
            continue;
        if (!Quiet(k.quiet, s, facts)) notes.Add(given, k.doc);
    }
}

// ---------------------------------------------------------------------------------------------
// The documentation.

std::string Cell(const std::string& text) {
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string SwitchCell(const PovrayKey& k) {
    std::vector<std::string> parts;
    for (const std::string& f : Items(k.flags, ' '))
        if (!f.empty()) parts.push_back("`+" + f + "`/`-" + f + "`");
    const char* arg = *k.arg                 ? k.arg
                      : k.value == V::kInt   ? "n"
                      : k.value == V::kFloat ? "n.n"
                                             : "s";
    for (const std::string& p : Items(k.params, ' '))
        if (!p.empty()) parts.push_back("`+" + p + "`*" + arg + "*");
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
    return out;
}

// A value as the docs write it: On, Off, I.
std::string ValueName(const PovrayKey& k, const std::string& v) {
    if (k.value == V::kBool) return v == "on" ? "On" : "Off";
    std::string out = v;
    if (out.size() == 1)
        out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
    return out;
}

std::string QuietText(PovrayQuiet q) {
    switch (q) {
        case Q::kNever:
            return "";
        case Q::kAntialiasOff:
            return "Antialias is Off";
        case Q::kDisplayOff:
            return "Display is Off";
        case Q::kTestAbortOff:
            return "Test_Abort is Off";
        case Q::kDitherOff:
            return "Dither is Off";
        case Q::kNoRadiosityFile:
            return "Radiosity_From_File and Radiosity_To_File are Off";
        case Q::kExrOutput:
            return "the image is .exr";
    }
    return "";
}

std::string NscCell(const PovrayKey& k) {
    if (k.use == U::kOption)
        return std::string("`") + k.nsc + "`" + (k.repeats ? " (each one)" : "");
    if (k.use == U::kRule) return k.nsc;
    std::vector<std::string> when;
    for (const std::string& v : Items(k.same, '|')) when.push_back(ValueName(k, v));
    if (k.quiet != Q::kNever) when.push_back(QuietText(k.quiet));
    std::string out = "ignored";
    for (std::size_t i = 0; i < when.size(); ++i)
        out += (i == 0 ? "; no note when " : " or ") + when[i];
    return out;
}

}  // namespace

std::span<const PovrayKey> PovrayKeys() {
    return kKeys;
}

Translation TranslatePovray(const Words& args, const CommandOptions& target, CommandLine line) {
    const UserWords user = SplitWords(args, target, line);
    if (user.povray.empty() && line == CommandLine::kNsc) return {args, {}};
    Settings settings;
    Reader reader(settings);
    for (const std::string& w : user.povray) reader.Word(w, "command line", {});
    Notes notes;
    Emitter emit(target, user, notes);
    Facts facts;
    const std::string scene = MapScene(settings, emit, user, line);
    MapOutput(settings, emit, scene, line, facts);
    if (auto o = user.given.find("--output"); o != user.given.end()) facts.output = o->second;
    MapOptions(settings, emit, facts);
    for (auto [option, size] : {std::pair{"--width", &facts.width}, {"--height", &facts.height}})
        if (auto o = user.given.find(option); o != user.given.end())
            if (auto n = ParseWhole(o->second)) *size = *n;
    MapAntialias(settings, emit);
    MapRegion(settings, emit, user, facts);
    MapFrames(settings, emit, user);
    MapVerbose(settings, emit);
    NoteIgnored(settings, notes, facts);
    Translation t;
    t.words = std::move(emit.words);
    t.words.insert(t.words.end(), user.nsc.begin(), user.nsc.end());
    t.notes = notes.InOrder();
    return t;
}

bool IsPovrayCommandLine(const std::string& first) {
    if (IsSwitchWord(first)) return MatchSwitch(first.substr(1)).key != nullptr;
    if (auto key = KeyBeforeEquals(first)) return FindKey(*key) != nullptr;
    return IsIniName(first) || IEndsWith(first, ".pov");
}

std::string PovrayKeysMarkdown() {
    std::string md =
        "| INI key | switch | nsc | what, or why nsc ignores it |\n|---|---|---|---|\n";
    for (const PovrayKey& k : kKeys)
        md += "| `" + std::string(k.ini) + "` | " + SwitchCell(k) + " | " + Cell(NscCell(k)) +
              " | " + Cell(k.doc) + " |\n";
    return md;
}

}  // namespace nsc::cli
