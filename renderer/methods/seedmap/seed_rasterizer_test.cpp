// The seed-map rasteriser and the camera projection: a seed must lie under its pixel's ray.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/methods/seedmap/seed_rasterizer.h"

using namespace nsc;
using namespace nsc::render;

namespace {

scene::Camera PerspectiveCamera() {
    scene::Camera c;
    c.location = {0.3, -0.2, -1.0};
    c.direction = {0.05, 0.02, 1.0};
    c.right = {1.33, 0.0, -0.05};
    c.up = {0.0, 1.0, 0.1};
    return c;
}

// A quad in the plane z = 4 covering x, y in [-1, 1], u = (x+1)/2, v = (y+1)/2, as two triangles.
SeedMesh Quad(const CameraProjection& proj, double zNear, double zFar, std::uint32_t id) {
    SeedMesh m;
    const double xs[2] = {-1, 1}, ys[2] = {-1, 1};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const glm::dvec3 q = proj.ToCamera({xs[i], ys[j], 4.0});
            const glm::dvec4 c = proj.ClipOf(q, zNear, zFar);
            SeedVertex v{{float(c.x), float(c.y), float(c.z), float(c.w)},
                         {float(i), float(j), float(q.z), 1.0f},
                         id};
            m.vertices.push_back(v);
        }
    m.indices = {0, 1, 3, 0, 3, 2};
    return m;
}

void CheckQuadMap(const scene::Camera& camera, int W, int H, std::uint32_t id) {
    std::string error;
    auto r = SeedRasterizer::Create(&error);
    INFO(error);
    REQUIRE(r);
    const CameraProjection proj(camera);
    REQUIRE(proj.Valid());
    SeedMap map;
    REQUIRE(r->Render(Quad(proj, 0.5, 20.0, id), W, H, &map, &error));
    REQUIRE(map.width == W);
    REQUIRE(map.height == H);
    int inside = 0, outside = 0, bad = 0;
    double worstUv = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const WorldRay ray = proj.RayThrough(x + 0.5, y + 0.5, W, H);
            const double t = (4.0 - ray.origin.z) / ray.direction.z;
            const glm::dvec3 p = ray.origin + t * ray.direction;
            // Distance to the quad's border in pixels, from the projected footprint.
            const glm::dvec3 q = proj.ToCamera(p + glm::dvec3(0.01, 0, 0));
            const double pxPerUnit =
                glm::length(proj.ImageOf(q, W, H) - proj.ImageOf(proj.ToCamera(p), W, H)) / 0.01;
            const double border = std::min(1 - std::abs(p.x), 1 - std::abs(p.y)) * pxPerUnit;
            if (border > 0.02) {
                ++inside;
                if (map.Id(x, y) != id) {
                    ++bad;
                    continue;
                }
                const float* s = map.Params(x, y);
                worstUv = std::max(
                    {worstUv, std::abs(s[0] - (p.x + 1) / 2), std::abs(s[1] - (p.y + 1) / 2)});
                CHECK(s[2] == Approx(proj.ToCamera(p).z).epsilon(1e-5));
            } else if (border < -0.02) {
                ++outside;
                if (map.Id(x, y) != 0) ++bad;
            }
        }
    INFO("inside " << inside << " outside " << outside << " worst uv " << worstUv);
    CHECK(inside > W * H / 20);
    CHECK(outside > W * H / 20);
    CHECK(bad == 0);
    CHECK(worstUv < 2e-5);
}

}  // namespace

TEST_CASE("camera projection inverts the ray convention", "[methods][seedmap]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int kind = 0; kind < 2; ++kind) {
        scene::Camera cam = PerspectiveCamera();
        if (kind == 1) cam.kind = scene::Camera::Kind::Orthographic;
        const CameraProjection proj(cam);
        REQUIRE(proj.Valid());
        for (int i = 0; i < 200; ++i) {
            const double x = uni(rng) * 640, y = uni(rng) * 480, t = 0.5 + 10 * uni(rng);
            const WorldRay ray = proj.RayThrough(x, y, 640, 480);
            const glm::dvec3 q = proj.ToCamera(ray.origin + t * ray.direction);
            const glm::dvec2 img = proj.ImageOf(q, 640, 480);
            CHECK(img.x == Approx(x).margin(1e-9));
            CHECK(img.y == Approx(y).margin(1e-9));
            CHECK(q.z == Approx(t).margin(1e-9));  // depth is the ray parameter
        }
    }
    scene::Camera degenerate;
    degenerate.right = {0, 0, 0};
    CHECK_FALSE(CameraProjection(degenerate).Valid());
}

