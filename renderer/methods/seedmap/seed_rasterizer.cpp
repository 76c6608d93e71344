#include "renderer/methods/seedmap/seed_rasterizer.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <future>
#include <mutex>
#include <vector>

#include "renderer/methods/seedmap/gl_api.h"

namespace nsc::render {
namespace {

constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaProfile = 0x33,
              kOsmesaCoreProfile = 0x34, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec4 clipPosition;
layout(location = 1) in vec4 params;
layout(location = 2) in uint id;
out vec3 vParams;
flat out float vCoverage;
flat out uint vId;
void main() {
    gl_Position = clipPosition;
    vParams = params.xyz;
    vCoverage = params.w;
    vId = id;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 vParams;
flat in float vCoverage;
flat in uint vId;
layout(location = 0) out vec4 outParams;
layout(location = 1) out uint outId;
void main() {
    outParams = vec4(vParams, vCoverage);
    outId = vId;
}
)";

// A band's framebuffer: RGBA32F parameters, R32UI ids, 32-bit float depth.
constexpr std::size_t kBytesPerPixel = 16 + 4 + 4;
// About 4 MB of framebuffer: whole maps up to about 400x400 in one band, a 1080p map in 14.
constexpr std::size_t kBandBytes = std::size_t(4) << 20;

double Since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct SeedRasterizer::Impl {
    const gl::Api* gl = nullptr;
    gl::OSMesaContext context = nullptr;
    float dummy[4 * 4] = {};
    GLuint program = 0, vao = 0, vbo = 0, ebo = 0, fbo = 0, rbParams = 0, rbIds = 0, rbDepth = 0;
    int fbWidth = 0, fbHeight = 0;
    int maxSize = 0;

    bool MakeCurrent() { return gl->MakeCurrent(context, dummy, GL_FLOAT, 1, 1) != 0; }
    void Release() { gl->MakeCurrent(nullptr, nullptr, 0, 0, 0); }

    GLuint Compile(GLenum type, const char* source, std::string* error) {
        GLuint s = gl->CreateShader(type);
        gl->ShaderSource(s, 1, &source, nullptr);
        gl->CompileShader(s);
        GLint ok = 0;
        gl->GetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[1024] = {};
            gl->GetShaderInfoLog(s, sizeof log, nullptr, log);
            *error = std::string("seed map shader: ") + log;
            gl->DeleteShader(s);
            return 0;
        }
        return s;
    }

    bool ResizeFramebuffer(int w, int h, std::string* error) {
        if (fbo && w == fbWidth && h == fbHeight) return true;
        if (fbo) {
            gl->DeleteFramebuffers(1, &fbo);
            GLuint rbs[3] = {rbParams, rbIds, rbDepth};
            gl->DeleteRenderbuffers(3, rbs);
        }
        gl->GenFramebuffers(1, &fbo);
        gl->BindFramebuffer(GL_FRAMEBUFFER, fbo);
        GLuint rbs[3];
        gl->GenRenderbuffers(3, rbs);
        rbParams = rbs[0], rbIds = rbs[1], rbDepth = rbs[2];
        const GLenum formats[3] = {GL_RGBA32F, GL_R32UI, GL_DEPTH_COMPONENT32F};
        const GLenum points[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
        for (int i = 0; i < 3; ++i) {
            gl->BindRenderbuffer(GL_RENDERBUFFER, rbs[i]);
            gl->RenderbufferStorage(GL_RENDERBUFFER, formats[i], w, h);
            gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, points[i], GL_RENDERBUFFER, rbs[i]);
        }
        GLenum status = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            *error = "seed map framebuffer incomplete (status " + std::to_string(status) + ")";
            gl->DeleteFramebuffers(1, &fbo);
            gl->DeleteRenderbuffers(3, rbs);
            fbo = 0;
            return false;
        }
        const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        gl->DrawBuffers(2, bufs);
        fbWidth = w, fbHeight = h;
        return true;
    }
};

