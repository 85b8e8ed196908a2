// Reference back end: OSMesa context and per-vertex feedback (DESIGN.md section 3).
#include "render/osmesa_reference.h"

#include "ffl/context.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace ffl {
namespace {
constexpr int kBufferSize = 32;  // pixels per side; feedback needs a drawable, not a large one
}

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  context_ = ctx;
  ok_ = ctx && OSMesaMakeCurrent(ctx, buffer_.data(), GL_FLOAT, width, height);
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::begin_frame(const glm::vec4& background) {
  glViewport(0, 0, width_, height_);
  // A float colour buffer leaves fragment colours unclamped by default (GL_FIXED_ONLY); clamp
  // them as the fixed-point framebuffers that fixed-function programs were written for do.
  glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE);
  glClearColor(background.r, background.g, background.b, background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::vector<float> OsmesaContext::clamped_pixels() const {
  glFinish();
  std::vector<float> out = buffer_;
  // Mesa leaves the colour sum (primary + secondary) unclamped in a float buffer even with
  // GL_CLAMP_FRAGMENT_COLOR; GL 2.1 section 3.9 clamps it (docs/MESA_DIFFERENCES.md).
  for (float& c : out) c = std::clamp(c, 0.0f, 1.0f);
  return out;
}

std::string OsmesaContext::renderer() const {
  if (!ok_) return "unavailable";
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " | " + (v ? v : "?");
}

std::string osmesa_version() {
  const OsmesaContext context;
  if (!context.ok()) return "unavailable (OSMesaCreateContextExt failed)";
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(v ? v : "?") + " | " + (r ? r : "?");
}

FeedbackRecorder::FeedbackRecorder(VertexSink sink) : feedback_(256), sink_(std::move(sink)) {
  // Facing must come from the window-space winding of our two triangles alone.
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);  // with GL_FLAT every corner would carry the provoking (last) one's colour
  glViewport(0, 0, kBufferSize, kBufferSize);
}

// GL's real glBegin is deferred, so GL cannot see the calls it forbids between glBegin and
// glEnd (GL 2.1 section 2.6.3); this raises their GL_INVALID_OPERATION instead.
bool FeedbackRecorder::reject_inside_begin_end() {
  if (!in_begin_) return false;
  if (begin_error_ == GL_NO_ERROR) begin_error_ = GL_INVALID_OPERATION;
  return true;
}

