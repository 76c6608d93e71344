#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <zlib.h>

#include "renderer/image/atomic_file.h"
#include "renderer/image/image_io.h"
#include "renderer/image/oiio_loader.h"

using namespace nsc::image;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        char tmpl[] = "/tmp/nsc-image-test-XXXXXX";
        path = mkdtemp(tmpl);
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path, ec);
    }
};

struct Planes {
    int w = 7, h = 5;
    std::vector<float> r, g, b, a, z;
    Planes() {
        for (int i = 0; i < w * h; ++i) {
            r.push_back(i / float(w * h));
            g.push_back(0.5f);
            b.push_back(1.0f - i / float(w * h));
            a.push_back(i % 2 ? 1.0f : 0.0f);
            z.push_back(float(i) * 0.25f);
        }
    }
    ImageView View(bool withZ) const {
        ImageView v{w, h, {{"R", r.data()}, {"G", g.data()}, {"B", b.data()}, {"A", a.data()}}};
        if (withZ) v.channels.push_back({"Z", z.data()});
        return v;
    }
};

std::string ReadAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("sRGB encoding follows IEC 61966-2-1", "[image]") {
    CHECK(LinearToSrgb8(0.0f) == 0);
    CHECK(LinearToSrgb8(1.0f) == 255);
    CHECK(LinearToSrgb8(2.0f) == 255);
    CHECK(LinearToSrgb8(-1.0f) == 0);
    CHECK(LinearToSrgb8(std::numeric_limits<float>::quiet_NaN()) == 0);
    // 0.5 linear is 0.7354 encoded -> 188; 0.0031308 is the knee (12.92 * x below it).
    CHECK(LinearToSrgb8(0.5f) == 188);
    CHECK(LinearToSrgb8(0.002f) == 7);   // 12.92 * 0.002 * 255 = 6.59
    CHECK(LinearToSrgb8(0.18f) == 118);  // middle grey
}

TEST_CASE("sRGB codes from the table equal the formula's", "[image]") {
    // The table holds each code's first float; check both sides of every boundary, ulp by ulp,
    // and random floats (the full sweep over all 1.07e9 floats in (0, 1) took 30 s, once).
    using nsc::image::LinearToSrgb8;
    using nsc::image::LinearToSrgb8Exact;
    int checked = 0, codeChanges = 0;
    float x = 1e-6f;
    unsigned char last = LinearToSrgb8Exact(x);
    while (x < 1.0f) {  // walk up by ~1/4096 relative steps, then scan each change in ulps
        const float next = std::min(1.0f, x * (1.0f + 1.0f / 4096));
        const unsigned char code = LinearToSrgb8Exact(next);
        if (code != last) {
            ++codeChanges;
            for (float y = x; y <= next; y = std::nextafter(y, 2.0f)) {
                REQUIRE(LinearToSrgb8(y) == LinearToSrgb8Exact(y));
                ++checked;
                if (checked > 50000000) break;
            }
        }
        last = code, x = next;
    }
    CHECK(codeChanges >= 200);
    std::uint32_t state = 12345;
    for (int i = 0; i < 100000; ++i) {
        state = state * 1664525u + 1013904223u;
        const float y = float(state >> 8) / float(1u << 24) * 1.25f - 0.1f;
        REQUIRE(LinearToSrgb8(y) == LinearToSrgb8Exact(y));
    }
    for (float y : {-1.0f, -0.0f, 0.0f, 1.0f, 2.0f, 1e30f, std::nanf("")})
        CHECK(LinearToSrgb8(y) == LinearToSrgb8Exact(y));
}

