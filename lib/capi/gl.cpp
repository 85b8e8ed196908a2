// The C drop-in API (include/ffl/gl.h): each ffl* call forwards to the current thread's
// ffl::Context, converting GL's other argument types the way GL does (table 2.9 for integer
// normals and colours, transposes for the *TransposeMatrix calls).
#include "ffl/gl.h"

#include "capi/capi_context.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <new>
#include <set>
#include <string>

#include <glm/glm.hpp>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/cpu.h"
#include "ffl/display_lists.h"
#include "ffl/evaluators.h"
#include "ffl/glu.h"
#include "ffl/version.h"

struct FflContext {
  FflContext(int max_lights, ffl::CapiFrontEnd front_end)
      : context(ffl::ContextLimits{.max_lights = max_lights}),
        wrapper(front_end.wrap ? front_end.wrap(context) : nullptr),
        gl(wrapper ? *wrapper : static_cast<ffl::GlApi&>(context)),
        listener(capture) {
    context.set_vertex_listener(front_end.listener ? front_end.listener : &listener);
  }
  ffl::Context context;
  std::unique_ptr<ffl::GlApi> wrapper;  // a front end's, between the lists and the context
  ffl::DisplayListApi gl;  // every GL call goes through here, so any can be compiled into a list
  ffl::Capture capture;
  ffl::CaptureListener listener;
  std::set<std::string> accepted;  // the accepted, unmodelled calls made, by GL name
  std::string accepted_text;
  GLuint next_texture = 1;
};

namespace {

thread_local FflContext* g_current = nullptr;

// Runs `f` on the current context's GL calls (through its display lists); without one, does
// nothing.
template <class F>
void with_gl(F f) {
  if (g_current) f(g_current->gl);
}
// The same for the queries, which GL never compiles into a list.
template <class F>
void with_context(F f) {
  if (g_current) f(g_current->context);
}
// The same for queries: without a context the answer is `none`.
template <class F, class R>
R query(F f, R none) {
  return g_current ? f(g_current->context) : none;
}

// A pointer GL would read: null is GL_INVALID_VALUE here, where GL would crash.
template <class T>
bool readable(ffl::DisplayListApi& c, const T* p) {
  if (!p) c.record_error(ffl::gl::INVALID_VALUE);
  return p != nullptr;
}

// GLUT tessellation counts, bounded as in call scripts so that no call can exhaust memory.
bool tessellation_ok(ffl::DisplayListApi& c, GLint a, GLint b) {
  const bool ok = a >= 0 && b >= 0 && a <= 4096 && b <= 4096;
  if (!ok) c.record_error(ffl::gl::INVALID_VALUE);
  return ok;
}
template <class Draw>
void glut_round(GLint a, GLint b, Draw draw) {
  with_gl([&](ffl::DisplayListApi& c) { if (tessellation_ok(c, a, b)) draw(c); });
}
// The sponge holds 4^levels tetrahedra: levels past 8 (65,536 of them) are GL_INVALID_VALUE here.
void glut_sponge(int levels, const GLdouble* offset, GLdouble scale, bool wire) {
  with_gl([&](ffl::DisplayListApi& c) {
    if (!readable(c, offset)) return;
    if (levels > 8) return c.record_error(ffl::gl::INVALID_VALUE);
    ffl::glut_sierpinski_sponge(c, wire, levels, offset, scale);
  });
}

// A glMap*d's control points as floats, in their own layout; empty where GL rejects the layout
// (the float call then raises its error) or for null points.
std::vector<GLfloat> map_floats(GLenum target, int dimensions, GLint ustride, GLint uorder, GLint vstride, GLint vorder,
                                const GLdouble* points) {
  const int k = ffl::Evaluators::layout_ok(target, dimensions, ustride, uorder, vstride, vorder);
  if (!points || k == 0) return {};
  std::vector<GLfloat> out(static_cast<size_t>(ffl::Evaluators::floats_read(target, ustride, uorder, vstride, vorder)), 0.0f);
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c) {
        const size_t at = static_cast<size_t>(i) * ustride + static_cast<size_t>(j) * vstride + c;
        out[at] = static_cast<GLfloat>(points[at]);
      }
  return out;
}

template <class T>
void load_transposed(ffl::DisplayListApi& c, const T* m, bool multiply) {
  if (!readable(c, m)) return;
  glm::dmat4 t;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) t[k][r] = static_cast<double>(m[r * 4 + k]);
  if (multiply) c.MultMatrixd(&t[0][0]);
  else c.LoadMatrixd(&t[0][0]);
}

float ub(GLubyte c) { return static_cast<float>(c / 255.0); }

// An accepted call that ffl does not model: remembered by name for fflAcceptedCalls.
void accepted(const char* gl_name) {
  if (!g_current || !g_current->accepted.insert(gl_name).second) return;
  g_current->accepted_text.clear();
  for (const std::string& name : g_current->accepted)
    g_current->accepted_text += (g_current->accepted_text.empty() ? "" : " ") + name;
}

}  // namespace

namespace ffl {
const Capture* current_capture() { return g_current ? &g_current->capture : nullptr; }
FflContext* create_capi_context(int max_lights, CapiFrontEnd front_end) {
  return new FflContext(max_lights > 0 ? max_lights : kDefaultMaxLights, std::move(front_end));
}
Context& capi_context(FflContext* context) { return context->context; }
DisplayListApi& capi_lists(FflContext* context) { return context->gl; }
}  // namespace ffl

namespace {
using ffl::signed_to_float;
// GL 2.1 table 2.9: an unsigned integer colour component c maps to c / (2^bits - 1).
float unsigned_to_float(double c, int bits) { return static_cast<float>(c / (std::ldexp(1.0, bits) - 1.0)); }
template <class T>
bool readable_v(const T* p) {
  bool ok = false;
  with_gl([&](ffl::DisplayListApi& c) { ok = readable(c, p); });
  return ok;
}
// glRect: GL 2.1 section 2.10's polygon of the four corners, in a list as in immediate mode.
// Between glBegin and glEnd it is GL_INVALID_OPERATION, and draws nothing.
void rect(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  with_gl([&](ffl::DisplayListApi& c) {
    if (!c.compiling() && g_current->context.inside_begin_end()) return c.record_error(ffl::gl::INVALID_OPERATION);
    c.Begin(ffl::gl::POLYGON);
    c.Vertex4f(x1, y1, 0, 1);
    c.Vertex4f(x2, y1, 0, 1);
    c.Vertex4f(x2, y2, 0, 1);
    c.Vertex4f(x1, y2, 0, 1);
    c.End();
  });
}
}  // namespace

