// The bench's "what a user would write" loop: straightforward GLM, one vertex at a time.
#include "glm_baseline.h"

#include <cmath>

namespace ffl {

void glm_light_vertices(const LightingState& s, const glm::mat4& modelview, std::size_t count, const float* positions,
                        const float* normals, const float* colors, float* front_rgba, float* back_rgba) {
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(modelview)));
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 V = glm::vec3(modelview * glm::vec4(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], 1));
    glm::vec3 n = normal_matrix * glm::vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
    if (s.normalize) n = glm::normalize(n);
    const glm::vec4 color = colors ? glm::vec4(colors[4 * i], colors[4 * i + 1], colors[4 * i + 2], colors[4 * i + 3])
                                   : glm::vec4(1);
    for (int face = 0; face < (s.model.two_side ? 2 : 1); ++face) {
      const Material& m = s.material(face == 1);
      const glm::vec3 nf = face == 0 ? n : -n;
      const bool cm = s.color_material.enabled && s.color_material.mode == gl::AMBIENT_AND_DIFFUSE;
      const glm::vec3 ambient = cm ? glm::vec3(color) : glm::vec3(m.ambient);
      const glm::vec3 diffuse = cm ? glm::vec3(color) : glm::vec3(m.diffuse);
      glm::vec3 c = glm::vec3(m.emission) + ambient * glm::vec3(s.model.ambient);
      glm::vec3 spec_sum(0);
      for (const Light& light : s.lights) {
        if (!light.enabled) continue;
        glm::vec3 L;
        float att = 1;
        if (light.position.w != 0) {
          const glm::vec3 d = glm::vec3(light.position) / light.position.w - V;
          const float dist = glm::length(d);
          L = d / dist;
          att = 1 / (light.constant_attenuation + light.linear_attenuation * dist +
                     light.quadratic_attenuation * dist * dist);
        } else {
          L = glm::normalize(glm::vec3(light.position));
        }
        if (light.spot_cutoff != 180) {
          const float sc = glm::dot(-L, glm::normalize(light.spot_direction));
          att *= sc >= std::cos(glm::radians(light.spot_cutoff)) ? std::pow(sc, light.spot_exponent) : 0.0f;
        }
        const float ndl = glm::dot(nf, L);
        glm::vec3 term = ambient * glm::vec3(light.ambient) + std::max(ndl, 0.0f) * diffuse * glm::vec3(light.diffuse);
        if (ndl > 0) {
          const glm::vec3 eye = s.model.local_viewer ? glm::normalize(-V) : glm::vec3(0, 0, 1);
          const glm::vec3 h = glm::normalize(L + eye);
          spec_sum += att * std::pow(std::max(glm::dot(nf, h), 0.0f), m.shininess) * glm::vec3(m.specular) *
                      glm::vec3(light.specular);
        }
        c += att * term;
      }
      if (!s.model.separate_specular) c += spec_sum;
      float* out = face == 0 ? front_rgba : back_rgba;
      const glm::vec4 result = glm::clamp(glm::vec4(c, cm ? color.a : m.diffuse.a), 0.0f, 1.0f);
      out[4 * i] = result.r;
      out[4 * i + 1] = result.g;
      out[4 * i + 2] = result.b;
      out[4 * i + 3] = result.a;
    }
  }
}

}  // namespace ffl
