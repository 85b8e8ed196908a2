// State stage: GL 2.1 sections 2.5 (errors), 2.11 (matrices), 2.14.1-2.14.3 (lighting state):
// validate, then apply. A rejected call records its error and changes nothing.
#include "ffl/context.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace ffl {
namespace {

constexpr float kMaxSpotExponent = 128.0f;  // GL_MAX_SPOT_EXPONENT is not in GL 2.1: fixed 128
constexpr float kMaxShininess = 128.0f;

// GL 2.1 table 2.9: a signed integer colour component c maps to (2c + 1) / (2^32 - 1).
float int_to_color(GLint c) { return static_cast<float>((2.0 * c + 1.0) / 4294967295.0); }
// Rounds to the nearest GLint, saturating; NaN reads as 0 (converting it would be undefined).
GLint round_to_int(double v) {
  if (std::isnan(v)) return 0;
  return static_cast<GLint>(std::clamp(std::round(v), -2147483648.0, 2147483647.0));
}
GLint color_to_int(float f) { return round_to_int((4294967295.0 * f - 1.0) / 2.0); }

// The capabilities of GL 2.1 table 6.x that ffl accepts without modelling them, each with its
// bit in Context::other_capabilities_ (fewer than 64).
constexpr GLenum kOtherCapabilities[] = {
    0x0B10 /* POINT_SMOOTH */, 0x0B20 /* LINE_SMOOTH */, 0x0B24 /* LINE_STIPPLE */, 0x0B41 /* POLYGON_SMOOTH */,
    0x0B42 /* POLYGON_STIPPLE */, 0x0B60 /* FOG */, 0x0B90 /* STENCIL_TEST */, 0x0BC0 /* ALPHA_TEST */,
    0x0BD0 /* DITHER */, 0x0BE2 /* BLEND */, 0x0BF1 /* INDEX_LOGIC_OP */, 0x0BF2 /* COLOR_LOGIC_OP */,
    0x0C60 /* TEXTURE_GEN_S */, 0x0C61 /* TEXTURE_GEN_T */, 0x0C62 /* TEXTURE_GEN_R */,
    0x0C63 /* TEXTURE_GEN_Q */, 0x0D91 /* MAP1_INDEX */,
    0x0D93 /* MAP1_TEXTURE_COORD_1 */, 0x0D94 /* MAP1_TEXTURE_COORD_2 */, 0x0D95 /* MAP1_TEXTURE_COORD_3 */,
    0x0D96 /* MAP1_TEXTURE_COORD_4 */, 0x0DB1 /* MAP2_INDEX */, 0x0DB3 /* MAP2_TEXTURE_COORD_1 */,
    0x0DB4 /* MAP2_TEXTURE_COORD_2 */, 0x0DB5 /* MAP2_TEXTURE_COORD_3 */, 0x0DB6 /* MAP2_TEXTURE_COORD_4 */, 0x0DE0 /* TEXTURE_1D */,
    0x0DE1 /* TEXTURE_2D */, 0x3000 /* CLIP_PLANE0 */, 0x3001, 0x3002, 0x3003, 0x3004, 0x3005,
    0x806F /* TEXTURE_3D */, 0x809D /* MULTISAMPLE */, 0x809E /* SAMPLE_ALPHA_TO_COVERAGE */,
    0x809F /* SAMPLE_ALPHA_TO_ONE */, 0x80A0 /* SAMPLE_COVERAGE */, 0x8458 /* COLOR_SUM */, 0x8513 /* TEXTURE_CUBE_MAP */,
    0x8642 /* VERTEX_PROGRAM_POINT_SIZE */, 0x8643 /* VERTEX_PROGRAM_TWO_SIDE */, 0x8861 /* POINT_SPRITE */};
static_assert(std::size(kOtherCapabilities) <= 64);

// The bit of an accepted, unmodelled capability; -1 for any other value.
int other_capability_bit(GLenum cap) {
  for (size_t i = 0; i < std::size(kOtherCapabilities); ++i)
    if (kOtherCapabilities[i] == cap) return static_cast<int>(i);
  return -1;
}

bool is_color_pname(GLenum pname) {
  return pname == gl::AMBIENT || pname == gl::DIFFUSE || pname == gl::SPECULAR ||
         pname == gl::EMISSION || pname == gl::AMBIENT_AND_DIFFUSE || pname == gl::LIGHT_MODEL_AMBIENT;
}

bool valid_face(GLenum face) { return face == gl::FRONT || face == gl::BACK || face == gl::FRONT_AND_BACK; }

// Converts integer parameters the way GL 2.1 section 2.14.2 says: colours are mapped with
// table 2.9, everything else converts directly.
template <int N>
std::array<float, N> ints_to_floats(GLenum pname, const GLint* params, int count) {
  std::array<float, N> out{};
  for (int i = 0; i < count; ++i)
    out[i] = is_color_pname(pname) ? int_to_color(params[i]) : static_cast<float>(params[i]);
  return out;
}

}  // namespace

bool is_unmodelled_capability(GLenum cap) { return other_capability_bit(cap) >= 0; }

Context::Context(ContextLimits limits) : limits_(limits), state_(limits.max_lights) {
  for (auto& stack : stacks_) stack.assign(1, glm::mat4(1.0f));
}

void Context::record_error(GLenum error) {
  ++errors_recorded_;
  if (error_ == gl::NO_ERROR) error_ = error;  // GL keeps the first error until glGetError
}

GLenum Context::GetError() {
  const GLenum e = error_;
  error_ = gl::NO_ERROR;
  return e;
}

bool Context::reject_inside_begin_end() {
  if (!inside_begin_end()) return false;
  record_error(gl::INVALID_OPERATION);
  return true;
}

