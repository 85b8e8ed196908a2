#include "live/driver.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <type_traits>

namespace ffl::live {
namespace {

struct RealLibraries {
  void* gl = nullptr;
  void* egl = nullptr;
  std::string gl_path;
  void* (*glx_get_proc)(const GLubyte*) = nullptr;
  void* (*egl_get_proc)(const char*) = nullptr;
};

// FFL_REAL_LIBGL names the system's libGL (default libGL.so.1, as the dynamic linker finds it).
// A library that turns out to be ffl's own (installed as libGL.so.1) would recurse: refused.
const RealLibraries& libraries() {
  static const RealLibraries& r = *[] {
    auto* heap = new RealLibraries;  // never destroyed: the exit log prints its path
    RealLibraries& l = *heap;
    const char* env = std::getenv("FFL_REAL_LIBGL");
    l.gl_path = env && *env ? env : "libGL.so.1";
    l.gl = dlopen(l.gl_path.c_str(), RTLD_LAZY | RTLD_GLOBAL);
    if (!l.gl) std::fprintf(stderr, "libffl_gl: cannot open the system's libGL (%s): %s\n", l.gl_path.c_str(), dlerror());
    l.egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_GLOBAL);
    Dl_info self{}, theirs{};
    void* own = reinterpret_cast<void*>(&real_symbol);
    if (l.gl) {
      void* begin = real_dlsym(l.gl, "glBegin");
      if (begin && dladdr(begin, &theirs) && dladdr(own, &self) && theirs.dli_fbase == self.dli_fbase) {
        std::fprintf(stderr, "libffl_gl: %s is ffl's own library; set FFL_REAL_LIBGL to the system's libGL\n", l.gl_path.c_str());
        l.gl = nullptr;
      }
      if (l.gl && dladdr(real_dlsym(l.gl, "glXGetProcAddressARB"), &theirs) && theirs.dli_fname) l.gl_path = theirs.dli_fname;
    }
    if (l.gl) l.glx_get_proc = reinterpret_cast<void* (*)(const GLubyte*)>(real_dlsym(l.gl, "glXGetProcAddressARB"));
    if (l.egl) l.egl_get_proc = reinterpret_cast<void* (*)(const char*)>(real_dlsym(l.egl, "eglGetProcAddress"));
    return heap;
  }();
  return r;
}

}  // namespace

// glibc's own dlsym, found by version so that ffl's exported dlsym is passed by.
DlsymFunction glibc_dlsym() {
  static DlsymFunction f = [] {
    for (const char* version : {"GLIBC_2.34", "GLIBC_2.2.5", "GLIBC_2.0"})
      if (void* p = dlvsym(RTLD_NEXT, "dlsym", version)) return reinterpret_cast<DlsymFunction>(p);
    return static_cast<DlsymFunction>(nullptr);
  }();
  return f;
}

void* real_dlsym(void* handle, const char* name) {
  DlsymFunction f = glibc_dlsym();
  return f ? f(handle, name) : nullptr;
}

void* real_symbol(const char* name) {
  const RealLibraries& l = libraries();
  void* p = nullptr;
  const bool egl_name = name[0] == 'e';
  if (egl_name && l.egl) p = real_dlsym(l.egl, name);
  if (!p && l.gl) p = real_dlsym(l.gl, name);
  if (!p && !egl_name && l.glx_get_proc) p = l.glx_get_proc(reinterpret_cast<const GLubyte*>(name));
  if (!p && l.egl_get_proc) p = l.egl_get_proc(name);
  return p;
}

const std::string& real_libgl_path() { return libraries().gl_path; }

std::string Driver::load() {
  std::string missing;
  auto one = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(real_symbol(name));
    if (!fn && missing.empty()) missing = name;
  };
#define FFL_GL(name) one(name, "gl" #name)
  FFL_GL(GetIntegerv); FFL_GL(GetFloatv); FFL_GL(PixelStorei); FFL_GL(IsEnabled); FFL_GL(Enable); FFL_GL(Disable); FFL_GL(GetError); FFL_GL(GetString);
  FFL_GL(DrawArrays); FFL_GL(DrawElements); FFL_GL(ActiveTexture); FFL_GL(UseProgram); FFL_GL(GenVertexArrays); FFL_GL(BindVertexArray);
  FFL_GL(DeleteVertexArrays);  FFL_GL(GenBuffers); FFL_GL(DeleteBuffers); FFL_GL(BindBuffer); FFL_GL(BufferData); FFL_GL(BufferSubData);
  FFL_GL(VertexAttribPointer); FFL_GL(EnableVertexAttribArray);
  FFL_GL(DisableVertexAttribArray); FFL_GL(CreateShader); FFL_GL(ShaderSource); FFL_GL(CompileShader); FFL_GL(GetShaderiv);
  FFL_GL(GetShaderInfoLog); FFL_GL(CreateProgram); FFL_GL(AttachShader); FFL_GL(BindAttribLocation); FFL_GL(LinkProgram);
  FFL_GL(GetProgramiv); FFL_GL(GetProgramInfoLog); FFL_GL(DeleteShader); FFL_GL(GetUniformLocation); FFL_GL(Uniform1iv);
  FFL_GL(Uniform1fv); FFL_GL(Uniform3fv); FFL_GL(Uniform4fv); FFL_GL(UniformMatrix3fv); FFL_GL(UniformMatrix4fv);
#undef FFL_GL
  GetTexGeniv = reinterpret_cast<decltype(GetTexGeniv)>(real_symbol("glGetTexGeniv"));
  GetTexLevelParameteriv = reinterpret_cast<decltype(GetTexLevelParameteriv)>(real_symbol("glGetTexLevelParameteriv"));
  // The other texture units' coordinate arrays (a compatibility context's), all four or none.
  ClientActiveTexture = reinterpret_cast<decltype(ClientActiveTexture)>(real_symbol("glClientActiveTexture"));
  TexCoordPointer = reinterpret_cast<decltype(TexCoordPointer)>(real_symbol("glTexCoordPointer"));
  EnableClientState = reinterpret_cast<decltype(EnableClientState)>(real_symbol("glEnableClientState"));
  DisableClientState = reinterpret_cast<decltype(DisableClientState)>(real_symbol("glDisableClientState"));
  if (!TexCoordPointer || !EnableClientState || !DisableClientState) ClientActiveTexture = nullptr;
  return missing;
}

const Driver& driver() {
  static Driver d;
  static std::once_flag once;
  std::call_once(once, [] {
    const std::string missing = d.load();
    if (!missing.empty()) std::fprintf(stderr, "libffl_gl: the driver has no %s; ffl cannot draw\n", missing.c_str());
  });
  return d;
}

}  // namespace ffl::live
