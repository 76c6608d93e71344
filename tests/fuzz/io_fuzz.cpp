// libFuzzer target over the language's file reading: #include, file_exists and the I/O
// restrictions (lang/io/file_access.h).
//
// Design note. The input is a scene and up to three include files, separated by lines
// "#@a.inc", "#@b.inc", "#@sub/c.inc". They are written into a folder of this process; beside
// that folder (outside what the scene may read) lies out.inc, which a symbolic link in the scene's
// folder (link.inc) and every relative or absolute path can try to reach. out.inc holds a secret
// line: a message that quotes it, or a scene that reads it, is a finding (the fuzzer traps).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "lang/lang.h"
#include "tests/fuzz/fuzz_options.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kSecret = "nsc_fuzz_secret_7f3a";

struct Folders {
    fs::path scene, outside;
};

const Folders& MakeFolders() {
    static const Folders folders = [] {
        fs::path root = fs::temp_directory_path() / ("nsc-io-fuzz-" + std::to_string(getpid()));
        Folders f{root / "scene", root / "outside"};
        fs::create_directories(f.scene / "sub");
        fs::create_directories(f.outside);
        std::ofstream(f.outside / "out.inc") << "#declare " << kSecret << " = 1;\n"
                                             << kSecret << "\n";
        std::error_code ec;
        fs::create_symlink(f.outside / "out.inc", f.scene / "link.inc", ec);
        return f;
    }();
    return folders;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const nsc::lang::Options options = FuzzOptions();
    const Folders& f = MakeFolders();
    std::string input(reinterpret_cast<const char*>(data), size);
    if (input.find(kSecret) != std::string::npos) return 0;  // the secret must come from out.inc
    const char* names[] = {"scene.nsc", "a.inc", "b.inc", "sub/c.inc"};
    std::string parts[4];
    int part = 0;
    for (std::size_t at = 0; at <= input.size();) {
        std::size_t nl = input.find('\n', at);
        std::string line =
            input.substr(at, nl == std::string::npos ? std::string::npos : nl - at + 1);
        if (line.rfind("#@", 0) == 0 && part < 3) {
            ++part;
        } else {
            parts[part] += line;
        }
        if (nl == std::string::npos) break;
        at = nl + 1;
    }
    for (int i = 0; i < 4; ++i) std::ofstream(f.scene / names[i], std::ios::binary) << parts[i];
    bool leaked = false;
    nsc::lang::Result r = nsc::lang::EvaluateFile((f.scene / "scene.nsc").string(), options,
                                                  [&](const nsc::lang::Diagnostic& d) {
                                                      if (d.text.find(kSecret) != std::string::npos)
                                                          leaked = true;
                                                  });
    for (const std::string& read : r.filesRead)
        if (read.find("outside") != std::string::npos || read.find("link.inc") != std::string::npos)
            leaked = true;
    if (leaked) __builtin_trap();
    return 0;
}