struct SeedRasterizer::Pool {
    // Two cover a renderer's seed map beside a test's or a benchmark's own rasteriser; more
    // contexts alive at once are destroyed as before.
    static constexpr std::size_t kMax = 2;
    std::mutex mutex;
    std::vector<std::unique_ptr<Impl>> free;
    /// Never destroyed: contexts must not be torn down after OSMesa's own static state at exit,
    /// and a pool reachable from a static pointer is no leak for LeakSanitizer.
    static Pool& Get() {
        static Pool* pool = new Pool;
        return *pool;
    }
};

namespace {
// The start-up BeginStartup runs: its future (waited for by Create) and what it measured.
struct Startup {
    std::mutex mutex;
    std::future<void> running;
    double createSeconds = 0;
    static Startup& Get() {
        static Startup* s = new Startup;  // never destroyed, as the pool
        return *s;
    }
};
}  // namespace

bool SeedRasterizer::BeginStartup() {
    Startup& s = Startup::Get();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.running.valid()) return false;
    {
        Pool& pool = Pool::Get();
        std::lock_guard<std::mutex> poolLock(pool.mutex);
        if (!pool.free.empty()) return false;
    }
    s.running = std::async(std::launch::async, [&s] {
        // Destroyed at once: the context goes to the pool, where Create takes it. A failure is
        // reported by that Create (gl::Load keeps its error; a failed context is retried).
        std::string ignored;
        auto r = CreateNow(&ignored);
        std::lock_guard<std::mutex> done(s.mutex);
        s.createSeconds = r ? r->CreateSeconds() : 0;
    });
    return true;
}

double SeedRasterizer::StartupCreateSeconds() {
    Startup& s = Startup::Get();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.createSeconds;
}

void SeedRasterizer::WaitForStartup() {
    std::future<void> running;
    {
        Startup& s = Startup::Get();
        std::lock_guard<std::mutex> lock(s.mutex);
        running = std::move(s.running);
    }
    if (running.valid()) running.wait();
}

std::unique_ptr<SeedRasterizer> SeedRasterizer::Create(std::string* error) {
    WaitForStartup();  // its context is then pooled, for CreateNow to take
    return CreateNow(error);
}

std::unique_ptr<SeedRasterizer> SeedRasterizer::CreateNow(std::string* error) {
    std::string local;
    if (!error) error = &local;
    const gl::Api* api = gl::Load(error);  // timed separately (gl::LoadSeconds)
    if (!api) return nullptr;
    auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<SeedRasterizer> r(new SeedRasterizer);
    {
        Pool& pool = Pool::Get();
        std::lock_guard<std::mutex> lock(pool.mutex);
        if (!pool.free.empty()) {
            r->impl_ = std::move(pool.free.back());
            pool.free.pop_back();
            r->maxSize_ = r->impl_->maxSize;
            r->createSeconds_ = Since(t0);
            return r;
        }
    }
    r->impl_ = std::make_unique<Impl>();
    Impl& im = *r->impl_;
    im.gl = api;
    const int attribs[] = {kOsmesaFormat,
                           GL_RGBA,
                           kOsmesaDepthBits,
                           24,
                           kOsmesaProfile,
                           kOsmesaCoreProfile,
                           kOsmesaMajor,
                           3,
                           kOsmesaMinor,
                           3,
                           0};
    im.context = api->CreateContextAttribs(attribs, nullptr);
    if (!im.context) {
        *error = "OSMesa could not create an OpenGL 3.3 core context";
        r->impl_.reset();
        return nullptr;
    }
    if (!im.MakeCurrent()) {
        *error = "OSMesaMakeCurrent failed";
        return nullptr;  // ~SeedRasterizer destroys the context
    }
    GLuint vs = im.Compile(GL_VERTEX_SHADER, kVertexShader, error);
    GLuint fs = vs ? im.Compile(GL_FRAGMENT_SHADER, kFragmentShader, error) : 0;
    if (!vs || !fs) {
        im.Release();
        return nullptr;
    }
    im.program = api->CreateProgram();
    api->AttachShader(im.program, vs);
    api->AttachShader(im.program, fs);
    api->LinkProgram(im.program);
    api->DeleteShader(vs);
    api->DeleteShader(fs);
    GLint linked = 0;
    api->GetProgramiv(im.program, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[1024] = {};
        api->GetProgramInfoLog(im.program, sizeof log, nullptr, log);
        *error = std::string("seed map program: ") + log;
        im.Release();
        return nullptr;
    }
    GLint maxRb = 0, maxVp[2] = {0, 0};
    api->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRb);
    api->GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxVp);
    r->maxSize_ = im.maxSize = std::min<int>(maxRb, std::min(maxVp[0], maxVp[1]));

    api->GenVertexArrays(1, &im.vao);
    api->BindVertexArray(im.vao);
    api->GenBuffers(1, &im.vbo);
    api->GenBuffers(1, &im.ebo);
    api->BindBuffer(GL_ARRAY_BUFFER, im.vbo);
    api->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, im.ebo);
    const GLsizei stride = sizeof(SeedVertex);
    api->EnableVertexAttribArray(0);
    api->VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<void*>(offsetof(SeedVertex, clip)));
    api->EnableVertexAttribArray(1);
    api->VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<void*>(offsetof(SeedVertex, params)));
    api->EnableVertexAttribArray(2);
    api->VertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride,
                              reinterpret_cast<void*>(offsetof(SeedVertex, id)));
    im.Release();
    r->createSeconds_ = Since(t0);
    return r;
}