extern "C" {

FflContext* fflCreateContext(int max_lights) { return ffl::create_capi_context(max_lights, {}); }
void fflDestroyContext(FflContext* context) {
  if (g_current == context) g_current = nullptr;
  delete context;
}
void fflMakeCurrent(FflContext* context) { g_current = context; }
FflContext* fflGetCurrentContext(void) { return g_current; }

size_t fflCapturedVertexCount(void) { return g_current ? g_current->capture.vertices.size() : 0; }
void fflClearCapture(void) {
  if (!g_current) return;
  // Between glBegin and glEnd the open primitive would lose its record: refused, as GL would.
  if (g_current->context.inside_begin_end()) return g_current->context.record_error(ffl::gl::INVALID_OPERATION);
  g_current->capture = {};  // the listener sees an empty state list and snapshots afresh
}

size_t fflLightCaptured(GLfloat* front, GLfloat* back, GLfloat* front_secondary, GLfloat* back_secondary, size_t count) {
  if (!g_current) return 0;
  const ffl::Capture& cap = g_current->capture;
  const size_t n = std::min(count, cap.vertices.size());
  auto put = [](GLfloat* out, size_t i, const glm::vec4& c) {
    if (out) std::copy(&c[0], &c[0] + 4, out + 4 * i);
  };
  for (size_t i = 0; i < n; ++i) {
    const ffl::CapturedVertex& v = cap.vertices[i];
    const ffl::LitColors<float> c =
        ffl::light_vertex(cap.states[v.state], ffl::VertexInput<float>{v.position, v.normal, v.color, v.modelview});
    put(front, i, c.front_primary);
    put(back, i, c.back_primary);
    put(front_secondary, i, glm::vec4(c.front_secondary, 0));
    put(back_secondary, i, glm::vec4(c.back_secondary, 0));
  }
  return n;
}

void fflEnable(GLenum cap) { with_gl([&](ffl::DisplayListApi& c) { c.Enable(cap); }); }
void fflDisable(GLenum cap) { with_gl([&](ffl::DisplayListApi& c) { c.Disable(cap); }); }
GLboolean fflIsEnabled(GLenum cap) {
  if (g_current && (cap == 0x8074 || cap == 0x8075 || cap == 0x8076))  // the client arrays
    return g_current->gl.arrays().IsEnabled(cap);
  return query([&](ffl::Context& c) { return c.IsEnabled(cap); }, GLboolean(0));
}

void fflLightf(GLenum l, GLenum p, GLfloat v) { with_gl([&](ffl::DisplayListApi& c) { c.Lightf(l, p, v); }); }
void fflLighti(GLenum l, GLenum p, GLint v) { with_gl([&](ffl::DisplayListApi& c) { c.Lighti(l, p, v); }); }
void fflLightfv(GLenum l, GLenum p, const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { c.Lightfv(l, p, v); }); }
void fflLightiv(GLenum l, GLenum p, const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { c.Lightiv(l, p, v); }); }
void fflGetLightfv(GLenum l, GLenum p, GLfloat* v) { with_context([&](ffl::Context& c) { c.GetLightfv(l, p, v); }); }
void fflGetLightiv(GLenum l, GLenum p, GLint* v) { with_context([&](ffl::Context& c) { c.GetLightiv(l, p, v); }); }
void fflMaterialf(GLenum f, GLenum p, GLfloat v) { with_gl([&](ffl::DisplayListApi& c) { c.Materialf(f, p, v); }); }
void fflMateriali(GLenum f, GLenum p, GLint v) { with_gl([&](ffl::DisplayListApi& c) { c.Materiali(f, p, v); }); }
void fflMaterialfv(GLenum f, GLenum p, const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { c.Materialfv(f, p, v); }); }
void fflMaterialiv(GLenum f, GLenum p, const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { c.Materialiv(f, p, v); }); }
void fflGetMaterialfv(GLenum f, GLenum p, GLfloat* v) { with_context([&](ffl::Context& c) { c.GetMaterialfv(f, p, v); }); }
void fflGetMaterialiv(GLenum f, GLenum p, GLint* v) { with_context([&](ffl::Context& c) { c.GetMaterialiv(f, p, v); }); }
void fflLightModelf(GLenum p, GLfloat v) { with_gl([&](ffl::DisplayListApi& c) { c.LightModelf(p, v); }); }
void fflLightModeli(GLenum p, GLint v) { with_gl([&](ffl::DisplayListApi& c) { c.LightModeli(p, v); }); }
void fflLightModelfv(GLenum p, const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { c.LightModelfv(p, v); }); }
void fflLightModeliv(GLenum p, const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { c.LightModeliv(p, v); }); }
void fflColorMaterial(GLenum f, GLenum m) { with_gl([&](ffl::DisplayListApi& c) { c.ColorMaterial(f, m); }); }
void fflShadeModel(GLenum m) { with_gl([&](ffl::DisplayListApi& c) { c.ShadeModel(m); }); }
void fflFrontFace(GLenum m) { with_gl([&](ffl::DisplayListApi& c) { c.FrontFace(m); }); }

void fflMatrixMode(GLenum m) { with_gl([&](ffl::DisplayListApi& c) { c.MatrixMode(m); }); }
void fflLoadIdentity(void) { with_gl([&](ffl::DisplayListApi& c) { c.LoadIdentity(); }); }
void fflLoadMatrixf(const GLfloat* m) { with_gl([&](ffl::DisplayListApi& c) { c.LoadMatrixf(m); }); }
void fflLoadMatrixd(const GLdouble* m) { with_gl([&](ffl::DisplayListApi& c) { c.LoadMatrixd(m); }); }
void fflMultMatrixf(const GLfloat* m) { with_gl([&](ffl::DisplayListApi& c) { c.MultMatrixf(m); }); }
void fflMultMatrixd(const GLdouble* m) { with_gl([&](ffl::DisplayListApi& c) { c.MultMatrixd(m); }); }
void fflLoadTransposeMatrixf(const GLfloat* m) { with_gl([&](ffl::DisplayListApi& c) { load_transposed(c, m, false); }); }
void fflLoadTransposeMatrixd(const GLdouble* m) { with_gl([&](ffl::DisplayListApi& c) { load_transposed(c, m, false); }); }
void fflMultTransposeMatrixf(const GLfloat* m) { with_gl([&](ffl::DisplayListApi& c) { load_transposed(c, m, true); }); }
void fflMultTransposeMatrixd(const GLdouble* m) { with_gl([&](ffl::DisplayListApi& c) { load_transposed(c, m, true); }); }
void fflPushMatrix(void) { with_gl([&](ffl::DisplayListApi& c) { c.PushMatrix(); }); }
void fflPopMatrix(void) { with_gl([&](ffl::DisplayListApi& c) { c.PopMatrix(); }); }
void fflTranslatef(GLfloat x, GLfloat y, GLfloat z) { with_gl([&](ffl::DisplayListApi& c) { c.Translatef(x, y, z); }); }
void fflTranslated(GLdouble x, GLdouble y, GLdouble z) { with_gl([&](ffl::DisplayListApi& c) { c.Translatef(GLfloat(x), GLfloat(y), GLfloat(z)); }); }
void fflRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { with_gl([&](ffl::DisplayListApi& c) { c.Rotatef(a, x, y, z); }); }
void fflRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { with_gl([&](ffl::DisplayListApi& c) { c.Rotatef(GLfloat(a), GLfloat(x), GLfloat(y), GLfloat(z)); }); }
void fflScalef(GLfloat x, GLfloat y, GLfloat z) { with_gl([&](ffl::DisplayListApi& c) { c.Scalef(x, y, z); }); }
void fflScaled(GLdouble x, GLdouble y, GLdouble z) { with_gl([&](ffl::DisplayListApi& c) { c.Scalef(GLfloat(x), GLfloat(y), GLfloat(z)); }); }
void fflFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  with_gl([&](ffl::DisplayListApi& c) { c.Frustum(l, r, b, t, n, f); });
}
void fflOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  with_gl([&](ffl::DisplayListApi& c) { c.Ortho(l, r, b, t, n, f); });
}

