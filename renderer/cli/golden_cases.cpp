#include "renderer/cli/golden_cases.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "renderer/cli/arguments.h"

namespace nsc::cli {
namespace fs = std::filesystem;

namespace {

// A manifest is data beside the scenes: what it names stays in its folder, as a scene's own
// reads do (docs/language.md, "Files a scene may read").
bool Inside(const fs::path& folder, const fs::path& path) {
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    auto [r, q] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
    return r == root.end();
}

void CheckManifestLine(const fs::path& dir, const std::string& where, const GoldenCase& c) {
    if (!Inside(dir, c.scene))
        throw UsageError{where + ": scene '" + c.scene + "' is outside '" + dir.string() + "'"};
    for (std::size_t i = 0; i < c.args.size(); ++i) {
        const std::string& a = c.args[i];
        if (a == "--allow-read")
            throw UsageError{where + ": a manifest may not let scenes read more (--allow-read)"};
        if (a == "--allow-write")
            throw UsageError{where + ": a manifest may not let scenes write more (--allow-write)"};
        if ((a == "-I" || a == "--include-path") && i + 1 < c.args.size() &&
            !Inside(dir, c.args[i + 1]))
            throw UsageError{where + ": include folder '" + c.args[i + 1] + "' is outside '" +
                             dir.string() + "'"};
    }
}

}  // namespace

std::vector<GoldenCase> ReadGoldenCases(const std::string& dir) {
    std::vector<GoldenCase> cases;
    const fs::path manifest = fs::path(dir) / "nsc-test.txt";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw UsageError{"'" + dir + "' is not a folder"};
    if (fs::exists(manifest, ec)) {
        std::ifstream in(manifest);
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
            std::istringstream words(line);
            GoldenCase c;
            std::string word;
            if (!(words >> word)) continue;
            c.scene = (fs::path(dir) / word).string();
            c.name = fs::path(word).stem().string();
            c.line = number;
            while (words >> word) c.args.push_back(word);
            const std::string where = manifest.string() + ":" + std::to_string(number);
            CheckManifestLine(dir, where, c);
            if (!fs::exists(c.scene, ec))
                throw UsageError{where + ": no scene file '" + c.scene + "'"};
            cases.push_back(std::move(c));
        }
        return cases;
    }
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        if (entry.path().extension() != ".nsc") continue;
        GoldenCase c;
        c.scene = entry.path().string();
        c.name = entry.path().stem().string();
        cases.push_back(std::move(c));
    }
    std::sort(cases.begin(), cases.end(),
              [](const GoldenCase& a, const GoldenCase& b) { return a.name < b.name; });
    return cases;
}

}  // namespace nsc::cli