TEST_CASE("PNG and EXR are written and read back", "[image]") {
    TempDir dir;
    Planes p;
    const fs::path png = dir.path / "a.png";
    const fs::path exr = dir.path / "a.exr";
    REQUIRE(WriteImage(png.string(), p.View(false)).ok);
    REQUIRE(WriteImage(exr.string(), p.View(true)).ok);
    CHECK(ReadAll(png).substr(1, 3) == "PNG");
    CHECK(ReadAll(exr).substr(0, 4) == std::string("\x76\x2f\x31\x01", 4));

    const OiioModule& oiio = LoadOiioModule();
    INFO(oiio.error);
    REQUIRE(oiio.Loaded());
    std::vector<unsigned char> rgb = EncodeSrgb8(p.View(false));
    NscCompareResult same{};
    char err[512] = {0};
    REQUIRE(oiio.compare(rgb.data(), p.w, p.h, png.string().c_str(), 0.004, 0.002, nullptr, 1.0,
                         &same, err, sizeof err) == 0);
    CHECK(same.maxError == 0.0);
    CHECK(same.pixelsOverFail == 0);
    CHECK_FALSE(same.sizeMismatch);

    rgb[0] = static_cast<unsigned char>(rgb[0] + 40);
    NscCompareResult changed{};
    const fs::path diff = dir.path / "d.png";
    REQUIRE(oiio.compare(rgb.data(), p.w, p.h, png.string().c_str(), 0.004, 0.002,
                         diff.string().c_str(), 16.0, &changed, err, sizeof err) == 0);
    CHECK(changed.pixelsOverFail == 1);
    CHECK(changed.maxError == Approx(40.0 / 255.0).margin(1e-6));
    CHECK(changed.maxX == 0);
    CHECK(fs::exists(diff));

    NscCompareResult wrongSize{};
    REQUIRE(oiio.compare(rgb.data(), p.w - 1, p.h, png.string().c_str(), 0.004, 0.002, nullptr, 1.0,
                         &wrongSize, err, sizeof err) == 0);
    CHECK(wrongSize.sizeMismatch);
    CHECK(oiio.compare(rgb.data(), p.w, p.h, (dir.path / "none.png").string().c_str(), 0.004, 0.002,
                       nullptr, 1.0, &wrongSize, err, sizeof err) != 0);
}

TEST_CASE("an interleaved view (stride) writes what the planar view writes", "[image]") {
    // The CLI hands the writers the frame's RGBA in place, one channel every 4 floats.
    TempDir dir;
    Planes p;
    std::vector<float> rgbaz;
    for (int i = 0; i < p.w * p.h; ++i)
        for (float v : {p.r[i], p.g[i], p.b[i], p.a[i], p.z[i]}) rgbaz.push_back(v);
    ImageView inter{p.w, p.h, {}};
    const char* names[5] = {"R", "G", "B", "A", "Z"};
    for (int c = 0; c < 5; ++c) inter.channels.push_back({names[c], rgbaz.data() + c, 5});
    CHECK(EncodeSrgb8(inter) == EncodeSrgb8(p.View(true)));
    for (const char* ext : {".png", ".exr", ".tif"}) {
        INFO(ext);
        const fs::path a = dir.path / (std::string("planar") + ext);
        const fs::path b = dir.path / (std::string("inter") + ext);
        const IoStatus sa = WriteImage(a.string(), p.View(true)),
                       sb = WriteImage(b.string(), inter);
        INFO(sa.message << sb.message);
        REQUIRE(sa.ok);
        REQUIRE(sb.ok);
        CHECK(ReadAll(a) == ReadAll(b));
    }
}