// Culling would hide one of the two feedback triangles; the capabilities ffl does not model
// (fog, textures, blending, ...) stay off, so that Mesa draws what ffl is compared on.
void FeedbackRecorder::Enable(GLenum cap) {
  if (reject_inside_begin_end()) return;
  if (cap != GL_CULL_FACE && !is_unmodelled_capability(cap)) glEnable(cap);
}
void FeedbackRecorder::Disable(GLenum cap) {
  if (reject_inside_begin_end()) return;
  if (cap != GL_CULL_FACE && !is_unmodelled_capability(cap)) glDisable(cap);
}
void FeedbackRecorder::Lightf(GLenum l, GLenum p, GLfloat v) { if (reject_inside_begin_end()) return; glLightf(l, p, v); }
void FeedbackRecorder::Lighti(GLenum l, GLenum p, GLint v) { if (reject_inside_begin_end()) return; glLighti(l, p, v); }
void FeedbackRecorder::Lightfv(GLenum l, GLenum p, const GLfloat* v) { if (reject_inside_begin_end()) return; glLightfv(l, p, v); }
void FeedbackRecorder::Lightiv(GLenum l, GLenum p, const GLint* v) { if (reject_inside_begin_end()) return; glLightiv(l, p, v); }
void FeedbackRecorder::Materialf(GLenum f, GLenum p, GLfloat v) { glMaterialf(f, p, v); }
void FeedbackRecorder::Materiali(GLenum f, GLenum p, GLint v) { glMateriali(f, p, v); }
void FeedbackRecorder::Materialfv(GLenum f, GLenum p, const GLfloat* v) { glMaterialfv(f, p, v); }
void FeedbackRecorder::Materialiv(GLenum f, GLenum p, const GLint* v) { glMaterialiv(f, p, v); }
void FeedbackRecorder::LightModelf(GLenum p, GLfloat v) { if (reject_inside_begin_end()) return; glLightModelf(p, v); }
void FeedbackRecorder::LightModeli(GLenum p, GLint v) { if (reject_inside_begin_end()) return; glLightModeli(p, v); }
void FeedbackRecorder::LightModelfv(GLenum p, const GLfloat* v) { if (reject_inside_begin_end()) return; glLightModelfv(p, v); }
void FeedbackRecorder::LightModeliv(GLenum p, const GLint* v) { if (reject_inside_begin_end()) return; glLightModeliv(p, v); }
void FeedbackRecorder::ColorMaterial(GLenum f, GLenum m) { if (reject_inside_begin_end()) return; glColorMaterial(f, m); }
// Shading model only matters after lighting; feedback stays smooth (see the constructor).
void FeedbackRecorder::ShadeModel(GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (mode != GL_FLAT && mode != GL_SMOOTH) glShadeModel(mode);  // keep GL's error for bad values
}
void FeedbackRecorder::PushAttrib(GLbitfield mask) { if (reject_inside_begin_end()) return; glPushAttrib(mask); }
void FeedbackRecorder::PopAttrib() { if (reject_inside_begin_end()) return; glPopAttrib(); }
void FeedbackRecorder::FrontFace(GLenum mode) { if (reject_inside_begin_end()) return; glFrontFace(mode); }
void FeedbackRecorder::MatrixMode(GLenum mode) { if (reject_inside_begin_end()) return; glMatrixMode(mode); }
void FeedbackRecorder::LoadIdentity() { if (reject_inside_begin_end()) return; glLoadIdentity(); }
void FeedbackRecorder::LoadMatrixf(const GLfloat* m) { if (reject_inside_begin_end()) return; glLoadMatrixf(m); }
void FeedbackRecorder::LoadMatrixd(const GLdouble* m) { if (reject_inside_begin_end()) return; glLoadMatrixd(m); }
void FeedbackRecorder::MultMatrixf(const GLfloat* m) { if (reject_inside_begin_end()) return; glMultMatrixf(m); }
void FeedbackRecorder::MultMatrixd(const GLdouble* m) { if (reject_inside_begin_end()) return; glMultMatrixd(m); }
void FeedbackRecorder::PushMatrix() { if (reject_inside_begin_end()) return; glPushMatrix(); }
void FeedbackRecorder::PopMatrix() { if (reject_inside_begin_end()) return; glPopMatrix(); }
void FeedbackRecorder::Translatef(GLfloat x, GLfloat y, GLfloat z) { if (reject_inside_begin_end()) return; glTranslatef(x, y, z); }
void FeedbackRecorder::Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { if (reject_inside_begin_end()) return; glRotatef(a, x, y, z); }
void FeedbackRecorder::Scalef(GLfloat x, GLfloat y, GLfloat z) { if (reject_inside_begin_end()) return; glScalef(x, y, z); }
void FeedbackRecorder::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { if (reject_inside_begin_end()) return; glFrustum(l, r, b, t, n, f); }
void FeedbackRecorder::Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { if (reject_inside_begin_end()) return; glOrtho(l, r, b, t, n, f); }
void FeedbackRecorder::Normal3f(GLfloat x, GLfloat y, GLfloat z) { glNormal3f(x, y, z); }
void FeedbackRecorder::TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { glTexCoord4f(s, t, r, q); }
void FeedbackRecorder::Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { glColor4f(r, g, b, a); }
// The recorder owns the viewport and the framebuffer; these do not affect lighting.
void FeedbackRecorder::Viewport(GLint, GLint, GLsizei w, GLsizei h) {
  if (reject_inside_begin_end()) return;
  if (w < 0 || h < 0) glViewport(0, 0, w, h);  // let GL raise its GL_INVALID_VALUE
}
// Per-fragment state and sizes do not change what feedback returns; GL keeps them (and raises its
// errors). A polygon mode would (lines instead of triangles), so GL sees only invalid ones.
void FeedbackRecorder::DepthFunc(GLenum func) { if (reject_inside_begin_end()) return; glDepthFunc(func); }
void FeedbackRecorder::DepthMask(GLboolean flag) { if (reject_inside_begin_end()) return; glDepthMask(flag); }
void FeedbackRecorder::CullFace(GLenum mode) { if (reject_inside_begin_end()) return; glCullFace(mode); }
void FeedbackRecorder::PolygonMode(GLenum face, GLenum mode) {
  if (reject_inside_begin_end()) return;
  const bool valid_face = face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
  if (!valid_face || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) glPolygonMode(face, mode);
}
void FeedbackRecorder::Scissor(GLint x, GLint y, GLsizei w, GLsizei h) { if (reject_inside_begin_end()) return; glScissor(x, y, w, h); }
void FeedbackRecorder::PointSize(GLfloat size) { if (reject_inside_begin_end()) return; glPointSize(size); }
void FeedbackRecorder::LineWidth(GLfloat width) { if (reject_inside_begin_end()) return; glLineWidth(width); }
void FeedbackRecorder::PolygonOffset(GLfloat factor, GLfloat units) { if (reject_inside_begin_end()) return; glPolygonOffset(factor, units); }
void FeedbackRecorder::ClearColor(GLfloat, GLfloat, GLfloat, GLfloat) { reject_inside_begin_end(); }
void FeedbackRecorder::ClearDepth(GLdouble) { reject_inside_begin_end(); }
// The maps reach GL; what GL evaluates from them is drawn inside GL, where feedback of single
// vertices cannot follow: a script that evaluates is compared by its image instead.
void FeedbackRecorder::Map1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  if (reject_inside_begin_end()) return;
  glMap1f(target, u1, u2, stride, order, points);
}
void FeedbackRecorder::Map2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                             GLint vstride, GLint vorder, const GLfloat* points) {
  if (reject_inside_begin_end()) return;
  glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void FeedbackRecorder::MapGrid1f(GLint n, GLfloat u1, GLfloat u2) { if (reject_inside_begin_end()) return; glMapGrid1f(n, u1, u2); }
void FeedbackRecorder::MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  if (reject_inside_begin_end()) return;
  glMapGrid2f(un, u1, u2, vn, v1, v2);
}
void FeedbackRecorder::EvalCoord1f(GLfloat) { evaluated(); }
void FeedbackRecorder::EvalCoord2f(GLfloat, GLfloat) { evaluated(); }
void FeedbackRecorder::EvalPoint1(GLint) { evaluated(); }
void FeedbackRecorder::EvalPoint2(GLint, GLint) { evaluated(); }
void FeedbackRecorder::EvalMesh1(GLenum, GLint, GLint) { evaluated(); }
void FeedbackRecorder::EvalMesh2(GLenum, GLint, GLint, GLint, GLint) { evaluated(); }
void FeedbackRecorder::evaluated() {
  if (sink_ && failure_.empty()) failure_ = "evaluated vertices (glEvalCoord, glEvalPoint, glEvalMesh) are drawn inside GL, out of feedback's reach: compare this script's image";
}
void FeedbackRecorder::Clear(GLbitfield mask) { if (reject_inside_begin_end()) return; if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)) glClear(mask); }