// ---------------------------------------------------------------- enables

bool Context::set_capability(GLenum cap, bool value) {
  if (cap >= gl::LIGHT0 && cap < gl::LIGHT0 + state_.lights.size()) {
    state_.lights[cap - gl::LIGHT0].enabled = value;
    return true;
  }
  if (evaluators_.set_enabled(cap, value)) return true;
  switch (cap) {
    case gl::LIGHTING: state_.lighting = value; return true;
    case gl::NORMALIZE: state_.normalize = value; return true;
    case gl::RESCALE_NORMAL: state_.rescale_normal = value; return true;
    case gl::COLOR_MATERIAL:
      state_.color_material.enabled = value;
      // Section 2.14.3: while enabled, the tracked material follows the current colour, starting now.
      if (value) apply_color_material();
      return true;
    case gl::CULL_FACE: raster_.cull_face = value; return true;
    case gl::DEPTH_TEST: raster_.depth_test = value; return true;
    case gl::SCISSOR_TEST: raster_.scissor_test = value; return true;
    case gl::POLYGON_OFFSET_FILL: raster_.offset_fill = value; return true;
    case gl::POLYGON_OFFSET_LINE: raster_.offset_line = value; return true;
    case gl::POLYGON_OFFSET_POINT: raster_.offset_point = value; return true;
    default: break;
  }
  const int bit = other_capability_bit(cap);
  if (bit < 0) return false;
  if (value) other_capabilities_ |= std::uint64_t(1) << bit;
  else other_capabilities_ &= ~(std::uint64_t(1) << bit);
  return true;
}

void Context::Enable(GLenum cap) {
  if (reject_inside_begin_end()) return;
  if (!set_capability(cap, true)) return record_error(gl::INVALID_ENUM);
  ++state_version_;
}

void Context::Disable(GLenum cap) {
  if (reject_inside_begin_end()) return;
  if (!set_capability(cap, false)) return record_error(gl::INVALID_ENUM);
  ++state_version_;
}

GLboolean Context::IsEnabled(GLenum cap) {
  if (reject_inside_begin_end()) return 0;
  if (cap >= gl::LIGHT0 && cap < gl::LIGHT0 + state_.lights.size())
    return state_.lights[cap - gl::LIGHT0].enabled;
  if (const std::optional<bool> e = evaluators_.enabled(cap)) return *e;
  switch (cap) {
    case gl::LIGHTING: return state_.lighting;
    case gl::NORMALIZE: return state_.normalize;
    case gl::RESCALE_NORMAL: return state_.rescale_normal;
    case gl::COLOR_MATERIAL: return state_.color_material.enabled;
    case gl::CULL_FACE: return raster_.cull_face;
    case gl::DEPTH_TEST: return raster_.depth_test;
    case gl::SCISSOR_TEST: return raster_.scissor_test;
    case gl::POLYGON_OFFSET_FILL: return raster_.offset_fill;
    case gl::POLYGON_OFFSET_LINE: return raster_.offset_line;
    case gl::POLYGON_OFFSET_POINT: return raster_.offset_point;
    default: break;
  }
  const int bit = other_capability_bit(cap);
  if (bit < 0) {
    record_error(gl::INVALID_ENUM);
    return 0;
  }
  return (other_capabilities_ >> bit) & 1;
}

// ---------------------------------------------------------------- lights

Light* Context::light_for(GLenum light) {
  if (light < gl::LIGHT0 || light >= gl::LIGHT0 + state_.lights.size()) {
    record_error(gl::INVALID_ENUM);
    return nullptr;
  }
  return &state_.lights[light - gl::LIGHT0];
}

void Context::set_light(GLenum light, GLenum pname, const float* v, int count) {
  if (reject_inside_begin_end()) return;
  Light* l = light_for(light);
  if (!l) return;
  const int needed = light_param_count(pname);
  if (needed == 0 || (count == 1 && needed != 1)) return record_error(gl::INVALID_ENUM);
  if (v == nullptr) return record_error(gl::INVALID_VALUE);
  switch (pname) {
    case gl::SPOT_EXPONENT:
      if (v[0] < 0.0f || v[0] > kMaxSpotExponent) return record_error(gl::INVALID_VALUE);
      break;
    case gl::SPOT_CUTOFF:
      if ((v[0] < 0.0f || v[0] > 90.0f) && v[0] != 180.0f) return record_error(gl::INVALID_VALUE);
      break;
    case gl::CONSTANT_ATTENUATION: case gl::LINEAR_ATTENUATION: case gl::QUADRATIC_ATTENUATION:
      if (v[0] < 0.0f) return record_error(gl::INVALID_VALUE);
      break;
    default: break;
  }
  const glm::mat4& mv = modelview();
  switch (pname) {
    case gl::AMBIENT: l->ambient = glm::make_vec4(v); break;
    case gl::DIFFUSE: l->diffuse = glm::make_vec4(v); break;
    case gl::SPECULAR: l->specular = glm::make_vec4(v); break;
    // Section 2.14.2: position and spot direction are transformed by the modelview current now.
    case gl::POSITION: l->position = mv * glm::make_vec4(v); break;
    case gl::SPOT_DIRECTION: l->spot_direction = glm::mat3(mv) * glm::make_vec3(v); break;
    case gl::SPOT_EXPONENT: l->spot_exponent = v[0]; break;
    case gl::SPOT_CUTOFF: l->spot_cutoff = v[0]; break;
    case gl::CONSTANT_ATTENUATION: l->constant_attenuation = v[0]; break;
    case gl::LINEAR_ATTENUATION: l->linear_attenuation = v[0]; break;
    case gl::QUADRATIC_ATTENUATION: l->quadratic_attenuation = v[0]; break;
    default: break;
  }
  ++state_version_;
}

