// Rendering back end: fixed function through OSMesa, generated GLSL through OSMesa or EGL.
#include "render/render.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <png.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "render/draws.h"
#include "render/osmesa_reference.h"
#include "render/timing.h"

namespace ffl {
namespace {

Diagnostic error_at(const std::string& file, const std::string& message) {
  return Diagnostic{Diagnostic::Severity::Error, file, {0, 0}, false, message};
}

// The GL entry points the GLSL path calls, loaded from the context's own loader so that the
// same code runs on OSMesa and on EGL.
struct GlFunctions {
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
  PFNGLUSEPROGRAMPROC UseProgram;
  PFNGLDELETESHADERPROC DeleteShader;
  PFNGLDELETEPROGRAMPROC DeleteProgram;
  PFNGLGENBUFFERSPROC GenBuffers;
  PFNGLBINDBUFFERPROC BindBuffer;
  PFNGLBUFFERDATAPROC BufferData;
  PFNGLDELETEBUFFERSPROC DeleteBuffers;
  PFNGLGENVERTEXARRAYSPROC GenVertexArrays;
  PFNGLBINDVERTEXARRAYPROC BindVertexArray;
  PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays;
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer;
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray;
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
  PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers;
  PFNGLGENRENDERBUFFERSPROC GenRenderbuffers;
  PFNGLBINDRENDERBUFFERPROC BindRenderbuffer;
  PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers;
  PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus;
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
  PFNGLUNIFORM1IVPROC Uniform1iv;
  PFNGLUNIFORM1FVPROC Uniform1fv;
  PFNGLUNIFORM3FVPROC Uniform3fv;
  PFNGLUNIFORM4FVPROC Uniform4fv;
  PFNGLUNIFORMMATRIX3FVPROC UniformMatrix3fv;
  PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv;
  PFNGLTRANSFORMFEEDBACKVARYINGSPROC TransformFeedbackVaryings;
  PFNGLBEGINTRANSFORMFEEDBACKPROC BeginTransformFeedback;
  PFNGLENDTRANSFORMFEEDBACKPROC EndTransformFeedback;
  PFNGLBINDBUFFERBASEPROC BindBufferBase;
  PFNGLBINDBUFFERRANGEPROC BindBufferRange;
  PFNGLGETBUFFERSUBDATAPROC GetBufferSubData;
  PFNGLDISABLEVERTEXATTRIBARRAYPROC DisableVertexAttribArray;
  void (*Enable)(GLenum);
  void (*Disable)(GLenum);
  void (*DepthFunc)(GLenum);
  void (*DepthMask)(GLboolean);
  void (*CullFace)(GLenum);
  void (*PolygonMode)(GLenum, GLenum);
  void (*Scissor)(GLint, GLint, GLsizei, GLsizei);
  void (*PointSize)(GLfloat);
  void (*LineWidth)(GLfloat);
  void (*PolygonOffset)(GLfloat, GLfloat);
  void (*FrontFace)(GLenum);
  void (*ShadeModel)(GLenum);  // compatibility contexts only
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
  void (*Clear)(GLbitfield);
  void (*ClearDepth)(GLdouble);
  void (*DrawArrays)(GLenum, GLint, GLsizei);
  void (*DrawElements)(GLenum, GLsizei, GLenum, const void*);
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
  void (*Finish)();
  GLenum (*GetError)();
  const GLubyte* (*GetString)(GLenum);

  // Fills every pointer; returns the first name the loader did not know, or empty.
  template <class Loader>
  std::string load(Loader get) {
    std::string missing;
    auto one = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(get(name));
      if (!fn && missing.empty()) missing = name;
    };
#define FFL_GL(name) one(name, "gl" #name)
    FFL_GL(CreateShader); FFL_GL(ShaderSource); FFL_GL(CompileShader); FFL_GL(GetShaderiv); FFL_GL(GetShaderInfoLog);
    FFL_GL(CreateProgram); FFL_GL(AttachShader); FFL_GL(BindAttribLocation); FFL_GL(LinkProgram); FFL_GL(GetProgramiv);
    FFL_GL(GetProgramInfoLog); FFL_GL(UseProgram); FFL_GL(DeleteShader); FFL_GL(DeleteProgram); FFL_GL(GenBuffers);
    FFL_GL(BindBuffer); FFL_GL(BufferData); FFL_GL(DeleteBuffers); FFL_GL(GenVertexArrays); FFL_GL(BindVertexArray);
    FFL_GL(DeleteVertexArrays); FFL_GL(VertexAttribPointer); FFL_GL(EnableVertexAttribArray); FFL_GL(GenFramebuffers);
    FFL_GL(BindFramebuffer); FFL_GL(DeleteFramebuffers); FFL_GL(GenRenderbuffers); FFL_GL(BindRenderbuffer);
    FFL_GL(DeleteRenderbuffers); FFL_GL(RenderbufferStorage); FFL_GL(FramebufferRenderbuffer);
    FFL_GL(CheckFramebufferStatus); FFL_GL(GetUniformLocation); FFL_GL(Uniform1iv); FFL_GL(Uniform1fv);
    FFL_GL(Uniform3fv); FFL_GL(Uniform4fv); FFL_GL(UniformMatrix3fv); FFL_GL(UniformMatrix4fv); FFL_GL(Enable); FFL_GL(Disable);
    FFL_GL(TransformFeedbackVaryings); FFL_GL(BeginTransformFeedback); FFL_GL(EndTransformFeedback);
    FFL_GL(BindBufferBase); FFL_GL(BindBufferRange); FFL_GL(GetBufferSubData); FFL_GL(DisableVertexAttribArray);
    FFL_GL(ShadeModel);
    FFL_GL(DepthFunc); FFL_GL(DepthMask); FFL_GL(CullFace); FFL_GL(PolygonMode); FFL_GL(Scissor); FFL_GL(PointSize);
    FFL_GL(LineWidth); FFL_GL(PolygonOffset); FFL_GL(FrontFace); FFL_GL(Viewport); FFL_GL(ClearColor); FFL_GL(Clear); FFL_GL(ClearDepth); FFL_GL(DrawArrays);
    FFL_GL(DrawElements); FFL_GL(ReadPixels); FFL_GL(Finish); FFL_GL(GetError); FFL_GL(GetString);
#undef FFL_GL
    return missing;
  }

