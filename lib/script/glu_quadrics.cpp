// Script stage: GLU's quadrics, vertex for vertex as Debian's libGLU emits them: the same
// primitives in the same order, the same positions and normals, and glNormal issued at the same
// points, so a normal that GLU leaves over from one primitive to the next is left over here too.
// compat_tests/glut/check_shapes.cpp holds every style against libGLU itself.
//
// The conventions, as libGLU draws them: angles run from +y towards +x (x = r sin a,
// y = r cos a); the sphere runs from +z (stack 0) to -z; the cylinder from z = 0 to its height;
// disks lie in z = 0, their loops from the outer radius inwards. GLU_FLAT normals belong to a
// face and sit at its middle: half a slice back (and, on the sphere, half a stack up) from the
// vertex they are issued before.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/glu.h"

namespace ffl {
namespace {

constexpr double kPi = std::numbers::pi;
// libGLU tabulates at most this many slices, stacks and loops and clamps larger counts to it.
constexpr int kMaxSegments = 239;

// sin and cos of `count` + 1 angles, start + sweep * i / count (radians), rounded to float as
// libGLU's tables are.
struct Circle {
  std::vector<float> sin, cos;
  Circle(int count, double start, double sweep, bool closed) : sin(count + 1), cos(count + 1) {
    for (int i = 0; i <= count; ++i) {
      const auto a = static_cast<float>(start + sweep * i / count);  // the angle in float, then sinf and cosf
      sin[i] = std::sin(a);
      cos[i] = std::cos(a);
    }
    if (closed) {  // the seam: the last entry is the first, exactly
      sin[count] = sin[0];
      cos[count] = cos[0];
    }
  }
};

// Issues the quadric's vertices and normals: GLU_NONE drops normals; GLU_INSIDE negates them
// (all of them on spheres and disks; only x and y on cylinders, as libGLU does).
class Emitter {
 public:
  Emitter(GlApi& api, const Quadric& q, bool cylinder)
      : api_(api), q_(q), inside_(q.orientation == glu::INSIDE), cylinder_(cylinder) {}
  bool inside() const { return inside_; }
  bool flat() const { return q_.normals == glu::FLAT; }
  bool smooth() const { return q_.normals == glu::SMOOTH; }
  // Lines and points have no faces: under GLU_FLAT they take the smooth normal.
  bool any_normals() const { return q_.normals != glu::NONE; }

  void normal(glm::vec3 n) {
    if (!any_normals()) return;
    if (inside_) n = cylinder_ ? glm::vec3(-n.x, -n.y, n.z) : -n;
    api_.Normal3f(n.x, n.y, n.z);
  }
  void vertex(glm::vec3 p) { api_.Vertex4f(p.x, p.y, p.z, 1.0f); }
  void begin(GLenum mode) { api_.Begin(mode); }
  void end() { api_.End(); }