void Context::Lightf(GLenum light, GLenum pname, GLfloat param) { set_light(light, pname, &param, 1); }
void Context::Lighti(GLenum light, GLenum pname, GLint param) {
  const float f = static_cast<float>(param);
  set_light(light, pname, &f, 1);
}
void Context::Lightfv(GLenum light, GLenum pname, const GLfloat* params) { set_light(light, pname, params, 4); }
void Context::Lightiv(GLenum light, GLenum pname, const GLint* params) {
  if (params == nullptr) return set_light(light, pname, nullptr, 4);
  const auto f = ints_to_floats<4>(pname, params, std::max(1, light_param_count(pname)));
  set_light(light, pname, f.data(), 4);
}

void Context::GetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  if (reject_inside_begin_end()) return;
  const Light* l = light_for(light);
  if (!l) return;
  if (light_param_count(pname) == 0) return record_error(gl::INVALID_ENUM);
  if (params == nullptr) return record_error(gl::INVALID_VALUE);
  auto put = [&](const float* src, int n) { std::copy(src, src + n, params); };
  switch (pname) {
    case gl::AMBIENT: put(glm::value_ptr(l->ambient), 4); break;
    case gl::DIFFUSE: put(glm::value_ptr(l->diffuse), 4); break;
    case gl::SPECULAR: put(glm::value_ptr(l->specular), 4); break;
    case gl::POSITION: put(glm::value_ptr(l->position), 4); break;
    case gl::SPOT_DIRECTION: put(glm::value_ptr(l->spot_direction), 3); break;
    case gl::SPOT_EXPONENT: params[0] = l->spot_exponent; break;
    case gl::SPOT_CUTOFF: params[0] = l->spot_cutoff; break;
    case gl::CONSTANT_ATTENUATION: params[0] = l->constant_attenuation; break;
    case gl::LINEAR_ATTENUATION: params[0] = l->linear_attenuation; break;
    case gl::QUADRATIC_ATTENUATION: params[0] = l->quadratic_attenuation; break;
    default: break;
  }
}

void Context::GetLightiv(GLenum light, GLenum pname, GLint* params) {
  get_as_ints([&](float* f) { GetLightfv(light, pname, f); }, params, light_param_count(pname), is_color_pname(pname));
}

// The integer glGet forms: the float query with its own error flag, then GL 2.1's conversion
// (table 2.9 for colours, rounding for everything else).
void Context::get_as_ints(const std::function<void(float*)>& get_floats, GLint* params, int count, bool color) {
  float f[16];
  const GLenum before = error_;
  error_ = gl::NO_ERROR;
  get_floats(params ? f : nullptr);
  const GLenum e = error_;
  error_ = before;
  if (e != gl::NO_ERROR) return record_error(e);
  for (int i = 0; i < count; ++i) params[i] = color ? color_to_int(f[i]) : round_to_int(f[i]);
}

// ---------------------------------------------------------------- materials

void Context::set_material(GLenum face, GLenum pname, const float* v, int count) {
  // glMaterial is one of the few calls GL allows between glBegin and glEnd.
  if (!valid_face(face)) return record_error(gl::INVALID_ENUM);
  const int needed = material_param_count(pname);
  if (needed == 0 || (count == 1 && needed != 1)) return record_error(gl::INVALID_ENUM);
  if (v == nullptr) return record_error(gl::INVALID_VALUE);
  if (pname == gl::SHININESS && (v[0] < 0.0f || v[0] > kMaxShininess)) return record_error(gl::INVALID_VALUE);
  for (bool back : {false, true}) {
    if (face == (back ? gl::FRONT : gl::BACK)) continue;
    Material& m = back ? state_.back : state_.front;
    // Mesa leaves parameters that GL_COLOR_MATERIAL is tracking untouched (vbo_exec_Materialfv):
    // the current colour owns them until tracking stops.
    const ColorMaterialTargets tracked = color_material_targets(state_.color_material, back);
    switch (pname) {
      case gl::AMBIENT: if (!tracked.ambient) m.ambient = glm::make_vec4(v); break;
      case gl::DIFFUSE: if (!tracked.diffuse) m.diffuse = glm::make_vec4(v); break;
      case gl::AMBIENT_AND_DIFFUSE:
        if (!tracked.ambient) m.ambient = glm::make_vec4(v);
        if (!tracked.diffuse) m.diffuse = glm::make_vec4(v);
        break;
      case gl::SPECULAR: if (!tracked.specular) m.specular = glm::make_vec4(v); break;
      case gl::EMISSION: if (!tracked.emission) m.emission = glm::make_vec4(v); break;
      case gl::SHININESS: m.shininess = v[0]; break;
      case gl::COLOR_INDEXES: m.color_indexes = glm::make_vec3(v); break;
      default: break;
    }
  }
  ++state_version_;
}

void Context::Materialf(GLenum face, GLenum pname, GLfloat param) { set_material(face, pname, &param, 1); }
void Context::Materiali(GLenum face, GLenum pname, GLint param) {
  const float f = static_cast<float>(param);
  set_material(face, pname, &f, 1);
}
void Context::Materialfv(GLenum face, GLenum pname, const GLfloat* params) { set_material(face, pname, params, 4); }
void Context::Materialiv(GLenum face, GLenum pname, const GLint* params) {
  if (params == nullptr) return set_material(face, pname, nullptr, 4);
  const auto f = ints_to_floats<4>(pname, params, std::max(1, material_param_count(pname)));
  set_material(face, pname, f.data(), 4);
}