void FeedbackRecorder::GetFloatv(GLenum pname, GLfloat* params) {
  if (reject_inside_begin_end()) return;
  glGetFloatv(pname, params);
}

GLenum FeedbackRecorder::GetError() {
  if (in_begin_) return GL_NO_ERROR;  // glGetError is itself an error inside glBegin/glEnd; ask after glEnd
  if (begin_error_ != GL_NO_ERROR) {
    const GLenum e = begin_error_;
    begin_error_ = GL_NO_ERROR;
    return e;
  }
  return glGetError();
}

void FeedbackRecorder::Begin(GLenum mode) {
  // The real glBegin is never issued here; GL's own checks are reproduced instead.
  if (reject_inside_begin_end()) return;
  if (mode > GL_POLYGON) { begin_error_ = GL_INVALID_ENUM; return; }
  in_begin_ = true;
  glGetDoublev(GL_MODELVIEW_MATRIX, glm::value_ptr(modelview_));
  glGetDoublev(GL_PROJECTION_MATRIX, glm::value_ptr(projection_));
}

void FeedbackRecorder::End() {
  if (!in_begin_) { if (begin_error_ == GL_NO_ERROR) begin_error_ = GL_INVALID_OPERATION; return; }
  in_begin_ = false;
}

void FeedbackRecorder::Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  if (!in_begin_ || !sink_) return;
  const glm::vec4 v(x, y, z, w);
  const glm::dvec4 V = modelview_ * glm::dvec4(v);

  // Helper corners v + e_a and v + e_b (object basis vectors), whose eye-space offsets are
  // columns of the modelview. Pick the pair and a fourth eye direction that keep the basis
  // [V, M e_a, M e_b, d] best conditioned, then map it onto clip space so that V lands at the
  // centre and the helpers to its right and above.
  const glm::dvec4 eye_dirs[4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  double best = -1;
  int best_a = 0, best_b = 1;
  glm::dmat4 best_basis(1.0);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      if (a == b) continue;
      for (const glm::dvec4& d : eye_dirs) {
        glm::dmat4 basis(V, modelview_[a], modelview_[b], d);
        for (int c = 0; c < 4; ++c) {
          const double len = glm::length(basis[c]);
          if (len > 0) basis[c] /= len;
        }
        const double det = std::abs(glm::determinant(basis));
        if (det > best) {
          best = det;
          best_a = a;
          best_b = b;
          best_basis = glm::dmat4(V, modelview_[a], modelview_[b], d);
        }
      }
    }
  const glm::dmat4 target(glm::dvec4(0, 0, 0, 1), glm::dvec4(0.5, 0, 0, 0), glm::dvec4(0, 0.5, 0, 0),
                          glm::dvec4(0, 0, 0.5, 0));
  const glm::dmat4 P = target * glm::inverse(best_basis);
  glm::vec4 ha = v, hb = v;
  ha[best_a] += 1.0f;
  hb[best_b] += 1.0f;

  GLint mode = GL_MODELVIEW;
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(glm::value_ptr(P));

  glFeedbackBuffer(static_cast<GLsizei>(feedback_.size()), GL_3D_COLOR, feedback_.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_TRIANGLES);
  glVertex4fv(glm::value_ptr(v)); glVertex4fv(glm::value_ptr(ha)); glVertex4fv(glm::value_ptr(hb));  // CCW
  glVertex4fv(glm::value_ptr(v)); glVertex4fv(glm::value_ptr(hb)); glVertex4fv(glm::value_ptr(ha));  // CW
  glEnd();
  const GLint count = glRenderMode(GL_RENDER);

  glLoadMatrixd(glm::value_ptr(projection_));
  glMatrixMode(static_cast<GLenum>(mode));

  // Each polygon: GL_POLYGON_TOKEN, n, then n vertices of (x, y, z, r, g, b, a). The vertex
  // nearest the viewport centre is V itself.
  std::array<glm::vec4, 2> colors{};
  int polygons = 0;
  for (GLint i = 0; i + 1 < count && polygons < 2;) {
    if (feedback_[i] != GL_POLYGON_TOKEN) { failure_ = "unexpected feedback token"; return; }
    const int n = static_cast<int>(feedback_[i + 1]);
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      const float* p = &feedback_[i + 2 + 7 * k];
      const double d = std::hypot(p[0] - kBufferSize / 2.0, p[1] - kBufferSize / 2.0);
      if (d < nearest) { nearest = d; colors[polygons] = glm::vec4(p[3], p[4], p[5], p[6]); }
    }
    i += 2 + 7 * n;
    ++polygons;
  }
  if (polygons != 2) {
    failure_ = "feedback returned " + std::to_string(polygons) + " of 2 triangles";
    sink_({glm::vec4(std::nanf("")), glm::vec4(std::nanf(""))});
    return;
  }
  GLint front_face = GL_CCW;
  glGetIntegerv(GL_FRONT_FACE, &front_face);
  const bool ccw_is_front = front_face == GL_CCW;
  sink_({ccw_is_front ? colors[0] : colors[1], ccw_is_front ? colors[1] : colors[0]});
}