  GlUniformFunctions uniform_table() const {
    GlUniformFunctions u;
    u.GetUniformLocation = [](unsigned p, const char* n) -> int { return current->GetUniformLocation(p, n); };
    u.Uniform1iv = [](int l, int c, const int* v) { current->Uniform1iv(l, c, v); };
    u.Uniform1fv = [](int l, int c, const float* v) { current->Uniform1fv(l, c, v); };
    u.Uniform3fv = [](int l, int c, const float* v) { current->Uniform3fv(l, c, v); };
    u.Uniform4fv = [](int l, int c, const float* v) { current->Uniform4fv(l, c, v); };
    u.UniformMatrix3fv = [](int l, int c, unsigned char t, const float* v) { current->UniformMatrix3fv(l, c, t, v); };
    u.UniformMatrix4fv = [](int l, int c, unsigned char t, const float* v) { current->UniformMatrix4fv(l, c, t, v); };
    return u;
  }
  static thread_local const GlFunctions* current;  // the table uniform_table() forwards to
};
thread_local const GlFunctions* GlFunctions::current = nullptr;

// An EGL surfaceless core-profile context with a float colour and a depth renderbuffer.
class EglTarget {
 public:
  EglTarget(int width, int height, GlFunctions& gl) : width_(width), height_(height), gl_(gl) {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) { error_ = "EGL has no eglGetPlatformDisplayEXT"; return; }
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (!display_ || !eglInitialize(display_, &major, &minor)) { error_ = "no EGL surfaceless display"; return; }
    eglBindAPI(EGL_OPENGL_API);
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    eglChooseConfig(display_, config_attribs, &config, 1, &configs);
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, configs ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attribs);
    if (!context_ || !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      error_ = "could not make an EGL core 3.3 context current";
      return;
    }
    error_ = gl_.load([](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
    if (!error_.empty()) { error_ = "EGL has no " + error_; return; }
    gl_.GenFramebuffers(1, &fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.GenRenderbuffers(2, rbo_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, rbo_[0]);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo_[0]);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, rbo_[1]);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo_[1]);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) error_ = "float framebuffer incomplete";
  }
  ~EglTarget() {
    if (fbo_) {
      gl_.DeleteFramebuffers(1, &fbo_);
      gl_.DeleteRenderbuffers(2, rbo_);
    }
    if (context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
    }
  }
  const std::string& error() const { return error_; }
  std::vector<float> read() const {
    std::vector<float> out(static_cast<size_t>(width_) * height_ * 4);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, out.data());
    return out;
  }

 private:
  int width_, height_;
  GlFunctions& gl_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint fbo_ = 0, rbo_[2] = {0, 0};
  std::string error_;
};

// The polygons of a quad or polygon primitive, each as its vertices in order (offsets from the
// primitive's first) and its provoking vertex: what GL's GL_LINE and GL_POINT polygon modes
// outline. Triangles are left to the core profile's own polygon modes.
struct PolygonOutline {
  std::vector<GLuint> corners;
  GLuint provoking;
};
std::vector<PolygonOutline> polygons_of(GLenum mode, GLuint count) {
  std::vector<PolygonOutline> out;
  if (mode == GL_QUADS) {
    for (GLuint q = 0; q + 4 <= count; q += 4) out.push_back({{q, q + 1, q + 2, q + 3}, q + 3});
  } else if (mode == GL_QUAD_STRIP) {
    for (GLuint q = 0; q + 4 <= count; q += 2) out.push_back({{q, q + 1, q + 3, q + 2}, q + 3});
  } else if (mode == GL_POLYGON && count >= 3) {
    PolygonOutline p{{}, 0};
    for (GLuint k = 0; k < count; ++k) p.corners.push_back(k);
    out.push_back(std::move(p));
  }
  return out;
}

bool has_secondary(const GlslProgram& p) { return p.vertex.find("ffl_v_front_secondary") != std::string::npos; }

// Compiles and links `generated` with the attribute locations GlslAttributes names, and with
// `feedback`, its per-vertex outputs captured by transform feedback (front, back [, secondaries]).
// Sets `error` (when it is empty) on a compile or link failure.
GLuint build_program(GlFunctions& gl, const GlslProgram& generated, bool feedback, std::string& error) {
  const GLuint program = gl.CreateProgram();
  for (auto [type, source] : {std::pair{GLenum(GL_VERTEX_SHADER), &generated.vertex},
                              std::pair{GLenum(GL_FRAGMENT_SHADER), &generated.fragment}}) {
    const GLuint shader = gl.CreateShader(type);
    const char* text = source->c_str();
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok && error.empty()) {
      char log[2048] = {0};
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader did not compile: " + log;
    }
    gl.AttachShader(program, shader);
    gl.DeleteShader(shader);
  }
  for (const GlslAttributeName& a : glsl_attribute_names()) gl.BindAttribLocation(program, a.location, a.name);
  if (feedback) {
    const char* names[] = {"ffl_v_front", "ffl_v_back", "ffl_v_front_secondary", "ffl_v_back_secondary"};
    gl.TransformFeedbackVaryings(program, has_secondary(generated) ? 4 : 2, names, GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(program);
  GLint linked = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked && error.empty()) {
    char log[2048] = {0};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    error = std::string("program did not link: ") + log;
  }
  return program;
}

// True when the raster state culls front (or, with `back`, back) faces.
bool culls(const RasterState& r, bool back) {
  return r.cull_face && (r.cull_face_mode == GL_FRONT_AND_BACK || r.cull_face_mode == (back ? GL_BACK : GL_FRONT));
}

// The per-fragment tests, viewport and sizes of a primitive, on any GL (the function table, or
// OSMesa's own through GlFunctions::of_current). Culling stays the caller's: its passes decide.
// A viewport never set (width 0) is the whole frame. Line widths the context refuses (wide
// lines in a core profile) leave GL's width and its error is dropped.
template <class Gl>
void apply_raster(const Gl& gl, const RasterState& r, int width, int height) {
  auto set = [&](GLenum cap, bool on) { on ? gl.Enable(cap) : gl.Disable(cap); };
  set(GL_DEPTH_TEST, r.depth_test);
  gl.DepthFunc(r.depth_func);
  gl.DepthMask(r.depth_mask ? GL_TRUE : GL_FALSE);
  set(GL_SCISSOR_TEST, r.scissor_test);
  gl.Scissor(r.scissor[0], r.scissor[1], r.scissor[2], r.scissor[3]);
  if (r.viewport[2] > 0 || r.viewport[3] > 0) gl.Viewport(r.viewport[0], r.viewport[1], r.viewport[2], r.viewport[3]);
  else gl.Viewport(0, 0, width, height);
  set(GL_CULL_FACE, r.cull_face);
  gl.CullFace(r.cull_face_mode);
  set(GL_POLYGON_OFFSET_FILL, r.offset_fill);
  set(GL_POLYGON_OFFSET_LINE, r.offset_line);
  set(GL_POLYGON_OFFSET_POINT, r.offset_point);
  gl.PolygonOffset(r.offset_factor, r.offset_units);
  gl.PointSize(r.point_size);
  gl.LineWidth(r.line_width);
  (void)gl.GetError();
}

// The depth clears recorded before a primitive, each under its own scissor and depth mask.
template <class Gl>
void clear_depth_before(const Gl& gl, const CapturedPrimitive& prim, int width, int height) {
  for (const RasterState& r : prim.depth_clears) {
    apply_raster(gl, r, width, height);
    gl.ClearDepth(r.clear_depth);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
  }
}

class GlslDrawer {
 public:
  // With `outputs`, nothing is rasterised: every vertex's front and back colours are captured
  // from the vertex shader by transform feedback instead (per-vertex mode).
  GlslDrawer(GlFunctions& gl, const GlslRenderOptions& o, std::vector<ShadeRow>* outputs = nullptr)
      : gl_(gl), o_(o), outputs_(outputs) {}
  ~GlslDrawer() {
    for (auto* programs : {&programs_, &feedback_programs_})
      for (auto& [id, program] : *programs) gl_.DeleteProgram(program);
    for (GLuint program : pass_through_)
      if (program) gl_.DeleteProgram(program);
  }

