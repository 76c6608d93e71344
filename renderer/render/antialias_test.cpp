#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/render/antialias.h"
#include "renderer/render/render.h"

using namespace nsc;
using namespace nsc::render;

namespace {

// An image of a vertical edge: white left of x = edge, black right of it (alpha 1 both).
AaSampleFn EdgeAt(double edge, int* calls = nullptr) {
    return [edge, calls](double x, double, int) {
        if (calls) ++*calls;
        AaSample s;
        s.color = Rgb(x < edge ? 1.0 : 0.0);
        s.alpha = 1;
        return s;
    };
}

// The whole width x height image, traced as tiles of tw x th pixels.
std::vector<AaSample> RenderTiles(const AntialiasOptions& o, int width, int height, int tw, int th,
                                  const AaSampleFn& fn, AaCounters* counters = nullptr) {
    std::vector<AaSample> image(std::size_t(width) * height);
    AaCounters local;
    for (int y0 = 0; y0 < height; y0 += th)
        for (int x0 = 0; x0 < width; x0 += tw) {
            const int x1 = std::min(width, x0 + tw), y1 = std::min(height, y0 + th);
            AntialiasedTile tile(o, width, height, x0, y0, x1, y1, fn,
                                 counters ? *counters : local);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) image[std::size_t(y) * width + x] = tile.Pixel(x, y);
        }
    return image;
}

}  // namespace

TEST_CASE("Anti-aliasing colour distance: gamma-encoded RGB plus transmittance",
          "[render][antialias]") {
    AaSample a, b;
    a.color = Rgb(1, 0, 0);
    b.color = Rgb(0, 0.25, 0);
    b.alpha = 1;
    // 1 + 0.25^(1/2.5) + 0 + |0 - 1|: exponent 1/2.5, assumed_gamma 1 and Antialias_Gamma 2.5
    REQUIRE(AaColourDistance(a, b, 1 / 2.5) == Approx(2.0 + std::pow(0.25, 0.4)));
    REQUIRE(AaColourDistance(a, b, 1.0) == Approx(2.25));
    REQUIRE(AaColourDistance(a, a, 1 / 2.5) == 0.0);
}

TEST_CASE("Method 1 supersamples the pixels at an edge, not the flat ones", "[render][antialias]") {
    AntialiasOptions o;
    o.method = 1;
    o.depth = 3;
    o.jitter = 0;
    AaCounters counters;
    const auto image = RenderTiles(o, 10, 4, 16, 16, EdgeAt(5.3), &counters);
    // Pixel 5's centre (5.5) is black, pixel 4's (4.5) white: both are supersampled. Pixel 6
    // is too: as in POV-Ray, its first sample (black) is compared with pixel 5's colour by
    // then, supersampled to 0.3. Pixel 7 meets pixel 6's, black again.
    REQUIRE(counters.supersampledPixels == 3 * 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 10; ++x) {
            const double v = image[std::size_t(y) * 10 + x].color.x;
            if (x < 5)
                REQUIRE(v == 1.0);  // pixel 4: all its samples are white
            else if (x == 5)
                // grid columns 5 + 1/6 (white), 5.5, 5 + 5/6 and the centre: 3 of 10 white
                REQUIRE(v == Approx(0.3));
            else
                REQUIRE(v == 0.0);
        }
    }
    // A flat image: one sample per pixel plus the ring, nothing supersampled.
    AaCounters flat;
    RenderTiles(o, 10, 4, 16, 16, EdgeAt(100), &flat);
    REQUIRE(flat.supersampledPixels == 0);
    // 40 centres, the row above (10) and the column left (4).
    REQUIRE(flat.samples == 40 + 10 + 4);
}

TEST_CASE("Method 1 decides per 32-pixel block, as POV-Ray does", "[render][antialias]") {
    AntialiasOptions o;
    o.method = 1;
    o.jitter = 0;
    // An edge at x = 32.3, just inside POV-Ray's second block: pixel 32 (centre black) differs
    // from its left neighbour (white, traced again as the second block's ring) and is
    // supersampled to 0.3, and so pixel 33 is too; pixel 31 is not, since a block never
    // supersamples another block's pixels.
    AaCounters counters;
    const auto image = RenderTiles(o, 40, 1, 40, 1, EdgeAt(32.3), &counters);
    REQUIRE(counters.supersampledPixels == 2);
    REQUIRE(image[31].color.x == 1.0);
    REQUIRE(image[32].color.x == Approx(0.3));
    REQUIRE(image[33].color.x == 0.0);
    // The same edge inside a block (21.3): pixels 20, 21 and 22.
    AaCounters inside;
    RenderTiles(o, 40, 1, 40, 1, EdgeAt(21.3), &inside);
    REQUIRE(inside.supersampledPixels == 3);
}

TEST_CASE("Method 1: below the threshold nothing is supersampled", "[render][antialias]") {
    AntialiasOptions o;
    o.method = 1;
    o.threshold = 3.5;  // more than any distance of colours in [0, 1] and alpha
    AaCounters counters;
    RenderTiles(o, 10, 4, 16, 16, EdgeAt(5.3), &counters);
    REQUIRE(counters.supersampledPixels == 0);
}

