// State stage: GL 2.1 defaults that differ per light, colour-material targets, enum names.
#include "ffl/state.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <string>
#include <unordered_map>

namespace ffl {

LightingState::LightingState(int max_lights) : lights(static_cast<size_t>(max_lights)) {
  if (!lights.empty()) {
    // Table 6.10: GL_LIGHT0 alone starts with white diffuse and specular.
    lights[0].diffuse = glm::vec4(1.0f);
    lights[0].specular = glm::vec4(1.0f);
  }
}

ColorMaterialTargets color_material_targets(const ColorMaterial& cm, bool back_face) {
  ColorMaterialTargets t;
  if (!cm.enabled) return t;
  const bool face_tracked = cm.face == gl::FRONT_AND_BACK || cm.face == (back_face ? gl::BACK : gl::FRONT);
  if (!face_tracked) return t;
  t.emission = cm.mode == gl::EMISSION;
  t.ambient = cm.mode == gl::AMBIENT || cm.mode == gl::AMBIENT_AND_DIFFUSE;
  t.diffuse = cm.mode == gl::DIFFUSE || cm.mode == gl::AMBIENT_AND_DIFFUSE;
  t.specular = cm.mode == gl::SPECULAR;
  return t;
}

namespace {

struct NamedEnum {
  std::string_view name;
  GLenum value;
};

// Enums a lighting script may name. Order matters only for enum_name(): the first entry with a
// value is its canonical name (GL_COLOR_BUFFER_BIT shares 0x4000 with GL_LIGHT0).
constexpr NamedEnum kEnums[] = {
    NamedEnum{"GL_NO_ERROR", gl::NO_ERROR},
    NamedEnum{"GL_INVALID_ENUM", gl::INVALID_ENUM},
    NamedEnum{"GL_INVALID_VALUE", gl::INVALID_VALUE},
    NamedEnum{"GL_INVALID_OPERATION", gl::INVALID_OPERATION},
    NamedEnum{"GL_STACK_OVERFLOW", gl::STACK_OVERFLOW},
    NamedEnum{"GL_STACK_UNDERFLOW", gl::STACK_UNDERFLOW},
    NamedEnum{"GL_OUT_OF_MEMORY", gl::OUT_OF_MEMORY},
    NamedEnum{"GL_LIGHTING", gl::LIGHTING},
    NamedEnum{"GL_NORMALIZE", gl::NORMALIZE},
    NamedEnum{"GL_RESCALE_NORMAL", gl::RESCALE_NORMAL},
    NamedEnum{"GL_RESCALE_NORMAL_EXT", gl::RESCALE_NORMAL},
    NamedEnum{"GL_COLOR_MATERIAL", gl::COLOR_MATERIAL},
    NamedEnum{"GL_CULL_FACE", gl::CULL_FACE},
    NamedEnum{"GL_DEPTH_TEST", gl::DEPTH_TEST},
    NamedEnum{"GL_AMBIENT", gl::AMBIENT},
    NamedEnum{"GL_DIFFUSE", gl::DIFFUSE},
    NamedEnum{"GL_SPECULAR", gl::SPECULAR},
    NamedEnum{"GL_POSITION", gl::POSITION},
    NamedEnum{"GL_SPOT_DIRECTION", gl::SPOT_DIRECTION},
    NamedEnum{"GL_SPOT_EXPONENT", gl::SPOT_EXPONENT},
    NamedEnum{"GL_SPOT_CUTOFF", gl::SPOT_CUTOFF},
    NamedEnum{"GL_CONSTANT_ATTENUATION", gl::CONSTANT_ATTENUATION},
    NamedEnum{"GL_LINEAR_ATTENUATION", gl::LINEAR_ATTENUATION},
    NamedEnum{"GL_QUADRATIC_ATTENUATION", gl::QUADRATIC_ATTENUATION},
    NamedEnum{"GL_EMISSION", gl::EMISSION},
    NamedEnum{"GL_SHININESS", gl::SHININESS},
    NamedEnum{"GL_AMBIENT_AND_DIFFUSE", gl::AMBIENT_AND_DIFFUSE},
    NamedEnum{"GL_COLOR_INDEXES", gl::COLOR_INDEXES},
    NamedEnum{"GL_FRONT", gl::FRONT},
    NamedEnum{"GL_BACK", gl::BACK},
    NamedEnum{"GL_FRONT_AND_BACK", gl::FRONT_AND_BACK},
    NamedEnum{"GL_LIGHT_MODEL_LOCAL_VIEWER", gl::LIGHT_MODEL_LOCAL_VIEWER},
    NamedEnum{"GL_LIGHT_MODEL_TWO_SIDE", gl::LIGHT_MODEL_TWO_SIDE},
    NamedEnum{"GL_LIGHT_MODEL_AMBIENT", gl::LIGHT_MODEL_AMBIENT},
    NamedEnum{"GL_LIGHT_MODEL_COLOR_CONTROL", gl::LIGHT_MODEL_COLOR_CONTROL},
    NamedEnum{"GL_SINGLE_COLOR", gl::SINGLE_COLOR},
    NamedEnum{"GL_SEPARATE_SPECULAR_COLOR", gl::SEPARATE_SPECULAR_COLOR},
    NamedEnum{"GL_FLAT", gl::FLAT},
    NamedEnum{"GL_SMOOTH", gl::SMOOTH},
    NamedEnum{"GL_CW", gl::CW},
    NamedEnum{"GL_CCW", gl::CCW},
    NamedEnum{"GL_MODELVIEW", gl::MODELVIEW},
    NamedEnum{"GL_PROJECTION", gl::PROJECTION},
    NamedEnum{"GL_TEXTURE", gl::TEXTURE},
    NamedEnum{"GL_POINTS", gl::POINTS},
    NamedEnum{"GL_LINES", gl::LINES},
    NamedEnum{"GL_LINE_LOOP", gl::LINE_LOOP},
    NamedEnum{"GL_LINE_STRIP", gl::LINE_STRIP},
    NamedEnum{"GL_TRIANGLES", gl::TRIANGLES},
    NamedEnum{"GL_TRIANGLE_STRIP", gl::TRIANGLE_STRIP},
    NamedEnum{"GL_TRIANGLE_FAN", gl::TRIANGLE_FAN},
    NamedEnum{"GL_QUADS", gl::QUADS},
    NamedEnum{"GL_QUAD_STRIP", gl::QUAD_STRIP},
    NamedEnum{"GL_POLYGON", gl::POLYGON},
    NamedEnum{"GL_CURRENT_COLOR", gl::CURRENT_COLOR},
    NamedEnum{"GL_CURRENT_NORMAL", gl::CURRENT_NORMAL},
    NamedEnum{"GL_SHADE_MODEL", gl::SHADE_MODEL},
    NamedEnum{"GL_COLOR_MATERIAL_FACE", gl::COLOR_MATERIAL_FACE},
    NamedEnum{"GL_COLOR_MATERIAL_PARAMETER", gl::COLOR_MATERIAL_PARAMETER},
    NamedEnum{"GL_FRONT_FACE", gl::FRONT_FACE},
    NamedEnum{"GL_MATRIX_MODE", gl::MATRIX_MODE},
    NamedEnum{"GL_MODELVIEW_STACK_DEPTH", gl::MODELVIEW_STACK_DEPTH},
    NamedEnum{"GL_PROJECTION_STACK_DEPTH", gl::PROJECTION_STACK_DEPTH},
    NamedEnum{"GL_TEXTURE_STACK_DEPTH", gl::TEXTURE_STACK_DEPTH},
    NamedEnum{"GL_MODELVIEW_MATRIX", gl::MODELVIEW_MATRIX},
    NamedEnum{"GL_PROJECTION_MATRIX", gl::PROJECTION_MATRIX},
    NamedEnum{"GL_TEXTURE_MATRIX", gl::TEXTURE_MATRIX},
    NamedEnum{"GL_MAX_LIGHTS", gl::MAX_LIGHTS},
    NamedEnum{"GL_MAX_MODELVIEW_STACK_DEPTH", gl::MAX_MODELVIEW_STACK_DEPTH},
    NamedEnum{"GL_MAX_PROJECTION_STACK_DEPTH", gl::MAX_PROJECTION_STACK_DEPTH},
    NamedEnum{"GL_MAX_TEXTURE_STACK_DEPTH", gl::MAX_TEXTURE_STACK_DEPTH},
    NamedEnum{"GL_VIEWPORT", gl::VIEWPORT},
    NamedEnum{"GL_COLOR_CLEAR_VALUE", gl::COLOR_CLEAR_VALUE},
    NamedEnum{"GL_DEPTH_BUFFER_BIT", gl::DEPTH_BUFFER_BIT},
    NamedEnum{"GL_STENCIL_BUFFER_BIT", gl::STENCIL_BUFFER_BIT},
    NamedEnum{"GL_COLOR_BUFFER_BIT", gl::COLOR_BUFFER_BIT},
    NamedEnum{"GL_CURRENT_BIT", gl::CURRENT_BIT},
    NamedEnum{"GL_POLYGON_BIT", gl::POLYGON_BIT},
    NamedEnum{"GL_LIGHTING_BIT", gl::LIGHTING_BIT},
    NamedEnum{"GL_VIEWPORT_BIT", gl::VIEWPORT_BIT},
    NamedEnum{"GL_TRANSFORM_BIT", gl::TRANSFORM_BIT},
    NamedEnum{"GL_ENABLE_BIT", gl::ENABLE_BIT},
    NamedEnum{"GL_ALL_ATTRIB_BITS", gl::ALL_ATTRIB_BITS},
    NamedEnum{"GL_ATTRIB_STACK_DEPTH", gl::ATTRIB_STACK_DEPTH},
    NamedEnum{"GL_MAX_ATTRIB_STACK_DEPTH", gl::MAX_ATTRIB_STACK_DEPTH},
    NamedEnum{"GL_COMPILE", gl::COMPILE},
    NamedEnum{"GL_COMPILE_AND_EXECUTE", gl::COMPILE_AND_EXECUTE},
    NamedEnum{"GL_LIST_MODE", gl::LIST_MODE},
    NamedEnum{"GL_MAX_LIST_NESTING", gl::MAX_LIST_NESTING},
    NamedEnum{"GL_LIST_BASE", gl::LIST_BASE},
    NamedEnum{"GL_LIST_INDEX", gl::LIST_INDEX},
    NamedEnum{"GL_BYTE", gl::BYTE},
    NamedEnum{"GL_UNSIGNED_BYTE", gl::UNSIGNED_BYTE},
    NamedEnum{"GL_SHORT", gl::SHORT},
    NamedEnum{"GL_UNSIGNED_SHORT", gl::UNSIGNED_SHORT},
    NamedEnum{"GL_INT", gl::INT},
    NamedEnum{"GL_UNSIGNED_INT", gl::UNSIGNED_INT},
    NamedEnum{"GL_FLOAT", gl::FLOAT},
    NamedEnum{"GL_2_BYTES", gl::TWO_BYTES},
    NamedEnum{"GL_3_BYTES", gl::THREE_BYTES},
    NamedEnum{"GL_4_BYTES", gl::FOUR_BYTES},
    NamedEnum{"GL_FALSE", 0},
    NamedEnum{"GL_TRUE", 1},
    // Every other GL 1.x name, so that scripts and traces of whole programs parse; the names
    // above come first, as the canonical names of values that several share.
#include "gl_enum_table.inc"
};

constexpr std::string_view kLightPrefix = "GL_LIGHT";
constexpr GLenum kLastLightEnum = 0x4FFF;

}  // namespace

int light_param_count(GLenum pname) {
  switch (pname) {
    case gl::AMBIENT: case gl::DIFFUSE: case gl::SPECULAR: case gl::POSITION: return 4;
    case gl::SPOT_DIRECTION: return 3;
    case gl::SPOT_EXPONENT: case gl::SPOT_CUTOFF: case gl::CONSTANT_ATTENUATION:
    case gl::LINEAR_ATTENUATION: case gl::QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

int material_param_count(GLenum pname) {
  switch (pname) {
    case gl::AMBIENT: case gl::DIFFUSE: case gl::SPECULAR: case gl::EMISSION:
    case gl::AMBIENT_AND_DIFFUSE: return 4;
    case gl::COLOR_INDEXES: return 3;
    case gl::SHININESS: return 1;
    default: return 0;
  }
}

int light_model_param_count(GLenum pname) {
  switch (pname) {
    case gl::LIGHT_MODEL_AMBIENT: return 4;
    case gl::LIGHT_MODEL_LOCAL_VIEWER: case gl::LIGHT_MODEL_TWO_SIDE:
    case gl::LIGHT_MODEL_COLOR_CONTROL: return 1;
    default: return 0;
  }
}

std::optional<GLenum> enum_from_name(std::string_view name) {
  // A trace names an enum in most calls: look names up in a table built once.
  static const std::unordered_map<std::string_view, GLenum> by_name = [] {
    std::unordered_map<std::string_view, GLenum> m;
    for (const NamedEnum& e : kEnums) m.emplace(e.name, e.value);
    return m;
  }();
  if (const auto it = by_name.find(name); it != by_name.end()) return it->second;
  if (name.substr(0, kLightPrefix.size()) == kLightPrefix) {
    std::string_view digits = name.substr(kLightPrefix.size());
    unsigned index = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (!digits.empty() && ec == std::errc() && end == digits.data() + digits.size() &&
        index <= kLastLightEnum - gl::LIGHT0)
      return gl::LIGHT0 + index;
  }
  return std::nullopt;
}

std::string enum_name(GLenum value) {
  if (value >= gl::LIGHT0 && value <= kLastLightEnum) return "GL_LIGHT" + std::to_string(value - gl::LIGHT0);
  for (const NamedEnum& e : kEnums)
    if (e.value == value && e.name != "GL_FALSE" && e.name != "GL_TRUE" && e.name != "GL_POINTS")
      return std::string(e.name);
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", value);
  return buf;
}

}  // namespace ffl