  // Draws every captured primitive; returns an error, or empty.
  std::string draw(const Capture& capture, std::vector<std::string>& notes) {
    GlFunctions::current = &gl_;
    std::vector<float> attribs;
    attribs.reserve(capture.vertices.size() * 11);
    for (const CapturedVertex& v : capture.vertices) {
      attribs.insert(attribs.end(), {v.position.x, v.position.y, v.position.z, v.position.w, v.normal.x, v.normal.y,
                                     v.normal.z, v.color.r, v.color.g, v.color.b, v.color.a});
    }
    GLuint vao = 0, vbo = 0, ibo = 0;
    gl_.GenVertexArrays(1, &vao);
    gl_.BindVertexArray(vao);
    gl_.GenBuffers(1, &vbo);
    gl_.GenBuffers(1, &ibo);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(attribs.size() * sizeof(float)), attribs.data(), GL_STATIC_DRAW);
    const GLsizei stride = 11 * sizeof(float);
    gl_.VertexAttribPointer(GlslAttributes::kPosition, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl_.VertexAttribPointer(GlslAttributes::kNormal, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
    gl_.VertexAttribPointer(GlslAttributes::kColor, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(7 * sizeof(float)));
    for (int a : {GlslAttributes::kPosition, GlslAttributes::kNormal, GlslAttributes::kColor}) gl_.EnableVertexAttribArray(a);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);

    std::string error;
    bool warned_flat = false, warned_outline = false;
    GLuint material_vbo = 0;
    for (const CapturedPrimitive& prim : capture.primitives) {
      clear_depth_before(gl_, prim, o_.width, o_.height);
      if (prim.count == 0) continue;
      const CapturedVertex& first = capture.vertices[prim.first];
      const LightingState& state = capture.states[first.state];
      const std::vector<Run> runs = runs_of(capture, prim);
      const bool flat_unmodelled = state.shade_model == gl::FLAT && o_.dialect == GlslDialect::Glsl120;
      // A core profile has no quads: a quad or polygon in GL_LINE or GL_POINT mode is outlined
      // from its lit vertices (its triangles would show their diagonals).
      const bool outlined = o_.context == GlslContext::EglCore && !outputs_ && !polygons_of(prim.mode, prim.count).empty() &&
                            (prim.raster.polygon_mode[0] != GL_FILL || prim.raster.polygon_mode[1] != GL_FILL);
      if (outlined && o_.mode == LightingMode::PerFragment && !warned_outline) {
        notes.push_back("per fragment in a core profile, quads and polygons in GL_LINE or GL_POINT mode are drawn as their triangles' edges");
        warned_outline = true;
      }
      if (o_.mode == LightingMode::PerVertex && !o_.points_at_centre &&
          (outputs_ || runs.size() > 1 || flat_unmodelled || outlined)) {
        // Each vertex lit by the program of its own state, read back by transform feedback;
        // then, when drawing, the primitive rasterised with those colours.
        std::vector<ShadeRow> lit;
        for (const Run& run : runs)
          if (!light_run(capture, prim, run, lit, error)) break;
        if (!error.empty()) break;
        if (outputs_) {
          outputs_->insert(outputs_->end(), lit.begin(), lit.end());
        } else if (outlined) {
          draw_lit(capture, prim, lit, attribs, error, /*fill_only=*/true);
          if (error.empty()) draw_outline(capture, prim, lit, attribs, error);
        } else {
          draw_lit(capture, prim, lit, attribs, error);
        }
        if (!error.empty()) break;
        gl_.BindVertexArray(vao);
        continue;
      }
      if (flat_unmodelled && !warned_flat) {
        notes.push_back("GLSL 1.20 has no flat varyings: per fragment, GL_FLAT is drawn smooth (GLSL 3.30 and ES 3.00 draw it)");
        warned_flat = true;
      }
      GlslOptions go = options_for(state);
      // Per fragment, a primitive whose vertices have different materials (glMaterial between
      // glBegin and glEnd) takes them from vertex attributes, interpolated.
      go.vertex_materials = runs.size() > 1;
      if (go.vertex_materials && !material_vbo) material_vbo = material_buffer(capture);
      for (int a = GlslAttributes::kMaterial; a <= GlslAttributes::kMaterialShininess; ++a) {
        if (go.vertex_materials) gl_.EnableVertexAttribArray(a);
        else gl_.DisableVertexAttribArray(a);
      }
      const ShadingKey key = make_key(state);
      const GlslProgram& generated = cache_.get(key, go);
      const GLuint program = program_for(generated, false, error);
      if (!error.empty()) break;
      gl_.UseProgram(program);
      GlslUniforms uniforms = make_uniforms(state, key, first.modelview, prim.projection, go);
      if (o_.points_at_centre) uniforms.modelview_projection = glm::mat4(glm::vec4(0), glm::vec4(0), glm::vec4(0), glm::vec4(0, 0, 0, 1));
      upload_uniforms(gl_.uniform_table(), program, generated, uniforms);
      gl_.FrontFace(state.front_face);
      const std::vector<GLuint> tris = o_.context == GlslContext::EglCore ? triangles_for(prim.mode, prim.first, prim.count, state.shade_model == gl::FLAT,
                                                                                        needs_clipping(capture, prim))
                                                                          : std::vector<GLuint>{};
      if (!tris.empty())
        gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(tris.size() * sizeof(GLuint)), tris.data(), GL_STREAM_DRAW);
      rasterise(prim, [&] {
        if (!tris.empty()) gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(tris.size()), GL_UNSIGNED_INT, nullptr);
        else gl_.DrawArrays(o_.points_at_centre ? GL_POINTS : prim.mode, static_cast<GLint>(prim.first), static_cast<GLsizei>(prim.count));
      });
      if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR && error.empty()) {
        char text[64];
        std::snprintf(text, sizeof text, "GL error 0x%04x drawing a primitive of mode %u", e, prim.mode);
        error = text;
      }
    }
    gl_.Finish();
    gl_.DeleteBuffers(1, &vbo);
    gl_.DeleteBuffers(1, &ibo);
    if (material_vbo) gl_.DeleteBuffers(1, &material_vbo);
    gl_.DeleteVertexArrays(1, &vao);
    return error;
  }

  int programs() const { return static_cast<int>(programs_.size() + feedback_programs_.size()); }

 private:
  // Draws (with `draw`) under the primitive's raster state. Polygons whose two faces differ in
  // polygon mode are drawn twice, once per face, each with the other culled.
  // With `fill_only`, faces in GL_LINE or GL_POINT mode are left out (draw_outline draws them).
  template <class Draw>
  void rasterise(const CapturedPrimitive& prim, Draw draw, bool fill_only = false) {
    apply_raster(gl_, prim.raster, o_.width, o_.height);
    const RasterState& r = prim.raster;
    const bool polygon = prim.mode >= GL_TRIANGLES;
    if (fill_only) {
      for (int face = 0; face < 2; ++face) {
        if (culls(r, face == 1) || r.polygon_mode[face] != GL_FILL) continue;
        gl_.Enable(GL_CULL_FACE);
        gl_.CullFace(face == 0 ? GL_BACK : GL_FRONT);
        draw();
      }
      return;
    }
    if (!polygon || r.polygon_mode[0] == r.polygon_mode[1]) {
      if (polygon) gl_.PolygonMode(GL_FRONT_AND_BACK, r.polygon_mode[0]);
      draw();
      gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      return;
    }
    for (int face = 0; face < 2; ++face) {
      if (culls(r, face == 1)) continue;
      gl_.Enable(GL_CULL_FACE);
      gl_.CullFace(face == 0 ? GL_BACK : GL_FRONT);
      gl_.PolygonMode(GL_FRONT_AND_BACK, r.polygon_mode[face]);
      draw();
    }
    gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  // Every captured vertex's front and back materials, bound (in the current vertex array) to
  // the attributes that GlslOptions::vertex_materials programs read; left disabled.
  GLuint material_buffer(const Capture& capture) {
    std::vector<float> data;
    data.reserve(capture.vertices.size() * GlslAttributes::kMaterialFloats);
    for (const CapturedVertex& v : capture.vertices) append_vertex_materials(capture.states[v.state], data);
    GLuint buffer = 0;
    gl_.GenBuffers(1, &buffer);
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    set_material_attributes(gl_.VertexAttribPointer);
    return buffer;
  }

  // Consecutive vertices of a primitive that one program and its uniforms light alike.
  struct Run {
    std::uint32_t first, count;  // within the capture's vertices
  };

  GlslOptions options_for(const LightingState& state) const {
    GlslOptions go;
    go.dialect = o_.dialect;
    go.mode = o_.mode;
    go.debug = o_.debug;
    go.uber = o_.uber;
    go.max_lights = static_cast<int>(state.lights.size());
    return go;
  }

  // glMaterial between glBegin and glEnd gives a primitive's vertices different states.
  std::vector<Run> runs_of(const Capture& capture, const CapturedPrimitive& prim) const {
    std::vector<Run> runs{{prim.first, 1}};
    for (std::uint32_t i = prim.first + 1; i < prim.first + prim.count; ++i) {
      const std::uint32_t s = capture.vertices[i].state, r = capture.vertices[runs.back().first].state;
      if (s == r || lit_alike(capture.states[r], capture.states[s])) ++runs.back().count;
      else runs.push_back({i, 1});
    }
    return runs;
  }

  // Lights the run's vertices with their state's program and appends their colours (front,
  // back, and the secondaries where the program has them), read back by transform feedback.
  bool light_run(const Capture& capture, const CapturedPrimitive& prim, const Run& run, std::vector<ShadeRow>& out,
                 std::string& error) {
    const CapturedVertex& v = capture.vertices[run.first];
    const LightingState& state = capture.states[v.state];
    const GlslOptions go = options_for(state);
    const ShadingKey key = make_key(state);
    const GlslProgram& generated = cache_.get(key, go);
    const GLuint program = program_for(generated, true, error);
    if (!error.empty()) return false;
    gl_.UseProgram(program);
    upload_uniforms(gl_.uniform_table(), program, generated, make_uniforms(state, key, v.modelview, prim.projection, go));
    const bool secondary = has_secondary(generated);
    const size_t floats = secondary ? 14 : 8;  // vec4 front, vec4 back [, vec3, vec3]
    GLuint tfb = 0;
    gl_.GenBuffers(1, &tfb);
    gl_.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, tfb);
    const GLsizeiptr bytes = static_cast<GLsizeiptr>(run.count * floats * sizeof(float));
    gl_.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    gl_.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfb);
    gl_.Enable(GL_RASTERIZER_DISCARD);
    gl_.BeginTransformFeedback(GL_POINTS);
    gl_.DrawArrays(GL_POINTS, static_cast<GLint>(run.first), static_cast<GLsizei>(run.count));
    gl_.EndTransformFeedback();
    gl_.Disable(GL_RASTERIZER_DISCARD);
    std::vector<float> data(run.count * floats);
    gl_.GetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, data.data());
    for (size_t i = 0; i < run.count; ++i) {
      const float* d = &data[i * floats];
      ShadeRow row{glm::dvec4(d[0], d[1], d[2], d[3]), glm::dvec4(d[4], d[5], d[6], d[7]), glm::dvec3(0), glm::dvec3(0), true};
      if (secondary) {
        row.front_secondary = glm::dvec3(d[8], d[9], d[10]);
        row.back_secondary = glm::dvec3(d[11], d[12], d[13]);
      }
      out.push_back(row);
    }
    gl_.DeleteBuffers(1, &tfb);
    return true;
  }

  // Rasterises the primitive with colours lit already: a program that passes them through,
  // chooses the face's colours and sums primary and secondary. GL_FLAT: `flat` varyings in GLSL
  // 3.30; in GLSL 1.20, GL's own colour varyings under glShadeModel, selected per face by
  // GL_VERTEX_PROGRAM_TWO_SIDE (a compatibility context).
  void draw_lit(const Capture& capture, const CapturedPrimitive& prim, const std::vector<ShadeRow>& lit,
                const std::vector<float>& attribs, std::string& error, bool fill_only = false) {
    const LightingState& state = capture.states[capture.vertices[prim.first].state];
    const bool legacy = o_.dialect == GlslDialect::Glsl120, flat = state.shade_model == gl::FLAT;
    const GLuint program = pass_through(legacy, flat && !legacy, error);
    if (!error.empty()) return;
    std::vector<float> data;
    data.reserve(prim.count * 18);
    for (std::uint32_t i = 0; i < prim.count; ++i) {
      const float* p = &attribs[(prim.first + i) * 11];
      const ShadeRow& c = lit[i];
      data.insert(data.end(), {p[0], p[1], p[2], p[3], float(c.front.r), float(c.front.g), float(c.front.b), float(c.front.a),
                               float(c.back.r), float(c.back.g), float(c.back.b), float(c.back.a), float(c.front_secondary.r),
                               float(c.front_secondary.g), float(c.front_secondary.b), float(c.back_secondary.r),
                               float(c.back_secondary.g), float(c.back_secondary.b)});
    }
    GLuint vao = 0, vbo = 0, ibo = 0;
    lit_vertex_buffer(data, vao, vbo);
    gl_.UseProgram(program);
    const glm::mat4 mvp = prim.projection * capture.vertices[prim.first].modelview;
    gl_.UniformMatrix4fv(gl_.GetUniformLocation(program, "ffl_modelview_projection"), 1, GL_FALSE, &mvp[0][0]);
    gl_.FrontFace(state.front_face);
    if (legacy) {
      gl_.Enable(GL_VERTEX_PROGRAM_TWO_SIDE);
      gl_.ShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    }
    const std::vector<GLuint> tris = o_.context == GlslContext::EglCore ? triangles_for(prim.mode, 0, prim.count, flat, needs_clipping(capture, prim))
                                                                    : std::vector<GLuint>{};
    if (!tris.empty()) {
      gl_.GenBuffers(1, &ibo);
      gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
      gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(tris.size() * sizeof(GLuint)), tris.data(), GL_STREAM_DRAW);
    }
    rasterise(prim, [&] {
      if (!tris.empty()) gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(tris.size()), GL_UNSIGNED_INT, nullptr);
      else gl_.DrawArrays(prim.mode, 0, static_cast<GLsizei>(prim.count));
    }, fill_only);
    if (!tris.empty()) gl_.DeleteBuffers(1, &ibo);
    if (legacy) {
      gl_.ShadeModel(GL_SMOOTH);
      gl_.Disable(GL_VERTEX_PROGRAM_TWO_SIDE);
    }
    gl_.DeleteBuffers(1, &vbo);
    gl_.DeleteVertexArrays(1, &vao);
  }

  // The faces of a quad or polygon primitive that are in GL_LINE or GL_POINT mode, drawn as GL
  // draws them: each polygon's edges as lines, or its corners as points, in its face's colours
  // (the provoking vertex's for GL_FLAT). A polygon's face is the sign of its area in window
  // space (GL 2.1 section 3.5.1) under the primitive's first vertex's transform.
  void draw_outline(const Capture& capture, const CapturedPrimitive& prim, const std::vector<ShadeRow>& lit,
                    const std::vector<float>& attribs, std::string& error) {
    const LightingState& state = capture.states[capture.vertices[prim.first].state];
    const bool flat = state.shade_model == gl::FLAT;
    const glm::mat4 mvp = prim.projection * capture.vertices[prim.first].modelview;
    std::vector<float> lines, points;
    for (const PolygonOutline& polygon : polygons_of(prim.mode, prim.count)) {
      double area = 0;
      std::vector<glm::vec2> window;
      for (GLuint k : polygon.corners) {
        const glm::vec4 clip = mvp * capture.vertices[prim.first + k].position;
        window.push_back(glm::vec2(clip) / clip.w);
      }
      for (std::size_t k = 0; k < window.size(); ++k) {
        const glm::vec2 a = window[k], b = window[(k + 1) % window.size()];
        area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
      }
      const bool front = (area > 0) == (state.front_face == gl::CCW);
      const int face = front ? 0 : 1;
      const GLenum mode = prim.raster.polygon_mode[face];
      if (mode == GL_FILL || culls(prim.raster, !front)) continue;
      auto put = [&](std::vector<float>& out, GLuint k) {
        const float* p = &attribs[(prim.first + k) * 11];
        const ShadeRow& c = lit[flat ? polygon.provoking : k];
        const glm::dvec4 colour = front ? c.front : c.back;
        const glm::dvec3 secondary = front ? c.front_secondary : c.back_secondary;
        // Lines and points are always front facing: the face's colours go in the front slots.
        out.insert(out.end(), {p[0], p[1], p[2], p[3], float(colour.r), float(colour.g), float(colour.b), float(colour.a),
                               float(colour.r), float(colour.g), float(colour.b), float(colour.a), float(secondary.r),
                               float(secondary.g), float(secondary.b), float(secondary.r), float(secondary.g), float(secondary.b)});
      };
      for (std::size_t k = 0; k < polygon.corners.size(); ++k) {
        if (mode == GL_POINT) {
          put(points, polygon.corners[k]);
        } else {
          put(lines, polygon.corners[k]);
          put(lines, polygon.corners[(k + 1) % polygon.corners.size()]);
        }
      }
    }
    const GLuint program = pass_through(false, false, error);
    if (!error.empty()) return;
    gl_.UseProgram(program);
    gl_.UniformMatrix4fv(gl_.GetUniformLocation(program, "ffl_modelview_projection"), 1, GL_FALSE, &mvp[0][0]);
    apply_raster(gl_, prim.raster, o_.width, o_.height);
    gl_.Disable(GL_CULL_FACE);
    for (const auto& [data, mode] : {std::pair{&lines, GLenum(GL_LINES)}, std::pair{&points, GLenum(GL_POINTS)}}) {
      if (data->empty()) continue;
      GLuint vao = 0, vbo = 0;
      lit_vertex_buffer(*data, vao, vbo);
      gl_.DrawArrays(mode, 0, static_cast<GLsizei>(data->size() / 18));
      gl_.DeleteBuffers(1, &vbo);
      gl_.DeleteVertexArrays(1, &vao);
    }
  }

  // A vertex array and buffer of lit vertices for the pass-through programs, bound: per vertex 18
  // floats, position, front and back colours, front and back secondary colours.
  void lit_vertex_buffer(const std::vector<float>& data, GLuint& vao, GLuint& vbo) {
    gl_.GenVertexArrays(1, &vao);
    gl_.BindVertexArray(vao);
    gl_.GenBuffers(1, &vbo);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    const GLsizei stride = 18 * sizeof(float);
    const std::pair<int, int> layout[] = {{0, 4}, {4, 4}, {8, 4}, {12, 3}, {15, 3}};  // offset, size
    for (GLuint a = 0; a < 5; ++a) {
      gl_.VertexAttribPointer(a, layout[a].second, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(static_cast<std::uintptr_t>(layout[a].first * sizeof(float))));
      gl_.EnableVertexAttribArray(a);
    }
  }

  // The pass-through programs of draw_lit, built once each.
  GLuint pass_through(bool legacy, bool flat, std::string& error) {
    GLuint& program = pass_through_[legacy ? 2 : flat ? 1 : 0];
    if (program) return program;
    const GlslProgram source = lit_pass_through({legacy ? GlslDialect::Glsl120 : GlslDialect::Glsl330, flat, false, false});
    program = build_program(gl_, source, false, error);
    for (GLuint a = 0; a < 5; ++a) gl_.BindAttribLocation(program, a, kLitPassThroughAttributes[a]);
    gl_.LinkProgram(program);  // again, with the locations bound
    return program;
  }

  GLuint program_for(const GlslProgram& generated, bool feedback, std::string& error) {
    auto& programs = feedback ? feedback_programs_ : programs_;
    auto it = programs.find(&generated);
    if (it != programs.end()) return it->second;
    return programs[&generated] = build_program(gl_, generated, feedback, error);
  }

  GlFunctions& gl_;
  GlslRenderOptions o_;
  std::vector<ShadeRow>* outputs_;
  GlslCache cache_;
  std::map<const GlslProgram*, GLuint> programs_, feedback_programs_;  // cache_ entries never move
  GLuint pass_through_[3] = {0, 0, 0};
};