SeedRasterizer::~SeedRasterizer() {
    if (!impl_ || !impl_->context) return;
    // Only a fully created rasteriser (maxSize is set after the program linked) is kept.
    if (impl_->maxSize > 0) {
        Pool& pool = Pool::Get();
        std::lock_guard<std::mutex> lock(pool.mutex);
        if (pool.free.size() < Pool::kMax) {
            pool.free.push_back(std::move(impl_));
            return;
        }
    }
    Impl& im = *impl_;
    if (im.MakeCurrent()) {
        if (im.fbo) {
            im.gl->DeleteFramebuffers(1, &im.fbo);
            GLuint rbs[3] = {im.rbParams, im.rbIds, im.rbDepth};
            im.gl->DeleteRenderbuffers(3, rbs);
        }
        GLuint bufs[2] = {im.vbo, im.ebo};
        if (im.vbo) im.gl->DeleteBuffers(2, bufs);
        if (im.vao) im.gl->DeleteVertexArrays(1, &im.vao);
        if (im.program) im.gl->DeleteProgram(im.program);
        im.Release();
    }
    im.gl->DestroyContext(im.context);
}

bool SeedRasterizer::Render(const SeedMesh& mesh, int width, int height, PixelRect rect,
                            SeedMap* out, std::string* error) {
    auto t0 = std::chrono::steady_clock::now();
    std::string local;
    if (!error) error = &local;
    if (width <= 0 || height <= 0 || width > maxSize_ || height > maxSize_) {
        *error = "seed map size " + std::to_string(width) + "x" + std::to_string(height) +
                 " outside the OpenGL limit " + std::to_string(maxSize_);
        return false;
    }
    rect.x0 = std::clamp(rect.x0, 0, width), rect.x1 = std::clamp(rect.x1, rect.x0, width);
    rect.y0 = std::clamp(rect.y0, 0, height), rect.y1 = std::clamp(rect.y1, rect.y0, height);
    const int w = rect.Width(), h = rect.Height();
    out->width = width;
    out->height = height;
    out->rect = rect;
    bands_ = 0;
    if (w == 0 || h == 0) {  // nothing held: no GL work
        out->ids.clear();
        out->params.clear();
        renderSeconds_ = Since(t0);
        return true;
    }
    Impl& im = *impl_;
    const gl::Api& g = *im.gl;
    if (!im.MakeCurrent()) {
        *error = "OSMesaMakeCurrent failed";
        return false;
    }
    // A context from the pool may still hold an error latched by an earlier image's failed
    // render; it is not this image's, and GetError below must only see this one's.
    for (int i = 0; i < 16 && g.GetError() != GL_NO_ERROR; ++i) {
    }
    // The rectangle is drawn in bands of whole rows through one framebuffer of a band's size,
    // reused: llvmpipe's buffers cost 24 bytes per pixel, and on first touch each page costs a
    // fault (about 2.5 ms per MB here: 50 MB and 0.12 s of CPU for a whole 1080p map), while a
    // band's pages stay resident from one band to the next. A framebuffer kept from an earlier,
    // larger map is used in its lower-left corner: the scissor keeps the clear and the draw there.
    const std::size_t bandBytes = bandBytes_ ? bandBytes_ : kBandBytes;
    const int bandRows =
        int(std::clamp<std::size_t>(bandBytes / (std::size_t(w) * kBytesPerPixel), 1, h));
    bands_ = (h + bandRows - 1) / bandRows;
    if (!im.ResizeFramebuffer(std::max(w, im.fbWidth), std::max(bandRows, im.fbHeight), error)) {
        im.Release();
        return false;
    }
    g.BindFramebuffer(GL_FRAMEBUFFER, im.fbo);
    g.Enable(GL_SCISSOR_TEST);
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LESS);
    g.Disable(GL_CULL_FACE);  // two-sided: the camera may see either side of a surface
    if (!mesh.indices.empty()) {
        g.UseProgram(im.program);
        g.BindVertexArray(im.vao);
        g.BindBuffer(GL_ARRAY_BUFFER, im.vbo);
        g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(SeedVertex)),
                     mesh.vertices.data(), GL_STREAM_DRAW);
        g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, im.ebo);
        g.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                     GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                     GL_STREAM_DRAW);
    }
    out->ids.resize(size_t(w) * h);
    out->params.resize(size_t(w) * h * 4);
    g.PixelStorei(GL_PACK_ALIGNMENT, 1);
    const float zeroF[4] = {0, 0, 0, 0};
    const GLuint zeroU[4] = {0, 0, 0, 0};
    const float one = 1.0f;
    // GL row r of the rectangle (row 0 its bottom, image row y1 - 1) is framebuffer row r - r0
    // in the band from r0, so the whole image's viewport starts y1 - height - r0 below it.
    for (int r0 = 0; r0 < h; r0 += bandRows) {
        const int rows = std::min(bandRows, h - r0);
        g.Viewport(-rect.x0, rect.y1 - height - r0, width, height);
        g.Scissor(0, 0, w, rows);
        g.ClearBufferfv(GL_COLOR, 0, zeroF);
        g.ClearBufferuiv(GL_COLOR, 1, zeroU);
        g.ClearBufferfv(GL_DEPTH, 0, &one);
        if (!mesh.indices.empty())
            g.DrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        // Read straight into the map (bottom-up, turned top-down in place below): bottom-up
        // copies would cost 5 MB of zero-filled, page-faulted memory at 512x512.
        g.ReadBuffer(GL_COLOR_ATTACHMENT0);
        g.ReadPixels(0, 0, w, rows, GL_RGBA, GL_FLOAT,
                     out->params.data() + std::size_t(r0) * w * 4);
        g.ReadBuffer(GL_COLOR_ATTACHMENT1);
        g.ReadPixels(0, 0, w, rows, GL_RED_INTEGER, GL_UNSIGNED_INT,
                     out->ids.data() + std::size_t(r0) * w);
    }
    g.Disable(GL_SCISSOR_TEST);
    GLenum err = g.GetError();
    g.BindFramebuffer(GL_FRAMEBUFFER, 0);
    im.Release();
    if (err != GL_NO_ERROR) {
        *error = "OpenGL error " + std::to_string(err) + " while building the seed map";
        return false;
    }
    // GL's row 0 is the bottom.
    for (int y = 0, src = h - 1; y < src; ++y, --src) {
        std::swap_ranges(out->params.begin() + std::ptrdiff_t(y) * w * 4,
                         out->params.begin() + std::ptrdiff_t(y + 1) * w * 4,
                         out->params.begin() + std::ptrdiff_t(src) * w * 4);
        std::swap_ranges(out->ids.begin() + std::ptrdiff_t(y) * w,
                         out->ids.begin() + std::ptrdiff_t(y + 1) * w,
                         out->ids.begin() + std::ptrdiff_t(src) * w);
    }
    renderSeconds_ = Since(t0);
    return true;
}

}  // namespace nsc::render
