// Script stage: GLU's perspective and look-at matrices, and the GLUT solids tessellated into triangle
// strips with analytic normals. Each surface is a (u, v) grid; its strips are wound
// counter-clockwise seen from outside, so the default glFrontFace(GL_CCW) sees the outside as front.
#include "ffl/glu.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "teapot_data.h"

namespace ffl {
namespace {

struct SurfacePoint {
  glm::dvec3 position;
  glm::dvec3 normal;  // unit, pointing outside
};

using Surface = std::function<SurfacePoint(double u, double v)>;

void emit(GlApi& api, const SurfacePoint& p) {
  api.Normal3f(static_cast<float>(p.normal.x), static_cast<float>(p.normal.y), static_cast<float>(p.normal.z));
  api.Vertex4f(static_cast<float>(p.position.x), static_cast<float>(p.position.y), static_cast<float>(p.position.z), 1.0f);
}

// True when the strip order (row v0, row v1) winds counter-clockwise around the outward normal.
bool strip_is_ccw(const Surface& s, int u_steps, double v0, double v1) {
  for (int i = 0; i < u_steps; ++i) {
    const double u0 = static_cast<double>(i) / u_steps, u1 = static_cast<double>(i + 1) / u_steps;
    // The strip's first two triangles: (a0, b0, a1) and (b0, b1, a1) with a = row v0, b = row v1.
    const SurfacePoint a0 = s(u0, v0), b0 = s(u0, v1), a1 = s(u1, v0), b1 = s(u1, v1);
    for (const auto& [p, q, r] : {std::tuple{a0, b0, a1}, std::tuple{b0, b1, a1}}) {
      const glm::dvec3 n = glm::cross(q.position - p.position, r.position - p.position);
      if (glm::dot(n, n) > 1e-18) return glm::dot(n, p.normal + q.normal + r.normal) > 0.0;
    }
  }
  return true;
}

void emit_surface(GlApi& api, const Surface& s, int u_steps, int v_steps) {
  if (u_steps < 1 || v_steps < 1) return;
  for (int j = 0; j < v_steps; ++j) {
    double v0 = static_cast<double>(j) / v_steps, v1 = static_cast<double>(j + 1) / v_steps;
    if (!strip_is_ccw(s, u_steps, v0, v1)) std::swap(v0, v1);
    api.Begin(gl::TRIANGLE_STRIP);
    for (int i = 0; i <= u_steps; ++i) {
      const double u = static_cast<double>(i) / u_steps;
      emit(api, s(u, v0));
      emit(api, s(u, v1));
    }
    api.End();
  }
}

constexpr double kPi = std::numbers::pi;

glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = glm::length(v);
  return len > 1e-12 ? v / len : fallback;
}

}  // namespace

void glut_solid_sphere(GlApi& api, double radius, int slices, int stacks) {
  emit_surface(api, [radius](double u, double v) {
    const double phi = 2 * kPi * u, theta = kPi * v;  // theta from +z down to -z
    const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    return SurfacePoint{radius * n, n};
  }, slices, stacks);
}

void glut_solid_cube(GlApi& api, double size) {
  const double h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      glm::dvec3 n(0), a(0), b(0);
      n[axis] = sign;
      a[(axis + 1) % 3] = 1;
      b[(axis + 2) % 3] = 1;
      emit_surface(api, [=](double u, double v) {
        return SurfacePoint{h * n + (2 * u - 1) * h * a + (2 * v - 1) * h * b, n};
      }, 1, 1);
    }
  }
}

void glut_solid_torus(GlApi& api, double inner_radius, double outer_radius, int sides, int rings) {
  // GLUT: the tube has radius inner_radius; its centre circles the z axis at outer_radius.
  emit_surface(api, [=](double u, double v) {
    const double ring = 2 * kPi * u, side = 2 * kPi * v;
    const glm::dvec3 n(std::cos(side) * std::cos(ring), std::cos(side) * std::sin(ring), std::sin(side));
    const glm::dvec3 centre(outer_radius * std::cos(ring), outer_radius * std::sin(ring), 0);
    return SurfacePoint{centre + inner_radius * n, n};
  }, rings, sides);
}