void Context::GetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  if (reject_inside_begin_end()) return;
  // GL 2.1 section 6.1.8: GetMaterial takes GL_FRONT or GL_BACK, and not AMBIENT_AND_DIFFUSE.
  if ((face != gl::FRONT && face != gl::BACK) || material_param_count(pname) == 0 ||
      pname == gl::AMBIENT_AND_DIFFUSE)
    return record_error(gl::INVALID_ENUM);
  if (params == nullptr) return record_error(gl::INVALID_VALUE);
  const Material& m = state_.material(face == gl::BACK);
  auto put = [&](const float* src, int n) { std::copy(src, src + n, params); };
  switch (pname) {
    case gl::AMBIENT: put(glm::value_ptr(m.ambient), 4); break;
    case gl::DIFFUSE: put(glm::value_ptr(m.diffuse), 4); break;
    case gl::SPECULAR: put(glm::value_ptr(m.specular), 4); break;
    case gl::EMISSION: put(glm::value_ptr(m.emission), 4); break;
    case gl::SHININESS: params[0] = m.shininess; break;
    case gl::COLOR_INDEXES: put(glm::value_ptr(m.color_indexes), 3); break;
    default: break;
  }
}

void Context::GetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  get_as_ints([&](float* f) { GetMaterialfv(face, pname, f); }, params, material_param_count(pname),
              is_color_pname(pname));
}

void Context::apply_color_material() {
  for (bool back : {false, true}) {
    const ColorMaterialTargets t = color_material_targets(state_.color_material, back);
    Material& m = back ? state_.back : state_.front;
    if (t.emission) m.emission = current_color_;
    if (t.ambient) m.ambient = current_color_;
    if (t.diffuse) m.diffuse = current_color_;
    if (t.specular) m.specular = current_color_;
  }
}

void Context::ColorMaterial(GLenum face, GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (!valid_face(face)) return record_error(gl::INVALID_ENUM);
  if (mode != gl::EMISSION && mode != gl::AMBIENT && mode != gl::DIFFUSE && mode != gl::SPECULAR &&
      mode != gl::AMBIENT_AND_DIFFUSE)
    return record_error(gl::INVALID_ENUM);
  state_.color_material.face = face;
  state_.color_material.mode = mode;
  apply_color_material();
  ++state_version_;
}

// ---------------------------------------------------------------- light model

void Context::set_light_model(GLenum pname, const float* v, int count) {
  if (reject_inside_begin_end()) return;
  const int needed = light_model_param_count(pname);
  if (needed == 0 || (count == 1 && needed != 1)) return record_error(gl::INVALID_ENUM);
  if (v == nullptr) return record_error(gl::INVALID_VALUE);
  switch (pname) {
    case gl::LIGHT_MODEL_AMBIENT: state_.model.ambient = glm::make_vec4(v); break;
    case gl::LIGHT_MODEL_LOCAL_VIEWER: state_.model.local_viewer = v[0] != 0.0f; break;
    case gl::LIGHT_MODEL_TWO_SIDE: state_.model.two_side = v[0] != 0.0f; break;
    case gl::LIGHT_MODEL_COLOR_CONTROL: {
      // Compare as floats: converting a negative, huge or NaN float to GLenum is undefined.
      if (v[0] != float(gl::SINGLE_COLOR) && v[0] != float(gl::SEPARATE_SPECULAR_COLOR)) return record_error(gl::INVALID_ENUM);
      const auto mode = static_cast<GLenum>(v[0]);
      state_.model.separate_specular = mode == gl::SEPARATE_SPECULAR_COLOR;
      break;
    }
    default: break;
  }
  ++state_version_;
}

void Context::LightModelf(GLenum pname, GLfloat param) { set_light_model(pname, &param, 1); }
void Context::LightModeli(GLenum pname, GLint param) {
  const float f = static_cast<float>(param);
  set_light_model(pname, &f, 1);
}
void Context::LightModelfv(GLenum pname, const GLfloat* params) { set_light_model(pname, params, 4); }
void Context::LightModeliv(GLenum pname, const GLint* params) {
  if (params == nullptr) return set_light_model(pname, nullptr, 4);
  const auto f = ints_to_floats<4>(pname, params, std::max(1, light_model_param_count(pname)));
  set_light_model(pname, f.data(), 4);
}

void Context::ShadeModel(GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (mode != gl::FLAT && mode != gl::SMOOTH) return record_error(gl::INVALID_ENUM);
  state_.shade_model = mode;
  ++state_version_;
}

void Context::FrontFace(GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (mode != gl::CW && mode != gl::CCW) return record_error(gl::INVALID_ENUM);
  state_.front_face = mode;
  ++state_version_;
}

// ---------------------------------------------------------------- matrices (section 2.11.2)

std::vector<glm::mat4>& Context::current_stack() { return stacks_[matrix_mode_index_]; }

void Context::MatrixMode(GLenum mode) {
  if (reject_inside_begin_end()) return;
  switch (mode) {
    case gl::MODELVIEW: matrix_mode_index_ = 0; break;
    case gl::PROJECTION: matrix_mode_index_ = 1; break;
    case gl::TEXTURE: matrix_mode_index_ = 2; break;
    default: record_error(gl::INVALID_ENUM); break;
  }
}

void Context::mult_current(const glm::mat4& m) {
  if (reject_inside_begin_end()) return;
  current_stack().back() = current_stack().back() * m;
}

void Context::LoadIdentity() {
  if (reject_inside_begin_end()) return;
  current_stack().back() = glm::mat4(1.0f);
}