void prepare_framebuffer(const GlFunctions& gl, int width, int height, const glm::vec4& background = glm::vec4(0.0f)) {
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(background.r, background.g, background.b, background.a);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::string renderer_of(const GlFunctions& gl) {
  const auto* r = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  return std::string(r ? r : "?") + " | " + (v ? v : "?");
}

}  // namespace

RenderResult render_fixed_function(const Script& script, int width, int height) {
  RenderResult out;
  OsmesaContext context(width, height);
  if (!context.ok()) {
    out.error = error_at(script.file, "could not create an OSMesa context");
    return out;
  }
  out.renderer = context.renderer();
  context.begin_frame();
  FixedFunctionDrawer drawer(width, height);
  ReplayResult replayed = replay(script, drawer);
  out.warnings = std::move(replayed.warnings);
  out.error = std::move(replayed.error);
  out.image = {width, height, context.clamped_pixels()};
  return out;
}

namespace {

// Replays the script into ffl's Context and records what it draws. False (with out.error) on
// an error.
bool capture_script(const Script& script, Capture& capture, RenderResult& out) {
  Context ctx;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  ReplayResult replayed = replay(script, ctx);
  out.warnings = std::move(replayed.warnings);
  if (replayed.error) out.error = std::move(replayed.error);
  return !out.error;
}

// Makes a GLSL-capable context current and runs `work(gl, read_back)` in it; returns an error
// message, or empty.
template <class Work>
std::string in_glsl_context(const GlslRenderOptions& o, std::string& renderer, Work work) {
  if (o.context == GlslContext::EglCore && o.dialect != GlslDialect::Glsl330)
    return "the EGL core-profile context runs GLSL 3.30 only";
  GlFunctions gl{};
  if (o.context == GlslContext::Osmesa) {
    OsmesaContext context(o.width, o.height);
    if (!context.ok()) return "could not create an OSMesa context";
    const std::string missing = gl.load([](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); });
    if (!missing.empty()) return "OSMesa has no " + missing;
    renderer = renderer_of(gl);
    return work(gl, [&] { return context.pixels(); });
  }
  EglTarget target(o.width, o.height, gl);
  if (!target.error().empty()) return target.error();
  renderer = renderer_of(gl);
  return work(gl, [&] { return target.read(); });
}