void glut_solid_cone(GlApi& api, double base, double height, int slices, int stacks) {
  // GLUT: the base disc lies in z = 0, the apex at z = height.
  const double slant = std::hypot(base, height);
  emit_surface(api, [=](double u, double v) {
    const double phi = 2 * kPi * u;
    const glm::dvec3 n = slant > 0 ? glm::dvec3(height * std::cos(phi), height * std::sin(phi), base) / slant
                                   : glm::dvec3(0, 0, 1);
    return SurfacePoint{glm::dvec3(base * (1 - v) * std::cos(phi), base * (1 - v) * std::sin(phi), height * v), n};
  }, slices, stacks);
  emit_surface(api, [=](double u, double v) {
    const double phi = 2 * kPi * u;
    return SurfacePoint{glm::dvec3(base * v * std::cos(phi), base * v * std::sin(phi), 0), glm::dvec3(0, 0, -1)};
  }, slices, 1);
}

void glut_solid_teapot(GlApi& api, double size) {
  constexpr int kGrid = 8;  // segments per patch edge
  for (const teapot::PatchGroup& group : teapot::kGroups) {
    for (int p = group.first_patch; p < group.first_patch + group.patch_count; ++p) {
      glm::dvec3 cp[4][4];
      for (int k = 0; k < 16; ++k) {
        const float* q = teapot::kPoints[teapot::kPatches[p][k]];
        cp[k / 4][k % 4] = glm::dvec3(q[0], q[1], q[2]);
      }
      auto bezier = [&](double u, double v) {
        auto basis = [](double t, double b[4], double d[4]) {
          const double s = 1 - t;
          b[0] = s * s * s; b[1] = 3 * t * s * s; b[2] = 3 * t * t * s; b[3] = t * t * t;
          d[0] = -3 * s * s; d[1] = 3 * s * s - 6 * t * s; d[2] = 6 * t * s - 3 * t * t; d[3] = 3 * t * t;
        };
        double bu[4], du[4], bv[4], dv[4];
        basis(u, bu, du);
        basis(v, bv, dv);
        glm::dvec3 pos(0), tu(0), tv(0);
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            pos += bu[i] * bv[j] * cp[i][j];
            tu += du[i] * bv[j] * cp[i][j];
            tv += bu[i] * dv[j] * cp[i][j];
          }
        return std::tuple{pos, tu, tv};
      };
      // Outward at the patch centre: away from the pot's centre for the body, lid and bottom;
      // away from the mirror plane y = 0 for the handle and spout (they lie in y <= 0).
      auto [centre, cu, cv] = bezier(0.5, 0.5);
      const glm::dvec3 outward = group.mirror_x ? centre - glm::dvec3(0, 0, 1.5) : glm::dvec3(0, -1, 0);
      const double orientation = glm::dot(glm::cross(cu, cv), outward) >= 0 ? 1.0 : -1.0;

      for (int mirror = 0; mirror < 4; ++mirror) {
        const bool mx = mirror & 1, my = mirror & 2;
        if ((mx && !group.mirror_x) || (my && !group.mirror_y)) continue;
        const glm::dvec3 m(mx ? -1 : 1, my ? -1 : 1, 1);
        emit_surface(api, [&, m, orientation](double u, double v) {
          auto [pos, tu, tv] = bezier(u, v);
          glm::dvec3 n = glm::cross(tu, tv);
          if (glm::dot(n, n) < 1e-18) {  // a collapsed edge (lid knob, bottom centre)
            auto [p2, tu2, tv2] = bezier(std::clamp(u, 1e-3, 1 - 1e-3), std::clamp(v, 1e-3, 1 - 1e-3));
            n = glm::cross(tu2, tv2);
          }
          n = unit_or(orientation * n, glm::dvec3(0, 0, 1)) * m;  // mirroring a normal keeps it outward
          pos *= m;
          // GLUT's placement: z-up data turned y-up, centred, half size: 0.5*size*(x, z-1.5, -y).
          const double s = 0.5 * size;
          return SurfacePoint{s * glm::dvec3(pos.x, pos.z - 1.5, -pos.y), glm::dvec3(n.x, n.z, -n.y)};
        }, kGrid, kGrid);
      }
    }
  }
}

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
