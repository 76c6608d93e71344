// nsc bench --stability: each stability case (tests/stability/*.nsc) rendered by every NURBS
// method and compared pixel by pixel with the reference (renderer/accuracy/accuracy.h).
//
// Design note. The suite's job is to show where methods fail, so what it reports is a count of
// wrong pixels, not an error statistic: holes, wrong roots and false hits of the camera rays,
// and - for the case whose header says `stability-measure: image` (secondary rays) - pixels of
// the shaded image more than 4/255 away from the reference's (shadow leaks, acne), because
// there the camera rays are not the point. `--check FILE` turns the table into a test: the
// complete seedmap path must have no failure at all, every other method at most the rate
// recorded for it, so a regression of any method shows (tests/stability/CMakeLists.txt).
// `--random N` adds the generated random rational cases, judged instead against the subdivision
// reference that no method computes (stability_random.h).
#include "renderer/cli/bench_stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <glm/geometric.hpp>

#include "renderer/accuracy/accuracy.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/scene_options.h"
#include "renderer/cli/stability_random.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/image_data.h"
#include "renderer/image/image_io.h"
#include "renderer/render/render.h"

namespace nsc::cli {
namespace {

namespace fs = std::filesystem;

struct MethodChoice {
    std::string name;
    scene::NurbsMethod camera, secondary;
};

// seedmap is the product's complete path: seed map for camera rays with its hand-overs and
// fallbacks, and the default secondary method. Each baseline answers every ray itself.
const std::vector<MethodChoice>& AllMethods() {
    static const std::vector<MethodChoice> methods = [] {
        std::vector<MethodChoice> all;
        for (const scene::NurbsMethodName& m : scene::kNurbsMethodNames)
            if (m.kind != scene::NurbsMethod::Default)  // auto is a choice between these
                all.push_back(
                    {m.name, m.kind,
                     m.kind == scene::NurbsMethod::SeedMap ? scene::NurbsMethod::Default : m.kind});
        return all;
    }();
    return methods;
}

/// One row of the table: a case rendered by one method.
struct Row {
    std::string caseName, method;
    bool imageMeasure = false;  ///< the case is judged by its shaded image
    accuracy::Accuracy accuracy;
    long imagePixels = 0;  ///< pixels whose sRGB differs from the reference's by > 4/255
    long noMapRays = 0;    ///< camera rays seedmap sent to clip for want of a seed map
    double imageRate = 0;  ///< imagePixels / all pixels
    double Measure() const { return imageMeasure ? imageRate : accuracy.FailureRate(); }
};

/// A recorded rate: the measure of a case × method when it was checked in, and the most the
/// check allows (above the recorded value only where it depends on floating-point details).
struct Recorded {
    double rate = 0, allowed = 0;
};

std::vector<std::string> SplitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
}

/// Reads case,method,rate,allowed rows ('#' lines are comments); nullopt and `error` set when
/// the file cannot be read or a row is malformed.
std::optional<std::map<std::pair<std::string, std::string>, Recorded>> ReadRecorded(
    const std::string& path, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = "cannot read " + path;
        return std::nullopt;
    }
    std::map<std::pair<std::string, std::string>, Recorded> out;
    std::string line;
    int lineNo = 0;
    bool header = true;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        if (header) {  // case,method,rate,allowed
            header = false;
            continue;
        }
        const std::vector<std::string> cells = SplitCsv(line);
        auto number = [](const std::string& text, double* value) {
            char* end = nullptr;
            *value = std::strtod(text.c_str(), &end);
            return end != text.c_str() && std::isfinite(*value);
        };
        Recorded r;
        if (cells.size() < 4 || !number(cells[2], &r.rate) || !number(cells[3], &r.allowed)) {
            *error = path + ":" + std::to_string(lineNo) + ": expected case,method,rate,allowed";
            return std::nullopt;
        }
        out[{cells[0], cells[1]}] = r;
    }
    return out;
}