TEST_CASE("PNG in strips: the same file on any thread count, read back exactly", "[image]") {
    // 300x200: three strips of deflate, each primed with the window before it.
    TempDir dir;
    const int w = 300, h = 200;
    std::vector<float> rgba(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = &rgba[(std::size_t(y) * w + x) * 4];
            p[0] = float(x) / w, p[1] = 0.5f + 0.5f * std::sin(0.1f * float(x + 3 * y)),
            p[2] = float((x * y) % 17) / 16;
            p[3] = 1;
        }
    ImageView view{
        w, h, {{"R", rgba.data(), 4}, {"G", rgba.data() + 1, 4}, {"B", rgba.data() + 2, 4}}};
    std::string first;
    for (int threads : {1, 2, 3, 8}) {
        // Appended, not `"t" + ...`: GCC 12's -Wrestrict misreads that (bug 105329).
        const fs::path png =
            dir.path / std::string("t").append(std::to_string(threads)).append(".png");
        REQUIRE(WriteImage(png.string(), view, threads).ok);
        const std::string bytes = ReadAll(png);
        if (first.empty()) first = bytes;
        INFO("threads " << threads);
        CHECK(bytes == first);
    }
    {
        // The container itself: every chunk's CRC, IHDR's fields, and one zlib stream across the
        // IDATs that inflates to filter-Up rows (libpng only warns on a bad ancillary CRC).
        const std::string& b = first;
        REQUIRE(b.size() > 8);
        CHECK(b.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0);
        auto u32 = [&](std::size_t at) {
            return (std::uint32_t(std::uint8_t(b[at])) << 24) |
                   (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
                   (std::uint32_t(std::uint8_t(b[at + 2])) << 8) |
                   std::uint32_t(std::uint8_t(b[at + 3]));
        };
        std::vector<std::string> types;
        std::string stream;
        for (std::size_t at = 8; at + 12 <= b.size();) {
            const std::uint32_t len = u32(at);
            REQUIRE(at + 12 + len <= b.size());
            const std::string type = b.substr(at + 4, 4);
            const auto* p = reinterpret_cast<const Bytef*>(b.data() + at + 4);
            CHECK(crc32(0L, p, 4 + len) == u32(at + 8 + len));
            if (type == "IHDR") {
                CHECK(len == 13);
                CHECK(u32(at + 8) == std::uint32_t(w));
                CHECK(u32(at + 12) == std::uint32_t(h));
                CHECK(b.substr(at + 16, 5) == std::string("\x08\x02\x00\x00\x00", 5));
            }
            if (type == "IDAT") stream += b.substr(at + 8, len);
            types.push_back(type);
            at += 12 + len;
        }
        REQUIRE(!types.empty());
        CHECK(types.front() == "IHDR");
        CHECK(types.back() == "IEND");
        const std::size_t rowBytes = 1 + 3 * std::size_t(w);
        std::vector<unsigned char> raw(rowBytes * h + 1);
        uLongf rawLen = raw.size();
        REQUIRE(uncompress(raw.data(), &rawLen, reinterpret_cast<const Bytef*>(stream.data()),
                           stream.size()) == Z_OK);
        CHECK(rawLen == rowBytes * h);
        int upRows = 0;
        for (int y = 0; y < h; ++y) upRows += raw[std::size_t(y) * rowBytes] == 2;
        CHECK(upRows == h);
    }
    const OiioModule& oiio = LoadOiioModule();
    INFO(oiio.error);
    REQUIRE(oiio.Loaded());
    const std::vector<unsigned char> rgb = EncodeSrgb8(view);
    {
        // 240,000 pixels: EncodeSrgb8 splits them into 3 parts on 4 threads (65,536 a part at
        // least).
        std::vector<float> wide(std::size_t(600) * 400 * 4);
        for (std::size_t i = 0; i < wide.size(); ++i)
            wide[i] = float((i * 2654435761u) % 1000) / 999.0f;
        ImageView big{
            600,
            400,
            {{"R", wide.data(), 4}, {"G", wide.data() + 1, 4}, {"B", wide.data() + 2, 4}}};
        CHECK(EncodeSrgb8(big, 4) == EncodeSrgb8(big, 1));
        CHECK(EncodeSrgb8(big, 2) == EncodeSrgb8(big, 1));
    }
    NscCompareResult same{};
    char err[512] = {0};
    REQUIRE(oiio.compare(rgb.data(), w, h, (dir.path / "t3.png").string().c_str(), 0.0, 0.0,
                         nullptr, 1.0, &same, err, sizeof err) == 0);
    CHECK_FALSE(same.sizeMismatch);
    CHECK(same.maxError == 0.0);

    // Noise does not compress: its stream spans more than one IDAT chunk (1 MB each).
    const int nw = 700, nh = 520;
    std::vector<float> noise(std::size_t(nw) * nh * 4);
    std::uint32_t state = 12345;
    for (float& v : noise)
        v = float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24);
    ImageView noisy{
        nw, nh, {{"R", noise.data(), 4}, {"G", noise.data() + 1, 4}, {"B", noise.data() + 2, 4}}};
    const fs::path big = dir.path / "noise.png";
    REQUIRE(WriteImage(big.string(), noisy, 2).ok);
    const std::string bytes = ReadAll(big);
    std::size_t idats = 0;
    for (std::size_t at = bytes.find("IDAT"); at != std::string::npos;
         at = bytes.find("IDAT", at + 4))
        ++idats;
    CHECK(idats >= 2);
    const std::vector<unsigned char> noisyRgb = EncodeSrgb8(noisy);
    NscCompareResult exact{};
    REQUIRE(oiio.compare(noisyRgb.data(), nw, nh, big.string().c_str(), 0.0, 0.0, nullptr, 1.0,
                         &exact, err, sizeof err) == 0);
    CHECK_FALSE(exact.sizeMismatch);
    CHECK(exact.maxError == 0.0);
}