void fflBegin(GLenum mode) { with_gl([&](ffl::DisplayListApi& c) { c.Begin(mode); }); }
void fflEnd(void) { with_gl([&](ffl::DisplayListApi& c) { c.End(); }); }
void fflVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { with_gl([&](ffl::DisplayListApi& c) { c.Vertex4f(x, y, z, w); }); }
void fflVertex2f(GLfloat x, GLfloat y) { fflVertex4f(x, y, 0, 1); }
void fflVertex3f(GLfloat x, GLfloat y, GLfloat z) { fflVertex4f(x, y, z, 1); }
void fflVertex2d(GLdouble x, GLdouble y) { fflVertex4f(GLfloat(x), GLfloat(y), 0, 1); }
void fflVertex3d(GLdouble x, GLdouble y, GLdouble z) { fflVertex4f(GLfloat(x), GLfloat(y), GLfloat(z), 1); }
void fflVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { fflVertex4f(GLfloat(x), GLfloat(y), GLfloat(z), GLfloat(w)); }
void fflVertex2fv(const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(v[0], v[1], 0, 1); }); }
void fflVertex3fv(const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(v[0], v[1], v[2], 1); }); }
void fflVertex4fv(const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(v[0], v[1], v[2], v[3]); }); }
void fflVertex2dv(const GLdouble* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), 0, 1); }); }
void fflVertex3dv(const GLdouble* v) {
  with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), 1); });
}
void fflVertex4dv(const GLdouble* v) {
  with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3])); });
}
void fflNormal3f(GLfloat x, GLfloat y, GLfloat z) { with_gl([&](ffl::DisplayListApi& c) { c.Normal3f(x, y, z); }); }
void fflNormal3d(GLdouble x, GLdouble y, GLdouble z) { fflNormal3f(GLfloat(x), GLfloat(y), GLfloat(z)); }
void fflNormal3b(GLbyte x, GLbyte y, GLbyte z) { fflNormal3f(ffl::signed_to_float(x, 8), ffl::signed_to_float(y, 8), ffl::signed_to_float(z, 8)); }
void fflNormal3s(GLshort x, GLshort y, GLshort z) { fflNormal3f(ffl::signed_to_float(x, 16), ffl::signed_to_float(y, 16), ffl::signed_to_float(z, 16)); }
void fflNormal3i(GLint x, GLint y, GLint z) { fflNormal3f(ffl::signed_to_float(x, 32), ffl::signed_to_float(y, 32), ffl::signed_to_float(z, 32)); }
void fflNormal3fv(const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Normal3f(v[0], v[1], v[2]); }); }
void fflNormal3dv(const GLdouble* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Normal3f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2])); }); }
void fflNormal3bv(const GLbyte* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflNormal3b(v[0], v[1], v[2]); }); }
void fflNormal3sv(const GLshort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflNormal3s(v[0], v[1], v[2]); }); }
void fflNormal3iv(const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflNormal3i(v[0], v[1], v[2]); }); }
void fflColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { with_gl([&](ffl::DisplayListApi& c) { c.Color4f(r, g, b, a); }); }
void fflColor3f(GLfloat r, GLfloat g, GLfloat b) { fflColor4f(r, g, b, 1); }
void fflColor3d(GLdouble r, GLdouble g, GLdouble b) { fflColor4f(GLfloat(r), GLfloat(g), GLfloat(b), 1); }
void fflColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) { fflColor4f(GLfloat(r), GLfloat(g), GLfloat(b), GLfloat(a)); }
void fflColor3ub(GLubyte r, GLubyte g, GLubyte b) { fflColor4f(ub(r), ub(g), ub(b), 1); }
void fflColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) { fflColor4f(ub(r), ub(g), ub(b), ub(a)); }
void fflColor3fv(const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(v[0], v[1], v[2], 1); }); }
void fflColor4fv(const GLfloat* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(v[0], v[1], v[2], v[3]); }); }
void fflColor3dv(const GLdouble* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflColor3d(v[0], v[1], v[2]); }); }
void fflColor4dv(const GLdouble* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflColor4d(v[0], v[1], v[2], v[3]); }); }
void fflColor3ubv(const GLubyte* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflColor3ub(v[0], v[1], v[2]); }); }
void fflColor4ubv(const GLubyte* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) fflColor4ub(v[0], v[1], v[2], v[3]); }); }