void Context::LoadMatrixf(const GLfloat* m) {
  if (reject_inside_begin_end()) return;
  if (m == nullptr) return record_error(gl::INVALID_VALUE);
  current_stack().back() = glm::make_mat4(m);  // column-major, as GL
}

void Context::LoadMatrixd(const GLdouble* m) {
  if (m == nullptr) return LoadMatrixf(nullptr);
  float f[16];
  std::copy(m, m + 16, f);  // GL stores single precision (Mesa converts the same way)
  LoadMatrixf(f);
}

void Context::MultMatrixf(const GLfloat* m) {
  if (m == nullptr) {
    if (!reject_inside_begin_end()) record_error(gl::INVALID_VALUE);
    return;
  }
  mult_current(glm::make_mat4(m));
}

void Context::MultMatrixd(const GLdouble* m) {
  if (m == nullptr) return MultMatrixf(nullptr);
  float f[16];
  std::copy(m, m + 16, f);
  MultMatrixf(f);
}

void Context::PushMatrix() {
  if (reject_inside_begin_end()) return;
  const int max_depth = std::array{limits_.max_modelview_depth, limits_.max_projection_depth,
                                   limits_.max_texture_depth}[matrix_mode_index_];
  auto& stack = current_stack();
  if (static_cast<int>(stack.size()) >= max_depth) return record_error(gl::STACK_OVERFLOW);
  stack.push_back(stack.back());
}

void Context::PopMatrix() {
  if (reject_inside_begin_end()) return;
  auto& stack = current_stack();
  if (stack.size() <= 1) return record_error(gl::STACK_UNDERFLOW);
  stack.pop_back();
}

void Context::Translatef(GLfloat x, GLfloat y, GLfloat z) {
  mult_current(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)));
}

void Context::Rotatef(GLfloat angle_degrees, GLfloat x, GLfloat y, GLfloat z) {
  if (reject_inside_begin_end()) return;
  // GL 2.1 section 2.11.2 rotates about the normalised axis. Normalising in double keeps a tiny
  // axis such as (0, 0, 1e-30) a rotation, as in Mesa; a zero axis leaves the matrix unchanged.
  const glm::dvec3 axis(x, y, z);
  const double length = glm::length(axis);
  if (length == 0.0) return;
  mult_current(glm::mat4(glm::rotate(glm::dmat4(1.0), glm::radians(static_cast<double>(angle_degrees)), axis / length)));
}

void Context::Scalef(GLfloat x, GLfloat y, GLfloat z) {
  mult_current(glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z)));
}

void Context::Translated(GLdouble x, GLdouble y, GLdouble z) {
  Translatef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void Context::Rotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  Rotatef(static_cast<float>(a), static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void Context::Scaled(GLdouble x, GLdouble y, GLdouble z) {
  Scalef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

void Context::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (reject_inside_begin_end()) return;
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) return record_error(gl::INVALID_VALUE);
  mult_current(glm::mat4(glm::frustum(l, r, b, t, n, f)));
}

void Context::Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (reject_inside_begin_end()) return;
  if (l == r || b == t || n == f) return record_error(gl::INVALID_VALUE);
  mult_current(glm::mat4(glm::ortho(l, r, b, t, n, f)));
}

// ---------------------------------------------------------------- immediate mode

void Context::Begin(GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (mode > gl::POLYGON) return record_error(gl::INVALID_ENUM);
  begin_mode_ = mode;
  if (listener_) listener_->on_begin(*this, mode);
}

void Context::End() {
  if (!inside_begin_end()) return record_error(gl::INVALID_OPERATION);
  begin_mode_ = kNoPrimitive;
  if (listener_) listener_->on_end(*this);
}

void Context::Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  // Outside glBegin/glEnd a vertex is undefined in GL 2.1; nothing is drawn.
  if (inside_begin_end() && listener_) listener_->on_vertex(*this, glm::vec4(x, y, z, w));
}

void Context::IndexedVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w, std::uint32_t element) {
  vertex_element_ = element;
  Vertex4f(x, y, z, w);
  vertex_element_ = kNoElement;
}

void Context::Normal3f(GLfloat x, GLfloat y, GLfloat z) { current_normal_ = glm::vec3(x, y, z); }
void Context::TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { current_texcoord_ = glm::vec4(s, t, r, q); }

void Context::Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  current_color_ = glm::vec4(r, g, b, a);
  if (state_.color_material.enabled) {
    apply_color_material();
    ++state_version_;
  }
}

// ---------------------------------------------------------------- attribute stack (section 6.1.14)

void Context::PushAttrib(GLbitfield mask) {
  if (reject_inside_begin_end()) return;
  if (static_cast<int>(attrib_stack_.size()) >= limits_.max_attrib_depth) return record_error(gl::STACK_OVERFLOW);
  attrib_stack_.push_back({mask, state_, current_normal_, current_color_, current_texcoord_, matrix_mode_index_, raster_, evaluators_,
                           clear_color_, other_capabilities_});
}

