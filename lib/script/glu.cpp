// Script stage: GLU's perspective and look-at matrices.
#include "ffl/glu.h"

#include <cmath>
#include <numbers>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace ffl {

void glu_perspective(GlApi& api, double fovy, double aspect, double z_near, double z_far) {
  const double half = fovy * 0.5 * std::numbers::pi / 180.0;
  const double sine = std::sin(half), depth = z_far - z_near;
  if (depth == 0.0 || sine == 0.0 || aspect == 0.0) return;  // GLU silently does nothing
  const double cot = std::cos(half) / sine;
  const double m[16] = {cot / aspect, 0, 0, 0, 0, cot, 0, 0, 0, 0, -(z_far + z_near) / depth, -1,
                        0, 0, -2.0 * z_near * z_far / depth, 0};
  api.MultMatrixd(m);
}

void glu_look_at(GlApi& api, double ex, double ey, double ez, double cx, double cy, double cz, double ux, double uy,
                 double uz) {
  const glm::dvec3 eye(ex, ey, ez), center(cx, cy, cz), up(ux, uy, uz);
  auto unit = [](glm::dvec3 d) { const double l = glm::length(d); return l == 0.0 ? d : d / l; };
  const glm::dvec3 forward = unit(center - eye);
  const glm::dvec3 side = unit(glm::cross(forward, up));
  const glm::dvec3 true_up = glm::cross(side, forward);
  glm::dmat4 m(1.0);
  m[0][0] = side.x; m[1][0] = side.y; m[2][0] = side.z;
  m[0][1] = true_up.x; m[1][1] = true_up.y; m[2][1] = true_up.z;
  m[0][2] = -forward.x; m[1][2] = -forward.y; m[2][2] = -forward.z;
  m = glm::translate(m, -eye);
  api.MultMatrixd(glm::value_ptr(m));
}

float signed_to_float(double c, int bits) { return static_cast<float>((2.0 * c + 1.0) / (std::ldexp(1.0, bits) - 1.0)); }

}  // namespace ffl