void fflEnableClientState(GLenum a) { with_gl([&](ffl::DisplayListApi& c) { c.arrays().EnableClientState(c, a, true); }); }
void fflDisableClientState(GLenum a) { with_gl([&](ffl::DisplayListApi& c) { c.arrays().EnableClientState(c, a, false); }); }
void fflVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  with_gl([&](ffl::DisplayListApi& c) { c.arrays().VertexPointer(c, size, type, stride, p); });
}
void fflNormalPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  with_gl([&](ffl::DisplayListApi& c) { c.arrays().NormalPointer(c, type, stride, p); });
}
void fflColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  with_gl([&](ffl::DisplayListApi& c) { c.arrays().ColorPointer(c, size, type, stride, p); });
}
// Texture coordinates are kept with each vertex (the live libGL textures with them); ffl's own
// drawing has no textures, so they stay among the calls accepted without effect there.
void fflTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  accepted("glTexCoordPointer");
  with_gl([&](ffl::DisplayListApi& c) { c.arrays().TexCoordPointer(c, size, type, stride, p); });
}
void fflInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* p) {
  with_gl([&](ffl::DisplayListApi& c) { c.arrays().InterleavedArrays(c, format, stride, p); });
}
// The C API's arrays are the caller's memory: no extent to check, so the draws return no message.
void fflArrayElement(GLint i) { with_gl([&](ffl::DisplayListApi& c) { (void)c.arrays().ArrayElement(c, i); }); }
void fflDrawArrays(GLenum mode, GLint first, GLsizei count) {
  with_gl([&](ffl::DisplayListApi& c) { (void)c.arrays().DrawArrays(c, mode, first, count); });
}
void fflDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  with_gl([&](ffl::DisplayListApi& c) { (void)c.arrays().DrawElements(c, mode, count, type, indices); });
}
void fflDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const GLvoid* indices) {
  with_gl([&](ffl::DisplayListApi& c) { (void)c.arrays().DrawRangeElements(c, mode, start, end, count, type, indices); });
}
void fflMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
  with_gl([&](ffl::DisplayListApi& c) { (void)c.arrays().MultiDrawArrays(c, mode, first, count, primcount); });
}
void fflPushClientAttrib(GLbitfield mask) { with_gl([&](ffl::DisplayListApi& c) { c.arrays().PushClientAttrib(c, mask); }); }
void fflPopClientAttrib(void) { with_gl([&](ffl::DisplayListApi& c) { c.arrays().PopClientAttrib(c); }); }

void fflPushAttrib(GLbitfield mask) { with_gl([&](ffl::DisplayListApi& c) { c.PushAttrib(mask); }); }
void fflPopAttrib(void) { with_gl([&](ffl::DisplayListApi& c) { c.PopAttrib(); }); }
void fflViewport(GLint x, GLint y, GLsizei w, GLsizei h) { with_gl([&](ffl::DisplayListApi& c) { c.Viewport(x, y, w, h); }); }
void fflClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { with_gl([&](ffl::DisplayListApi& c) { c.ClearColor(r, g, b, a); }); }
void fflClear(GLbitfield mask) { with_gl([&](ffl::DisplayListApi& c) { c.Clear(mask); }); }
GLenum fflGetError(void) { return g_current ? g_current->gl.GetError() : GLenum(0); }
void fflGetFloatv(GLenum p, GLfloat* v) {
  GLint list_state = 0;
  if (g_current && v && g_current->gl.get_list_state(p, &list_state)) *v = static_cast<GLfloat>(list_state);
  else with_context([&](ffl::Context& c) { c.GetFloatv(p, v); });
}
void fflGetIntegerv(GLenum p, GLint* v) {
  if (!(g_current && v && g_current->gl.get_list_state(p, v))) with_context([&](ffl::Context& c) { c.GetIntegerv(p, v); });
}

GLuint fflGenLists(GLsizei range) { return g_current ? g_current->gl.GenLists(range) : 0; }
void fflNewList(GLuint list, GLenum mode) { with_gl([&](ffl::DisplayListApi& c) { c.NewList(list, mode); }); }
void fflEndList(void) { with_gl([&](ffl::DisplayListApi& c) { c.EndList(); }); }
void fflCallList(GLuint list) { with_gl([&](ffl::DisplayListApi& c) { c.CallList(list); }); }
void fflCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  with_gl([&](ffl::DisplayListApi& c) { c.CallLists(n, type, lists); });
}
void fflListBase(GLuint base) { with_gl([&](ffl::DisplayListApi& c) { c.ListBase(base); }); }
void fflDeleteLists(GLuint list, GLsizei range) { with_gl([&](ffl::DisplayListApi& c) { c.DeleteLists(list, range); }); }
GLboolean fflIsList(GLuint list) { return g_current ? g_current->gl.IsList(list) : GLboolean(0); }

const GLubyte* fflGetString(GLenum name) {
  static const std::string version = std::string("2.1 ffl ") + FFL_VERSION_STRING;
  const char* text = nullptr;
  switch (name) {
    case 0x1F00: text = "ffl"; break;
    case 0x1F01: text = "ffl fixed-function lighting (GL 2.1 section 2.14.1)"; break;
    case 0x1F02: text = version.c_str(); break;
    case 0x1F03: text = ""; break;
    default: if (g_current) g_current->gl.record_error(ffl::gl::INVALID_ENUM); break;
  }
  return reinterpret_cast<const GLubyte*>(text);
}

void fflMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  with_gl([&](ffl::DisplayListApi& c) { c.Map1f(target, u1, u2, stride, order, points); });
}
void fflMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
              GLint vorder, const GLfloat* points) {
  with_gl([&](ffl::DisplayListApi& c) { c.Map2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points); });
}
void fflMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
  const std::vector<GLfloat> f = map_floats(target, 1, stride, order, 0, 1, points);
  fflMap1f(target, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2), stride, order, f.empty() ? nullptr : f.data());
}
void fflMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
              GLint vstride, GLint vorder, const GLdouble* points) {
  const std::vector<GLfloat> f = map_floats(target, 2, ustride, uorder, vstride, vorder, points);
  fflMap2f(target, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2), ustride, uorder, static_cast<GLfloat>(v1),
           static_cast<GLfloat>(v2), vstride, vorder, f.empty() ? nullptr : f.data());
}
void fflMapGrid1f(GLint n, GLfloat u1, GLfloat u2) { with_gl([&](ffl::DisplayListApi& c) { c.MapGrid1f(n, u1, u2); }); }
void fflMapGrid1d(GLint n, GLdouble u1, GLdouble u2) { fflMapGrid1f(n, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2)); }
void fflMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  with_gl([&](ffl::DisplayListApi& c) { c.MapGrid2f(un, u1, u2, vn, v1, v2); });
}
void fflMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  fflMapGrid2f(un, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2), vn, static_cast<GLfloat>(v1), static_cast<GLfloat>(v2));
}
void fflEvalCoord1f(GLfloat u) { with_gl([&](ffl::DisplayListApi& c) { c.EvalCoord1f(u); }); }
void fflEvalCoord1d(GLdouble u) { fflEvalCoord1f(static_cast<GLfloat>(u)); }
void fflEvalCoord1fv(const GLfloat* u) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, u)) c.EvalCoord1f(u[0]); }); }
void fflEvalCoord1dv(const GLdouble* u) {
  with_gl([&](ffl::DisplayListApi& c) { if (readable(c, u)) c.EvalCoord1f(static_cast<GLfloat>(u[0])); });
}
void fflEvalCoord2f(GLfloat u, GLfloat v) { with_gl([&](ffl::DisplayListApi& c) { c.EvalCoord2f(u, v); }); }
void fflEvalCoord2d(GLdouble u, GLdouble v) { fflEvalCoord2f(static_cast<GLfloat>(u), static_cast<GLfloat>(v)); }
void fflEvalCoord2fv(const GLfloat* uv) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, uv)) c.EvalCoord2f(uv[0], uv[1]); }); }
void fflEvalCoord2dv(const GLdouble* uv) {
  with_gl([&](ffl::DisplayListApi& c) {
    if (readable(c, uv)) c.EvalCoord2f(static_cast<GLfloat>(uv[0]), static_cast<GLfloat>(uv[1]));
  });
}
void fflEvalPoint1(GLint i) { with_gl([&](ffl::DisplayListApi& c) { c.EvalPoint1(i); }); }
void fflEvalPoint2(GLint i, GLint j) { with_gl([&](ffl::DisplayListApi& c) { c.EvalPoint2(i, j); }); }
void fflEvalMesh1(GLenum mode, GLint i1, GLint i2) { with_gl([&](ffl::DisplayListApi& c) { c.EvalMesh1(mode, i1, i2); }); }
void fflEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  with_gl([&](ffl::DisplayListApi& c) { c.EvalMesh2(mode, i1, i2, j1, j2); });
}