void add_notes(const std::string& file, const std::vector<std::string>& notes, RenderResult& out) {
  for (const std::string& n : notes) out.warnings.push_back({Diagnostic::Severity::Note, file, {0, 0}, false, n});
}

}  // namespace

RenderResult render_capture_glsl(const Capture& capture, const GlslRenderOptions& o, const std::string& file) {
  RenderResult out;
  std::vector<std::string> notes;
  const std::string error = in_glsl_context(o, out.renderer, [&](GlFunctions& gl, auto read_back) {
    prepare_framebuffer(gl, o.width, o.height, capture.background.value_or(glm::vec4(0.0f)));
    GlslDrawer drawer(gl, o);
    const std::string e = drawer.draw(capture, notes);
    out.programs = drawer.programs();
    out.image = {o.width, o.height, read_back()};
    return e;
  });
  add_notes(file, notes, out);
  if (!error.empty()) out.error = error_at(file, error);
  return out;
}

RenderResult render_glsl(const Script& script, const GlslRenderOptions& o) {
  RenderResult out;
  Capture capture;
  if (!capture_script(script, capture, out)) return out;
  RenderResult drawn = render_capture_glsl(capture, o, script.file);
  drawn.warnings.insert(drawn.warnings.begin(), out.warnings.begin(), out.warnings.end());
  return drawn;
}