TEST_CASE("other formats go through the OpenImageIO module", "[image]") {
    TempDir dir;
    Planes p;
    const fs::path tif = dir.path / "a.tif";
    IoStatus s = WriteImage(tif.string(), p.View(false));
    INFO(s.message);
    REQUIRE(s.ok);
    CHECK(fs::file_size(tif) > 0);
    CHECK_FALSE(WriteImage((dir.path / "a.nosuchformat").string(), p.View(false)).ok);
    CHECK_FALSE(fs::exists(dir.path / "a.nosuchformat"));
}

TEST_CASE("writes are atomic: failures leave nothing and clobber nothing", "[image]") {
    TempDir dir;
    Planes p;
    const fs::path target = dir.path / "keep.png";
    { std::ofstream(target) << "old contents"; }
    // A view whose channels are missing still encodes (black); make a write fail instead by
    // pointing into a folder that does not exist.
    IoStatus missing = WriteImage((dir.path / "no" / "x.png").string(), p.View(false));
    CHECK_FALSE(missing.ok);
    CHECK(missing.message.find("does not exist") != std::string::npos);
    CHECK(CheckOutputPath((dir.path / "noext").string()).ok == false);
    CHECK(CheckOutputPath(dir.path.string()).ok == false);

    // An unwritable format fails after the temporary was made: the old file at that path stays.
    const fs::path oddTarget = dir.path / "keep.nosuchformat";
    { std::ofstream(oddTarget) << "old contents"; }
    IoStatus bad = WriteImage(oddTarget.string(), p.View(false));
    CHECK_FALSE(bad.ok);
    CHECK(ReadAll(oddTarget) == "old contents");
    CHECK(ReadAll(target) == "old contents");
    for (const auto& e : fs::directory_iterator(dir.path))
        CHECK(e.path().filename().string().find("nsc-tmp") == std::string::npos);

    // A successful write replaces it whole.
    REQUIRE(WriteImage(target.string(), p.View(false)).ok);
    CHECK(ReadAll(target).substr(1, 3) == "PNG");
}

namespace {

bool IsPng(const fs::path& p) {
    return ReadAll(p).substr(1, 3) == "PNG";
}

std::vector<std::string> TemporariesIn(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find("nsc-tmp") != std::string::npos)
            found.push_back(e.path().filename().string());
    return found;
}

// A PID that no process has (a child that has exited and been reaped).
pid_t DeadPid() {
    pid_t pid = fork();
    if (pid == 0) _exit(0);
    int status = 0;
    waitpid(pid, &status, 0);
    return pid;
}

}  // namespace

TEST_CASE("outputs never replace a protected input, by any of its names", "[image]") {
    // Static: the registry outlives the test case, so the file must too (a later file reusing
    // the inode would be refused).
    static TempDir inputs;
    const fs::path scene = inputs.path / "s.nsc";
    { std::ofstream(scene) << "sphere { 0, 1 }"; }
    ProtectInput(scene.string(), "the scene file");
    fs::create_hard_link(scene, inputs.path / "hard.nsc");
    fs::create_symlink("s.nsc", inputs.path / "soft.png");
    for (const fs::path& name :
         {scene, inputs.path / "." / "s.nsc", inputs.path / "hard.nsc", inputs.path / "soft.png"}) {
        IoStatus s = CheckWritable(name.string());
        CHECK_FALSE(s.ok);
        CHECK(s.message == "cannot write '" + name.string() + "': it is the scene file '" +
                               scene.string() + "' (nsc does not overwrite its input)");
    }
    Planes p;
    CHECK_FALSE(WriteImage((inputs.path / "soft.png").string(), p.View(false)).ok);
    CHECK(ReadAll(scene) == "sphere { 0, 1 }");
    CHECK(fs::is_symlink(inputs.path / "soft.png"));
    CHECK(TemporariesIn(inputs.path).empty());
}