 private:
  GlApi& api_;
  const Quadric& q_;
  bool inside_, cylinder_;
};

bool valid_style(const Quadric& q) {
  return q.draw_style == glu::FILL || q.draw_style == glu::LINE || q.draw_style == glu::SILHOUETTE ||
         q.draw_style == glu::POINT;
}

}  // namespace

GLenum glu_sphere(GlApi& api, const Quadric& q, double radius, int slices, int stacks) {
  if (slices < 2 || stacks < 1 || radius < 0.0) return glu::INVALID_VALUE;
  if (!valid_style(q)) return glu::INVALID_ENUM;
  slices = std::min(slices, kMaxSegments);
  stacks = std::min(stacks, kMaxSegments);
  const auto r = static_cast<float>(radius);
  const Circle around(slices, 0.0, 2 * kPi, true), down(stacks, 0.0, kPi, false);
  // Flat normals: each face's middle, half a slice back and half a stack up.
  const Circle around_mid(slices, -kPi / slices, 2 * kPi, true), down_mid(stacks, -kPi / (2 * stacks), kPi, false);

  auto position = [&](int j, int i) {
    const float ring = (j == 0 || j == stacks) ? 0.0f : r * down.sin[j];  // the poles are points
    return glm::vec3(around.sin[i] * ring, around.cos[i] * ring, r * down.cos[j]);
  };
  auto smooth = [&](int j, int i) {
    return glm::vec3(around.sin[i] * down.sin[j], around.cos[i] * down.sin[j], down.cos[j]);
  };
  // The face normal of band `band` (between rings band - 1 and band) at half slice i - 1/2.
  auto face = [&](int band, int i) {
    return glm::vec3(around_mid.sin[i] * down_mid.sin[band], around_mid.cos[i] * down_mid.sin[band], down_mid.cos[band]);
  };
  Emitter e(api, q, false);

  if (q.draw_style == glu::FILL) {
    // The caps are fans around the poles; a smooth pole's normal is its slice's, as libGLU's is.
    auto cap = [&](int pole, int ring, int band, bool forward) {
      e.begin(gl::TRIANGLE_FAN);
      if (e.smooth()) e.normal(smooth(pole, pole == 0 ? 0 : slices - 1));
      e.vertex(position(pole, 0));
      for (int k = 0; k <= slices; ++k) {
        const int i = forward ? k : slices - k;
        if (e.smooth()) e.normal(smooth(ring, i));
        // A flat normal comes before the vertex that closes its face, and before the first ring
        // vertex of a fan that turns forwards (libGLU's order).
        if (e.flat() && (k > 0 || forward)) e.normal(face(band, forward ? i : i + 1));
        e.vertex(position(ring, i));
      }
      e.end();
    };
    // Outside, the top cap turns clockwise seen from +z and the bottom cap the other way.
    cap(0, 1, 1, e.inside());
    cap(stacks, stacks - 1, stacks, !e.inside());
    for (int j = 1; j + 1 < stacks; ++j) {
      const int first = e.inside() ? j : j + 1, second = e.inside() ? j + 1 : j;
      e.begin(gl::QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (e.smooth()) e.normal(smooth(first, i));
        e.vertex(position(first, i));
        if (e.flat()) e.normal(face(j + 1, i));
        if (e.smooth()) e.normal(smooth(second, i));
        e.vertex(position(second, i));
      }
      e.end();
    }
    return 0;
  }

  auto lit = [&](int j, int i) {
    e.normal(smooth(j, i));
    e.vertex(position(j, i));
  };
  if (q.draw_style == glu::POINT) {
    e.begin(gl::POINTS);
    for (int j = 0; j <= stacks; ++j)
      for (int i = 0; i < slices; ++i) lit(j, i);
    e.end();
    return 0;
  }
  // GLU_LINE and GLU_SILHOUETTE: the inner rings, then the meridians from pole to pole.
  for (int j = 1; j < stacks; ++j) {
    e.begin(gl::LINE_STRIP);
    for (int i = 0; i <= slices; ++i) lit(j, i);
    e.end();
  }
  for (int i = 0; i < slices; ++i) {
    e.begin(gl::LINE_STRIP);
    for (int j = 0; j <= stacks; ++j) lit(j, i);
    e.end();
  }
  return 0;
}

GLenum glu_cylinder(GlApi& api, const Quadric& q, double base, double top, double height, int slices, int stacks) {
  if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) return glu::INVALID_VALUE;
  if (!valid_style(q)) return glu::INVALID_ENUM;
  slices = std::min(slices, kMaxSegments);
  stacks = std::min(stacks, kMaxSegments);
  const Circle around(slices, 0.0, 2 * kPi, true), around_mid(slices, -kPi / slices, 2 * kPi, true);
  // The side's normal leans by the slope: (xy, z) = (height, base - top) / its length.
  const double slope_length = std::hypot(height, base - top);
  const auto xy = static_cast<float>(slope_length > 0 ? height / slope_length : 0.0);
  const auto z = static_cast<float>(slope_length > 0 ? (base - top) / slope_length : 0.0);
  auto position = [&](int j, int i) {
    const auto ring = static_cast<float>(base + (top - base) * j / stacks);
    return glm::vec3(around.sin[i] * ring, around.cos[i] * ring, static_cast<float>(height * j / stacks));
  };
  auto smooth = [&](int i) { return glm::vec3(around.sin[i] * xy, around.cos[i] * xy, z); };
  auto face = [&](int i) { return glm::vec3(around_mid.sin[i] * xy, around_mid.cos[i] * xy, z); };
  Emitter e(api, q, true);