RenderResult render_capture_cpu(const Capture& capture, int width, int height, const std::string& file) {
  RenderResult out;
  OsmesaContext context(width, height);
  if (!context.ok()) {
    out.error = error_at(file, "could not create an OSMesa context");
    return out;
  }
  out.renderer = "ffl CPU reference (float), drawn by " + context.renderer();
  std::vector<LitColors<float>> lit;
  lit.reserve(capture.vertices.size());
  for (const CapturedVertex& v : capture.vertices)
    lit.push_back(light_vertex(capture.states[v.state], VertexInput<float>{v.position, v.normal, v.color, v.modelview}));
  context.begin_frame(capture.background.value_or(glm::vec4(0.0f)));
  glEnable(GL_COLOR_SUM);  // lit colours are given; GL only sums primary and secondary
  // OSMesa's own entry points, under the names apply_raster calls.
  struct {
    decltype(&glEnable) Enable = glEnable;
    decltype(&glDisable) Disable = glDisable;
    decltype(&glDepthFunc) DepthFunc = glDepthFunc;
    decltype(&glDepthMask) DepthMask = glDepthMask;
    decltype(&glScissor) Scissor = glScissor;
    decltype(&glViewport) Viewport = glViewport;
    decltype(&glCullFace) CullFace = glCullFace;
    decltype(&glPointSize) PointSize = glPointSize;
    decltype(&glLineWidth) LineWidth = glLineWidth;
    decltype(&glPolygonOffset) PolygonOffset = glPolygonOffset;
    decltype(&glGetError) GetError = glGetError;
    decltype(&glClearDepth) ClearDepth = glClearDepth;
    decltype(&glClear) Clear = glClear;
  } const osmesa;
  for (const CapturedPrimitive& prim : capture.primitives) {
    clear_depth_before(osmesa, prim, width, height);
    if (prim.count == 0) continue;
    const CapturedVertex& first = capture.vertices[prim.first];
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(prim.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(first.modelview));
    glFrontFace(capture.states[first.state].front_face);
    glShadeModel(capture.states[first.state].shade_model);  // GL picks the provoking vertex's colours
    apply_raster(osmesa, prim.raster, width, height);
    // Front faces get the front colours, back faces the back colours: one pass each, each with
    // its face's polygon mode, and none for a face the program culls.
    const bool polygon = prim.mode >= GL_TRIANGLES;
    for (bool back : {false, true}) {
      if (!polygon && back) break;  // points and lines have no face: front colours, once
      if (polygon) {
        if (culls(prim.raster, back)) continue;
        glEnable(GL_CULL_FACE);
        glCullFace(back ? GL_FRONT : GL_BACK);
        glPolygonMode(GL_FRONT_AND_BACK, prim.raster.polygon_mode[back ? 1 : 0]);
      }
      glBegin(prim.mode);
      for (std::uint32_t k = 0; k < prim.count; ++k) {
        const LitColors<float>& c = lit[prim.first + k];
        const glm::vec4& primary = back ? c.back_primary : c.front_primary;
        const glm::vec3& secondary = back ? c.back_secondary : c.front_secondary;
        glColor4fv(glm::value_ptr(primary));
        glSecondaryColor3fv(glm::value_ptr(secondary));
        glVertex4fv(glm::value_ptr(capture.vertices[prim.first + k].position));
      }
      glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  out.image = {width, height, context.clamped_pixels()};
  return out;
}

RenderResult render_cpu(const Script& script, int width, int height) {
  RenderResult out;
  Capture capture;
  if (!capture_script(script, capture, out)) return out;
  RenderResult drawn = render_capture_cpu(capture, width, height, script.file);
  drawn.warnings.insert(drawn.warnings.begin(), out.warnings.begin(), out.warnings.end());
  return drawn;
}

namespace {

// Captures the script, then runs `work(capture, rows, notes)` in a GLSL context made from
// `options`; the replay's warnings and any error, with the notes, come back in the run.
template <class Work>
ShadeRun shade_in_glsl_context(const Script& script, const GlslRenderOptions& options, Work work) {
  RenderResult out;
  Capture capture;
  ShadeRun run;
  if (capture_script(script, capture, out)) {
    std::vector<std::string> notes;
    const std::string error = in_glsl_context(options, out.renderer, [&](GlFunctions& gl, auto read_back) {
      return work(gl, read_back, capture, run.rows, notes);
    });
    add_notes(script.file, notes, out);
    if (!error.empty()) out.error = error_at(script.file, error);
  }
  run.warnings = std::move(out.warnings);
  run.error = std::move(out.error);
  return run;
}

}  // namespace

ShadeRun shade_glsl(const Script& script, const GlslRenderOptions& o) {
  GlslRenderOptions per_vertex = o;
  per_vertex.mode = LightingMode::PerVertex;
  per_vertex.width = per_vertex.height = 1;
  return shade_in_glsl_context(script, per_vertex,
                               [&](GlFunctions& gl, auto, const Capture& capture, std::vector<ShadeRow>& rows,
                                   std::vector<std::string>& notes) {
                                 GlslDrawer drawer(gl, per_vertex, &rows);
                                 return drawer.draw(capture, notes);
                               });
}

ShadeRun shade_glsl_per_fragment(const Script& script, const GlslRenderOptions& o) {
  GlslRenderOptions one = o;
  one.mode = LightingMode::PerFragment;
  one.width = one.height = 1;
  one.points_at_centre = true;
  return shade_in_glsl_context(
      script, one,
      [&](GlFunctions& gl, auto read_back, const Capture& capture, std::vector<ShadeRow>& rows,
          std::vector<std::string>& notes) {
        GlslDrawer drawer(gl, one);  // one drawer: each key's program is compiled once
        for (const CapturedVertex& v : capture.vertices) {
          Capture point{capture.states, {v}, {capture.primitives[v.primitive]}, std::nullopt};
          point.vertices[0].primitive = 0;
          point.primitives[0].first = 0;
          point.primitives[0].count = 1;
          prepare_framebuffer(gl, 1, 1);
          const std::string e = drawer.draw(point, notes);
          if (!e.empty()) return e;
          const std::vector<float> px = read_back();
          const glm::dvec4 c = px[3] > 0 ? glm::dvec4(px[0], px[1], px[2], px[3]) : glm::dvec4(NAN);
          rows.push_back({c, c, glm::dvec3(0), glm::dvec3(0), false});
        }
        return std::string();
      });
}

namespace {

// One buffer of `count` vertices' positions (xyz), normals and optional RGBA colours, as
// separate arrays, bound to the generated programs' attributes in a new vertex array (`vao`).
GLuint attribute_buffer(GlFunctions& gl, std::size_t count, const float* positions, const float* normals,
                        const float* colors, GLuint& vao) {
  GLuint vbo = 0;
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, &vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  std::vector<float> data(positions, positions + 3 * count);
  data.insert(data.end(), normals, normals + 3 * count);
  if (colors) data.insert(data.end(), colors, colors + 4 * count);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  gl.VertexAttribPointer(GlslAttributes::kPosition, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl.VertexAttribPointer(GlslAttributes::kNormal, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<void*>(count * 3 * sizeof(float)));
  gl.EnableVertexAttribArray(GlslAttributes::kPosition);
  gl.EnableVertexAttribArray(GlslAttributes::kNormal);
  if (colors) {
    gl.VertexAttribPointer(GlslAttributes::kColor, 4, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<void*>(count * 6 * sizeof(float)));
    gl.EnableVertexAttribArray(GlslAttributes::kColor);
  }
  return vbo;
}

}  // namespace

GlslThroughput glsl_throughput(LightingMode mode, const LightingState& state, const glm::mat4& modelview,
                               std::size_t count, const float* positions, const float* normals, const float* colors,
                               int repetitions, int size) {
  GlslThroughput result;
  setenv("LP_NUM_THREADS", "1", 0);  // as for OSMesa's fixed function: one core
  GlslRenderOptions o;
  o.mode = mode;
  o.width = o.height = mode == LightingMode::PerFragment ? size : 1;
  std::string renderer;
  result.error = in_glsl_context(o, renderer, [&](GlFunctions& gl, auto) -> std::string {
    GlFunctions::current = &gl;
    GlslOptions go;
    go.dialect = o.dialect;
    go.mode = mode;
    go.max_lights = static_cast<int>(state.lights.size());
    const ShadingKey key = make_key(state);
    const GlslProgram generated = generate_glsl(key, go);
    std::string error;
    const GLuint program = build_program(gl, generated, false, error);
    if (!error.empty()) return error;
    gl.UseProgram(program);
    GlslUniforms uniforms = make_uniforms(state, key, modelview, glm::mat4(1), go);

    // Attributes as separate arrays in one buffer: positions (w = 1), normals, colours.
    std::vector<float> quad;
    std::size_t n = count;
    const float* p = positions;
    const float* nrm = normals;
    const float* col = colors;
    std::vector<float> quad_normals, quad_colors;
    if (mode == LightingMode::PerFragment) {
      // Two triangles over the viewport: xy is clip space (the projection is replaced, z = 0),
      // the lighting sees the state's modelview as usual.
      const int corner[6] = {0, 1, 2, 0, 2, 3};
      const float xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int k : corner) {
        quad.insert(quad.end(), {xy[k][0], xy[k][1], 0.0f});
        quad_normals.insert(quad_normals.end(), normals + 3 * k, normals + 3 * k + 3);
        if (colors) quad_colors.insert(quad_colors.end(), colors + 4 * k, colors + 4 * k + 4);
      }
      n = 6;
      p = quad.data();
      nrm = quad_normals.data();
      col = colors ? quad_colors.data() : nullptr;
      uniforms.modelview_projection = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0), glm::vec4(0, 0, 0, 1));
    }
    upload_uniforms(gl.uniform_table(), program, generated, uniforms);
    GLuint vao = 0;
    const GLuint vbo = attribute_buffer(gl, n, p, nrm, col, vao);
    auto draw = [&] {
      gl.DrawArrays(mode == LightingMode::PerVertex ? GL_POINTS : GL_TRIANGLES, 0, static_cast<GLsizei>(n));
      gl.Finish();
    };
    if (mode == LightingMode::PerVertex) gl.Enable(GL_RASTERIZER_DISCARD);
    else gl.Viewport(0, 0, size, size);
    draw();  // compiles the shaders' machine code outside the timing
    const double best = best_seconds_of(repetitions, draw);
    if (gl.GetError() != GL_NO_ERROR) error = "GL error while drawing";
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.DeleteBuffers(1, &vbo);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteProgram(program);
    result.best_seconds = best;
    result.items = mode == LightingMode::PerVertex ? count : static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    return error;
  });
  return result;
}