void Context::PopAttrib() {
  if (reject_inside_begin_end()) return;
  if (attrib_stack_.empty()) return record_error(gl::STACK_UNDERFLOW);
  const AttribFrame f = std::move(attrib_stack_.back());
  attrib_stack_.pop_back();
  auto has = [&](GLbitfield group) { return (f.mask & group) != 0; };
  const LightingState& s = f.state;
  if (has(gl::CURRENT_BIT)) {
    current_color_ = f.color;
    current_normal_ = f.normal;
    current_texcoord_ = f.texcoord;
  }
  if (has(gl::LIGHTING_BIT)) {  // every lighting value, and the lighting enables
    state_.lights = s.lights;
    state_.front = s.front;
    state_.back = s.back;
    state_.model = s.model;
    state_.color_material = s.color_material;
    state_.lighting = s.lighting;
    state_.shade_model = s.shade_model;
  }
  if (has(gl::ENABLE_BIT)) {
    state_.lighting = s.lighting;
    if (!match_mesa_)  // GL 2.1 table 6.11 puts each GL_LIGHTi enable in this group too
      for (size_t i = 0; i < state_.lights.size(); ++i) state_.lights[i].enabled = s.lights[i].enabled;
    state_.color_material.enabled = s.color_material.enabled;
    state_.normalize = s.normalize;
    state_.rescale_normal = s.rescale_normal;
    raster_.cull_face = f.raster.cull_face;
    raster_.depth_test = f.raster.depth_test;
    raster_.scissor_test = f.raster.scissor_test;
    raster_.offset_fill = f.raster.offset_fill;
    raster_.offset_line = f.raster.offset_line;
    raster_.offset_point = f.raster.offset_point;
    evaluators_.restore_enables(f.evaluators);
    other_capabilities_ = f.other_capabilities;
  }
  if (has(gl::TRANSFORM_BIT)) {
    matrix_mode_index_ = f.matrix_mode_index;
    state_.normalize = s.normalize;
    state_.rescale_normal = s.rescale_normal;
  }
  if (has(gl::POLYGON_BIT)) {
    raster_.cull_face = f.raster.cull_face;
    raster_.cull_face_mode = f.raster.cull_face_mode;
    raster_.polygon_mode = f.raster.polygon_mode;
    raster_.offset_factor = f.raster.offset_factor;
    raster_.offset_units = f.raster.offset_units;
    raster_.offset_fill = f.raster.offset_fill;
    raster_.offset_line = f.raster.offset_line;
    raster_.offset_point = f.raster.offset_point;
    state_.front_face = s.front_face;
  }
  if (has(gl::COLOR_BUFFER_BIT)) clear_color_ = f.clear_color;
  if (has(gl::DEPTH_BUFFER_BIT)) {
    raster_.depth_test = f.raster.depth_test;
    raster_.depth_func = f.raster.depth_func;
    raster_.depth_mask = f.raster.depth_mask;
    raster_.clear_depth = f.raster.clear_depth;
  }
  if (has(gl::VIEWPORT_BIT)) raster_.viewport = f.raster.viewport;
  if (has(gl::SCISSOR_BIT)) {
    raster_.scissor_test = f.raster.scissor_test;
    raster_.scissor = f.raster.scissor;
  }
  if (has(gl::EVAL_BIT)) evaluators_ = f.evaluators;
  if (has(gl::POINT_BIT)) raster_.point_size = f.raster.point_size;
  if (has(gl::LINE_BIT)) raster_.line_width = f.raster.line_width;
  ++state_version_;
}

void Context::Viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (reject_inside_begin_end()) return;
  if (width < 0 || height < 0) return record_error(gl::INVALID_VALUE);
  raster_.viewport = {x, y, width, height};
}

// ---------------------------------------------------------------- evaluators (section 5.1)

void Context::Map1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  if (reject_inside_begin_end()) return;
  if (const GLenum e = evaluators_.map1(target, u1, u2, stride, order, points)) record_error(e);
}

void Context::Map2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                    GLint vstride, GLint vorder, const GLfloat* points) {
  if (reject_inside_begin_end()) return;
  if (const GLenum e = evaluators_.map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)) record_error(e);
}

void Context::MapGrid1f(GLint n, GLfloat u1, GLfloat u2) {
  if (reject_inside_begin_end()) return;
  if (const GLenum e = evaluators_.grid1(n, u1, u2)) record_error(e);
}

void Context::MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  if (reject_inside_begin_end()) return;
  if (const GLenum e = evaluators_.grid2(un, u1, u2, vn, v1, v2)) record_error(e);
}

// Evaluated normals and colours are used for their vertex and do not become current
// (section 5.1). A colour lights its vertex through GL_COLOR_MATERIAL as a glColor would; the
// tracked material then follows the current colour again, which did not change (as in Mesa).
void Context::emit_evaluated(const EvaluatedPoint& p) {
  const glm::vec3 normal = current_normal_;
  const glm::vec4 color = current_color_;
  if (p.color) Color4f(p.color->r, p.color->g, p.color->b, p.color->a);
  if (p.normal) current_normal_ = *p.normal;
  Vertex4f(p.position.x, p.position.y, p.position.z, p.position.w);
  current_normal_ = normal;
  if (p.color) {
    current_color_ = color;
    if (state_.color_material.enabled) {
      apply_color_material();
      ++state_version_;
    }
  }
}

void Context::EvalCoord1f(GLfloat u) {
  if (const std::optional<EvaluatedPoint> p = evaluators_.eval1(u)) emit_evaluated(*p);
}

void Context::EvalCoord2f(GLfloat u, GLfloat v) {
  if (const std::optional<EvaluatedPoint> p = evaluators_.eval2(u, v)) emit_evaluated(*p);
}

void Context::EvalPoint1(GLint i) { EvalCoord1f(evaluators_.grid1_u(i)); }
void Context::EvalPoint2(GLint i, GLint j) { EvalCoord2f(evaluators_.grid_u(i), evaluators_.grid_v(j)); }

// A mesh of more grid points than this (a 1024 x 1024 grid) is GL_OUT_OF_MEMORY: every point is
// a Bezier evaluation and a vertex that ffl keeps.
constexpr std::int64_t kMaxMeshPoints = std::int64_t(1) << 20;