TEST_CASE("seed map of a quad: ids and exact (u,v) under each pixel's ray", "[methods][seedmap]") {
    SECTION("perspective") {
        CheckQuadMap(PerspectiveCamera(), 96, 72, 1);
    }
    SECTION("orthographic") {
        scene::Camera c = PerspectiveCamera();
        c.kind = scene::Camera::Kind::Orthographic;
        c.right = {3.0, 0, 0};
        c.up = {0, 2.5, 0};
        CheckQuadMap(c, 80, 64, 1);
    }
    SECTION("ids above 2^24 survive") {
        CheckQuadMap(PerspectiveCamera(), 40, 30, 0x1234567u);
    }
}

TEST_CASE("seed map keeps the nearest surface", "[methods][seedmap]") {
    std::string error;
    auto r = SeedRasterizer::Create(&error);
    REQUIRE(r);
    const CameraProjection proj(PerspectiveCamera());
    SeedMesh far = Quad(proj, 0.5, 20, 7);
    // A second, nearer quad (z = 4 scaled towards the eye: every vertex halfway to the eye).
    SeedMesh nearQuad;
    for (SeedVertex v : far.vertices) {
        const glm::dvec3 q(v.clip[0] / 2.0 * v.clip[3], v.clip[1] / 2.0 * v.clip[3], v.clip[3]);
        const glm::dvec3 qn = 0.5 * q;  // same image position, half the depth
        const glm::dvec4 c = proj.ClipOf(qn, 0.5, 20);
        nearQuad.vertices.push_back({{float(c.x), float(c.y), float(c.z), float(c.w)},
                                     {v.params[0], v.params[1], float(qn.z), 1.0f},
                                     3});
    }
    SeedMesh both = far;
    for (auto v : nearQuad.vertices) both.vertices.push_back(v);
    for (std::uint32_t i : far.indices) both.indices.push_back(i + 4);
    SeedMap map;
    REQUIRE(r->Render(both, 64, 48, &map, &error));
    int near = 0, other = 0;
    for (std::uint32_t id : map.ids) {
        if (id == 3) ++near;
        if (id == 7) ++other;
    }
    CHECK(near > 100);
    CHECK(other == 0);
    // Re-rendering at another size reuses the context.
    REQUIRE(r->Render(both, 32, 24, &map, &error));
    CHECK(map.ids.size() == 32u * 24u);
    CHECK_FALSE(r->Render(both, 0, 24, &map, &error));
    CHECK_FALSE(r->Render(both, r->MaxSize() + 1, 24, &map, &error));
}