/// The case's header asks to be judged by its shaded image (the secondary-ray case).
bool WantsImageMeasure(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    for (int i = 0; i < 40 && std::getline(in, line); ++i)
        if (line.find("stability-measure: image") != std::string::npos) return true;
    return false;
}

/// Scene files: each positional is a .nsc file or a folder whose *.nsc are taken, sorted.
std::vector<std::string> CaseFiles(const std::vector<std::string>& positionals) {
    std::vector<std::string> files;
    for (const std::string& p : positionals) {
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            std::vector<std::string> inDir;
            for (const auto& e : fs::directory_iterator(p, ec))
                if (e.path().extension() == ".nsc") inDir.push_back(e.path().string());
            std::sort(inDir.begin(), inDir.end());
            files.insert(files.end(), inDir.begin(), inDir.end());
        } else {
            files.push_back(p);
        }
    }
    return files;
}

long ImageDifferences(const render::Image& a, const render::Image& b) {
    long n = 0;
    const size_t pixels = std::min(a.rgba.size(), b.rgba.size()) / 4;
    for (size_t p = 0; p < pixels; ++p)
        for (int c = 0; c < 3; ++c) {
            const int d = int(image::LinearToSrgb8(a.rgba[p * 4 + c])) -
                          int(image::LinearToSrgb8(b.rgba[p * 4 + c]));
            if (std::abs(d) > 4) {
                ++n;
                break;
            }
        }
    return n;
}

bool WritePng(const std::string& path, int width, int height, const std::vector<float>& rgba) {
    image::ImageView view;
    view.width = width, view.height = height;
    if (rgba.size() < static_cast<size_t>(width) * height * 4) view.width = view.height = 0;
    view.channels = {{"R", rgba.data(), 4}, {"G", rgba.data() + 1, 4}, {"B", rgba.data() + 2, 4}};
    const image::IoStatus s = image::WriteImage(path, view);
    if (!s.ok) std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
    return s.ok;
}

enum class PixelClass { Agree, Other, Hole, WrongRoot, FalseHit };

/// One pixel, reference against test, by the rules of accuracy::Compare (accuracy.h).
PixelClass Classify(const render::PixelHit& r, const render::PixelHit& t, double tol) {
    const bool rHit = r.objectIndex >= 0, tHit = t.objectIndex >= 0;
    const bool rNurbs = rHit && r.method != render::MethodId::None,
               tNurbs = tHit && t.method != render::MethodId::None;
    if (rNurbs) {
        if (!tHit) return PixelClass::Hole;
        if (t.objectIndex == r.objectIndex && glm::length(t.point - r.point) <= tol)
            return PixelClass::Agree;
        if (t.t > r.t && (t.objectIndex != r.objectIndex || !tNurbs)) return PixelClass::Hole;
        return PixelClass::WrongRoot;
    }
    if (tNurbs) return (!rHit || t.t < r.t) ? PixelClass::FalseHit : PixelClass::WrongRoot;
    return PixelClass::Other;
}

/// The failure map of a test render: the reference image dimmed, failed pixels in colour
/// (red: hole, yellow: wrong root, cyan: false hit; magenta: shaded colour differs > 4/255 on
/// an otherwise agreeing pixel). Classification as accuracy::Compare's.
std::vector<float> FailureMap(const accuracy::Capture& ref, const accuracy::Capture& test,
                              double diagonal, bool showImage) {
    const double tol = accuracy::CompareOptions{}.rootTolerance * diagonal;
    std::vector<float> out(ref.image.rgba.size());
    const size_t n = std::min(ref.hits.size(), test.hits.size());
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) out[i * 4 + c] = 0.25f * ref.image.rgba[i * 4 + c];
        out[i * 4 + 3] = 1;
        float colour[3] = {-1, -1, -1};
        switch (Classify(ref.hits[i], test.hits[i], tol)) {
            case PixelClass::Hole:
                colour[0] = 1, colour[1] = 0, colour[2] = 0;
                break;
            case PixelClass::WrongRoot:
                colour[0] = 1, colour[1] = 1, colour[2] = 0;
                break;
            case PixelClass::FalseHit:
                colour[0] = 0, colour[1] = 1, colour[2] = 1;
                break;
            default:
                break;
        }
        if (colour[0] < 0 && showImage) {
            for (int c = 0; c < 3; ++c) {
                const int d = int(image::LinearToSrgb8(ref.image.rgba[i * 4 + c])) -
                              int(image::LinearToSrgb8(test.image.rgba[i * 4 + c]));
                if (std::abs(d) > 4) colour[0] = 1, colour[1] = 0, colour[2] = 1;
            }
        }
        if (colour[0] >= 0)
            for (int c = 0; c < 3; ++c) out[i * 4 + c] = colour[c];
    }
    return out;
}

