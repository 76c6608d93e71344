#include "renderer/methods/seedmap/gl_api.h"

#include <dlfcn.h>

#include <chrono>
#include <mutex>

namespace nsc::render::gl {
namespace {

Api gApi;
std::string gError;
bool gLoaded = false;
double gLoadSeconds = 0;
std::once_flag gOnce;

template <typename F>
bool Sym(void* lib, const char* name, F* out, std::string* missing) {
    void* p = dlsym(lib, name);
    if (!p) {
        if (!missing->empty()) *missing += ", ";
        *missing += name;
        return false;
    }
    *out = reinterpret_cast<F>(p);
    return true;
}

void DoLoad() {
    auto start = std::chrono::steady_clock::now();
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        const char* e = dlerror();
        gError = std::string("cannot load libOSMesa: ") + (e ? e : "unknown error");
        return;
    }
    std::string missing;
    Api a;
    bool ok = true;
#define NSC_SYM(member, name) ok &= Sym(lib, name, &a.member, &missing)
    NSC_SYM(CreateContextAttribs, "OSMesaCreateContextAttribs");
    NSC_SYM(MakeCurrent, "OSMesaMakeCurrent");
    NSC_SYM(DestroyContext, "OSMesaDestroyContext");
    NSC_SYM(GetString, "glGetString");
    NSC_SYM(GetError, "glGetError");
    NSC_SYM(GetIntegerv, "glGetIntegerv");
    NSC_SYM(Viewport, "glViewport");
    NSC_SYM(Scissor, "glScissor");
    NSC_SYM(Enable, "glEnable");
    NSC_SYM(Disable, "glDisable");
    NSC_SYM(DepthFunc, "glDepthFunc");
    NSC_SYM(Finish, "glFinish");
    NSC_SYM(ReadPixels, "glReadPixels");
    NSC_SYM(ReadBuffer, "glReadBuffer");
    NSC_SYM(PixelStorei, "glPixelStorei");
    NSC_SYM(DrawBuffers, "glDrawBuffers");
    NSC_SYM(ClearBufferfv, "glClearBufferfv");
    NSC_SYM(ClearBufferuiv, "glClearBufferuiv");
    NSC_SYM(GenFramebuffers, "glGenFramebuffers");
    NSC_SYM(BindFramebuffer, "glBindFramebuffer");
    NSC_SYM(DeleteFramebuffers, "glDeleteFramebuffers");
    NSC_SYM(FramebufferRenderbuffer, "glFramebufferRenderbuffer");
    NSC_SYM(CheckFramebufferStatus, "glCheckFramebufferStatus");
    NSC_SYM(GenRenderbuffers, "glGenRenderbuffers");
    NSC_SYM(BindRenderbuffer, "glBindRenderbuffer");
    NSC_SYM(RenderbufferStorage, "glRenderbufferStorage");
    NSC_SYM(DeleteRenderbuffers, "glDeleteRenderbuffers");
    NSC_SYM(CreateShader, "glCreateShader");
    NSC_SYM(ShaderSource, "glShaderSource");
    NSC_SYM(CompileShader, "glCompileShader");
    NSC_SYM(GetShaderiv, "glGetShaderiv");
    NSC_SYM(GetShaderInfoLog, "glGetShaderInfoLog");
    NSC_SYM(DeleteShader, "glDeleteShader");
    NSC_SYM(CreateProgram, "glCreateProgram");
    NSC_SYM(AttachShader, "glAttachShader");
    NSC_SYM(LinkProgram, "glLinkProgram");
    NSC_SYM(GetProgramiv, "glGetProgramiv");
    NSC_SYM(GetProgramInfoLog, "glGetProgramInfoLog");
    NSC_SYM(UseProgram, "glUseProgram");
    NSC_SYM(DeleteProgram, "glDeleteProgram");
    NSC_SYM(GenVertexArrays, "glGenVertexArrays");
    NSC_SYM(BindVertexArray, "glBindVertexArray");
    NSC_SYM(DeleteVertexArrays, "glDeleteVertexArrays");
    NSC_SYM(GenBuffers, "glGenBuffers");
    NSC_SYM(BindBuffer, "glBindBuffer");
    NSC_SYM(BufferData, "glBufferData");
    NSC_SYM(DeleteBuffers, "glDeleteBuffers");
    NSC_SYM(EnableVertexAttribArray, "glEnableVertexAttribArray");
    NSC_SYM(VertexAttribPointer, "glVertexAttribPointer");
    NSC_SYM(VertexAttribIPointer, "glVertexAttribIPointer");
    NSC_SYM(DrawElements, "glDrawElements");
#undef NSC_SYM
    gLoadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!ok) {
        gError = "libOSMesa lacks entry points: " + missing;
        return;
    }
    gApi = a;
    gLoaded = true;
}

}  // namespace

const Api* Load(std::string* error) {
    std::call_once(gOnce, DoLoad);
    if (!gLoaded) {
        if (error) *error = gError;
        return nullptr;
    }
    return &gApi;
}

double LoadSeconds() {
    return gLoadSeconds;
}

}  // namespace nsc::render::gl
