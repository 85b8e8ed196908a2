// Reference back end: Mesa's real fixed-function pipeline through OSMesa, read back per vertex
// with GL_FEEDBACK (DESIGN.md section 3). Only the GL-facing libraries, the command line and
// compat_tests include this.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/gl_api.h"

namespace ffl {

// Lit, clamped primary colours of one glVertex as Mesa computes them. Feedback carries no
// secondary colour.
struct ReferenceVertex {
  glm::vec4 front;
  glm::vec4 back;
};

// A current OSMesa context (compatibility profile) drawing into a float RGBA buffer, with a
// depth buffer. One per thread at a time. Feedback needs only the small default size.
class OsmesaContext {
 public:
  explicit OsmesaContext(int width = 32, int height = 32);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  bool ok() const { return ok_; }
  std::string renderer() const;
  // The colour buffer, bottom row first, as GL wrote it (call glFinish first).
  const std::vector<float>& pixels() const { return buffer_; }

  // For drawing a picture with GL's fixed-function stages: the whole buffer as viewport,
  // colour cleared to `background` and depth to 1, fragment colours clamped. The depth test
  // stays as GL starts it (off): the drawing sets its own.
  void begin_frame(const glm::vec4& background = glm::vec4(0.0f));
  // After glFinish, the buffer clamped to [0, 1] as a fixed-point framebuffer stores it.
  std::vector<float> clamped_pixels() const;

 private:
  int width_, height_;
  void* context_ = nullptr;
  std::vector<float> buffer_;
  bool ok_ = false;
};

// What OSMesa reports at run time, "GL_VERSION | GL_RENDERER" (for `ffl --version`), or why no
// context could be made.
std::string osmesa_version();

// A GlApi over the current GL context that forwards state calls to GL and, for every glVertex
// between glBegin/glEnd, asks GL for that vertex's front and back colour: each vertex is fed
// back twice as the first corner of a tiny triangle, once counter-clockwise and once clockwise,
// under a projection built for that vertex so that nothing is clipped. The projection never
// enters lighting, which works in eye space.
class FeedbackRecorder : public GlApi {
 public:
  using VertexSink = std::function<void(const ReferenceVertex&)>;
  // Each vertex read back goes to `sink` (none: nothing is read back, the state calls alone
  // reach GL, as the bench needs).
  explicit FeedbackRecorder(VertexSink sink = nullptr);
  // Non-empty when feedback returned something unexpected; vertices() is unreliable then.
  const std::string& failure() const { return failure_; }

  void Enable(GLenum cap) override;
  void Disable(GLenum cap) override;
  void Lightf(GLenum light, GLenum pname, GLfloat param) override;
  void Lighti(GLenum light, GLenum pname, GLint param) override;
  void Lightfv(GLenum light, GLenum pname, const GLfloat* params) override;
  void Lightiv(GLenum light, GLenum pname, const GLint* params) override;
  void Materialf(GLenum face, GLenum pname, GLfloat param) override;
  void Materiali(GLenum face, GLenum pname, GLint param) override;
  void Materialfv(GLenum face, GLenum pname, const GLfloat* params) override;
  void Materialiv(GLenum face, GLenum pname, const GLint* params) override;
  void LightModelf(GLenum pname, GLfloat param) override;
  void LightModeli(GLenum pname, GLint param) override;
  void LightModelfv(GLenum pname, const GLfloat* params) override;
  void LightModeliv(GLenum pname, const GLint* params) override;
  void ColorMaterial(GLenum face, GLenum mode) override;
  void ShadeModel(GLenum mode) override;
  void FrontFace(GLenum mode) override;
  void MatrixMode(GLenum mode) override;
  void LoadIdentity() override;
  void LoadMatrixf(const GLfloat* m) override;
  void LoadMatrixd(const GLdouble* m) override;
  void MultMatrixf(const GLfloat* m) override;
  void MultMatrixd(const GLdouble* m) override;
  void PushMatrix() override;
  void PopMatrix() override;
  void Translatef(GLfloat x, GLfloat y, GLfloat z) override;
  void Rotatef(GLfloat angle_degrees, GLfloat x, GLfloat y, GLfloat z) override;
  void Scalef(GLfloat x, GLfloat y, GLfloat z) override;
  void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override;
  void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override;
  void Begin(GLenum mode) override;
  void End() override;
  void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) override;
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) override;
  void TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) override;
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void Map1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) override;
  void Map2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
             GLint vorder, const GLfloat* points) override;
  void MapGrid1f(GLint n, GLfloat u1, GLfloat u2) override;
  void MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) override;
  void EvalCoord1f(GLfloat u) override;
  void EvalCoord2f(GLfloat u, GLfloat v) override;
  void EvalPoint1(GLint i) override;
  void EvalPoint2(GLint i, GLint j) override;
  void EvalMesh1(GLenum mode, GLint i1, GLint i2) override;
  void EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) override;
  void PushAttrib(GLbitfield mask) override;
  void PopAttrib() override;
  void Viewport(GLint x, GLint y, GLsizei width, GLsizei height) override;
  void DepthFunc(GLenum func) override;
  void DepthMask(GLboolean flag) override;
  void CullFace(GLenum mode) override;
  void PolygonMode(GLenum face, GLenum mode) override;
  void Scissor(GLint x, GLint y, GLsizei width, GLsizei height) override;
  void PointSize(GLfloat size) override;
  void LineWidth(GLfloat width) override;
  void PolygonOffset(GLfloat factor, GLfloat units) override;
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void ClearDepth(GLdouble depth) override;
  void Clear(GLbitfield mask) override;
  GLenum GetError() override;
  void GetFloatv(GLenum pname, GLfloat* params) override;

 protected:
  bool reject_inside_begin_end();
  void evaluated();

  bool in_begin_ = false;
  GLenum begin_error_ = 0;    // errors the recorder raises for GL (calls inside glBegin/glEnd)

 private:
  glm::dmat4 modelview_{1.0};  // fetched at glBegin; GL forbids changing it inside
  glm::dmat4 projection_{1.0};
  VertexSink sink_;
  std::vector<float> feedback_;
  std::string failure_;
};

// The same calls drawn for real by Mesa's fixed-function pipeline into the current context's
// framebuffer: the reference image, with the program's viewport, culling, polygon modes, depth
// and scissor state, as the program set them.
class FixedFunctionDrawer final : public FeedbackRecorder {
 public:
  FixedFunctionDrawer(int width, int height);
  // Culling, the scissor test, polygon modes and the viewport reach GL here: they change the
  // picture (feedback keeps them off).
  void Enable(GLenum cap) override;
  void Disable(GLenum cap) override;
  void PolygonMode(GLenum face, GLenum mode) override;
  void Viewport(GLint x, GLint y, GLsizei width, GLsizei height) override;
  // Mesa's own evaluators draw here.
  void EvalCoord1f(GLfloat u) override;
  void EvalCoord2f(GLfloat u, GLfloat v) override;
  void EvalPoint1(GLint i) override;
  void EvalPoint2(GLint i, GLint j) override;
  void EvalMesh1(GLenum mode, GLint i1, GLint i2) override;
  void EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) override;
  void Begin(GLenum mode) override;
  void End() override;
  void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) override;
  void ShadeModel(GLenum mode) override;
  // A colour clear clears the picture to the script's clear colour, as in GL.
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void ClearDepth(GLdouble depth) override;
  void Clear(GLbitfield mask) override;
};

}  // namespace ffl