/// Prints up to `limit` failed pixels of a row as "x,y class", for `nsc probe --pixel X,Y`.
void ListFailures(const std::string& caseName, const std::string& method,
                  const accuracy::Capture& ref, const accuracy::Capture& test, double diagonal,
                  int width, int limit) {
    const double tol = accuracy::CompareOptions{}.rootTolerance * diagonal;
    int listed = 0;
    for (size_t i = 0; i < std::min(ref.hits.size(), test.hits.size()) && listed < limit; ++i) {
        const PixelClass c = Classify(ref.hits[i], test.hits[i], tol);
        const char* what = c == PixelClass::Hole        ? "hole"
                           : c == PixelClass::WrongRoot ? "wrong root"
                           : c == PixelClass::FalseHit  ? "false hit"
                                                        : nullptr;
        if (!what) continue;
        const render::PixelHit& r = ref.hits[i];
        const render::PixelHit& t = test.hits[i];
        std::printf(
            "  %s %s pixel %zu,%zu: %s (reference object %d t %.9g, test object %d t %.9g)\n",
            caseName.c_str(), method.c_str(), i % size_t(width), i / size_t(width), what,
            r.objectIndex, r.t, t.objectIndex, t.t);
        ++listed;
    }
}

std::string Percent(double rate) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f %%", 100.0 * rate);
    return buf;
}

void PrintTable(const std::vector<Row>& rows, std::FILE* out) {
    std::fprintf(out, "%-22s %-8s %8s %7s %7s %7s %10s %8s %10s\n", "case", "method", "nurbs_px",
                 "holes", "wrong", "false", "rate", "image_px", "measure");
    for (const Row& r : rows)
        std::fprintf(out, "%-22s %-8s %8ld %7ld %7ld %7ld %10.6f %8ld %10.6f%s\n",
                     r.caseName.c_str(), r.method.c_str(), r.accuracy.referenceNurbs,
                     r.accuracy.holes, r.accuracy.wrongRoots, r.accuracy.falseHits,
                     r.accuracy.FailureRate(), r.imagePixels, r.Measure(),
                     r.imageMeasure ? "  (image)" : "");
}

bool WriteCsv(const std::string& path, const std::vector<Row>& rows, int width, int height) {
    image::TextOutput f(path);
    f << "case,method,width,height,pixels,nurbs_px,holes,wrong_roots,false_hits,rate,image_px,"
         "image_rate,measure_kind,measure\n";
    char buf[64];
    for (const Row& r : rows) {
        f << r.caseName << ',' << r.method << ',' << width << ',' << height << ','
          << r.accuracy.pixels << ',' << r.accuracy.referenceNurbs << ',' << r.accuracy.holes << ','
          << r.accuracy.wrongRoots << ',' << r.accuracy.falseHits << ',';
        std::snprintf(buf, sizeof buf, "%.9g", r.accuracy.FailureRate());
        f << buf << ',' << r.imagePixels << ',';
        std::snprintf(buf, sizeof buf, "%.9g", r.imageRate);
        f << buf << ',' << (r.imageMeasure ? "image" : "camera") << ',';
        std::snprintf(buf, sizeof buf, "%.9g", r.Measure());
        f << buf << '\n';
    }
    return f.Commit().ok;
}