FixedFunctionDrawer::FixedFunctionDrawer(int width, int height) : FeedbackRecorder(nullptr) {
  glViewport(0, 0, width, height);
}

void FixedFunctionDrawer::Begin(GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (mode > GL_POLYGON) { begin_error_ = GL_INVALID_ENUM; return; }
  glBegin(mode);
  in_begin_ = true;
}

void FixedFunctionDrawer::End() {
  if (!in_begin_) { if (begin_error_ == GL_NO_ERROR) begin_error_ = GL_INVALID_OPERATION; return; }
  glEnd();
  in_begin_ = false;
}

void FixedFunctionDrawer::Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  if (in_begin_) glVertex4f(x, y, z, w);
}

void FixedFunctionDrawer::Enable(GLenum cap) {
  if (cap == GL_CULL_FACE || cap == GL_SCISSOR_TEST) {
    if (!reject_inside_begin_end()) glEnable(cap);
    return;
  }
  FeedbackRecorder::Enable(cap);
}

void FixedFunctionDrawer::Disable(GLenum cap) {
  if (cap == GL_CULL_FACE || cap == GL_SCISSOR_TEST) {
    if (!reject_inside_begin_end()) glDisable(cap);
    return;
  }
  FeedbackRecorder::Disable(cap);
}

void FixedFunctionDrawer::PolygonMode(GLenum face, GLenum mode) {
  if (reject_inside_begin_end()) return;
  glPolygonMode(face, mode);
}