TEST_CASE("Method 2 subdivides where the corners differ, down to depth - 1 levels",
          "[render][antialias]") {
    AntialiasOptions o;
    o.method = 2;
    o.jitter = 0;
    SECTION("depth 2: one subdivision, five samples") {
        o.depth = 2;
        AaCounters counters;
        const auto image = RenderTiles(o, 10, 1, 16, 16, EdgeAt(5.3), &counters);
        REQUIRE(counters.supersampledPixels == 1);
        REQUIRE(counters.samples == 11 * 2 + 5);
        // Quarters: the left ones (corners 5 and 5.5: white, black) are the mean of their
        // corners, 0.5; the right ones black.
        REQUIRE(image[5].color.x == Approx(0.25));
        REQUIRE(image[4].color.x == 1.0);
        REQUIRE(image[6].color.x == 0.0);
    }
    SECTION("depth 3: the quarters that differ are divided again, sharing their samples") {
        o.depth = 3;
        AaCounters counters;
        const auto image = RenderTiles(o, 10, 1, 16, 16, EdgeAt(5.3), &counters);
        REQUIRE(counters.supersampledPixels == 1);
        // 5 for the pixel, 5 for its upper-left quarter, 4 for the lower-left one (the
        // midpoint (5.25, 0.5) they share is traced once).
        REQUIRE(counters.samples == 11 * 2 + 14);
        // Left quarters: eighths [5, 5.25] white, [5.25, 5.5] half: 0.75; right ones black.
        REQUIRE(image[5].color.x == Approx(0.375));
    }
    SECTION("a flat pixel is the mean of its corners") {
        o.depth = 3;
        AaCounters counters;
        RenderTiles(o, 10, 1, 16, 16, EdgeAt(100), &counters);
        REQUIRE(counters.supersampledPixels == 0);
        REQUIRE(counters.samples == 11 * 2);
    }
}

TEST_CASE("Anti-aliased pixels are the same for any split into tiles", "[render][antialias]") {
    // A diagonal edge with jitter, so supersampled pixels and jittered samples both count.
    const AaSampleFn fn = [](double x, double y, int) {
        AaSample s;
        s.color = Rgb(x + 0.6 * y < 29.1 ? 0.9 : 0.1, std::fmod(x * 0.37, 1.0), 0.2);
        s.alpha = 1;
        return s;
    };
    for (int method : {1, 2}) {
        AntialiasOptions o;
        o.method = method;
        o.jitter = 1;
        // 70 x 40: three blocks of method 1 across, two down; tiles that cut them.
        const auto whole = RenderTiles(o, 70, 40, 70, 40, fn);
        for (auto [tw, th] : {std::pair{1, 1}, {4, 3}, {16, 16}, {32, 32}, {7, 40}}) {
            const auto tiled = RenderTiles(o, 70, 40, tw, th, fn);
            for (std::size_t i = 0; i < whole.size(); ++i) {
                REQUIRE(tiled[i].color == whole[i].color);
                REQUIRE(tiled[i].alpha == whole[i].alpha);
            }
        }
    }
}

TEST_CASE("Render with anti-aliasing is bit-identical for 1 and 2 threads",
          "[render][antialias][determinism]") {
    scene::Description d;
    d.camera.location = {0, 0, -5};
    d.camera.direction = {0, 0, 1};
    d.camera.right = {1.33, 0, 0};
    d.camera.up = {0, 1, 0};
    scene::Light l;
    l.position = {5, 8, -5};
    d.lights.push_back(l);
    d.settings.background = {0.1, 0.2, 0.3};
    scene::Object sphere;
    sphere.shape = scene::Sphere{{0, 0, 0}, 1.5};
    sphere.texture.pigment.color1 = {1, 0.5, 0.2};
    d.objects.push_back(sphere);
    for (int method : {1, 2}) {
        Options o;
        o.width = 40;
        o.height = 30;
        o.antialias.method = method;
        o.threads = 1;
        Stats s1, s2;
        const Image a = Render(d, o, &s1);
        o.threads = 2;
        const Image b = Render(d, o, &s2);
        REQUIRE(a.rgba == b.rgba);
        REQUIRE(s1.counters.at("aa.supersampled_pixels") ==
                s2.counters.at("aa.supersampled_pixels"));
        // The sphere's outline is supersampled, its inside and the background are not.
        const auto supersampled = s1.counters.at("aa.supersampled_pixels");
        REQUIRE(supersampled > 20);
        REQUIRE(supersampled < 40 * 30 / 3);
        REQUIRE(s1.counters.at("aa.samples") > 40u * 30u);
        o.antialias.method = 0;
        const Image plain = Render(d, o);
        REQUIRE(plain.rgba != a.rgba);
    }
}

TEST_CASE("Anti-aliasing compares colours decoded from the working gamma", "[render][antialias]") {
    // 0.8 against 0.95: encoded as v^(1/2.5) they differ by 3 x 0.065 < 0.3; decoded from
    // assumed_gamma 2.2 first, v^(2.2/2.5), by 3 x 0.134 > 0.3.
    const AaSampleFn fn = [](double x, double, int) {
        AaSample s;
        s.color = Rgb(x < 5.3 ? 0.8 : 0.95);
        s.alpha = 1;
        return s;
    };
    AntialiasOptions o;
    o.method = 1;
    AaCounters linear, gamma22;
    RenderTiles(o, 10, 1, 16, 16, fn, &linear);
    REQUIRE(linear.supersampledPixels == 0);
    o.workingGamma = 2.2;
    RenderTiles(o, 10, 1, 16, 16, fn, &gamma22);
    REQUIRE(gamma22.supersampledPixels >= 2);
}