bool WriteMarkdown(const std::string& path, const std::vector<Row>& rows, int width, int height,
                   const std::string& randomSection) {
    image::TextOutput f(path);
    std::vector<std::string> cases;
    for (const Row& r : rows)
        if (std::find(cases.begin(), cases.end(), r.caseName) == cases.end())
            cases.push_back(r.caseName);
    std::vector<std::string> methods;
    for (const Row& r : rows)
        if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
            methods.push_back(r.method);
    f << "Failure rate per case and method, " << width << "x" << height
      << ", one ray per pixel centre: (holes + wrong roots + false hits) / NURBS pixels of "
         "the reference; for cases marked (image), shaded pixels differing by > 4/255 / all "
         "pixels.\n\n| case |";
    for (const std::string& m : methods) f << ' ' << m << " |";
    f << "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) f << "---|";
    f << '\n';
    for (const std::string& c : cases) {
        bool image = false;
        for (const Row& r : rows) image = image || (r.caseName == c && r.imageMeasure);
        f << "| " << c << (image ? " (image)" : "") << " |";
        for (const std::string& m : methods)
            for (const Row& r : rows)
                if (r.caseName == c && r.method == m) f << ' ' << Percent(r.Measure()) << " |";
        f << '\n';
    }
    f << "\n| case | method | NURBS px | holes | wrong roots | false hits | rate | image px > "
         "4/255 |\n"
         "|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows)
        f << "| " << r.caseName << " | " << r.method << " | " << r.accuracy.referenceNurbs << " | "
          << r.accuracy.holes << " | " << r.accuracy.wrongRoots << " | " << r.accuracy.falseHits
          << " | " << Percent(r.accuracy.FailureRate()) << " | " << r.imagePixels << " |\n";
    if (!randomSection.empty()) f << '\n' << randomSection;
    return f.Commit().ok;
}

/// The check behind the ctest: seedmap flawless, the others no worse than recorded.
int Check(const std::vector<Row>& rows,
          const std::map<std::pair<std::string, std::string>, Recorded>& recorded) {
    int failures = 0;
    for (const Row& r : rows) {
        if (r.method == "seedmap") {
            // Without a seed map the row is clip's, which equals the reference: not a pass.
            if (r.noMapRays > 0) {
                std::printf(
                    "FAIL %s seedmap: no seed map was built; %ld camera rays went to clip\n",
                    r.caseName.c_str(), r.noMapRays);
                ++failures;
                continue;
            }
            const long camera = r.accuracy.holes + r.accuracy.wrongRoots + r.accuracy.falseHits;
            if (camera > 0 || (r.imageMeasure && r.imagePixels > 0)) {
                std::printf(
                    "FAIL %s seedmap: %ld holes, %ld wrong roots, %ld false hits, %ld "
                    "image pixels > 4/255 (must all be 0)\n",
                    r.caseName.c_str(), r.accuracy.holes, r.accuracy.wrongRoots,
                    r.accuracy.falseHits, r.imageMeasure ? r.imagePixels : 0L);
                ++failures;
            }
            continue;
        }
        auto it = recorded.find({r.caseName, r.method});
        if (it == recorded.end()) {
            std::printf("FAIL %s %s: no recorded rate (add the row to the recorded file)\n",
                        r.caseName.c_str(), r.method.c_str());
            ++failures;
        } else if (r.Measure() > it->second.allowed + 1e-9) {  // 1e-9: the file's 9 digits
            std::printf("FAIL %s %s: rate %.6f above the %.6f allowed (recorded %.6f)\n",
                        r.caseName.c_str(), r.method.c_str(), r.Measure(), it->second.allowed,
                        it->second.rate);
            ++failures;
        }
    }
    if (failures == 0) std::printf("stability check: all %zu rows pass\n", rows.size());
    return failures == 0 ? kExitOk : kExitTestFailed;
}

constexpr const char* kUsage =
    "bench --stability DIR|SCENE... [--random N] [-o OUTDIR] [--check RECORDED.csv] "
    "[--methods LIST] "
    "[--width N] [--height N] [--threads N] [--images] [--list N] [-I DIR] [-D NAME=VALUE]";