TEST_CASE("a write-protected file or a device is not replaced", "[image]") {
    TempDir dir;
    const fs::path target = dir.path / "out.png";
    { std::ofstream(target) << "old contents"; }
    fs::permissions(target, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    if (geteuid() != 0) {  // root may write anything, as with cp
        IoStatus s = WriteImage(target.string(), Planes().View(false));
        CHECK_FALSE(s.ok);
        CHECK(s.message.find("write-protected") != std::string::npos);
        CHECK(ReadAll(target) == "old contents");
        CHECK(TemporariesIn(dir.path).empty());
    }
    IoStatus device = CheckWritable("/dev/null");
    CHECK_FALSE(device.ok);
    fs::create_symlink("/dev/null", dir.path / "null.png");
    IoStatus viaLink = CheckOutputPath((dir.path / "null.png").string());
    CHECK_FALSE(viaLink.ok);
}

TEST_CASE("a symbolic link is written through and stays a link", "[image]") {
    TempDir dir;
    Planes p;
    fs::create_directory(dir.path / "real");
    const fs::path real = dir.path / "real" / "image.png";
    { std::ofstream(real) << "old contents"; }
    fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    const fs::path link = dir.path / "link.png";
    fs::create_symlink("real/image.png", link);
    REQUIRE(WriteImage(link.string(), p.View(false)).ok);
    CHECK(fs::is_symlink(link));
    CHECK(fs::read_symlink(link) == "real/image.png");
    CHECK(IsPng(real));
    // The replaced file's permissions are kept, as overwriting it would keep them.
    CHECK((fs::status(real).permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    CHECK(TemporariesIn(dir.path).empty());
    CHECK(TemporariesIn(dir.path / "real").empty());

    // A dangling link creates the file it names when that folder exists...
    fs::create_symlink("real/new.png", dir.path / "dangling.png");
    REQUIRE(WriteImage((dir.path / "dangling.png").string(), p.View(false)).ok);
    CHECK(fs::is_symlink(dir.path / "dangling.png"));
    CHECK(IsPng(dir.path / "real" / "new.png"));
    // ...and is an error naming the link's target when it does not.
    fs::create_symlink("nowhere/x.png", dir.path / "lost.png");
    IoStatus lost = CheckOutputPath((dir.path / "lost.png").string());
    CHECK_FALSE(lost.ok);
    CHECK(lost.message.find("symbolic link to") != std::string::npos);
    CHECK(lost.message.find("does not exist") != std::string::npos);
    // A loop of links.
    fs::create_symlink("loop2.png", dir.path / "loop1.png");
    fs::create_symlink("loop1.png", dir.path / "loop2.png");
    IoStatus loop = CheckOutputPath((dir.path / "loop1.png").string());
    CHECK_FALSE(loop.ok);
    CHECK(loop.message.find("symbolic links") != std::string::npos);
}

TEST_CASE("temporaries: a recognisable name; stale ones of dead processes are removed", "[image]") {
    TempDir dir;
    const fs::path target = dir.path / "frame.png";
    const std::string pid = std::to_string(getpid());
    {
        AtomicOutput out(target.string());
        REQUIRE(out.CheckWritable().ok);
        const std::string name = fs::path(out.TempPath()).filename().string();
        const std::regex form("\\.frame\\.nsc-tmp-" + pid + "-[0-9a-f]{8}\\.png");
        CHECK(std::regex_match(name, form));
        CHECK(fs::is_regular_file(out.TempPath()));
        CHECK(fs::file_size(out.TempPath()) == 0);
    }
    CHECK(TemporariesIn(dir.path).empty());  // not committed: removed

    const std::string dead = std::to_string(DeadPid());
    const std::vector<std::string> stale = {".frame.nsc-tmp-" + dead + "-0123abcd.png",
                                            ".frame.nsc-tmp-" + dead + ".png"};  // the older form
    const std::vector<std::string> kept = {
        ".frame.nsc-tmp-" + pid + "-0123abcd.png",   // a live process's (ours)
        ".other.nsc-tmp-" + dead + "-0123abcd.png",  // another target's
        ".frame.nsc-tmp-" + dead + "-0123abcd.exr",  // another target's (frame.exr)
        ".frame.nsc-tmp-" + dead + "-xyz.png"};      // not a name nsc makes
    for (const auto& n : stale) std::ofstream(dir.path / n) << "x";
    for (const auto& n : kept) std::ofstream(dir.path / n) << "x";
    REQUIRE(WriteImage(target.string(), Planes().View(false)).ok);
    for (const auto& n : stale) CHECK_FALSE(fs::exists(dir.path / n));
    for (const auto& n : kept) CHECK(fs::exists(dir.path / n));
}

TEST_CASE("a name at the longest a file system allows still gets a temporary", "[image]") {
    TempDir dir;
    const fs::path target = dir.path / (std::string(251, 'n') + ".png");
    REQUIRE(WriteImage(target.string(), Planes().View(false)).ok);
    CHECK(IsPng(target));
    CHECK(TemporariesIn(dir.path).empty());
}