  switch (q.draw_style) {
    case glu::FILL:
      for (int j = 0; j < stacks; ++j) {
        const int first = e.inside() ? j + 1 : j, second = e.inside() ? j : j + 1;
        e.begin(gl::QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          e.normal(e.flat() ? face(i) : smooth(i));
          e.vertex(position(first, i));
          e.vertex(position(second, i));
        }
        e.end();
      }
      break;
    case glu::POINT:
      e.begin(gl::POINTS);
      for (int i = 0; i < slices; ++i) {
        e.normal(smooth(i));
        for (int j = 0; j <= stacks; ++j) e.vertex(position(j, i));
      }
      e.end();
      break;
    default: {  // GLU_LINE: the inner rings, then both rims; GLU_SILHOUETTE: the rims alone
      auto ring = [&](int j) {
        e.begin(gl::LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          e.normal(smooth(i));
          e.vertex(position(j, i));
        }
        e.end();
      };
      if (q.draw_style == glu::LINE)
        for (int j = 1; j < stacks; ++j) ring(j);
      ring(0);
      ring(stacks);
      // libGLU gives the lines along the side a normal without its z (the slope's) part.
      for (int i = 0; i < slices; ++i) {
        e.normal(glm::vec3(around.sin[i] * xy, around.cos[i] * xy, 0.0f));
        e.begin(gl::LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) e.vertex(position(j, i));
        e.end();
      }
    }
  }
  return 0;
}

GLenum glu_partial_disk(GlApi& api, const Quadric& q, double inner, double outer, int slices, int loops,
                        double start_degrees, double sweep_degrees) {
  if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) return glu::INVALID_VALUE;
  if (!valid_style(q)) return glu::INVALID_ENUM;
  slices = std::min(slices, kMaxSegments);
  loops = std::min(loops, kMaxSegments);
  // A backwards sweep is the same sweep forwards from its far end; more than a turn is a turn.
  if (sweep_degrees < -360.0) sweep_degrees = 360.0;
  if (sweep_degrees > 360.0) sweep_degrees = 360.0;
  if (sweep_degrees < 0) {
    start_degrees += sweep_degrees;
    sweep_degrees = -sweep_degrees;
  }
  const bool full = sweep_degrees == 360.0;
  const Circle around(slices, start_degrees * kPi / 180.0, sweep_degrees * kPi / 180.0, full);
  auto position = [&](int j, int i) {  // loop 0 is the outer edge
    const auto radius = static_cast<float>(outer - (outer - inner) * j / loops);
    return glm::vec3(around.sin[i] * radius, around.cos[i] * radius, 0.0f);
  };
  Emitter e(api, q, false);
  e.normal(glm::vec3(0, 0, 1));  // one normal for the whole disk

  switch (q.draw_style) {
    case glu::FILL: {
      int strips = loops;
      if (inner == 0.0) {  // the innermost loop closes in a fan around the centre
        --strips;
        e.begin(gl::TRIANGLE_FAN);
        e.vertex(glm::vec3(0.0f));
        for (int k = 0; k <= slices; ++k) e.vertex(position(loops - 1, e.inside() ? k : slices - k));
        e.end();
      }
      for (int j = 0; j < strips; ++j) {
        e.begin(gl::QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          e.vertex(position(e.inside() ? j + 1 : j, i));
          e.vertex(position(e.inside() ? j : j + 1, i));
        }
        e.end();
      }
      break;
    }
    case glu::POINT:
      e.begin(gl::POINTS);
      for (int i = 0; i < (full ? slices : slices + 1); ++i)
        for (int j = 0; j <= loops; ++j) e.vertex(position(j, i));
      e.end();
      break;
    default: {
      auto arc = [&](int j) {
        e.begin(gl::LINE_STRIP);
        for (int i = 0; i <= slices; ++i) e.vertex(position(j, i));
        e.end();
      };
      auto spoke = [&](int i) {
        e.begin(gl::LINE_STRIP);
        for (int j = 0; j <= loops; ++j) e.vertex(position(j, i));
        e.end();
      };
      if (q.draw_style == glu::LINE) {  // every loop, then every spoke
        for (int j = 0; j <= loops; ++j) arc(j);
        for (int i = 0; i < (full ? slices : slices + 1); ++i) spoke(i);
      } else {  // the outline: a partial disk's two straight edges, then its outer and inner arcs
        if (!full) {
          spoke(0);
          spoke(slices);
        }
        arc(0);
        arc(loops);
      }
    }
  }
  return 0;
}

GLenum glu_disk(GlApi& api, const Quadric& q, double inner, double outer, int slices, int loops) {
  return glu_partial_disk(api, q, inner, outer, slices, loops, 0.0, 360.0);
}

}  // namespace ffl