int Usage(const std::string& message) {
    std::fprintf(stderr, "nsc: error: %s\nusage: nsc %s\n", message.c_str(), kUsage);
    return kExitUsage;
}

}  // namespace

int RunBenchStability(const std::vector<std::string>& words) {
    std::vector<std::string> files;
    std::vector<MethodChoice> methods;
    std::string outDir, checkPath;
    bool images = false;
    int listLimit = 0, threads = 0;
    int randomCases = 0;  // generated random rational cases (stability_random.h)
    int width = 128, height = 128;
    std::optional<lang::Options> langOptions;
    try {
        std::vector<std::string> valued = SceneValuedOptions();
        valued.insert(valued.end(),
                      {"--output", "--methods", "--check", "--list", "--threads", "--random"});
        Arguments args(words, valued, {"--stability", "--help", "--images"}, SceneAliases());
        if (args.Has("--help")) {
            std::printf("usage: nsc %s\n", kUsage);
            return kExitOk;
        }
        width = args.Int("--width", 1, 4096).value_or(128);
        height = args.Int("--height", 1, 4096).value_or(128);
        outDir = args.Value("--output").value_or("");
        checkPath = args.Value("--check").value_or("");
        images = args.Has("--images");
        listLimit = args.Int("--list", 0, 1000000).value_or(0);
        threads = args.Int("--threads", 0, 1024).value_or(0);
        if (images && outDir.empty()) throw UsageError{"--images needs -o OUTDIR"};
        randomCases = args.Int("--random", 0, 1000).value_or(0);
        if (args.Positionals().empty() && randomCases == 0)
            throw UsageError{"no stability cases given (a folder or scenes, or --random N)"};
        files = CaseFiles(args.Positionals());
        if (files.empty() && !args.Positionals().empty())
            throw UsageError{"no .nsc scenes in " + args.Positionals()[0]};
        if (auto list = args.Value("--methods")) {
            std::stringstream ss(*list);
            std::string name;
            while (std::getline(ss, name, ',')) {
                auto it = std::find_if(AllMethods().begin(), AllMethods().end(),
                                       [&](const MethodChoice& m) { return m.name == name; });
                if (it == AllMethods().end())
                    throw UsageError{"option --methods takes " + scene::NurbsMethodList() +
                                     ", not '" + name + "'"};
                methods.push_back(*it);
            }
        } else {
            methods = AllMethods();
        }
        langOptions = LangOptionsFrom(args, width, height);
        FramePlan plan;
        SetFrame(*langOptions, plan, plan.firstFrame);
    } catch (const UsageError& e) {
        return Usage(e.message);
    }

    std::optional<std::map<std::pair<std::string, std::string>, Recorded>> recorded;
    if (!checkPath.empty()) {
        std::string error;
        recorded = ReadRecorded(checkPath, &error);
        if (!recorded) {
            std::fprintf(stderr, "nsc: error: %s\n", error.c_str());
            return kExitIo;
        }
    }
    if (!outDir.empty()) {
        std::error_code ec;
        fs::create_directories(outDir, ec);
        if (ec) {
            std::fprintf(stderr, "nsc: error: cannot create %s: %s\n", outDir.c_str(),
                         ec.message().c_str());
            return kExitIo;
        }
    }

    for (const std::string& file : files) image::ProtectInput(file, "a stability case");
    std::vector<Row> rows;
    for (const std::string& file : files) {
        lang::Result evaluated;
        std::optional<scene::Description> scene = LoadScene(file, *langOptions, &evaluated);
        if (!scene) return evaluated.errors > 0 ? kExitSceneError : kExitIo;
        const std::string name = fs::path(file).stem().string();
        const bool imageMeasure = WantsImageMeasure(file);
        render::Options options;
        options.width = width, options.height = height;
        options.threads = threads;  // the counts are the same at any thread count
        try {
            const accuracy::Capture reference = accuracy::RenderReference(*scene, options);
            const double diagonal = accuracy::NurbsDiagonal(*scene);
            if (images && !WritePng((fs::path(outDir) / (name + ".png")).string(), width, height,
                                    reference.image.rgba))
                return kExitIo;
            for (const MethodChoice& m : methods) {
                render::Options o = options;
                o.cameraMethod = m.camera;
                o.secondaryMethod = m.secondary;
                const accuracy::Capture test = accuracy::RenderWithHits(*scene, o);
                Row row;
                row.caseName = name, row.method = m.name, row.imageMeasure = imageMeasure;
                row.accuracy = accuracy::Compare(reference, test, diagonal);
                row.imagePixels = ImageDifferences(reference.image, test.image);
                row.imageRate = double(row.imagePixels) / double(std::max(1L, row.accuracy.pixels));
                if (auto it = test.stats.counters.find("seedmap.nomap");
                    it != test.stats.counters.end())
                    row.noMapRays = long(it->second);
                rows.push_back(row);
                std::fprintf(stderr, "  %-22s %-8s %s\n", name.c_str(), m.name.c_str(),
                             Percent(row.Measure()).c_str());
                if (listLimit > 0)
                    ListFailures(name, m.name, reference, test, diagonal, width, listLimit);
                if (images) {
                    const std::string base = (fs::path(outDir) / (name + "_" + m.name)).string();
                    if (!WritePng(base + ".png", width, height, test.image.rgba) ||
                        !WritePng(base + "_failures.png", width, height,
                                  FailureMap(reference, test, diagonal, imageMeasure)))
                        return kExitIo;
                }
            }
        } catch (const render::RenderError& e) {
            std::fprintf(stderr, "nsc: error: %s: %s\n", file.c_str(), e.message.c_str());
            return kExitInternal;
        }
    }

    std::vector<RandomRow> randomRows;
    if (randomCases > 0) {
        std::vector<RandomMethod> randomMethods;
        for (const MethodChoice& m : methods)
            randomMethods.push_back({m.name, m.camera, m.secondary});
        try {
            if (!RunRandomCases(randomCases, randomMethods, width, height, threads, outDir,
                                listLimit, &randomRows)) {
                std::fprintf(stderr, "nsc: error: cannot write the random cases to %s\n",
                             outDir.c_str());
                return kExitIo;
            }
        } catch (const render::RenderError& e) {
            std::fprintf(stderr, "nsc: error: random cases: %s\n", e.message.c_str());
            return kExitInternal;
        }
    }

    if (!rows.empty()) PrintTable(rows, stdout);
    if (!randomRows.empty()) PrintRandomTable(randomRows, stdout);
    if (!outDir.empty()) {
        const std::string csv = (fs::path(outDir) / "stability.csv").string();
        const std::string md = (fs::path(outDir) / "stability.md").string();
        if (!WriteCsv(csv, rows, width, height) ||
            !WriteMarkdown(md, rows, width, height,
                           randomRows.empty() ? "" : RandomMarkdown(randomRows, width, height)) ||
            (!randomRows.empty() && !WriteRandomCsv((fs::path(outDir) / "random.csv").string(),
                                                    randomRows, width, height))) {
            std::fprintf(stderr, "nsc: error: cannot write %s or %s\n", csv.c_str(), md.c_str());
            return kExitIo;
        }
        std::printf("nsc: wrote %s and %s\n", csv.c_str(), md.c_str());
    }
    if (!recorded) return kExitOk;
    const int status = rows.empty() ? kExitOk : Check(rows, *recorded);
    if (randomRows.empty()) return status;
    const int randomFailures =
        CheckRandomRows(randomRows, [&](const std::string& c, const std::string& m) {
            auto it = recorded->find({c, m});
            return it == recorded->end() ? std::nullopt : std::optional<double>(it->second.allowed);
        });
    if (randomFailures == 0)
        std::printf("random cases check: all %zu rows pass\n", randomRows.size());
    return status == kExitOk && randomFailures == 0 ? kExitOk : kExitTestFailed;
}

}  // namespace nsc::cli