void fflDepthFunc(GLenum func) { with_gl([&](ffl::DisplayListApi& c) { c.DepthFunc(func); }); }
void fflDepthMask(GLboolean flag) { with_gl([&](ffl::DisplayListApi& c) { c.DepthMask(flag); }); }
void fflDepthRange(GLclampd, GLclampd) { accepted("glDepthRange"); }
void fflClearDepth(GLclampd depth) { with_gl([&](ffl::DisplayListApi& c) { c.ClearDepth(depth); }); }
void fflCullFace(GLenum mode) { with_gl([&](ffl::DisplayListApi& c) { c.CullFace(mode); }); }
void fflPolygonMode(GLenum face, GLenum mode) { with_gl([&](ffl::DisplayListApi& c) { c.PolygonMode(face, mode); }); }
void fflScissor(GLint x, GLint y, GLsizei w, GLsizei h) { with_gl([&](ffl::DisplayListApi& c) { c.Scissor(x, y, w, h); }); }
void fflPointSize(GLfloat size) { with_gl([&](ffl::DisplayListApi& c) { c.PointSize(size); }); }
void fflLineWidth(GLfloat width) { with_gl([&](ffl::DisplayListApi& c) { c.LineWidth(width); }); }
void fflLineStipple(GLint, GLushort) { accepted("glLineStipple"); }
void fflPolygonStipple(const GLubyte*) { accepted("glPolygonStipple"); }
void fflPolygonOffset(GLfloat factor, GLfloat units) { with_gl([&](ffl::DisplayListApi& c) { c.PolygonOffset(factor, units); }); }
void fflHint(GLenum, GLenum) { accepted("glHint"); }
void fflFlush(void) { accepted("glFlush"); }
void fflFinish(void) { accepted("glFinish"); }
void fflBlendFunc(GLenum, GLenum) { accepted("glBlendFunc"); }
void fflAlphaFunc(GLenum, GLclampf) { accepted("glAlphaFunc"); }
void fflColorMask(GLboolean, GLboolean, GLboolean, GLboolean) { accepted("glColorMask"); }
void fflLogicOp(GLenum) { accepted("glLogicOp"); }
void fflStencilFunc(GLenum, GLint, GLuint) { accepted("glStencilFunc"); }
void fflStencilOp(GLenum, GLenum, GLenum) { accepted("glStencilOp"); }
void fflStencilMask(GLuint) { accepted("glStencilMask"); }
void fflClearStencil(GLint) { accepted("glClearStencil"); }
void fflClearAccum(GLfloat, GLfloat, GLfloat, GLfloat) { accepted("glClearAccum"); }
void fflAccum(GLenum, GLfloat) { accepted("glAccum"); }
void fflDrawBuffer(GLenum) { accepted("glDrawBuffer"); }
void fflReadBuffer(GLenum) { accepted("glReadBuffer"); }
void fflPixelStorei(GLenum, GLint) { accepted("glPixelStorei"); }
void fflPixelZoom(GLfloat, GLfloat) { accepted("glPixelZoom"); }
void fflFogf(GLenum, GLfloat) { accepted("glFogf"); }
void fflFogi(GLenum, GLint) { accepted("glFogi"); }
void fflFogfv(GLenum, const GLfloat*) { accepted("glFogfv"); }
void fflFogiv(GLenum, const GLint*) { accepted("glFogiv"); }
void fflClipPlane(GLenum, const GLdouble*) { accepted("glClipPlane"); }
void fflTexParameteri(GLenum, GLenum, GLint) { accepted("glTexParameteri"); }
void fflTexParameterf(GLenum, GLenum, GLfloat) { accepted("glTexParameterf"); }
void fflTexParameterfv(GLenum, GLenum, const GLfloat*) { accepted("glTexParameterfv"); }
void fflTexEnvi(GLenum, GLenum, GLint) { accepted("glTexEnvi"); }
void fflTexEnvf(GLenum, GLenum, GLfloat) { accepted("glTexEnvf"); }
void fflTexEnvfv(GLenum, GLenum, const GLfloat*) { accepted("glTexEnvfv"); }
void fflTexGeni(GLenum, GLenum, GLint) { accepted("glTexGeni"); }
void fflTexGenf(GLenum, GLenum, GLfloat) { accepted("glTexGenf"); }
void fflTexGenfv(GLenum, GLenum, const GLfloat*) { accepted("glTexGenfv"); }
void fflTexImage1D(GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum, const GLvoid*) { accepted("glTexImage1D"); }
void fflTexImage2D(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const GLvoid*) { accepted("glTexImage2D"); }
void fflTexSubImage2D(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, const GLvoid*) { accepted("glTexSubImage2D"); }
void fflBindTexture(GLenum, GLuint) { accepted("glBindTexture"); }
void fflDeleteTextures(GLsizei, const GLuint*) { accepted("glDeleteTextures"); }
namespace {
void tex_coord(const char* gl_name, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  accepted(gl_name);
  with_gl([&](ffl::DisplayListApi& c) { c.TexCoord4f(s, t, r, q); });
}
}  // namespace
void fflTexCoord1f(GLfloat s) { tex_coord("glTexCoord1f", s, 0, 0, 1); }
void fflTexCoord2f(GLfloat s, GLfloat t) { tex_coord("glTexCoord2f", s, t, 0, 1); }
void fflTexCoord2d(GLdouble s, GLdouble t) { tex_coord("glTexCoord2d", GLfloat(s), GLfloat(t), 0, 1); }
void fflTexCoord2fv(const GLfloat* v) { if (readable_v(v)) tex_coord("glTexCoord2fv", v[0], v[1], 0, 1); }
void fflTexCoord3f(GLfloat s, GLfloat t, GLfloat r) { tex_coord("glTexCoord3f", s, t, r, 1); }
void fflTexCoord2i(GLint s, GLint t) { tex_coord("glTexCoord2i", GLfloat(s), GLfloat(t), 0, 1); }
void fflTexCoord2s(GLshort s, GLshort t) { tex_coord("glTexCoord2s", GLfloat(s), GLfloat(t), 0, 1); }
void fflTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { tex_coord("glTexCoord4f", s, t, r, q); }
void fflTexCoord2dv(const GLdouble* v) { if (readable_v(v)) tex_coord("glTexCoord2dv", GLfloat(v[0]), GLfloat(v[1]), 0, 1); }
void fflTexCoord3fv(const GLfloat* v) { if (readable_v(v)) tex_coord("glTexCoord3fv", v[0], v[1], v[2], 1); }
void fflTexCoord4fv(const GLfloat* v) { if (readable_v(v)) tex_coord("glTexCoord4fv", v[0], v[1], v[2], v[3]); }
// The other component types of glVertex, glColor and glTexCoord, and glRect.
void fflVertex2s(GLshort x, GLshort y) { fflVertex4f(GLfloat(x), GLfloat(y), 0, 1); }
void fflVertex2sv(const GLshort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), 0, 1); }); }
void fflVertex2i(GLint x, GLint y) { fflVertex4f(GLfloat(x), GLfloat(y), 0, 1); }
void fflVertex2iv(const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), 0, 1); }); }
void fflVertex3s(GLshort x, GLshort y, GLshort z) { fflVertex4f(GLfloat(x), GLfloat(y), GLfloat(z), 1); }
void fflVertex3sv(const GLshort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), 1); }); }
void fflVertex3i(GLint x, GLint y, GLint z) { fflVertex4f(GLfloat(x), GLfloat(y), GLfloat(z), 1); }
void fflVertex3iv(const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), 1); }); }
void fflVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { fflVertex4f(GLfloat(x), GLfloat(y), GLfloat(z), GLfloat(w)); }
void fflVertex4sv(const GLshort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3])); }); }
void fflVertex4i(GLint x, GLint y, GLint z, GLint w) { fflVertex4f(GLfloat(x), GLfloat(y), GLfloat(z), GLfloat(w)); }
void fflVertex4iv(const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Vertex4f(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3])); }); }
void fflColor3b(GLbyte r, GLbyte g, GLbyte b) { fflColor4f(signed_to_float(r, 8), signed_to_float(g, 8), signed_to_float(b, 8), 1); }
void fflColor3bv(const GLbyte* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(signed_to_float(v[0], 8), signed_to_float(v[1], 8), signed_to_float(v[2], 8), 1); }); }
void fflColor3s(GLshort r, GLshort g, GLshort b) { fflColor4f(signed_to_float(r, 16), signed_to_float(g, 16), signed_to_float(b, 16), 1); }
void fflColor3sv(const GLshort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(signed_to_float(v[0], 16), signed_to_float(v[1], 16), signed_to_float(v[2], 16), 1); }); }
void fflColor3i(GLint r, GLint g, GLint b) { fflColor4f(signed_to_float(r, 32), signed_to_float(g, 32), signed_to_float(b, 32), 1); }
void fflColor3iv(const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(signed_to_float(v[0], 32), signed_to_float(v[1], 32), signed_to_float(v[2], 32), 1); }); }
void fflColor3us(GLushort r, GLushort g, GLushort b) { fflColor4f(unsigned_to_float(r, 16), unsigned_to_float(g, 16), unsigned_to_float(b, 16), 1); }
void fflColor3usv(const GLushort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(unsigned_to_float(v[0], 16), unsigned_to_float(v[1], 16), unsigned_to_float(v[2], 16), 1); }); }
void fflColor3ui(GLuint r, GLuint g, GLuint b) { fflColor4f(unsigned_to_float(r, 32), unsigned_to_float(g, 32), unsigned_to_float(b, 32), 1); }
void fflColor3uiv(const GLuint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(unsigned_to_float(v[0], 32), unsigned_to_float(v[1], 32), unsigned_to_float(v[2], 32), 1); }); }
void fflColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) { fflColor4f(signed_to_float(r, 8), signed_to_float(g, 8), signed_to_float(b, 8), signed_to_float(a, 8)); }
void fflColor4bv(const GLbyte* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(signed_to_float(v[0], 8), signed_to_float(v[1], 8), signed_to_float(v[2], 8), signed_to_float(v[3], 8)); }); }
void fflColor4s(GLshort r, GLshort g, GLshort b, GLshort a) { fflColor4f(signed_to_float(r, 16), signed_to_float(g, 16), signed_to_float(b, 16), signed_to_float(a, 16)); }
void fflColor4sv(const GLshort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(signed_to_float(v[0], 16), signed_to_float(v[1], 16), signed_to_float(v[2], 16), signed_to_float(v[3], 16)); }); }
void fflColor4i(GLint r, GLint g, GLint b, GLint a) { fflColor4f(signed_to_float(r, 32), signed_to_float(g, 32), signed_to_float(b, 32), signed_to_float(a, 32)); }
void fflColor4iv(const GLint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(signed_to_float(v[0], 32), signed_to_float(v[1], 32), signed_to_float(v[2], 32), signed_to_float(v[3], 32)); }); }
void fflColor4us(GLushort r, GLushort g, GLushort b, GLushort a) { fflColor4f(unsigned_to_float(r, 16), unsigned_to_float(g, 16), unsigned_to_float(b, 16), unsigned_to_float(a, 16)); }
void fflColor4usv(const GLushort* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(unsigned_to_float(v[0], 16), unsigned_to_float(v[1], 16), unsigned_to_float(v[2], 16), unsigned_to_float(v[3], 16)); }); }
void fflColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) { fflColor4f(unsigned_to_float(r, 32), unsigned_to_float(g, 32), unsigned_to_float(b, 32), unsigned_to_float(a, 32)); }
void fflColor4uiv(const GLuint* v) { with_gl([&](ffl::DisplayListApi& c) { if (readable(c, v)) c.Color4f(unsigned_to_float(v[0], 32), unsigned_to_float(v[1], 32), unsigned_to_float(v[2], 32), unsigned_to_float(v[3], 32)); }); }
void fflTexCoord1s(GLshort s) { tex_coord("glTexCoord1s", GLfloat(s), 0, 0, 1); }
void fflTexCoord1sv(const GLshort* v) { if (readable_v(v)) tex_coord("glTexCoord1sv", GLfloat(v[0]), 0, 0, 1); }
void fflTexCoord1i(GLint s) { tex_coord("glTexCoord1i", GLfloat(s), 0, 0, 1); }
void fflTexCoord1iv(const GLint* v) { if (readable_v(v)) tex_coord("glTexCoord1iv", GLfloat(v[0]), 0, 0, 1); }
void fflTexCoord1fv(const GLfloat* v) { if (readable_v(v)) tex_coord("glTexCoord1fv", GLfloat(v[0]), 0, 0, 1); }
void fflTexCoord1d(GLdouble s) { tex_coord("glTexCoord1d", GLfloat(s), 0, 0, 1); }
void fflTexCoord1dv(const GLdouble* v) { if (readable_v(v)) tex_coord("glTexCoord1dv", GLfloat(v[0]), 0, 0, 1); }
void fflTexCoord2sv(const GLshort* v) { if (readable_v(v)) tex_coord("glTexCoord2sv", GLfloat(v[0]), GLfloat(v[1]), 0, 1); }
void fflTexCoord2iv(const GLint* v) { if (readable_v(v)) tex_coord("glTexCoord2iv", GLfloat(v[0]), GLfloat(v[1]), 0, 1); }
void fflTexCoord3s(GLshort s, GLshort t, GLshort r) { tex_coord("glTexCoord3s", GLfloat(s), GLfloat(t), GLfloat(r), 1); }
void fflTexCoord3sv(const GLshort* v) { if (readable_v(v)) tex_coord("glTexCoord3sv", GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), 1); }
void fflTexCoord3i(GLint s, GLint t, GLint r) { tex_coord("glTexCoord3i", GLfloat(s), GLfloat(t), GLfloat(r), 1); }
void fflTexCoord3iv(const GLint* v) { if (readable_v(v)) tex_coord("glTexCoord3iv", GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), 1); }
void fflTexCoord3d(GLdouble s, GLdouble t, GLdouble r) { tex_coord("glTexCoord3d", GLfloat(s), GLfloat(t), GLfloat(r), 1); }
void fflTexCoord3dv(const GLdouble* v) { if (readable_v(v)) tex_coord("glTexCoord3dv", GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), 1); }
void fflTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) { tex_coord("glTexCoord4s", GLfloat(s), GLfloat(t), GLfloat(r), GLfloat(q)); }
void fflTexCoord4sv(const GLshort* v) { if (readable_v(v)) tex_coord("glTexCoord4sv", GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3])); }
void fflTexCoord4i(GLint s, GLint t, GLint r, GLint q) { tex_coord("glTexCoord4i", GLfloat(s), GLfloat(t), GLfloat(r), GLfloat(q)); }
void fflTexCoord4iv(const GLint* v) { if (readable_v(v)) tex_coord("glTexCoord4iv", GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3])); }
void fflTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) { tex_coord("glTexCoord4d", GLfloat(s), GLfloat(t), GLfloat(r), GLfloat(q)); }
void fflTexCoord4dv(const GLdouble* v) { if (readable_v(v)) tex_coord("glTexCoord4dv", GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3])); }
void fflRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { rect(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2)); }
void fflRectsv(const GLshort* v1, const GLshort* v2) { if (readable_v(v1) && readable_v(v2)) rect(GLfloat(v1[0]), GLfloat(v1[1]), GLfloat(v2[0]), GLfloat(v2[1])); }
void fflRecti(GLint x1, GLint y1, GLint x2, GLint y2) { rect(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2)); }
void fflRectiv(const GLint* v1, const GLint* v2) { if (readable_v(v1) && readable_v(v2)) rect(GLfloat(v1[0]), GLfloat(v1[1]), GLfloat(v2[0]), GLfloat(v2[1])); }
void fflRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) { rect(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2)); }
void fflRectfv(const GLfloat* v1, const GLfloat* v2) { if (readable_v(v1) && readable_v(v2)) rect(GLfloat(v1[0]), GLfloat(v1[1]), GLfloat(v2[0]), GLfloat(v2[1])); }
void fflRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) { rect(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2)); }
void fflRectdv(const GLdouble* v1, const GLdouble* v2) { if (readable_v(v1) && readable_v(v2)) rect(GLfloat(v1[0]), GLfloat(v1[1]), GLfloat(v2[0]), GLfloat(v2[1])); }
void fflEdgeFlag(GLboolean) { accepted("glEdgeFlag"); }
void fflRasterPos2f(GLfloat, GLfloat) { accepted("glRasterPos2f"); }
void fflRasterPos2i(GLint, GLint) { accepted("glRasterPos2i"); }
void fflRasterPos3f(GLfloat, GLfloat, GLfloat) { accepted("glRasterPos3f"); }
void fflBitmap(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, const GLubyte*) { accepted("glBitmap"); }
void fflDrawPixels(GLsizei, GLsizei, GLenum, GLenum, const GLvoid*) { accepted("glDrawPixels"); }
void fflInitNames(void) { accepted("glInitNames"); }
void fflLoadName(GLuint) { accepted("glLoadName"); }
void fflPushName(GLuint) { accepted("glPushName"); }
void fflPopName(void) { accepted("glPopName"); }
void fflSelectBuffer(GLsizei, GLuint*) { accepted("glSelectBuffer"); }
void fflGenTextures(GLsizei n, GLuint* textures) {
  accepted("glGenTextures");
  if (!g_current || !textures || n < 0) return;
  for (GLsizei i = 0; i < n; ++i) textures[i] = g_current->next_texture++;
}
GLboolean fflIsTexture(GLuint texture) {
  accepted("glIsTexture");
  return g_current && texture != 0 && texture < g_current->next_texture;
}
GLint fflRenderMode(GLenum) {
  accepted("glRenderMode");
  return 0;
}
const char* fflAcceptedCalls(void) { return g_current ? g_current->accepted_text.c_str() : ""; }

}  // extern "C"

