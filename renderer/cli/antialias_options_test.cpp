#include <catch2/catch.hpp>

#include "renderer/cli/antialias_options.h"

using namespace nsc::cli;

namespace {

nsc::render::AntialiasOptions Read(const std::vector<std::string>& words) {
    std::vector<std::string> valued = AntialiasOptionNames();
    valued.push_back("--spp");
    return ReadAntialias(Arguments(words, valued, {}));
}

}  // namespace

TEST_CASE("--aa and its options", "[antialias_options]") {
    CHECK_FALSE(Read({"s.pov"}).Enabled());
    const auto d = Read({"s.pov", "--aa", "0.3"});
    CHECK(d.method == 1);
    CHECK(d.threshold == 0.3);
    CHECK(d.depth == 3);
    CHECK(d.jitter == 1.0);
    CHECK(d.gamma == 2.5);
    const auto o = Read({"s.pov", "--aa", "0.1", "--aa-method", "2", "--aa-depth", "4", "--jitter",
                         "0", "--aa-gamma", "1"});
    CHECK(o.method == 2);
    CHECK(o.threshold == 0.1);
    CHECK(o.depth == 4);
    CHECK(o.jitter == 0.0);
    CHECK(o.gamma == 1.0);
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "1.5"}), UsageError);
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "x"}), UsageError);
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "0.3", "--aa-method", "3"}), UsageError);
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "0.3", "--aa-depth", "10"}), UsageError);
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "0.3", "--jitter", "-1"}), UsageError);
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "0.3", "--aa-gamma", "0"}), UsageError);
    CHECK_THROWS_AS(Read({"s.pov", "--aa-depth", "2"}), UsageError);  // without --aa
    CHECK_THROWS_AS(Read({"s.pov", "--aa", "0.3", "--spp", "4"}), UsageError);
}