TEST_CASE("a rectangle of the seed map holds what the whole map shows there",
          "[methods][seedmap]") {
    std::string error;
    auto r = SeedRasterizer::Create(&error);
    INFO(error);
    REQUIRE(r);
    const CameraProjection proj(PerspectiveCamera());
    const SeedMesh quad = Quad(proj, 0.5, 20.0, 5);
    const int W = 96, H = 72;
    SeedMap whole;
    REQUIRE(r->Render(quad, W, H, &whole, &error));
    REQUIRE(whole.ids.size() == std::size_t(W) * H);
    // Inside the image, across its corner (clamped), and after a larger map (the framebuffer is
    // kept and used in its corner).
    for (PixelRect rect : {PixelRect{20, 10, 71, 50}, PixelRect{-5, -7, 40, 30},
                           PixelRect{50, 35, 200, 100}, PixelRect{0, 0, W, H}}) {
        SeedMap part;
        REQUIRE(r->Render(quad, W, H, rect, &part, &error));
        const PixelRect held{std::max(rect.x0, 0), std::max(rect.y0, 0), std::min(rect.x1, W),
                             std::min(rect.y1, H)};
        INFO("rect " << rect.x0 << "," << rect.y0 << " - " << rect.x1 << "," << rect.y1);
        CHECK(part.width == W);
        CHECK(part.height == H);
        CHECK(part.rect.x0 == held.x0);
        CHECK(part.rect.y1 == held.y1);
        CHECK(part.ids.size() == std::size_t(held.Width()) * held.Height());
        int drawn = 0, differ = 0;
        double worst = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const bool in = x >= held.x0 && x < held.x1 && y >= held.y0 && y < held.y1;
                REQUIRE(part.Holds(x, y) == in);
                if (!in) continue;
                if (part.Id(x, y) != whole.Id(x, y)) ++differ;
                if (whole.Id(x, y) == 0) continue;
                ++drawn;
                for (int c = 0; c < 3; ++c)
                    worst = std::max(
                        worst, double(std::abs(part.Params(x, y)[c] - whole.Params(x, y)[c])) /
                                   std::max(1.0, double(std::abs(whole.Params(x, y)[c]))));
            }
        CHECK(drawn > 50);
        CHECK(differ == 0);
        CHECK(worst < 1e-5);  // window coordinates round differently by the viewport's offset
    }
    SeedMap none;
    REQUIRE(r->Render(quad, W, H, PixelRect{200, 0, 300, 10}, &none, &error));
    CHECK(none.ids.empty());
    CHECK_FALSE(none.Holds(0, 0));
}

TEST_CASE("a seed map drawn in bands of rows holds what one band shows", "[methods][seedmap]") {
    std::string error;
    auto r = SeedRasterizer::Create(&error);
    INFO(error);
    REQUIRE(r);
    const CameraProjection proj(PerspectiveCamera());
    // Two overlapping quads at different depths: seams must keep the nearer one and the ids.
    SeedMesh mesh = Quad(proj, 0.5, 20.0, 3);
    SeedMesh back = Quad(proj, 0.5, 20.0, 9);
    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
    for (SeedVertex v : back.vertices) {
        v.clip[0] += 0.2f * v.clip[3], v.params[2] += 0.5f, v.clip[2] += 0.01f * v.clip[3];
        mesh.vertices.push_back(v);
    }
    for (std::uint32_t i : back.indices) mesh.indices.push_back(base + i);
    const int W = 150, H = 113;
    const PixelRect rect{7, 5, 140, 110};
    r->SetBandBytes(std::size_t(1) << 30);
    SeedMap whole;
    REQUIRE(r->Render(mesh, W, H, rect, &whole, &error));
    CHECK(r->BandsLastRender() == 1);
    for (int rows : {1, 7, 64}) {
        r->SetBandBytes(std::size_t(rect.Width()) * 24 * rows);
        SeedMap banded;
        REQUIRE(r->Render(mesh, W, H, rect, &banded, &error));
        INFO("rows per band " << rows);
        CHECK(r->BandsLastRender() == (rect.Height() + rows - 1) / rows);
        REQUIRE(banded.ids.size() == whole.ids.size());
        int drawn = 0, differ = 0, ids[10] = {};
        double worst = 0;
        for (int y = rect.y0; y < rect.y1; ++y)
            for (int x = rect.x0; x < rect.x1; ++x) {
                if (banded.Id(x, y) != whole.Id(x, y)) ++differ;
                if (whole.Id(x, y) == 0 || whole.Id(x, y) != banded.Id(x, y)) continue;
                ++drawn, ++ids[whole.Id(x, y)];
                for (int c = 0; c < 3; ++c)
                    worst = std::max(
                        worst, double(std::abs(banded.Params(x, y)[c] - whole.Params(x, y)[c])) /
                                   std::max(1.0, double(std::abs(whole.Params(x, y)[c]))));
            }
        CHECK(ids[3] > 500);
        CHECK(ids[9] > 100);
        // Window coordinates round by the viewport's offset: an edge pixel may change hands.
        CHECK(differ <= drawn / 1000);
        CHECK(worst < 1e-5);
    }
}