void Context::EvalMesh1(GLenum mode, GLint i1, GLint i2) {
  if (reject_inside_begin_end()) return;
  if (mode != gl::POINT && mode != gl::LINE) return record_error(gl::INVALID_ENUM);
  if (std::int64_t(i2) - i1 + 1 > kMaxMeshPoints) return record_error(gl::OUT_OF_MEMORY);
  Begin(mode == gl::POINT ? gl::POINTS : gl::LINE_STRIP);
  for (GLint i = i1; i <= i2; ++i) EvalPoint1(i);
  End();
}

// GL 2.1's equivalents: GL_FILL one strip per row of the grid, GL_LINE its rows then its columns
// as line strips, GL_POINT every grid point. The spec's strip is a GL_QUAD_STRIP; smooth-shaded,
// it is drawn as the GL_TRIANGLE_STRIP of the same vertices, which splits each quad along the
// diagonal Mesa's evaluators split it (GL leaves the split to the implementation). GL_FLAT keeps
// the quad strip, whose quads take one colour each as the spec says.
void Context::EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (reject_inside_begin_end()) return;
  if (mode != gl::POINT && mode != gl::LINE && mode != gl::FILL) return record_error(gl::INVALID_ENUM);
  const std::int64_t columns = std::max<std::int64_t>(0, std::int64_t(i2) - i1 + 1),
                     rows = std::max<std::int64_t>(0, std::int64_t(j2) - j1 + 1);
  if (columns > kMaxMeshPoints || rows > kMaxMeshPoints || columns * rows * 2 > kMaxMeshPoints)
    return record_error(gl::OUT_OF_MEMORY);
  if (mode == gl::FILL) {
    const GLenum strip = state_.shade_model == gl::FLAT && !match_mesa_ ? gl::QUAD_STRIP : gl::TRIANGLE_STRIP;
    for (GLint j = j1; j < j2; ++j) {
      Begin(strip);
      for (GLint i = i1; i <= i2; ++i) {
        EvalPoint2(i, j);
        EvalPoint2(i, j + 1);
      }
      End();
    }
  } else if (mode == gl::LINE) {
    for (GLint j = j1; j <= j2; ++j) {
      Begin(gl::LINE_STRIP);
      for (GLint i = i1; i <= i2; ++i) EvalPoint2(i, j);
      End();
    }
    for (GLint i = i1; i <= i2; ++i) {
      Begin(gl::LINE_STRIP);
      for (GLint j = j1; j <= j2; ++j) EvalPoint2(i, j);
      End();
    }
  } else {
    Begin(gl::POINTS);
    for (GLint j = j1; j <= j2; ++j)
      for (GLint i = i1; i <= i2; ++i) EvalPoint2(i, j);
    End();
  }
}

// ---------------------------------------------------------------- rasterisation (sections 3.4-3.5, 4.1)

void Context::DepthFunc(GLenum func) {
  if (reject_inside_begin_end()) return;
  if (func < gl::NEVER || func > gl::ALWAYS) return record_error(gl::INVALID_ENUM);
  raster_.depth_func = func;
}

void Context::DepthMask(GLboolean flag) {
  if (reject_inside_begin_end()) return;
  raster_.depth_mask = flag != 0;
}

void Context::CullFace(GLenum mode) {
  if (reject_inside_begin_end()) return;
  if (mode != gl::FRONT && mode != gl::BACK && mode != gl::FRONT_AND_BACK) return record_error(gl::INVALID_ENUM);
  raster_.cull_face_mode = mode;
}

void Context::PolygonMode(GLenum face, GLenum mode) {
  if (reject_inside_begin_end()) return;
  if ((face != gl::FRONT && face != gl::BACK && face != gl::FRONT_AND_BACK) || (mode != gl::POINT && mode != gl::LINE && mode != gl::FILL))
    return record_error(gl::INVALID_ENUM);
  if (face != gl::BACK) raster_.polygon_mode[0] = mode;
  if (face != gl::FRONT) raster_.polygon_mode[1] = mode;
}

void Context::Scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (reject_inside_begin_end()) return;
  if (width < 0 || height < 0) return record_error(gl::INVALID_VALUE);
  raster_.scissor = {x, y, width, height};
}

void Context::PointSize(GLfloat size) {
  if (reject_inside_begin_end()) return;
  if (!(size > 0.0f)) return record_error(gl::INVALID_VALUE);
  raster_.point_size = size;
}

void Context::PolygonOffset(GLfloat factor, GLfloat units) {
  if (reject_inside_begin_end()) return;
  raster_.offset_factor = factor;
  raster_.offset_units = units;
}

void Context::LineWidth(GLfloat width) {
  if (reject_inside_begin_end()) return;
  if (!(width > 0.0f)) return record_error(gl::INVALID_VALUE);
  raster_.line_width = width;
}

void Context::ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  if (reject_inside_begin_end()) return;
  clear_color_ = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f);  // GL 2.1 clamps the clear colour
}

void Context::ClearDepth(GLdouble depth) {
  if (reject_inside_begin_end()) return;
  raster_.clear_depth = static_cast<float>(std::clamp(depth, 0.0, 1.0));
}

void Context::Clear(GLbitfield mask) {
  if (reject_inside_begin_end()) return;
  constexpr GLbitfield kAccumBufferBit = 0x0200;
  if (mask & ~(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | kAccumBufferBit))
    return record_error(gl::INVALID_VALUE);
  if (listener_) listener_->on_clear(*this, mask);
}

// ---------------------------------------------------------------- glGet

