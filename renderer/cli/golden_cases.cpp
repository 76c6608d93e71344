#include "renderer/cli/golden_cases.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "renderer/cli/arguments.h"

namespace nsc::cli {
namespace fs = std::filesystem;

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
            if (!fs::exists(c.scene, ec))
                throw UsageError{manifest.string() + ":" + std::to_string(number) +
                                 ": no scene file '" + c.scene + "'"};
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
