// GLSL stage: uniform values from a LightingState, and their upload through caller-supplied GL
// entry points. Each precomputed value is rounded exactly as lib/cpu/reference.cpp rounds the
// same float expression, so the shaders see what the reference sees.
#include <cmath>
#include <numbers>

#include "ffl/glsl.h"

namespace ffl {
namespace {

glm::vec3 unit(const glm::vec3& v) {
  const float len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return len > 0.0f ? v / len : v;
}

GlslLightUniforms light_uniforms(const LightingState& s, const Light& light) {
  GlslLightUniforms u;
  u.enabled = light.enabled;
  u.positional = light.position.w != 0.0f;
  // A positional light's xyz / w, divided once here in float, as the reference divides: in the
  // shader it was three divisions per light and vertex (Mesa's, a reciprocal and products).
  u.position = u.positional ? glm::vec4(glm::vec3(light.position) / light.position.w, 1.0f) : light.position;
  u.direction = unit(glm::vec3(light.position));
  u.half_vector = unit(u.direction + glm::vec3(0, 0, 1));
  u.spot_direction = unit(light.spot_direction);
  u.spot = light.spot_cutoff != 180.0f;
  u.spot_exponent = light.spot_exponent;
  // The reference takes the cosine in float: cos(cutoff * pi / 180).
  u.spot_cos_cutoff = std::cos(light.spot_cutoff * std::numbers::pi_v<float> / 180.0f);
  u.attenuation = {light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation};
  u.attenuated = u.positional && u.attenuation != glm::vec3(1, 0, 0);
  u.ambient = glm::vec3(light.ambient);
  u.diffuse = glm::vec3(light.diffuse);
  u.specular = glm::vec3(light.specular);
  for (int f = 0; f < 2; ++f) {
    const Material& m = s.material(f == 1);
    u.ambient_product[f] = glm::vec3(m.ambient) * u.ambient;
    u.diffuse_product[f] = glm::vec3(m.diffuse) * u.diffuse;
    u.specular_product[f] = glm::vec3(m.specular) * u.specular;
  }
  return u;
}

}  // namespace

GlslUniforms make_uniforms(const LightingState& s, const ShadingKey& key, const glm::mat4& modelview,
                           const glm::mat4& projection, const GlslOptions& options) {
  GlslUniforms u;
  u.modelview = modelview;
  u.modelview_projection = projection * modelview;
  const glm::mat3 inv = normal_inverse(modelview);
  u.normal_matrix = glm::transpose(inv);
  const float len = std::sqrt(inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2]);
  u.rescale_length = len > 0.0f ? len : 1.0f;
  u.light_model_ambient = s.model.ambient;
  for (int f = 0; f < 2; ++f) {
    const Material& m = s.material(f == 1);
    const ColorMaterialTargets t = color_material_targets(s.color_material, f == 1);
    GlslFaceUniforms& face = u.face[f];
    face.scene_color = glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(s.model.ambient);
    face.emission = m.emission;
    face.ambient = m.ambient;
    face.diffuse = m.diffuse;
    face.specular = m.specular;
    face.shininess = m.shininess;
    face.alpha = m.diffuse.a;
    const bool cm = s.lighting && s.color_material.enabled;
    face.tracks_emission = cm && t.emission;
    face.tracks_ambient = cm && t.ambient;
    face.tracks_diffuse = cm && t.diffuse;
    face.tracks_specular = cm && t.specular;
  }
  if (options.uber) {
    // The enabled lights first, in GL's order, so that the uber program's loop stops at the
    // first disabled one instead of stepping over every light GL has.
    const size_t n = std::min<size_t>(s.lights.size(), static_cast<size_t>(std::max(1, options.max_lights)));
    for (size_t i = 0; i < s.lights.size() && u.lights.size() < n; ++i)
      if (s.lights[i].enabled) u.lights.push_back(light_uniforms(s, s.lights[i]));
  } else {
    for (const LightKey& l : key.lights) u.lights.push_back(light_uniforms(s, s.lights[l.index]));
  }
  u.lighting = key.lighting;
  u.two_side = key.two_side;
  u.local_viewer = key.local_viewer;
  u.separate_specular = key.separate_specular;
  u.normalize = key.normalize;
  u.rescale = key.rescale_normal;
  return u;
}

