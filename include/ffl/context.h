// State stage: a GL-shaped context. Every call validates first and changes state only when
// valid (GL 2.1 section 2.5: "the command is ignored" on error); the apply step cannot fail.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/evaluators.h"
#include "ffl/gl_api.h"
#include "ffl/state.h"

namespace ffl {

class Context;

// Receives immediate-mode geometry as it is specified. on_vertex sees the context exactly as GL
// would light that vertex: current normal, colour, material and modelview.
class VertexListener {
 public:
  virtual ~VertexListener() = default;
  virtual void on_begin(const Context&, GLenum /*mode*/) {}
  virtual void on_vertex(const Context&, const glm::vec4& object_position) = 0;
  virtual void on_end(const Context&) {}
  // glClear, after validation: the mask it cleared (a frame's background is clear_color()).
  virtual void on_clear(const Context&, GLbitfield /*mask*/) {}
};

struct ContextLimits {
  int max_lights = kDefaultMaxLights;  // reported as GL_MAX_LIGHTS
  int max_modelview_depth = 32;        // Mesa's values; GL 2.1 requires at least 32 and 2
  int max_projection_depth = 32;
  int max_texture_depth = 10;
  int max_attrib_depth = 16;           // GL_MAX_ATTRIB_STACK_DEPTH
};

// What GL draws a primitive with besides its lighting: the rasterisation settings and
// per-fragment tests that ffl's drawing paths reproduce (GL's initial values).
struct RasterState {
  bool depth_test = false;
  GLenum depth_func = gl::LESS;
  bool depth_mask = true;
  float clear_depth = 1.0f;  // glClearDepth, clamped to [0, 1]
  bool cull_face = false;
  GLenum cull_face_mode = gl::BACK;
  std::array<GLenum, 2> polygon_mode{gl::FILL, gl::FILL};  // front, back
  // In window pixels; a width of 0 (never set) is the whole frame.
  std::array<GLint, 4> viewport{0, 0, 0, 0};
  bool scissor_test = false;
  std::array<GLint, 4> scissor{0, 0, 0, 0};
  float point_size = 1.0f;
  float line_width = 1.0f;
  // glPolygonOffset, and its enables for filled, line and point polygons.
  float offset_factor = 0.0f, offset_units = 0.0f;
  bool offset_fill = false, offset_line = false, offset_point = false;
  friend bool operator==(const RasterState&, const RasterState&) = default;
};

// The GL 2.1 capabilities that Context accepts and reports without modelling them (blending,
// fog, textures, stencil, ...): nothing ffl draws depends on them.
bool is_unmodelled_capability(GLenum cap);

class Context final : public GlApi {
 public:
  explicit Context(ContextLimits limits = {});