DrawsTiming glsl_draws_throughput(const std::vector<LightingState>& states, const glm::mat4& modelview,
                                  const std::vector<Draw>& draws, std::size_t count, const float* positions,
                                  const float* normals, const float* colors, int repetitions, bool uber) {
  DrawsTiming result;
  setenv("LP_NUM_THREADS", "1", 0);
  GlslRenderOptions o;
  o.width = o.height = 1;
  std::string renderer;
  result.error = in_glsl_context(o, renderer, [&](GlFunctions& gl, auto) -> std::string {
    GlFunctions::current = &gl;
    GlslOptions go;
    go.dialect = o.dialect;
    go.mode = LightingMode::PerVertex;
    go.uber = uber;
    // The uber program is sized for the most lights any state has, so that one program serves
    // every key.
    std::size_t most_lights = 1;
    for (const LightingState& state : states) most_lights = std::max(most_lights, state.lights.size());
    auto options_for = [&](const LightingState& state) {
      go.max_lights = static_cast<int>(uber ? most_lights : state.lights.size());
      return go;
    };
    struct Built {
      GlslProgram generated;
      GLuint program = 0;
    };
    std::map<std::string, Built> by_source;  // the uber program's source is the same for every key
    std::map<std::vector<std::uint64_t>, const Built*> programs;  // by key
    std::string error;
    // The first frame: every key's program generated, compiled and linked, then every draw made
    // once, which is when llvmpipe generates the programs' machine code.
    const auto t0 = std::chrono::steady_clock::now();
    for (const LightingState& state : states) {
      const ShadingKey key = make_key(state);
      const Built*& found = programs[key.words()];
      if (found) continue;
      GlslProgram generated = generate_glsl(key, options_for(state));
      Built& b = by_source[generated.vertex + generated.fragment];
      if (!b.program) {
        b.generated = std::move(generated);
        b.program = build_program(gl, b.generated, false, error);
        if (!error.empty()) return error;
      }
      found = &b;
    }
    GLuint vao = 0;
    const GLuint vbo = attribute_buffer(gl, count, positions, normals, colors, vao);
    gl.Enable(GL_RASTERIZER_DISCARD);
    // Per draw: the key, its program (a switch where it differs from the last), the uniforms.
    auto frame = [&] {
      GLuint bound = 0;
      for (std::size_t i = 0; i < draws.size(); ++i) {
        const LightingState& state = states[i];
        const ShadingKey key = make_key(state);
        const Built& b = *programs.find(key.words())->second;
        if (b.program != bound) gl.UseProgram(bound = b.program);
        upload_uniforms(gl.uniform_table(), b.program, b.generated, make_uniforms(state, key, modelview, glm::mat4(1), options_for(state)));
        gl.DrawArrays(GL_POINTS, static_cast<GLint>(draws[i].first), static_cast<GLsizei>(draws[i].count));
      }
      gl.Finish();
    };
    frame();
    result.compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.programs = static_cast<int>(by_source.size());
    result.best_seconds = best_seconds_of(repetitions, frame);
    if (gl.GetError() != GL_NO_ERROR) error = "GL error while drawing";
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.DeleteBuffers(1, &vbo);
    gl.DeleteVertexArrays(1, &vao);
    for (auto& [source, b] : by_source) gl.DeleteProgram(b.program);
    return error;
  });
  return result;
}