void Context::GetFloatv(GLenum pname, GLfloat* params) {
  if (reject_inside_begin_end()) return;
  if (params == nullptr) return record_error(gl::INVALID_VALUE);
  auto put = [&](const float* src, int n) { std::copy(src, src + n, params); };
  switch (pname) {
    case gl::MAX_LIGHTS: params[0] = static_cast<float>(state_.lights.size()); break;
    case gl::MAX_MODELVIEW_STACK_DEPTH: params[0] = static_cast<float>(limits_.max_modelview_depth); break;
    case gl::MAX_PROJECTION_STACK_DEPTH: params[0] = static_cast<float>(limits_.max_projection_depth); break;
    case gl::MAX_TEXTURE_STACK_DEPTH: params[0] = static_cast<float>(limits_.max_texture_depth); break;
    case gl::MAX_ATTRIB_STACK_DEPTH: params[0] = static_cast<float>(limits_.max_attrib_depth); break;
    case gl::ATTRIB_STACK_DEPTH: params[0] = static_cast<float>(attrib_stack_.size()); break;
    case gl::MODELVIEW_STACK_DEPTH: params[0] = static_cast<float>(stacks_[0].size()); break;
    case gl::PROJECTION_STACK_DEPTH: params[0] = static_cast<float>(stacks_[1].size()); break;
    case gl::TEXTURE_STACK_DEPTH: params[0] = static_cast<float>(stacks_[2].size()); break;
    case gl::MODELVIEW_MATRIX: put(glm::value_ptr(stacks_[0].back()), 16); break;
    case gl::PROJECTION_MATRIX: put(glm::value_ptr(stacks_[1].back()), 16); break;
    case gl::TEXTURE_MATRIX: put(glm::value_ptr(stacks_[2].back()), 16); break;
    case gl::MATRIX_MODE:
      params[0] = static_cast<float>(std::array{gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE}[matrix_mode_index_]);
      break;
    case gl::CURRENT_COLOR: put(glm::value_ptr(current_color_), 4); break;
    case gl::CURRENT_NORMAL: put(glm::value_ptr(current_normal_), 3); break;
    case 0x0B03 /* GL_CURRENT_TEXTURE_COORDS */: put(glm::value_ptr(current_texcoord_), 4); break;
    case gl::LIGHT_MODEL_AMBIENT: put(glm::value_ptr(state_.model.ambient), 4); break;
    case gl::LIGHT_MODEL_LOCAL_VIEWER: params[0] = state_.model.local_viewer; break;
    case gl::LIGHT_MODEL_TWO_SIDE: params[0] = state_.model.two_side; break;
    case gl::LIGHT_MODEL_COLOR_CONTROL:
      params[0] = static_cast<float>(state_.model.separate_specular ? gl::SEPARATE_SPECULAR_COLOR : gl::SINGLE_COLOR);
      break;
    case gl::SHADE_MODEL: params[0] = static_cast<float>(state_.shade_model); break;
    case gl::FRONT_FACE: params[0] = static_cast<float>(state_.front_face); break;
    case gl::COLOR_MATERIAL_FACE: params[0] = static_cast<float>(state_.color_material.face); break;
    case gl::COLOR_MATERIAL_PARAMETER: params[0] = static_cast<float>(state_.color_material.mode); break;
    case gl::VIEWPORT:
      for (int i = 0; i < 4; ++i) params[i] = static_cast<float>(raster_.viewport[i]);
      break;
    case gl::SCISSOR_BOX:
      for (int i = 0; i < 4; ++i) params[i] = static_cast<float>(raster_.scissor[i]);
      break;
    case gl::DEPTH_FUNC: params[0] = static_cast<float>(raster_.depth_func); break;
    case gl::DEPTH_WRITEMASK: params[0] = raster_.depth_mask; break;
    case gl::DEPTH_CLEAR_VALUE: params[0] = raster_.clear_depth; break;
    case gl::CULL_FACE_MODE: params[0] = static_cast<float>(raster_.cull_face_mode); break;
    case gl::POLYGON_MODE:
      params[0] = static_cast<float>(raster_.polygon_mode[0]);
      params[1] = static_cast<float>(raster_.polygon_mode[1]);
      break;
    case gl::POINT_SIZE: params[0] = raster_.point_size; break;
    case gl::MAX_EVAL_ORDER: params[0] = static_cast<float>(Evaluators::kMaxOrder); break;
    case gl::LINE_WIDTH: params[0] = raster_.line_width; break;
    case gl::POLYGON_OFFSET_FACTOR: params[0] = raster_.offset_factor; break;
    case gl::POLYGON_OFFSET_UNITS: params[0] = raster_.offset_units; break;
    case gl::COLOR_CLEAR_VALUE: put(glm::value_ptr(clear_color_), 4); break;
    default: record_error(gl::INVALID_ENUM); break;
  }
}

void Context::GetIntegerv(GLenum pname, GLint* params) {
  int n = 1;
  switch (pname) {
    case gl::MODELVIEW_MATRIX: case gl::PROJECTION_MATRIX: case gl::TEXTURE_MATRIX: n = 16; break;
    case gl::CURRENT_COLOR: case gl::LIGHT_MODEL_AMBIENT: case gl::VIEWPORT: case gl::COLOR_CLEAR_VALUE: case gl::SCISSOR_BOX:
      n = 4;
      break;
    case gl::CURRENT_NORMAL: n = 3; break;
    case 0x0B03 /* GL_CURRENT_TEXTURE_COORDS */: n = 4; break;
    case gl::POLYGON_MODE: n = 2; break;
    default: break;
  }
  const bool color = pname == gl::CURRENT_COLOR || pname == gl::LIGHT_MODEL_AMBIENT || pname == gl::COLOR_CLEAR_VALUE;
  get_as_ints([&](float* f) { GetFloatv(pname, f); }, params, n, color);
}

}  // namespace ffl
