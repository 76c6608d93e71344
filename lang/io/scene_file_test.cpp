// Unit tests of the files a scene writes: where it may, and never over a file it did not make.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/io/scene_file.h"

using namespace nsc;
namespace fs = std::filesystem;

namespace {

struct TempFolder {
    fs::path path;
    TempFolder() {
        char name[] = "/tmp/nsc-scene-file-XXXXXX";
        path = ::mkdtemp(name);
    }
    ~TempFolder() { fs::remove_all(path); }
};

std::string Contents(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("A scene writes under its folder, again after a later run, and records it",
          "[scene_file]") {
    TempFolder scene;
    lang::WriteAccess access(lang::Options{}, scene.path.string());
    {
        lang::SceneFile f;
        REQUIRE(lang::SceneFile::OpenForWriting("data.txt", lang::SceneFile::Mode::Write, access,
                                                &f) == "");
        REQUIRE(f.Write("1,2\n", 1000) == "");
    }
    REQUIRE(Contents(scene.path / "data.txt") == "1,2\n");
    REQUIRE(Contents(scene.path / lang::kLedgerName) == "data.txt\n");
    {
        lang::SceneFile f;  // a later run: nsc made the file, so it may write it again
        REQUIRE(lang::SceneFile::OpenForWriting("data.txt", lang::SceneFile::Mode::Append, access,
                                                &f) == "");
        REQUIRE(f.Write("3\n", 1000) == "");
    }
    REQUIRE(Contents(scene.path / "data.txt") == "1,2\n3\n");
    REQUIRE(Contents(scene.path / lang::kLedgerName) == "data.txt\n");  // recorded once
}

TEST_CASE("A scene never clobbers a file it did not create", "[scene_file]") {
    TempFolder scene;
    lang::WriteAccess access(lang::Options{}, scene.path.string());
    std::ofstream(scene.path / "mine.txt") << "the user's\n";
    for (auto mode : {lang::SceneFile::Mode::Write, lang::SceneFile::Mode::Append}) {
        lang::SceneFile f;
        REQUIRE_THAT(lang::SceneFile::OpenForWriting("mine.txt", mode, access, &f),
                     Catch::Contains("nsc did not create it"));
    }
    REQUIRE(Contents(scene.path / "mine.txt") == "the user's\n");
    // A link in the scene's folder to a file elsewhere is not written through.
    TempFolder other;
    std::ofstream(other.path / "target.txt") << "elsewhere\n";
    fs::create_symlink(other.path / "target.txt", scene.path / "link.txt");
    lang::SceneFile f;
    REQUIRE(lang::SceneFile::OpenForWriting("link.txt", lang::SceneFile::Mode::Write, access, &f) !=
            "");
    REQUIRE(Contents(other.path / "target.txt") == "elsewhere\n");
}

TEST_CASE("Writing is confined to the allowed folders and to the file size limit", "[scene_file]") {
    TempFolder scene, other;
    lang::SceneFile f;
    lang::WriteAccess confined(lang::Options{}, scene.path.string());
    REQUIRE_THAT(lang::SceneFile::OpenForWriting((other.path / "x.txt").string(),
                                                 lang::SceneFile::Mode::Write, confined, &f),
                 Catch::Contains("outside the folders a scene may write"));
    REQUIRE_THAT(
        lang::SceneFile::OpenForWriting("../x.txt", lang::SceneFile::Mode::Write, confined, &f),
        Catch::Contains("outside the folders a scene may write"));
    lang::Options allow;
    allow.allowWrite.push_back(other.path.string());
    lang::WriteAccess allowed(allow, scene.path.string());
    REQUIRE(lang::SceneFile::OpenForWriting((other.path / "x.txt").string(),
                                            lang::SceneFile::Mode::Write, allowed, &f) == "");
    REQUIRE(f.Write("12345", 8) == "");
    REQUIRE_THAT(f.Write("6789", 8), Catch::Contains("would grow past 8 bytes"));
    f.Close();
    REQUIRE(Contents(other.path / "x.txt") == "12345");
}
