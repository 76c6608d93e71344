#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "renderer/farm/json.h"
#include "renderer/farm/part.h"
#include "renderer/farm/tile_split.h"

using namespace nsc::farm;

TEST_CASE("Tiles: the grid nearest to square tiles, covering every pixel once", "[farm]") {
    REQUIRE(GridOf(800, 600, 1)->columns == 1);
    REQUIRE(GridOf(800, 600, 4)->columns == 2);
    REQUIRE(GridOf(800, 600, 4)->rows == 2);
    REQUIRE(GridOf(1920, 1080, 8)->columns == 4);  // 480x540 beats 240x1080 and 960x270
    REQUIRE(GridOf(100, 10, 7)->columns == 7);     // a prime: strips
    REQUIRE(GridOf(3, 2, 7) == std::nullopt);      // no grid gives every tile a pixel
    REQUIRE(GridOf(5, 3, 0) == std::nullopt);
    for (int count : {1, 2, 3, 4, 6, 7, 12, 16, 30}) {
        const int w = 97, h = 61;
        const TileGrid grid = *GridOf(w, h, count);
        REQUIRE(grid.columns * grid.rows == count);
        std::vector<int> owner(size_t(w) * h, 0);
        for (int t = 1; t <= count; ++t) {
            const Region r = TileRegion(w, h, grid, t);
            REQUIRE(r.Width() > 0);
            REQUIRE(r.Height() > 0);
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x) ++owner[size_t(y) * w + x];
        }
        for (int n : owner) REQUIRE(n == 1);
    }
    // Raster order: tile 2 is right of tile 1.
    const TileGrid g = *GridOf(100, 100, 4);
    REQUIRE(TileRegion(100, 100, g, 2) == Region{50, 0, 100, 50});
    REQUIRE(TileRegion(100, 100, g, 3) == Region{0, 50, 50, 100});
}

TEST_CASE("Tiles: --region and --tile words", "[farm]") {
    std::string error;
    REQUIRE(ParseRegion("0,0,10,5", 10, 5, &error) == Region{0, 0, 10, 5});
    REQUIRE(!ParseRegion("0,0,11,5", 10, 5, &error));
    REQUIRE(error.find("no part of the 10x5 image") != std::string::npos);
    REQUIRE(!ParseRegion("3,0,3,5", 10, 5, &error));  // empty
    REQUIRE(!ParseRegion("1,2,3", 10, 5, &error));
    REQUIRE(!ParseRegion("-1,0,3,5", 10, 5, &error));
    REQUIRE(!ParseRegion("1, 2,3,4", 10, 5, &error));
    REQUIRE(ParseTile("3/4", &error) == std::pair<int, int>{3, 4});
    REQUIRE(!ParseTile("0/4", &error));
    REQUIRE(!ParseTile("5/4", &error));
    REQUIRE(!ParseTile("1/", &error));
    REQUIRE(!ParseTile("1/99999999999", &error));
}

TEST_CASE("JSON: what Dump writes, ParseJson reads back the same", "[farm]") {
    Json j = Json::Object();
    j.Set("a", Json::Number(3)).Set("b", Json::String("x\"y\\z\n\x01"));
    j.Set("c", Json::Array({Json::Bool(true), Json(), Json::Number(0.1)}));
    std::string error;
    const std::optional<Json> back = ParseJson(j.Dump(), &error);
    REQUIRE(back);
    REQUIRE(back->Dump() == j.Dump());
    REQUIRE(back->Find("b")->AsString() == "x\"y\\z\n\x01");
    REQUIRE(back->Find("c")->Items()[2].AsNumber() == 0.1);
    for (const char* bad : {"", "{", "{\"a\":}", "[1,]", "{\"a\" 1}", "\"open", "[1] 2", "nul"}) {
        error.clear();
        REQUIRE(!ParseJson(bad, &error));
        REQUIRE(error.rfind("line ", 0) == 0);
    }
    REQUIRE(!ParseJson(std::string(200, '['), &error));  // deep nesting is an error, not a crash
}

TEST_CASE("Parts: the digest follows the text, not the path; a sidecar reads back", "[farm]") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("nsc_farm_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto write = [&](const char* name, const char* text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    };
    const std::string a = write("a.pov", "sphere { 0, 1 }\n"),
                      b = write("b.inc", "#declare X = 1;");
    const std::string a2 = write("a2.pov", "sphere { 0, 1 }\n");
    const std::string moved1 = write("m1.pov", "sphere { 0, 1 }\n#"),
                      moved2 = write("m2.inc", "declare X = 1;");
    std::string error;
    const std::string d = DigestOfFiles({a, b}, &error);
    REQUIRE(d.rfind("fnv1a64:", 0) == 0);
    REQUIRE(DigestOfFiles({a2, b}, &error) == d);           // the same text elsewhere
    REQUIRE(DigestOfFiles({moved1, moved2}, &error) != d);  // text moved between the files
    REQUIRE(DigestOfFiles({b, a}, &error) != d);
    REQUIRE(DigestOfFiles({(dir / "none").string()}, &error).empty());
    REQUIRE(error.find("cannot read") != std::string::npos);

    PartInfo p;
    p.scene = a;
    p.digest = d;
    p.width = 20;
    p.height = 10;
    p.region = {10, 0, 20, 5};
    p.tileIndex = 2;
    p.tileCount = 4;
    p.image = "t2.png";
    p.options = Json::Object().Set("spp", Json::Number(4));
    const std::string sidecar = write("t2.png.json", ToJson(p).Dump().c_str());
    const std::optional<PartInfo> back = ReadPart(sidecar, &error);
    REQUIRE(back);
    REQUIRE(back->region == p.region);
    REQUIRE(back->tileIndex == 2);
    REQUIRE(back->options.Dump() == p.options.Dump());
    p.region = {10, 0, 21, 5};  // beyond the image
    REQUIRE(!ReadPart(write("bad.json", ToJson(p).Dump().c_str()), &error));
    REQUIRE(error.find("no part of its image") != std::string::npos);
    REQUIRE(!ReadPart(write("junk.json", "{\"nsc_part\": 1}"), &error));
    std::filesystem::remove_all(dir);
}
