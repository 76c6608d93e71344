// The OpenGL entry points the seed map needs, loaded lazily from libOSMesa.
//
// Design note. libOSMesa (with llvmpipe and LLVM behind it) costs tens of milliseconds just to
// load, so nsc does not link it: the first seed map dlopen()s libOSMesa.so.8 and looks up the few
// entry points below (libOSMesa exports every gl* symbol itself; docs/dependencies.md). Scenes
// without NURBS in view never pay for it, and a machine without OSMesa renders with `clip` instead
// of failing to start. Never link libGL alongside: calls would go to libGL's dispatcher.
#pragma once

#include <string>

#include <GL/glcorearb.h>

namespace nsc::render::gl {

struct OSMesaContextRec;
using OSMesaContext = OSMesaContextRec*;

/// \brief Function table; every pointer is non-null once Load() succeeded.
struct Api {
    // OSMesa
    OSMesaContext (*CreateContextAttribs)(const int* attribs, OSMesaContext share) = nullptr;
    unsigned char (*MakeCurrent)(OSMesaContext, void* buffer, GLenum type, int width,
                                 int height) = nullptr;
    void (*DestroyContext)(OSMesaContext) = nullptr;
    // GL
    PFNGLGETSTRINGPROC GetString = nullptr;
    PFNGLGETERRORPROC GetError = nullptr;
    PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
    PFNGLVIEWPORTPROC Viewport = nullptr;
    PFNGLSCISSORPROC Scissor = nullptr;
    PFNGLENABLEPROC Enable = nullptr;
    PFNGLDISABLEPROC Disable = nullptr;
    PFNGLDEPTHFUNCPROC DepthFunc = nullptr;
    PFNGLFINISHPROC Finish = nullptr;
    PFNGLREADPIXELSPROC ReadPixels = nullptr;
    PFNGLREADBUFFERPROC ReadBuffer = nullptr;
    PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
    PFNGLDRAWBUFFERSPROC DrawBuffers = nullptr;
    PFNGLCLEARBUFFERFVPROC ClearBufferfv = nullptr;
    PFNGLCLEARBUFFERUIVPROC ClearBufferuiv = nullptr;
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
    PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = nullptr;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = nullptr;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
    PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = nullptr;
    PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = nullptr;
    PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage = nullptr;
    PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers = nullptr;
    PFNGLCREATESHADERPROC CreateShader = nullptr;
    PFNGLSHADERSOURCEPROC ShaderSource = nullptr;
    PFNGLCOMPILESHADERPROC CompileShader = nullptr;
    PFNGLGETSHADERIVPROC GetShaderiv = nullptr;
    PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = nullptr;
    PFNGLDELETESHADERPROC DeleteShader = nullptr;
    PFNGLCREATEPROGRAMPROC CreateProgram = nullptr;
    PFNGLATTACHSHADERPROC AttachShader = nullptr;
    PFNGLLINKPROGRAMPROC LinkProgram = nullptr;
    PFNGLGETPROGRAMIVPROC GetProgramiv = nullptr;
    PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = nullptr;
    PFNGLUSEPROGRAMPROC UseProgram = nullptr;
    PFNGLDELETEPROGRAMPROC DeleteProgram = nullptr;
    PFNGLGENVERTEXARRAYSPROC GenVertexArrays = nullptr;
    PFNGLBINDVERTEXARRAYPROC BindVertexArray = nullptr;
    PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays = nullptr;
    PFNGLGENBUFFERSPROC GenBuffers = nullptr;
    PFNGLBINDBUFFERPROC BindBuffer = nullptr;
    PFNGLBUFFERDATAPROC BufferData = nullptr;
    PFNGLDELETEBUFFERSPROC DeleteBuffers = nullptr;
    PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray = nullptr;
    PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer = nullptr;
    PFNGLVERTEXATTRIBIPOINTERPROC VertexAttribIPointer = nullptr;
    PFNGLDRAWELEMENTSPROC DrawElements = nullptr;
};

/// Loads libOSMesa once per process (thread-safe). Returns null and sets *error when the library
/// or an entry point is missing. The library stays loaded: LLVM does not survive dlclose.
const Api* Load(std::string* error);

/// Seconds spent in the one dlopen + dlsym (0 before the first Load), for --stats.
double LoadSeconds();

}  // namespace nsc::render::gl