void FixedFunctionDrawer::Viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (reject_inside_begin_end()) return;
  glViewport(x, y, width, height);
}

void FixedFunctionDrawer::EvalCoord1f(GLfloat u) { glEvalCoord1f(u); }
void FixedFunctionDrawer::EvalCoord2f(GLfloat u, GLfloat v) { glEvalCoord2f(u, v); }
void FixedFunctionDrawer::EvalPoint1(GLint i) { glEvalPoint1(i); }
void FixedFunctionDrawer::EvalPoint2(GLint i, GLint j) { glEvalPoint2(i, j); }
void FixedFunctionDrawer::EvalMesh1(GLenum mode, GLint i1, GLint i2) {
  if (reject_inside_begin_end()) return;
  glEvalMesh1(mode, i1, i2);
}
void FixedFunctionDrawer::EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (reject_inside_begin_end()) return;
  glEvalMesh2(mode, i1, i2, j1, j2);
}

void FixedFunctionDrawer::ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  if (reject_inside_begin_end()) return;
  glClearColor(r, g, b, a);
}

void FixedFunctionDrawer::ClearDepth(GLdouble depth) {
  if (reject_inside_begin_end()) return;
  glClearDepth(depth);
}

void FixedFunctionDrawer::Clear(GLbitfield mask) {
  if (reject_inside_begin_end()) return;
  glClear(mask);  // the viewport is the whole image, so a clear covers it; GL checks the mask
}

void FixedFunctionDrawer::ShadeModel(GLenum mode) {
  if (reject_inside_begin_end()) return;
  glShadeModel(mode);
}

}  // namespace ffl
