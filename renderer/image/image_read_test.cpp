// ctest: unit.render.image_read. Images read through the OpenImageIO module and decoded as
// POV-Ray 3.7 decodes them (image_decode.h); a file that cannot be read is an error naming
// the place in the scene.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "renderer/image/image_decode.h"
#include "renderer/image/image_io.h"
#include "renderer/image/image_read.h"

using namespace nsc;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        char tmpl[] = "/tmp/nsc-image-read-XXXXXX";
        path = mkdtemp(tmpl);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::shared_ptr<scene::ImageFile> FileAt(const fs::path& p, const std::string& format) {
    auto f = std::make_shared<scene::ImageFile>();
    f->path = p.string();
    f->name = p.filename().string();
    f->format = format;
    f->file = "scene.pov";
    f->line = 3;
    f->column = 5;
    return f;
}

}  // namespace

TEST_CASE("sRGB, power and identity curves", "[image]") {
    using image::DecodeCurve;
    CHECK(image::Decode({DecodeCurve::Kind::Identity, 1}, 0.25f) == 0.25f);
    CHECK(image::Decode({DecodeCurve::Kind::Power, 2.2}, 0.5f) == Approx(std::pow(0.5, 2.2)));
    CHECK(image::Decode({DecodeCurve::Kind::Srgb, 1}, 0.5f) == Approx(0.214041));
    CHECK(image::Decode({DecodeCurve::Kind::Srgb, 1}, 0.02f) == Approx(0.02 / 12.92));
}

TEST_CASE("POV-Ray 3.7's default decoding by format", "[image]") {
    using K = image::DecodeCurve::Kind;
    NscImageInfo info{};
    info.bitsPerSample = 8;
    scene::ImageFile f;
    for (const char* srgb : {"png", "tga", "jpeg", "bmp", "gif", "tiff"}) {
        f.format = srgb;
        CHECK(image::CurveOf(f, info).kind == K::Srgb);
    }
    for (const char* linear : {"ppm", "pgm", "exr", "hdr"}) {
        f.format = linear;
        CHECK(image::CurveOf(f, info).kind == K::Identity);
    }
    f.format = "png";
    info.fileGamma = 2.2;  // a gAMA chunk
    CHECK(image::CurveOf(f, info).kind == K::Power);
    CHECK(image::CurveOf(f, info).power == 2.2);
    f.gamma = {scene::ImageGamma::Kind::Power, 1.8};  // `gamma 1.8` overrides the file
    CHECK(image::CurveOf(f, info).power == 1.8);
    f.gamma = {scene::ImageGamma::Kind::None, 1};  // image_pattern without gamma
    CHECK(image::CurveOf(f, info).kind == K::Identity);
    f.gamma = {};
    f.format = "tga";
    info.isFloat = 1;  // float data is linear whatever the keyword
    CHECK(image::CurveOf(f, info).kind == K::Identity);
}

TEST_CASE("grey, grey-alpha, RGB and RGBA become linear RGBA", "[image]") {
    NscImageInfo info{};
    info.width = 2;
    info.height = 1;
    info.bitsPerSample = 8;
    scene::ImageFile f;
    f.format = "ppm";  // linear
    info.channels = 2;
    info.hasAlpha = 1;
    const float ga[] = {0.25f, 0.5f, 0.75f, 1.0f};
    scene::ImagePixels p = image::DecodePixels(f, info, ga);
    CHECK(p.hasAlpha);
    CHECK(p.rgba == std::vector<float>{0.25f, 0.25f, 0.25f, 0.5f, 0.75f, 0.75f, 0.75f, 1.0f});
    info.channels = 3;
    info.hasAlpha = 0;
    const float rgb[] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
    p = image::DecodePixels(f, info, rgb);
    CHECK(p.rgba == std::vector<float>{0.1f, 0.2f, 0.3f, 1.0f, 0.4f, 0.5f, 0.6f, 1.0f});
    // An 8-bit grey PNG keeps POV-Ray's 8-bit store of the decoded value (measured: grey 24
    // of an sRGB PNG renders as linear 2/255, not 2.33/255).
    f.format = "png";
    info.channels = 1;
    info.width = 1;
    const float grey[] = {24 / 255.0f};
    p = image::DecodePixels(f, info, grey);
    CHECK(p.rgba[0] == Approx(2 / 255.0f));
}

TEST_CASE("Radiance HDR: POV-Ray's half-step rounding of RGBE mantissas", "[image]") {
    // RGBE (128, 64, 0, 129): OpenImageIO gives m * 2^-7, POV-Ray (m + 0.5) * 2^-7.
    NscImageInfo info{};
    info.width = info.height = 1;
    info.channels = 3;
    info.bitsPerSample = 32;
    info.isFloat = 1;
    scene::ImageFile f;
    f.format = "hdr";
    const float stored[] = {1.0f, 0.5f, 0.0f};
    const scene::ImagePixels p = image::DecodePixels(f, info, stored);
    CHECK(p.rgba[0] == 128.5f / 128);
    CHECK(p.rgba[1] == 64.5f / 128);
    CHECK(p.rgba[2] == 0.5f / 128);
}

TEST_CASE("scene images are read once, before rendering", "[image]") {
    TempDir dir;
    // A 2x1 PNG written by nsc's own writer: linear 0.25 and 1.0, stored as sRGB codes.
    const int w = 2, h = 1;
    std::vector<float> r = {0.25f, 1.0f}, g = {0.0f, 0.5f}, b = {1.0f, 0.0f};
    image::ImageView view{w, h, {{"R", r.data()}, {"G", g.data()}, {"B", b.data()}}};
    const fs::path png = dir.path / "two.png";
    REQUIRE(image::WriteImage(png.string(), view).ok);
    scene::Description scene;
    scene.images.push_back(FileAt(png, "png"));
    const image::IoStatus s = image::LoadSceneImages(scene);
    INFO(s.message);
    REQUIRE(s.ok);
    const scene::ImagePixels& px = *scene.images[0]->pixels;
    REQUIRE(px.width == 2);
    REQUIRE(px.height == 1);
    CHECK_FALSE(px.hasAlpha);
    CHECK(px.At(0, 0)[0] == Approx(0.25).margin(0.003));  // sRGB decoded back to linear
    CHECK(px.At(1, 0)[1] == Approx(0.5).margin(0.003));
    CHECK(px.At(1, 0)[3] == 1.0f);
    // Read once: a second call keeps the pixels it has.
    const scene::ImagePixels* first = scene.images[0]->pixels.get();
    REQUIRE(image::LoadSceneImages(scene).ok);
    CHECK(scene.images[0]->pixels.get() == first);
}

TEST_CASE("a corrupt, empty or missing image is an error at its place in the scene", "[image]") {
    TempDir dir;
    const fs::path broken = dir.path / "broken.png";
    std::ofstream(broken, std::ios::binary) << "\x89PNG\r\n\x1a\n not a png";
    const fs::path empty = dir.path / "empty.png";
    std::ofstream(empty, std::ios::binary).flush();
    for (const fs::path& p : {broken, empty, dir.path / "gone.png"}) {
        INFO(p);
        scene::Description scene;
        scene.images.push_back(FileAt(p, "png"));
        const image::IoStatus s = image::LoadSceneImages(scene);
        CHECK_FALSE(s.ok);
        CHECK(s.message.rfind(
                  "scene.pov:3:5: error: cannot read image '" + p.filename().string() + "'", 0) ==
              0);
        CHECK(scene.images[0]->pixels == nullptr);
    }
}
