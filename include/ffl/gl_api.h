// State stage: the GL 1.x entry points that ffl models, as an interface. ffl's Context implements
// it; the reference back ends implement it on a real GL, so one call script drives both.
#pragma once

#include <cstdint>

#include "ffl/gl_enums.h"

namespace ffl {

class GlApi {
 public:
  virtual ~GlApi() = default;

  virtual void Enable(GLenum cap) = 0;
  virtual void Disable(GLenum cap) = 0;

  virtual void Lightf(GLenum light, GLenum pname, GLfloat param) = 0;
  virtual void Lighti(GLenum light, GLenum pname, GLint param) = 0;
  virtual void Lightfv(GLenum light, GLenum pname, const GLfloat* params) = 0;
  virtual void Lightiv(GLenum light, GLenum pname, const GLint* params) = 0;
  virtual void Materialf(GLenum face, GLenum pname, GLfloat param) = 0;
  virtual void Materiali(GLenum face, GLenum pname, GLint param) = 0;
  virtual void Materialfv(GLenum face, GLenum pname, const GLfloat* params) = 0;
  virtual void Materialiv(GLenum face, GLenum pname, const GLint* params) = 0;
  virtual void LightModelf(GLenum pname, GLfloat param) = 0;
  virtual void LightModeli(GLenum pname, GLint param) = 0;
  virtual void LightModelfv(GLenum pname, const GLfloat* params) = 0;
  virtual void LightModeliv(GLenum pname, const GLint* params) = 0;
  virtual void ColorMaterial(GLenum face, GLenum mode) = 0;
  virtual void ShadeModel(GLenum mode) = 0;
  virtual void FrontFace(GLenum mode) = 0;

  virtual void MatrixMode(GLenum mode) = 0;
  virtual void LoadIdentity() = 0;
  virtual void LoadMatrixf(const GLfloat* m) = 0;
  virtual void LoadMatrixd(const GLdouble* m) = 0;
  virtual void MultMatrixf(const GLfloat* m) = 0;
  virtual void MultMatrixd(const GLdouble* m) = 0;
  virtual void PushMatrix() = 0;
  virtual void PopMatrix() = 0;
  virtual void Translatef(GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Rotatef(GLfloat angle_degrees, GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Scalef(GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) = 0;
  virtual void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) = 0;

  virtual void Begin(GLenum mode) = 0;
  virtual void End() = 0;
  virtual void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) = 0;
  // glVertex of element `element` of glDrawElements's arrays. Within one primitive the same
  // element is the same vertex, so a drawer may stream it once and draw by index; GL itself
  // sees a glVertex.
  virtual void IndexedVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w, std::uint32_t element) {
    (void)element;
    Vertex4f(x, y, z, w);
  }
  virtual void Normal3f(GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) = 0;
  // Texture unit 0's coordinates (s, t, r, q): carried with each vertex, not lit.
  virtual void TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) = 0;

  // Evaluators (GL 2.1 section 5.1); stride counts floats.
  virtual void Map1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) = 0;
  virtual void Map2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                     GLint vstride, GLint vorder, const GLfloat* points) = 0;
  virtual void MapGrid1f(GLint n, GLfloat u1, GLfloat u2) = 0;
  virtual void MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) = 0;
  virtual void EvalCoord1f(GLfloat u) = 0;
  virtual void EvalCoord2f(GLfloat u, GLfloat v) = 0;
  virtual void EvalPoint1(GLint i) = 0;
  virtual void EvalPoint2(GLint i, GLint j) = 0;
  virtual void EvalMesh1(GLenum mode, GLint i1, GLint i2) = 0;
  virtual void EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) = 0;

  virtual void PushAttrib(GLbitfield mask) = 0;
  virtual void PopAttrib() = 0;

  virtual void Viewport(GLint x, GLint y, GLsizei width, GLsizei height) = 0;
  virtual void DepthFunc(GLenum func) = 0;
  virtual void DepthMask(GLboolean flag) = 0;
  virtual void CullFace(GLenum mode) = 0;
  virtual void PolygonMode(GLenum face, GLenum mode) = 0;
  virtual void Scissor(GLint x, GLint y, GLsizei width, GLsizei height) = 0;
  virtual void PointSize(GLfloat size) = 0;
  virtual void LineWidth(GLfloat width) = 0;
  virtual void PolygonOffset(GLfloat factor, GLfloat units) = 0;
  virtual void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) = 0;
  virtual void ClearDepth(GLdouble depth) = 0;
  virtual void Clear(GLbitfield mask) = 0;

  virtual GLenum GetError() = 0;
  // State queries; display lists do not compile them.
  virtual void GetFloatv(GLenum pname, GLfloat* params) = 0;
};

}  // namespace ffl