struct GLUquadric {
  ffl::Quadric settings;
  void (*error)(GLenum) = nullptr;
};

namespace {
void quadric_error(GLUquadric* q, GLenum error) {
  if (q && q->error && error) q->error(error);
}
// A quadric setting: one of `allowed`, or GLU_INVALID_ENUM to the quadric's callback.
void set_quadric(GLUquadric* q, GLenum& setting, GLenum value, std::initializer_list<GLenum> allowed) {
  if (!q) return;
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) return quadric_error(q, GLU_INVALID_ENUM);
  setting = value;
}
template <class Draw>
void draw_quadric(GLUquadric* q, Draw draw) {
  if (!q) return;
  with_gl([&](ffl::DisplayListApi& c) { quadric_error(q, draw(c, q->settings)); });
}
}  // namespace

extern "C" {

GLUquadric* fflgluNewQuadric(void) { return new (std::nothrow) GLUquadric; }
void fflgluDeleteQuadric(GLUquadric* q) { delete q; }
void fflgluQuadricNormals(GLUquadric* q, GLenum v) { set_quadric(q, q->settings.normals, v, {GLU_SMOOTH, GLU_FLAT, GLU_NONE}); }
void fflgluQuadricOrientation(GLUquadric* q, GLenum v) { set_quadric(q, q->settings.orientation, v, {GLU_OUTSIDE, GLU_INSIDE}); }
void fflgluQuadricDrawStyle(GLUquadric* q, GLenum v) {
  set_quadric(q, q->settings.draw_style, v, {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT});
}
void fflgluQuadricTexture(GLUquadric*, GLboolean) { accepted("gluQuadricTexture"); }
void fflgluQuadricCallback(GLUquadric* q, GLenum which, FflGluCallback callback) {
  if (q && which == GLU_ERROR) q->error = reinterpret_cast<void (*)(GLenum)>(callback);
}
void fflgluSphere(GLUquadric* q, GLdouble radius, GLint slices, GLint stacks) {
  draw_quadric(q, [&](ffl::GlApi& c, const ffl::Quadric& s) { return ffl::glu_sphere(c, s, radius, slices, stacks); });
}
void fflgluCylinder(GLUquadric* q, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks) {
  draw_quadric(q, [&](ffl::GlApi& c, const ffl::Quadric& s) { return ffl::glu_cylinder(c, s, base, top, height, slices, stacks); });
}
void fflgluDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  draw_quadric(q, [&](ffl::GlApi& c, const ffl::Quadric& s) { return ffl::glu_disk(c, s, inner, outer, slices, loops); });
}
void fflgluPartialDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start,
                       GLdouble sweep) {
  draw_quadric(q, [&](ffl::GlApi& c, const ffl::Quadric& s) {
    return ffl::glu_partial_disk(c, s, inner, outer, slices, loops, start, sweep);
  });
}