namespace {

// Appends the value of `field` for one light or face to `out` (floats) or `ints`.
void gather(const GlslUniforms& u, const UniformSlot& slot, int element, std::vector<float>& out, std::vector<int>& ints) {
  auto v3 = [&](const glm::vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); };
  auto v4 = [&](const glm::vec4& v) { out.insert(out.end(), {v.x, v.y, v.z, v.w}); };
  const GlslFaceUniforms& face = u.face[slot.face];
  const bool light_field = slot.field >= UniformField::LightPosition && slot.field <= UniformField::LightAttenuated;
  static const GlslLightUniforms kNoLight;
  const GlslLightUniforms& l = light_field && element < static_cast<int>(u.lights.size()) ? u.lights[element] : kNoLight;
  switch (slot.field) {
    case UniformField::Modelview: out.insert(out.end(), &u.modelview[0][0], &u.modelview[0][0] + 16); break;
    case UniformField::TextureMatrix0: out.insert(out.end(), &u.texture_matrix0[0][0], &u.texture_matrix0[0][0] + 16); break;
    case UniformField::ModelviewProjection:
      out.insert(out.end(), &u.modelview_projection[0][0], &u.modelview_projection[0][0] + 16);
      break;
    case UniformField::NormalMatrix: out.insert(out.end(), &u.normal_matrix[0][0], &u.normal_matrix[0][0] + 9); break;
    case UniformField::RescaleLength: out.push_back(u.rescale_length); break;
    case UniformField::LightModelAmbient: v4(u.light_model_ambient); break;
    case UniformField::SceneColor: v3(face.scene_color); break;
    case UniformField::Emission: v4(face.emission); break;
    case UniformField::Ambient: v4(face.ambient); break;
    case UniformField::Diffuse: v4(face.diffuse); break;
    case UniformField::Specular: v4(face.specular); break;
    case UniformField::Shininess: out.push_back(face.shininess); break;
    case UniformField::Alpha: out.push_back(face.alpha); break;
    case UniformField::TracksEmission: ints.push_back(face.tracks_emission); break;
    case UniformField::TracksAmbient: ints.push_back(face.tracks_ambient); break;
    case UniformField::TracksDiffuse: ints.push_back(face.tracks_diffuse); break;
    case UniformField::TracksSpecular: ints.push_back(face.tracks_specular); break;
    case UniformField::LightPosition: v4(l.position); break;
    case UniformField::LightDirection: v3(l.direction); break;
    case UniformField::LightHalfVector: v3(l.half_vector); break;
    case UniformField::LightSpotDirection: v3(l.spot_direction); break;
    case UniformField::LightSpotExponent: out.push_back(l.spot_exponent); break;
    case UniformField::LightSpotCosCutoff: out.push_back(l.spot_cos_cutoff); break;
    case UniformField::LightAttenuation: v3(l.attenuation); break;
    case UniformField::LightAmbient: v3(l.ambient); break;
    case UniformField::LightDiffuse: v3(l.diffuse); break;
    case UniformField::LightSpecular: v3(l.specular); break;
    case UniformField::LightAmbientProduct: v3(l.ambient_product[slot.face]); break;
    case UniformField::LightDiffuseProduct: v3(l.diffuse_product[slot.face]); break;
    case UniformField::LightSpecularProduct: v3(l.specular_product[slot.face]); break;
    case UniformField::LightEnabled: ints.push_back(l.enabled); break;
    case UniformField::LightPositional: ints.push_back(l.positional); break;
    case UniformField::LightSpot: ints.push_back(l.spot); break;
    case UniformField::LightAttenuated: ints.push_back(l.attenuated); break;
    case UniformField::Lighting: ints.push_back(u.lighting); break;
    case UniformField::TwoSide: ints.push_back(u.two_side); break;
    case UniformField::LocalViewer: ints.push_back(u.local_viewer); break;
    case UniformField::SeparateSpecular: ints.push_back(u.separate_specular); break;
    case UniformField::Normalize: ints.push_back(u.normalize); break;
    case UniformField::Rescale: ints.push_back(u.rescale); break;
  }
}

}  // namespace

void upload_uniforms(const GlUniformFunctions& gl, unsigned program, const GlslProgram& generated,
                     const GlslUniforms& uniforms, UploadedUniforms* held) {
  const std::size_t slots = generated.uniforms.size();
  auto location_of = [&](const UniformSlot& slot) {
    return gl.GetUniformLocation(program, (slot.count ? slot.name + "[0]" : slot.name).c_str());
  };
  if (held && held->locations.size() != slots) {
    held->locations.clear();
    for (const UniformSlot& slot : generated.uniforms) held->locations.push_back(location_of(slot));
    held->floats.assign(slots, {});
    held->ints.assign(slots, {});
  }
  std::vector<float> f;
  std::vector<int> ints;
  for (std::size_t k = 0; k < slots; ++k) {
    const UniformSlot& slot = generated.uniforms[k];
    const int location = held ? held->locations[k] : location_of(slot);
    if (location < 0) continue;
    f.clear();
    ints.clear();
    const int n = std::max(slot.count, 1);
    for (int e = 0; e < n; ++e) gather(uniforms, slot, e, f, ints);
    if (held) {
      if (held->floats[k] == f && held->ints[k] == ints) continue;
      held->floats[k] = f;
      held->ints[k] = ints;
    }
    switch (slot.type) {
      case UniformType::Int: gl.Uniform1iv(location, n, ints.data()); break;
      case UniformType::Float: gl.Uniform1fv(location, n, f.data()); break;
      case UniformType::Vec3: gl.Uniform3fv(location, n, f.data()); break;
      case UniformType::Vec4: gl.Uniform4fv(location, n, f.data()); break;
      case UniformType::Mat3: gl.UniformMatrix3fv(location, n, 0, f.data()); break;
      case UniformType::Mat4: gl.UniformMatrix4fv(location, n, 0, f.data()); break;
    }
  }
}

void append_vertex_materials(const LightingState& state, std::vector<float>& out) {
  for (const Material* m : {&state.front, &state.back})
    for (const glm::vec4& c : {m->emission, m->ambient, m->diffuse, m->specular}) out.insert(out.end(), {c.r, c.g, c.b, c.a});
  out.insert(out.end(), {state.front.shininess, state.back.shininess});
}

void set_material_attributes(void (*vertex_attrib_pointer)(unsigned, int, unsigned, unsigned char, int, const void*)) {
  const int stride = GlslAttributes::kMaterialFloats * sizeof(float);
  for (int k = 0; k < 8; ++k)
    vertex_attrib_pointer(GlslAttributes::kMaterial + k, 4, gl::FLOAT, 0, stride, reinterpret_cast<const void*>(k * 4 * sizeof(float)));
  vertex_attrib_pointer(GlslAttributes::kMaterialShininess, 2, gl::FLOAT, 0, stride, reinterpret_cast<const void*>(32 * sizeof(float)));
}

}  // namespace ffl
