// The live libGL's view of the system's GL: the real libGL opened by its path with dlopen
// (libEGL beside it for EGL contexts), and every function ffl calls itself resolved there,
// never through ffl's own exports.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace ffl::live {

// The real library's function `name`: its own symbol, else what its glXGetProcAddressARB or
// libEGL's eglGetProcAddress give. Null when neither has it (a core profile's glBegin).
void* real_symbol(const char* name);
// dlsym as glibc gives it, past ffl's own interposer (exports.cpp).
using DlsymFunction = void* (*)(void*, const char*);
DlsymFunction glibc_dlsym();
void* real_dlsym(void* handle, const char* name);
// The path the real libGL was opened from, for messages and the log.
const std::string& real_libgl_path();
// " name count" for each function that went through the forwarding stubs (forward.cpp): every
// libGL function libffl_gl does not define itself. Nothing where the stubs are not built.
void append_stub_calls(std::string& line);

// The entry points the drawer calls, resolved once per process.
struct Driver {
  void (*GetIntegerv)(GLenum, GLint*);
  void (*GetFloatv)(GLenum, GLfloat*);
  void (*PixelStorei)(GLenum, GLint);
  GLboolean (*IsEnabled)(GLenum);
  void (*Enable)(GLenum);
  void (*Disable)(GLenum);
  GLenum (*GetError)();
  const GLubyte* (*GetString)(GLenum);
  void (*DrawArrays)(GLenum, GLint, GLsizei);
  void (*DrawElements)(GLenum, GLsizei, GLenum, const void*);
  PFNGLACTIVETEXTUREPROC ActiveTexture;
  PFNGLUSEPROGRAMPROC UseProgram;
  PFNGLGENVERTEXARRAYSPROC GenVertexArrays;
  PFNGLBINDVERTEXARRAYPROC BindVertexArray;
  PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays;
  PFNGLGENBUFFERSPROC GenBuffers;
  PFNGLDELETEBUFFERSPROC DeleteBuffers;
  PFNGLBINDBUFFERPROC BindBuffer;
  PFNGLBUFFERDATAPROC BufferData;
  PFNGLBUFFERSUBDATAPROC BufferSubData;
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer;
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray;
  PFNGLDISABLEVERTEXATTRIBARRAYPROC DisableVertexAttribArray;
  PFNGLCREATESHADERPROC CreateShader;
  PFNGLSHADERSOURCEPROC ShaderSource;
  PFNGLCOMPILESHADERPROC CompileShader;
  PFNGLGETSHADERIVPROC GetShaderiv;
  PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog;
  PFNGLCREATEPROGRAMPROC CreateProgram;
  PFNGLATTACHSHADERPROC AttachShader;
  PFNGLBINDATTRIBLOCATIONPROC BindAttribLocation;
  PFNGLLINKPROGRAMPROC LinkProgram;
  PFNGLGETPROGRAMIVPROC GetProgramiv;
  PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog;
  PFNGLDELETESHADERPROC DeleteShader;
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
  PFNGLUNIFORM1IVPROC Uniform1iv;
  PFNGLUNIFORM1FVPROC Uniform1fv;
  PFNGLUNIFORM3FVPROC Uniform3fv;
  PFNGLUNIFORM4FVPROC Uniform4fv;
  PFNGLUNIFORMMATRIX3FVPROC UniformMatrix3fv;
  PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv;
  // Compatibility contexts only: null where the driver has none.
  void (*GetTexGeniv)(GLenum, GLenum, GLint*);
  void (*GetTexLevelParameteriv)(GLenum, GLint, GLenum, GLint*);  // null on ES 3.0
  void (*ClientActiveTexture)(GLenum);
  void (*TexCoordPointer)(GLint, GLenum, GLsizei, const void*);
  void (*EnableClientState)(GLenum);
  void (*DisableClientState)(GLenum);

  // Fills every pointer; returns the first name the driver lacks, or empty.
  std::string load();
};
// The process's one table, loaded on first use (with a context current: GetProcAddress needs one
// on some drivers).
const Driver& driver();

}  // namespace ffl::live