void fflgluOrtho2D(GLdouble l, GLdouble r, GLdouble b, GLdouble t) {
  with_gl([&](ffl::DisplayListApi& c) { c.Ortho(l, r, b, t, -1, 1); });
}
void fflgluPerspective(GLdouble fovy, GLdouble aspect, GLdouble n, GLdouble f) {
  with_gl([&](ffl::DisplayListApi& c) { ffl::glu_perspective(c, fovy, aspect, n, f); });
}
void fflgluLookAt(GLdouble ex, GLdouble ey, GLdouble ez, GLdouble cx, GLdouble cy, GLdouble cz, GLdouble ux, GLdouble uy,
                  GLdouble uz) {
  with_gl([&](ffl::DisplayListApi& c) { ffl::glu_look_at(c, ex, ey, ez, cx, cy, cz, ux, uy, uz); });
}
void fflglutSolidSphere(GLdouble r, GLint slices, GLint stacks) { glut_round(slices, stacks, [&](auto& c) { ffl::glut_sphere(c, false, r, slices, stacks); }); }
void fflglutWireSphere(GLdouble r, GLint slices, GLint stacks) { glut_round(slices, stacks, [&](auto& c) { ffl::glut_sphere(c, true, r, slices, stacks); }); }
void fflglutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  glut_round(slices, stacks, [&](auto& c) { ffl::glut_cone(c, false, base, height, slices, stacks); });
}
void fflglutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  glut_round(slices, stacks, [&](auto& c) { ffl::glut_cone(c, true, base, height, slices, stacks); });
}
void fflglutSolidCylinder(GLdouble r, GLdouble height, GLint slices, GLint stacks) {
  glut_round(slices, stacks, [&](auto& c) { ffl::glut_cylinder(c, false, r, height, slices, stacks); });
}
void fflglutWireCylinder(GLdouble r, GLdouble height, GLint slices, GLint stacks) {
  glut_round(slices, stacks, [&](auto& c) { ffl::glut_cylinder(c, true, r, height, slices, stacks); });
}
void fflglutSolidTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
  glut_round(sides, rings, [&](auto& c) { ffl::glut_torus(c, false, inner, outer, sides, rings); });
}
void fflglutWireTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
  glut_round(sides, rings, [&](auto& c) { ffl::glut_torus(c, true, inner, outer, sides, rings); });
}
void fflglutSolidCube(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_cube(c, false, size); }); }
void fflglutWireCube(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_cube(c, true, size); }); }
void fflglutSolidTetrahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_tetrahedron(c, false); }); }
void fflglutWireTetrahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_tetrahedron(c, true); }); }
void fflglutSolidOctahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_octahedron(c, false); }); }
void fflglutWireOctahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_octahedron(c, true); }); }
void fflglutSolidDodecahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_dodecahedron(c, false); }); }
void fflglutWireDodecahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_dodecahedron(c, true); }); }
void fflglutSolidIcosahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_icosahedron(c, false); }); }
void fflglutWireIcosahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_icosahedron(c, true); }); }
void fflglutSolidRhombicDodecahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_rhombic_dodecahedron(c, false); }); }
void fflglutWireRhombicDodecahedron(void) { with_gl([](ffl::DisplayListApi& c) { ffl::glut_rhombic_dodecahedron(c, true); }); }
void fflglutSolidSierpinskiSponge(int levels, GLdouble offset[3], GLdouble scale) { glut_sponge(levels, offset, scale, false); }
void fflglutWireSierpinskiSponge(int levels, GLdouble offset[3], GLdouble scale) { glut_sponge(levels, offset, scale, true); }
void fflglutSolidTeapot(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_teapot(c, false, size); }); }
void fflglutWireTeapot(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_teapot(c, true, size); }); }
void fflglutSolidTeacup(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_teacup(c, false, size); }); }
void fflglutWireTeacup(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_teacup(c, true, size); }); }
void fflglutSolidTeaspoon(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_teaspoon(c, false, size); }); }
void fflglutWireTeaspoon(GLdouble size) { with_gl([&](ffl::DisplayListApi& c) { ffl::glut_teaspoon(c, true, size); }); }

}  // extern "C"