  // --- GlApi (the GL calls) ---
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
  void IndexedVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w, std::uint32_t element) override;
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) override;
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) override;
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
  // The groups ffl holds: CURRENT (colour, normal), LIGHTING, ENABLE, TRANSFORM (matrix mode,
  // normalize, rescale), POLYGON (culling, front face, polygon mode), COLOR_BUFFER (clear
  // colour), DEPTH_BUFFER (depth test, function and mask), VIEWPORT, SCISSOR, POINT (size) and
  // LINE (width), EVAL (maps, grids, their enables); other bits are accepted and hold nothing here.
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
  GLenum GetError() override;  // returns and clears the first recorded error

  // --- Further GL calls ---
  GLboolean IsEnabled(GLenum cap);
  void GetLightfv(GLenum light, GLenum pname, GLfloat* params);
  void GetLightiv(GLenum light, GLenum pname, GLint* params);
  void GetMaterialfv(GLenum face, GLenum pname, GLfloat* params);
  void GetMaterialiv(GLenum face, GLenum pname, GLint* params);
  void GetFloatv(GLenum pname, GLfloat* params) override;
  void GetIntegerv(GLenum pname, GLint* params);
  void Translated(GLdouble x, GLdouble y, GLdouble z);
  void Rotated(GLdouble angle_degrees, GLdouble x, GLdouble y, GLdouble z);
  void Scaled(GLdouble x, GLdouble y, GLdouble z);
  void Vertex3f(GLfloat x, GLfloat y, GLfloat z) { Vertex4f(x, y, z, 1.0f); }
  void Color3f(GLfloat r, GLfloat g, GLfloat b) { Color4f(r, g, b, 1.0f); }

  // --- Read access for the lighting paths ---
  const LightingState& state() const { return state_; }
  const glm::mat4& modelview() const { return stacks_[0].back(); }
  const glm::mat4& projection() const { return stacks_[1].back(); }
  const glm::vec3& current_normal() const { return current_normal_; }
  const glm::vec4& current_color() const { return current_color_; }
  const glm::vec4& current_texcoord() const { return current_texcoord_; }
  // The glDrawElements element of the vertex being specified (IndexedVertex4f), else kNoElement.
  static constexpr std::uint32_t kNoElement = UINT32_MAX;
  std::uint32_t vertex_element() const { return vertex_element_; }
  const glm::mat4& texture_matrix() const { return stacks_[2].back(); }
  const std::array<GLint, 4>& viewport() const { return raster_.viewport; }
  const RasterState& raster() const { return raster_; }
  const glm::vec4& clear_color() const { return clear_color_; }
  // Depths of the modelview, projection and texture stacks.
  std::array<int, 3> stack_depths() const {
    return {static_cast<int>(stacks_[0].size()), static_cast<int>(stacks_[1].size()), static_cast<int>(stacks_[2].size())};
  }
  bool inside_begin_end() const { return begin_mode_ != kNoPrimitive; }
  // Increments on every change to state(); lets observers snapshot the state only when needed.
  std::uint64_t state_version() const { return state_version_; }
  const ContextLimits& limits() const { return limits_; }

  void set_vertex_listener(VertexListener* listener) { listener_ = listener; }
  // Reproduces Mesa's departures from GL 2.1's state machine (docs/MESA_DIFFERENCES.md): its
  // glPopAttrib(GL_ENABLE_BIT) leaves the GL_LIGHTi enables as they are.
  void set_match_mesa(bool on) { match_mesa_ = on; }

  // Records a GL error (the first one sticks until GetError), for front ends that validate
  // arguments of their own: the C API's null pointers and tessellation counts.
  void record_error(GLenum error);
  // Counts every error recorded, also those GL's one flag drops: a front end that passes a call
  // on to a driver as well (the live libGL) does so only if this did not move.
  std::uint64_t errors_recorded() const { return errors_recorded_; }

 private:
  static constexpr GLenum kNoPrimitive = 0xFFFFFFFFu;

  bool reject_inside_begin_end();
  Light* light_for(GLenum light);  // nullptr (and INVALID_ENUM) when out of range
  void set_light(GLenum light, GLenum pname, const float* values, int count);
  void set_material(GLenum face, GLenum pname, const float* values, int count);
  void set_light_model(GLenum pname, const float* values, int count);
  void apply_color_material();
  void get_as_ints(const std::function<void(float*)>& get_floats, GLint* params, int count, bool color);
  bool set_capability(GLenum cap, bool value);
  std::vector<glm::mat4>& current_stack();
  // What glPushAttrib saved; PopAttrib restores the groups in `mask` only.
  struct AttribFrame {
    GLbitfield mask;
    LightingState state;
    glm::vec3 normal;
    glm::vec4 color;
    glm::vec4 texcoord;
    int matrix_mode_index;
    RasterState raster;
    Evaluators evaluators;
    glm::vec4 clear_color;
    std::uint64_t other_capabilities;
  };
  void mult_current(const glm::mat4& m);
  // A vertex from an evaluator: its normal and colour for it alone (section 5.1).
  void emit_evaluated(const EvaluatedPoint& p);

  ContextLimits limits_;
  LightingState state_;
  std::array<std::vector<glm::mat4>, 3> stacks_;  // modelview, projection, texture
  int matrix_mode_index_ = 0;
  glm::vec3 current_normal_{0.0f, 0.0f, 1.0f};         // table 6.5
  glm::vec4 current_color_{1.0f, 1.0f, 1.0f, 1.0f};    // table 6.5
  glm::vec4 current_texcoord_{0.0f, 0.0f, 0.0f, 1.0f};  // table 6.5, unit 0
  std::uint32_t vertex_element_ = kNoElement;
  RasterState raster_;
  Evaluators evaluators_;
  glm::vec4 clear_color_{0.0f, 0.0f, 0.0f, 0.0f};
  // GL 2.1's other capabilities (blending, fog, textures, ...): accepted and reported by
  // glIsEnabled as GL would, though nothing ffl draws depends on them.
  std::uint64_t other_capabilities_ = 0;
  std::vector<AttribFrame> attrib_stack_;
  GLenum begin_mode_ = kNoPrimitive;
  GLenum error_ = gl::NO_ERROR;
  std::uint64_t errors_recorded_ = 0;
  std::uint64_t state_version_ = 0;
  VertexListener* listener_ = nullptr;
  bool match_mesa_ = false;
};

}  // namespace ffl