PrecompileResult precompile_glsl(const Script& script, const GlslRenderOptions& o) {
  PrecompileResult result;
  Capture capture;
  RenderResult replayed;
  const bool captured = capture_script(script, capture, replayed);
  result.warnings = std::move(replayed.warnings);
  if (!captured) {
    result.error = std::move(replayed.error);
    return result;
  }
  // The programs the GLSL back end lights the draws with, in the order first drawn: per vertex,
  // one for each vertex's key; per fragment, one for each primitive's first vertex, in its
  // vertex-material variant where glMaterial changed inside the primitive.
  GlslCache cache;
  std::map<std::string, std::size_t> by_source;  // the uber program is one for every key
  std::map<std::pair<std::uint32_t, bool>, std::size_t> by_state;  // (captured state, vertex materials)
  auto use = [&](std::uint32_t state_index, bool vertex_materials, std::size_t vertices) {
    auto [known, first_use] = by_state.emplace(std::pair{state_index, vertex_materials}, 0);
    if (first_use) {
      const LightingState& state = capture.states[state_index];
      GlslOptions go;
      go.dialect = o.dialect;
      go.mode = o.mode;
      go.uber = o.uber;
      go.max_lights = static_cast<int>(state.lights.size());
      go.vertex_materials = vertex_materials;
      const ShadingKey key = make_key(state);
      const GlslProgram& generated = cache.get(key, go);
      auto [it, added] = by_source.emplace(generated.vertex + generated.fragment, result.programs.size());
      if (added) result.programs.push_back({key, go, generated, state});
      known->second = it->second;
    }
    result.programs[known->second].vertices += vertices;
  };
  for (const CapturedPrimitive& prim : capture.primitives) {
    if (prim.count == 0) continue;
    const std::uint32_t first_state = capture.vertices[prim.first].state;
    if (o.mode == LightingMode::PerFragment) {
      bool several = false;
      for (std::uint32_t i = prim.first; i < prim.first + prim.count && !several; ++i) {
        const std::uint32_t s = capture.vertices[i].state;
        several = s != first_state && !lit_alike(capture.states[first_state], capture.states[s]);
      }
      use(first_state, several, prim.count);
    } else {
      for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i) use(capture.vertices[i].state, false, 1);
    }
  }
  if (o.dialect == GlslDialect::Es300) return result;  // generated only: there is no ES context here

  GlslRenderOptions target = o;
  target.width = target.height = 1;
  const std::string error = in_glsl_context(target, result.renderer, [&](GlFunctions& gl, auto) -> std::string {
    GlFunctions::current = &gl;
    // One vertex at the centre of the 1x1 target, drawn as a point with each program: the first
    // draw is when llvmpipe generates a program's machine code.
    const float position[3] = {0, 0, 0}, normal[3] = {0, 0, 1};
    GLuint vao = 0;
    const GLuint vbo = attribute_buffer(gl, 1, position, normal, nullptr, vao);
    std::string failure;
    for (PrecompiledProgram& p : result.programs) {
      const auto t0 = std::chrono::steady_clock::now();
      const GLuint program = build_program(gl, p.generated, false, failure);
      gl.Finish();
      const auto t1 = std::chrono::steady_clock::now();
      if (failure.empty()) {
        gl.UseProgram(program);
        upload_uniforms(gl.uniform_table(), program, p.generated, make_uniforms(p.state, p.key, glm::mat4(1), glm::mat4(1), p.options));
        gl.DrawArrays(GL_POINTS, 0, 1);
        gl.Finish();
      }
      const auto t2 = std::chrono::steady_clock::now();
      p.compile_seconds = std::chrono::duration<double>(t1 - t0).count();
      p.first_draw_seconds = std::chrono::duration<double>(t2 - t1).count();
      gl.DeleteProgram(program);
      if (!failure.empty()) return "program " + std::to_string(&p - result.programs.data() + 1) + ": " + failure;
    }
    if (gl.GetError() != GL_NO_ERROR) failure = "GL error while drawing";
    gl.DeleteBuffers(1, &vbo);
    gl.DeleteVertexArrays(1, &vao);
    return failure;
  });
  if (!error.empty()) result.error = error_at(script.file, error);
  result.compiled = !result.error;
  return result;
}

ImageDiff diff_images(const Image& a, const Image& b) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height) return d;
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * a.width + x) * 4;
      const bool ca = a.rgba[i + 3] > 0, cb = b.rgba[i + 3] > 0;
      if (ca != cb) { ++d.coverage_mismatch; continue; }
      if (!ca) continue;
      ++d.pixels;
      double m = 0;
      for (int c = 0; c < 4; ++c) {
        const double e = std::abs(double(a.rgba[i + c]) - double(b.rgba[i + c]));
        m = std::isnan(e) ? INFINITY : std::max(m, e);
        sum += std::isnan(e) ? 0 : e;
      }
      if (m > d.max_abs) { d.max_abs = m; d.worst_x = x; d.worst_y = y; }
      if (m > 1.0001 / 255) ++d.pixels_over_1_level;  // a ten-thousandth of a level for rounding to 8 bits
    }
  d.mean_abs = d.pixels ? sum / (4.0 * d.pixels) : 0;
  return d;
}

Image diff_heatmap(const Image& a, const Image& b, double full_scale) {
  Image h{a.width, a.height, std::vector<float>(a.rgba.size(), 0.0f)};
  for (size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4) {
    double m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(double(a.rgba[i + c]) - double(b.rgba[i + c])));
    const float t = static_cast<float>(std::min(1.0, m / full_scale));
    // black -> red -> yellow -> white as the difference grows
    h.rgba[i] = std::min(1.0f, 3 * t);
    h.rgba[i + 1] = std::clamp(3 * t - 1, 0.0f, 1.0f);
    h.rgba[i + 2] = std::clamp(3 * t - 2, 0.0f, 1.0f);
    h.rgba[i + 3] = 1;
  }
  return h;
}

std::string write_png(const Image& image, const std::string& path) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return "cannot write " + path;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    std::remove(tmp.c_str());
    return "libpng failed writing " + path;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<png_byte> row(static_cast<size_t>(image.width) * 4);
  for (int y = image.height - 1; y >= 0; --y) {
    for (int x = 0; x < image.width * 4; ++x) {
      const float v = image.rgba[static_cast<size_t>(y) * image.width * 4 + x];
      row[x] = static_cast<png_byte>(std::lround(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f));
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) {
    std::remove(tmp.c_str());
    return "cannot write " + path;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return ec ? "cannot rename " + tmp + ": " + ec.message() : "";
}

std::string read_png(const std::string& path, Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return "cannot read " + path + ": " + png.message;
  png.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> bytes(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, bytes.data(), 0, nullptr)) {
    png_image_free(&png);
    return "cannot decode " + path + ": " + png.message;
  }
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(bytes.size());
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)  // PNG rows run top to bottom
    for (size_t x = 0; x < row; ++x)
      image.rgba[static_cast<size_t>(image.height - 1 - y) * row + x] = bytes[static_cast<size_t>(y) * row + x] / 255.0f;
  return {};
}

}  // namespace ffl
