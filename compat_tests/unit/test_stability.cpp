// [stability]: docs/STABILITY.md's policy, rule by rule, on every CPU path (the reference in
// float, double and long double; the batch tiers on every ISA compiled and supported here), and
// a property test: 100,000 random states drawn near the catalogue's boundaries, each vertex lit
// by every CPU path and held against the long double reference.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "ffl/batch.h"
#include "ffl/cpu.h"
#include "ffl/key.h"
#include "harness/random_scene.h"

using namespace ffl;

namespace {

using LD = long double;

// One lit vertex: the state (light positions and spot directions already in eye space, as GL
// stores them) and the vertex with its modelview.
struct Sample {
  LightingState state{8};
  glm::mat4 modelview{1.0f};
  glm::vec4 position{0, 0, 0, 1};
  glm::vec3 normal{0, 0, 1};
  glm::vec4 color{1.0f};
  bool unit_eye_normal = true;  // the tiers' contracts are for unit eye normals
  int family = 0;
};

// Front primary (4), back primary (4), front secondary (3), back secondary (3).
using Colors = std::array<double, 14>;

template <class T>
Colors flatten(const LitColors<T>& c) {
  Colors out{};
  for (int k = 0; k < 4; ++k) {
    out[k] = double(c.front_primary[k]);
    out[4 + k] = double(c.back_primary[k]);
  }
  for (int k = 0; k < 3; ++k) {
    out[8 + k] = double(c.front_secondary[k]);
    out[11 + k] = double(c.back_secondary[k]);
  }
  return out;
}

template <class T>
Colors light_reference(const LightingState& state, const Sample& s) {
  VertexInput<T> in;
  in.position = Vec4<T>(s.position);
  in.normal = Vec3<T>(s.normal);
  in.color = Vec4<T>(s.color);
  in.modelview = Mat4<T>(s.modelview);
  return flatten(light_vertex(state, in));
}

Colors light_batch(const Sample& s, Tier tier, Isa isa) {
  BatchLighter lighter;
  lighter.prepare(s.state, s.modelview, tier, isa);
  float pos[4] = {s.position.x, s.position.y, s.position.z, s.position.w};
  float nrm[3] = {s.normal.x, s.normal.y, s.normal.z};
  float col[4] = {s.color.r, s.color.g, s.color.b, s.color.a};
  float fp[4], bp[4], fs[4], bs[4];
  lighter.run(BatchInput::aos(1, pos, 4, nrm, col), {fp, bp, fs, bs});
  Colors out{};
  for (int k = 0; k < 4; ++k) {
    out[k] = fp[k];
    out[4 + k] = bp[k];
  }
  for (int k = 0; k < 3; ++k) {
    out[8 + k] = fs[k];
    out[11 + k] = bs[k];
  }
  return out;
}

enum class Path { FloatRef, DoubleRef, BatchDouble, BatchExact, BatchFast };

const char* path_name(Path p) {
  switch (p) {
    case Path::FloatRef: return "float reference";
    case Path::DoubleRef: return "double reference";
    case Path::BatchDouble: return "batch double";
    case Path::BatchExact: return "batch exact";
    case Path::BatchFast: return "batch fast";
  }
  return "?";
}

Colors light_path(const Sample& s, Path p, Isa isa) {
  switch (p) {
    case Path::FloatRef: return light_reference<float>(s.state, s);
    case Path::DoubleRef: return light_reference<double>(s.state, s);
    case Path::BatchDouble: return light_batch(s, Tier::Double, isa);
    case Path::BatchExact: return light_batch(s, Tier::Exact, isa);
    case Path::BatchFast: return light_batch(s, Tier::Fast, isa);
  }
  return {};
}

// The contracts of include/ffl/batch.h; the float reference is held to the exact tier's, the
// double reference to the double tier's.
double contract(Path p, double max_exponent) {
  switch (p) {
    case Path::DoubleRef:
    case Path::BatchDouble: return 1e-7;
    case Path::FloatRef:
    case Path::BatchExact: return 2e-6 + 2.4e-7 * std::max(max_exponent, 1.0);
    case Path::BatchFast: return 0.5 / 255;
  }
  return 0;
}

// How far a path's c = -VP.s or n.VP may sit from long double's: the batch tiers' cone
// widening (policy 6), which also bounds their rounding of those dot products; for the
// references, a few ulps of their type.
double decision_tolerance(Path p) {
  switch (p) {
    case Path::DoubleRef:
    case Path::BatchDouble: return 0x1p-40;
    case Path::FloatRef:
    case Path::BatchExact: return 0x1p-21;
    case Path::BatchFast: return 0x1p-16;
  }
  return 0;
}

double max_exponent(const LightingState& s) {
  double e = std::max(s.front.shininess, s.back.shininess);
  for (const Light& l : s.lights)
    if (l.enabled && l.spot_cutoff != 180.0f) e = std::max(e, double(l.spot_exponent));
  return e;
}

double distance(const Colors& a, const Colors& b) {
  double m = 0;
  for (size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

bool finite_in_unit_range(const Colors& c) {
  return std::all_of(c.begin(), c.end(), [](double x) { return x >= 0.0 && x <= 1.0; });  // NaN fails both
}

// ---------------------------------------------------------------------------------------------
// Sampling near the boundaries.

struct Rng {
  std::mt19937_64 engine;
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine); }
  bool chance(double p) { return uniform(0, 1) < p; }
  template <class T>
  T pick(std::initializer_list<T> values) {
    const auto i = std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(engine);
    return *(values.begin() + i);
  }
  glm::dvec3 direction() {
    for (;;) {
      const glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double l = glm::length(v);
      if (l > 0.1 && l <= 1) return v / l;
    }
  }
  glm::vec4 colour(double lo, double hi) {
    return glm::vec4(float(uniform(lo, hi)), float(uniform(lo, hi)), float(uniform(lo, hi)), float(uniform(0, 1)));
  }
};

// Rotates unit vector v by `angle` radians towards a direction perpendicular to it.
glm::dvec3 tilt(const glm::dvec3& v, double angle, Rng& rng) {
  const glm::dvec3 axis = glm::normalize(glm::cross(v, rng.direction()));
  return std::cos(angle) * v + std::sin(angle) * axis;
}

// The state's unit VP for light `l` at eye-space vertex V (homogeneous), by section 2.14.1's
// P1P2 rules, in long double.
Vec3<LD> vp_direction(const Light& l, const Vec4<LD>& V) {
  const Vec4<LD> P(l.position);
  Vec3<LD> d;
  if (P.w != 0 && V.w != 0) d = Vec3<LD>(P) / P.w - Vec3<LD>(V) / V.w;
  else if (V.w != 0) d = Vec3<LD>(P);
  else if (P.w != 0) d = -Vec3<LD>(V);
  else d = Vec3<LD>(P) - Vec3<LD>(V);
  const LD len = glm::length(d);
  return len > 0 ? d / len : d;
}

glm::dvec3 eye_of(const Sample& s) {
  const glm::dvec4 e = glm::dmat4(s.modelview) * glm::dvec4(s.position);
  return glm::dvec3(e) / e.w;
}

// Object-space normal whose eye-space normal points along n_eye (M3^T n_eye, as the normal
// matrix is M3^-T).
glm::vec3 object_normal(const glm::mat4& modelview, const glm::dvec3& n_eye) {
  return glm::vec3(glm::transpose(glm::dmat3(glm::dmat4(modelview))) * n_eye);
}

glm::vec4 object_position(const glm::mat4& modelview, const glm::dvec3& eye) {
  return glm::vec4(glm::inverse(glm::dmat4(modelview)) * glm::dvec4(eye, 1.0));
}

// A plain random state: 1-3 lights, colours mostly in [0, 1], every model switch.
Sample random_sample(Rng& rng, bool nonnegative) {
  Sample s;
  LightingState& st = s.state;
  st.lighting = true;
  st.lights[0].diffuse = st.lights[0].specular = glm::vec4(0, 0, 0, 1);  // no GL_LIGHT0 defaults
  const double lo = nonnegative ? 0.0 : -0.5;
  const int count = 1 + static_cast<int>(rng.uniform(0, 3));
  for (int k = 0; k < count; ++k) {
    Light& l = st.lights[static_cast<std::size_t>(rng.uniform(0, 8))];
    l.enabled = true;
    l.ambient = rng.colour(0, 0.3);
    l.diffuse = rng.colour(0, 1);
    l.specular = rng.colour(0, 1);
    if (rng.chance(0.15)) l.diffuse = rng.colour(lo, 2);
    if (rng.chance(0.4)) {
      l.position = glm::vec4(glm::vec3(rng.direction()), 0);
    } else {
      l.position = glm::vec4(float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 1);
      if (rng.chance(0.5)) {
        l.constant_attenuation = float(rng.uniform(0.2, 2));
        l.linear_attenuation = float(rng.uniform(0, 1));
        l.quadratic_attenuation = float(rng.uniform(0, 1));
      }
      if (rng.chance(0.4)) {
        l.spot_cutoff = rng.pick<float>({float(rng.uniform(1, 89)), 0.0f, 90.0f, float(rng.uniform(0, 1))});
        l.spot_exponent = rng.pick<float>({float(rng.uniform(0, 128)), 0.0f, 128.0f});
        l.spot_direction = glm::vec3(rng.direction());
      }
    }
  }
  for (Material* m : {&st.front, &st.back}) {
    m->ambient = rng.colour(0, 0.3);
    m->diffuse = rng.colour(0, 1);
    m->specular = rng.colour(0, 1);
    m->emission = rng.chance(0.2) ? rng.colour(0, 0.2) : glm::vec4(0, 0, 0, 1);
    m->shininess = rng.pick<float>({float(rng.uniform(0, 128)), 0.0f, 128.0f, float(rng.uniform(0, 5))});
    if (rng.chance(0.1)) m->diffuse = rng.colour(lo, 3);
  }
  st.model.ambient = rng.colour(0, 0.3);
  st.model.local_viewer = rng.chance(0.5);
  st.model.two_side = rng.chance(0.3);
  st.model.separate_specular = rng.chance(0.3);
  if (rng.chance(0.2)) {
    st.color_material.enabled = true;
    st.color_material.mode = rng.pick<GLenum>({gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION, gl::AMBIENT_AND_DIFFUSE});
  }
  // Modelview: a rotation and translation; with GL_NORMALIZE also a non-uniform scale, with
  // GL_RESCALE_NORMAL a uniform one, with neither none (so that eye normals stay unit).
  const int normals = static_cast<int>(rng.uniform(0, 3));
  glm::dmat4 m = glm::translate(glm::dmat4(1), glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, -1)));
  m = glm::rotate(m, rng.uniform(-3, 3), rng.direction());
  if (normals == 0) {
    st.normalize = true;
    m = glm::scale(m, glm::dvec3(rng.uniform(0.3, 3), rng.uniform(0.3, 3), rng.uniform(0.3, 3)));
  } else if (normals == 1) {
    st.rescale_normal = true;
    const double k = rng.uniform(0.3, 3);
    m = glm::scale(m, glm::dvec3(k));
  }
  s.modelview = glm::mat4(m);
  s.position = object_position(s.modelview, glm::dvec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)));
  s.normal = glm::vec3(rng.direction());
  if (normals == 0) s.normal *= float(rng.uniform(0.2, 5));
  s.color = rng.colour(0, 1);
  return s;
}

Light& first_light(Sample& s) {
  for (Light& l : s.state.lights)
    if (l.enabled) return l;
  return s.state.lights[0];
}

// Places the sample near one of the catalogue's boundaries (`family`, 1-9; 0 leaves it).
void push_to_boundary(Sample& s, int family, Rng& rng) {
  LightingState& st = s.state;
  Light& l = first_light(s);
  const glm::dvec3 V = eye_of(s);
  switch (family) {
    case 1: {  // the spot cone's surface, and a few ulps to a few thousandths either side
      s.modelview = glm::mat4(1.0f);
      l.position = glm::vec4(float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), 1);
      l.spot_cutoff = rng.pick<float>({float(rng.uniform(1, 89)), 0.0f, 90.0f, float(rng.uniform(0, 1))});
      l.spot_exponent = rng.pick<float>({float(rng.uniform(0, 128)), 0.0f, 1.0f, 128.0f});
      const glm::dvec3 axis = rng.direction();
      l.spot_direction = glm::vec3(axis * rng.pick<double>({1.0, 1e-3, 1e3}));
      const double eps = rng.pick<double>({0.0, 1e-7, -1e-7, 1e-6, -1e-6, 1e-4, -1e-4, 1e-3, -1e-3});
      const double angle = std::abs(double(l.spot_cutoff) * std::numbers::pi / 180 + eps);
      const glm::dvec3 to_vertex = tilt(axis, angle, rng);
      const glm::dvec3 eye = glm::dvec3(l.position) + rng.uniform(0.5, 3) * to_vertex;
      s.position = glm::vec4(glm::vec3(eye), 1);
      break;
    }
    case 2: {  // a grazing light: n.VP at 0, and a hair either side, with every shininess
      st.normalize = true;
      st.rescale_normal = false;
      const glm::dvec3 vp = glm::dvec3(vp_direction(l, Vec4<LD>(glm::dvec4(V, 1))));
      if (glm::length(vp) == 0) break;
      const double eps = rng.pick<double>({0.0, 1e-7, -1e-7, 1e-5, -1e-5, 1e-3, -1e-3});
      const glm::dvec3 n = glm::normalize(glm::cross(vp, rng.direction())) + eps * vp;
      s.normal = object_normal(s.modelview, n);
      st.front.shininess = rng.pick<float>({0.0f, float(rng.uniform(0, 128)), 128.0f});
      break;
    }
    case 3: {  // shininess or spot exponent 128 with the dot product just below 1
      st.normalize = true;
      st.rescale_normal = false;
      const glm::dvec3 vp = glm::dvec3(vp_direction(l, Vec4<LD>(glm::dvec4(V, 1))));
      const glm::dvec3 e = st.model.local_viewer ? -glm::normalize(V) : glm::dvec3(0, 0, 1);
      const glm::dvec3 h = glm::length(vp + e) > 1e-3 ? glm::normalize(vp + e) : vp;
      if (glm::length(h) == 0) break;
      st.front.shininess = st.back.shininess = 128;
      s.normal = object_normal(s.modelview, tilt(h, rng.pick<double>({0.0, 1e-4, 1e-3, 1e-2, 0.1}), rng));
      break;
    }
    case 4: {  // attenuation: zero, tiny and huge coefficients; the vertex at or near the light
      s.modelview = glm::mat4(1.0f);
      st.normalize = true;
      l.position = glm::vec4(float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), 1);
      for (float* k : {&l.constant_attenuation, &l.linear_attenuation, &l.quadratic_attenuation})
        *k = rng.pick<float>({0.0f, 1e-30f, 1e-6f, 1.0f, 1e6f, 1e30f});
      const double offset = rng.pick<double>({0.0, 1e-20, 1e-10, 1e-3, 1.0});
      s.position = glm::vec4(glm::vec3(glm::dvec3(l.position) + offset * rng.direction()), 1);
      break;
    }
    case 5: {  // homogeneous coordinates: vertex w in {0, 2, -1, 1e-30, 1e-3}, light w tiny or negative
      const float w = rng.pick<float>({0.0f, 2.0f, -1.0f, 1e-30f, 1e-3f});
      s.position = w == 0 ? glm::vec4(glm::vec3(rng.direction()), 0) : glm::vec4(glm::vec3(s.position) * w, w);
      if (l.position.w != 0 && rng.chance(0.5)) {
        const float lw = rng.pick<float>({1e-30f, -1.0f});
        l.position = glm::vec4(glm::vec3(l.position) * lw, lw);
      }
      break;
    }
    case 6: {  // normals of length 0, 1e-40, 1e-20, 2, 1e20, 1e30, mostly with GL_NORMALIZE
      s.normal *= rng.pick<float>({0.0f, 1e-40f, 1e-20f, 2.0f, 1e20f, 1e30f});
      st.normalize = rng.chance(0.7);
      st.rescale_normal = !st.normalize && rng.chance(0.5);
      s.unit_eye_normal = st.normalize;
      break;
    }
    case 7: {  // degenerate geometry: a zero half vector, singular and nearly singular modelviews
      st.normalize = true;
      const int what = static_cast<int>(rng.uniform(0, 3));
      if (what == 0) {
        st.model.local_viewer = false;
        l.position = glm::vec4(0, 0, -1, 0);
        l.spot_cutoff = 180;
      } else {
        const float k = what == 1 ? 0.0f : rng.pick<float>({1e-7f, 1e-20f, 1e-30f});
        glm::vec3 scale(1.0f);
        scale[static_cast<int>(rng.uniform(0, 3))] = k;
        s.modelview = glm::scale(s.modelview, scale);
      }
      break;
    }
    case 8: {  // coordinates of 1e30, 1e15 and 1e-30: every light and the vertex scaled together
      const double k = rng.pick<double>({1e30, 1e15, 1e-30});
      s.modelview = glm::mat4(glm::scale(glm::dmat4(1), glm::dvec3(k)) * glm::dmat4(s.modelview));
      for (Light& li : st.lights)
        if (li.position.w != 0) li.position = glm::vec4(glm::dvec3(li.position) * k, li.position.w);
      st.normalize = true;
      st.rescale_normal = false;
      break;
    }
    case 9: {  // colours outside [0, 1]: negative and above 1, for lights and materials
      for (Light& li : st.lights) {
        li.ambient = rng.colour(-1, 1);
        li.diffuse = rng.colour(-1, 3);
        li.specular = rng.colour(-1, 3);
      }
      st.front.diffuse = rng.colour(-1, 3);
      st.front.specular = rng.colour(-1, 3);
      st.front.ambient = rng.colour(-1, 2);
      s.color = rng.colour(-1, 2);
      break;
    }
    default: break;
  }
}

Sample draw(Rng& rng) {
  const int family = static_cast<int>(rng.uniform(0, 10));
  // Policy 1's exception: two contributions that each overflow float, of opposite signs. Where
  // overflow is the point (attenuation, huge normals), colours stay non-negative.
  Sample s = random_sample(rng, family == 4 || family == 6);
  push_to_boundary(s, family, rng);
  s.family = family;
  if (!s.state.normalize && s.state.rescale_normal) {
    // GL_RESCALE_NORMAL gives unit eye normals only for uniform scales of unit normals.
    const glm::dmat3 m(glm::dmat4(s.modelview));
    const double a = glm::length(m[0]), b = glm::length(m[1]), c = glm::length(m[2]);
    s.unit_eye_normal = s.unit_eye_normal && std::abs(a - b) < 1e-6 * a && std::abs(a - c) < 1e-6 * a &&
                        std::abs(glm::length(glm::dvec3(s.normal)) - 1) < 1e-6;
  } else if (!s.state.normalize) {
    s.unit_eye_normal = s.unit_eye_normal && std::abs(glm::length(glm::dvec3(s.normal)) - 1) < 1e-6 &&
                        std::abs(glm::determinant(glm::dmat3(glm::dmat4(s.modelview))) - 1) < 1e-6;
  }
  return s;
}

// The long double values a path may give at a decision edge (policy 6): for each light whose
// cone surface or n.VP = 0 lies within 4 x `tol` of the sample in long double, the value with
// the decision taken each way: the light dropped or its cone widened past the vertex (exact
// alternatives); its specular term dropped (f_i = 0), or the normal moved just across n.VP = 0
// (f_i = 1 on either face), which also moves the continuous terms a little: `slack` says how much.
struct Alternative {
  Colors value;
  double slack;
};

std::vector<Alternative> edge_alternatives(const Sample& s, double tol, double exponent) {
  std::vector<Alternative> out;
  const double nudge_slack = (1 + exponent) * 64 * tol;
  const Vec4<LD> V = Mat4<LD>(s.modelview) * Vec4<LD>(s.position);
  const Vec3<LD> n = eye_normal(s.state, Mat4<LD>(s.modelview), Vec3<LD>(s.normal));
  for (std::size_t i = 0; i < s.state.lights.size(); ++i) {
    const Light& l = s.state.lights[i];
    if (!l.enabled) continue;
    const Vec3<LD> vp = vp_direction(l, V);
    if (l.spot_cutoff != 180.0f) {
      const Vec3<LD> dir(l.spot_direction);
      const LD len = glm::length(dir);
      const LD c = len > 0 ? -glm::dot(vp, dir / len) : 0;
      const LD cos_cutoff = std::cos(LD(l.spot_cutoff) * std::numbers::pi_v<LD> / 180);
      if (std::abs(c - cos_cutoff) <= 4 * tol) {
        LightingState outside = s.state, inside = s.state;
        outside.lights[i].enabled = false;
        inside.lights[i].spot_cutoff = float(std::acos(std::max(LD(-1), cos_cutoff - 8 * tol)) * 180 / std::numbers::pi_v<LD>);
        out.push_back({light_reference<LD>(outside, s), 0});
        out.push_back({light_reference<LD>(inside, s), 0});
      }
    }
    const LD n_dot_vp = glm::dot(n, vp);
    if (std::abs(n_dot_vp) <= 4 * tol * std::max(LD(1), glm::length(n))) {
      LightingState no_specular = s.state;
      no_specular.lights[i].specular = glm::vec4(0, 0, 0, 1);
      out.push_back({light_reference<LD>(no_specular, s), 0});
      for (LD side : {LD(1), LD(-1)}) {
        Sample moved = s;
        const Vec3<LD> n_moved = n + (side * 8 * tol - n_dot_vp) * vp;
        moved.normal = object_normal(s.modelview, glm::dvec3(n_moved));
        out.push_back({light_reference<LD>(moved.state, moved), nudge_slack});
      }
    }
  }
  return out;
}

// The contracts' conditioning clause (include/ffl/batch.h): x^e with e < 1 is ill-conditioned
// as x -> 0 (its derivative e x^(e-1) is unbounded), so a spot cosine or n.h near 0 raised to a
// fractional exponent turns the path's rounding of x (`tol`) into e x^(e-1) tol of error in the
// light's contribution (its colour terms are at most about 4 here).
double fractional_exponent_allowance(const Sample& s, double tol) {
  const Vec4<LD> V = Mat4<LD>(s.modelview) * Vec4<LD>(s.position);
  const Vec3<LD> n = eye_normal(s.state, Mat4<LD>(s.modelview), Vec3<LD>(s.normal));
  auto term = [tol](LD x, double e) {
    if (e <= 0 || e >= 1) return 0.0;
    x = std::max(std::abs(x), LD(tol));
    return std::min(1.0, 4 * e * double(std::pow(x, LD(e) - 1)) * 4 * tol);
  };
  double allowance = 0;
  for (const Light& l : s.state.lights) {
    if (!l.enabled) continue;
    const Vec3<LD> vp = vp_direction(l, V);
    if (l.spot_cutoff != 180.0f && glm::length(Vec3<LD>(l.spot_direction)) > 0)
      allowance += term(-glm::dot(vp, glm::normalize(Vec3<LD>(l.spot_direction))), l.spot_exponent);
    const Vec3<LD> e = s.state.model.local_viewer ? -glm::normalize(Vec3<LD>(V)) : Vec3<LD>(0, 0, 1);
    const Vec3<LD> h = vp + e;
    if (glm::length(h) > 0)
      for (float shininess : {s.state.front.shininess, s.state.back.shininess})
        allowance += term(glm::dot(n, glm::normalize(h)), shininess);
  }
  return allowance;
}

// The sample's conditioning: the largest move of the long double value when any one nonzero
// input (vertex, normal, colour, modelview, light positions, spot parameters, attenuation,
// shininess) moves by one float ulp either way. A float path rounds the inputs' eye-space
// images (V, n, VP, h) a few times over, so near a badly conditioned state (a light just off
// the vertex, a cancelling normal transform) its error may reach a few times this even where
// the contract's typical-geometry bound is smaller.
double input_ulp_sensitivity(const Sample& s, const Colors& ld) {
  Sample m = s;
  double worst = 0;
  auto probe = [&](float& x, float hi) {
    const float saved = x;
    if (x == 0.0f || !std::isfinite(x)) return;
    for (float to : {-hi, hi}) {
      x = std::nextafter(saved, to);
      if (std::abs(x) <= hi) worst = std::max(worst, distance(light_reference<LD>(m.state, m), ld));
      x = saved;
    }
  };
  const float any = std::numeric_limits<float>::max();
  for (int k = 0; k < 4; ++k) probe(m.position[k], any), probe(m.color[k], any);
  for (int k = 0; k < 3; ++k) probe(m.normal[k], any);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) probe(m.modelview[c][r], any);
  for (Light& l : m.state.lights) {
    if (!l.enabled) continue;
    for (int k = 0; k < 4; ++k) probe(l.position[k], any);
    for (int k = 0; k < 3; ++k) probe(l.spot_direction[k], any);
    for (float* k : {&l.constant_attenuation, &l.linear_attenuation, &l.quadratic_attenuation}) probe(*k, any);
    probe(l.spot_exponent, 128);
    if (l.spot_cutoff < 90) probe(l.spot_cutoff, 90);
  }
  probe(m.state.front.shininess, 128);
  probe(m.state.back.shininess, 128);
  return worst;
}

std::vector<Isa> compiled_isas() {
  std::vector<Isa> out;
  for (Isa isa : {Isa::Baseline, Isa::Avx2, Isa::Avx512})
    if (isa_supported(isa)) out.push_back(isa);
  return out;
}

// Lights one hand-made case with every CPU path on every ISA.
struct AllPaths {
  Colors ld;
  std::vector<std::pair<std::string, Colors>> paths;
};

AllPaths light_everywhere(const Sample& s) {
  AllPaths r{light_reference<LD>(s.state, s), {}};
  r.paths.emplace_back("float reference", light_reference<float>(s.state, s));
  r.paths.emplace_back("double reference", light_reference<double>(s.state, s));
  for (Isa isa : compiled_isas())
    for (Tier tier : {Tier::Double, Tier::Exact, Tier::Fast})
      r.paths.emplace_back(std::string("batch ") + tier_name(tier) + "/" + isa_name(isa), light_batch(s, tier, isa));
  return r;
}

// A directional white light straight on, grey diffuse and white specular, shininess 10.
Sample base_case() {
  Sample s;
  s.state.lighting = true;
  s.state.lights[0].enabled = true;
  s.state.model.ambient = glm::vec4(0, 0, 0, 1);
  s.state.front.ambient = glm::vec4(0, 0, 0, 1);
  s.state.front.diffuse = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  s.state.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  s.state.front.shininess = 10;
  return s;
}

}  // namespace

TEST_CASE("policy 1 and 3: overflow saturates; zero colour terms stay 0, never 0 * inf", "[stability]") {
  SECTION("all attenuation coefficients zero: 1/0") {
    Sample s = base_case();
    Light& l = s.state.lights[0];
    l.position = glm::vec4(0, 0, 2, 1);
    l.constant_attenuation = 0;
    l.specular = glm::vec4(1, 0, 1, 1);  // a zero channel: inf * 0 would be NaN
    s.state.model.separate_specular = true;
    const AllPaths r = light_everywhere(s);
    for (const auto& [name, c] : r.paths) {
      CAPTURE(name);
      CHECK(finite_in_unit_range(c));
      CHECK(c[0] == 1.0);   // 0.5 diffuse x inf saturates
      CHECK(c[8] == 1.0);   // the specular red channel saturates
      CHECK(c[9] == 0.0);   // the zero green channel stays 0
    }
  }
  SECTION("an attenuation whose k2 d^2 overflows float: 1/inf = 0") {
    Sample s = base_case();
    Light& l = s.state.lights[0];
    l.position = glm::vec4(0, 0, 20, 1);  // d^2 = 400: k2 d^2 = 4e38, beyond float
    l.quadratic_attenuation = 1e36f;
    l.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    const AllPaths r = light_everywhere(s);
    CHECK(r.ld[0] < 1e-30);
    for (const auto& [name, c] : r.paths) {
      CAPTURE(name);
      CHECK(finite_in_unit_range(c));
      CHECK(distance(c, r.ld) <= 1e-6);
    }
  }
  SECTION("a light at the vertex with k0 = 0") {
    Sample s = base_case();
    Light& l = s.state.lights[0];
    l.position = glm::vec4(0, 0, 0, 1);
    l.constant_attenuation = 0;
    l.quadratic_attenuation = 1;
    l.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    s.state.front.ambient = glm::vec4(0.5f, 0, 0.5f, 1);
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(name);
      CHECK(c[0] == 1.0);  // ambient 0.1 x inf
      CHECK(c[1] == 0.0);  // ambient 0 x inf
    }
  }
  SECTION("colour material: a zero colour channel stays 0 where the tracked sums pass float's range") {
    // Three diffuse terms of 2e38 sum beyond float. Summed without the colour and multiplied by
    // it after the lights (BatchPlanData::colour_after_sums), red would be 0 * inf = NaN.
    Sample s = base_case();
    s.state.color_material.enabled = true;  // GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE
    s.state.front.specular = glm::vec4(0, 0, 0, 1);
    s.color = glm::vec4(0, 0.5f, 1, 1);
    for (int j = 0; j < 3; ++j) {
      s.state.lights[j].enabled = true;
      s.state.lights[j].diffuse = glm::vec4(2e38f, 2e38f, 2e38f, 1);
    }
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(name);
      CHECK(finite_in_unit_range(c));
      CHECK(c[0] == 0.0);
      CHECK(c[1] == 1.0);
      CHECK(c[2] == 1.0);
    }
  }
  SECTION("(n.h)^128 of a normal of length 2 overflows float") {
    Sample s = base_case();
    s.state.front.shininess = 128;
    s.state.front.specular = glm::vec4(0.5f, 0, 0.5f, 1);
    s.state.front.diffuse = glm::vec4(0, 0, 0, 1);
    s.state.model.separate_specular = true;
    s.normal = glm::vec3(0, 0, 2);
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(name);
      CHECK(finite_in_unit_range(c));
      CHECK(c[8] == 1.0);
      CHECK(c[9] == 0.0);
    }
  }
}

TEST_CASE("policy 2: no range loss: normals and coordinates from 1e-40 to 1e30", "[stability]") {
  const Sample base = base_case();
  const Colors unit_normal = light_reference<LD>(base.state, base);
  for (float length : {1e-40f, 1e-20f, 1e20f, 1e30f}) {
    Sample s = base;
    s.state.normalize = true;
    s.normal = glm::vec3(0, 0, length);
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(length, name);
      CHECK(distance(c, unit_normal) <= 1e-6);
    }
  }
  {
    // The normal matrix (1e-10 here) takes the normal below float's normal range in eye space:
    // the batch kernels, which flush subnormal results to zero, must still hand it on.
    Sample s = base_case();
    s.state.normalize = true;
    s.normal = glm::vec3(0, 0, 1e-30f);
    s.modelview = glm::scale(glm::mat4(1.0f), glm::vec3(1e10f));
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(name);
      CHECK(distance(c, unit_normal) <= 1e-6);
    }
  }
  for (float scale : {1e30f, 1e-30f}) {
    Sample s = base_case();
    s.state.lights[0].position = glm::vec4(0, 0, 2 * scale, 1);
    s.position = glm::vec4(scale, 0, 0, 1);
    const AllPaths r = light_everywhere(s);
    CHECK(r.ld[0] > 0.01);
    for (const auto& [name, c] : r.paths) {
      CAPTURE(scale, name);
      CHECK(distance(c, r.ld) <= 1e-5);
    }
  }
  SECTION("a light position beyond the batch kernels' range sends the state to the reference") {
    Sample s = base_case();
    s.state.lights[0].position = glm::vec4(0, 0, 1, 1e-30f);  // P / w = 1e30
    const AllPaths r = light_everywhere(s);
    for (const auto& [name, c] : r.paths) {
      CAPTURE(name);
      CHECK(distance(c, r.ld) <= 1e-6);
    }
  }
}

TEST_CASE("policy 4: stated choices where GL 2.1 leaves the value open", "[stability]") {
  SECTION("a singular modelview leaves normals untransformed") {
    Sample s = base_case();
    s.modelview = glm::scale(glm::mat4(1.0f), glm::vec3(0, 1, 1));
    Sample identity = base_case();
    const Colors expected = light_reference<LD>(identity.state, identity);
    CHECK(expected[0] == Approx(1.0));
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(name);
      CHECK(distance(c, expected) <= 1e-6);
    }
  }
  SECTION("zero-length normal, spot direction and VP add no diffuse or specular") {
    Sample zero_normal = base_case();
    zero_normal.normal = glm::vec3(0);
    zero_normal.state.normalize = true;
    Sample zero_spot = base_case();
    zero_spot.state.lights[0].position = glm::vec4(0, 0, 2, 1);
    zero_spot.state.lights[0].spot_direction = glm::vec3(0);
    zero_spot.state.lights[0].spot_cutoff = 30;
    Sample at_light = base_case();
    at_light.state.lights[0].position = glm::vec4(0, 0, 0, 1);
    for (const Sample& s : {zero_normal, zero_spot, at_light})
      for (const auto& [name, c] : light_everywhere(s).paths) {
        CAPTURE(name);
        CHECK(c[0] == 0.0);
      }
  }
  SECTION("cutoff 90: a c just below 0 inside float's cone gives max(c, 0)^e, not NaN") {
    Sample s = base_case();
    Light& l = s.state.lights[0];
    l.position = glm::vec4(0, 0, 2, 1);
    l.spot_cutoff = 90;
    l.spot_exponent = 0.5f;
    s.position = glm::vec4(1000, 0, 2.00002f, 1);
    for (const auto& [name, c] : light_everywhere(s).paths) {
      CAPTURE(name);
      CHECK(finite_in_unit_range(c));
      CHECK(c[0] == 0.0);
    }
  }
}

TEST_CASE("policy 5: a vertex with w = 0 is a point at infinity (section 2.14.1's P1P2 rules)", "[stability]") {
  // Light at (0, 0, 2); the vertex at infinity along -z: VP = -(0, 0, -1) = +z, n.VP = 1 and
  // h = +z, so an unattenuated light gives 0.5 diffuse + 0.5 specular; an attenuated one is
  // infinitely far away and gives nothing.
  Sample s = base_case();
  s.state.lights[0].position = glm::vec4(0, 0, 2, 1);
  s.position = glm::vec4(0, 0, -1, 0);
  for (const auto& [name, c] : light_everywhere(s).paths) {
    CAPTURE(name);
    CHECK(c[0] == Approx(1.0).margin(1e-6));
  }
  s.state.lights[0].linear_attenuation = 1;
  for (const auto& [name, c] : light_everywhere(s).paths) {
    CAPTURE(name);
    CHECK(c[0] == 0.0);
  }
  // A directional light and a vertex at infinity: VP = unit(P - V) = unit((0,0,1) - (0,0,-1)).
  Sample both = base_case();
  both.position = glm::vec4(0, 0, -1, 0);
  for (const auto& [name, c] : light_everywhere(both).paths) {
    CAPTURE(name);
    CHECK(c[0] == Approx(1.0).margin(1e-6));
  }
}

TEST_CASE("policy 6: the batch tiers never drop a vertex on the cone's surface", "[stability]") {
  // Cutoff 0 lights only the axis; the kernels' c rounds just below 1 there.
  Sample s = base_case();
  Light& l = s.state.lights[0];
  l.position = glm::vec4(0, 0, 2, 1);
  l.spot_cutoff = 0;
  const AllPaths on_axis = light_everywhere(s);
  CHECK(on_axis.ld[0] == 1.0);
  for (const auto& [name, c] : on_axis.paths) {
    CAPTURE(name);
    CHECK(c[0] == Approx(1.0).margin(0.5 / 255));  // the fast tier's contract
  }
  // Well outside every tier's widening (cos(0.5 degrees) = 1 - 3.8e-5): dark on every path.
  s.position = glm::vec4(2 * std::tan(0.5f * std::numbers::pi_v<float> / 180), 0, 0, 1);
  for (const auto& [name, c] : light_everywhere(s).paths) {
    CAPTURE(name);
    CHECK(c[0] == 0.0);
  }
}

TEST_CASE("policy 7: NaN inputs reach the float outputs as NaN, the 8-bit outputs as 0", "[stability]") {
  Sample s = base_case();
  s.normal = glm::vec3(NAN, 0, 1);
  for (const auto& [name, c] : light_everywhere(s).paths) {
    CAPTURE(name);
    CHECK(std::isnan(c[0]));
  }
  for (Tier tier : {Tier::Double, Tier::Exact, Tier::Fast}) {
    BatchLighter lighter;
    lighter.prepare(s.state, s.modelview, tier);
    float pos[4] = {0, 0, 0, 1}, nrm[3] = {NAN, 0, 1};
    std::uint8_t rgba[4] = {7, 7, 7, 7};
    BatchOutput out;
    out.front_primary_rgba8 = rgba;
    lighter.run(BatchInput::aos(1, pos, 4, nrm), out);
    CAPTURE(tier_name(tier));
    CHECK(rgba[0] == 0);
    CHECK(rgba[3] == 255);
  }
}

TEST_CASE("100,000 random states near the boundaries: no NaN escapes, every path keeps its contract", "[stability]") {
  constexpr int kSamples = 100000;
  // The references once, the batch tiers on every ISA compiled and supported here.
  struct Run {
    Path path;
    Isa isa;
    double worst = 0, worst_fraction = 0;
    int in_contract = 0, conditioned = 0, at_edge = 0;
  };
  std::vector<Run> runs = {{Path::FloatRef, Isa::Baseline}, {Path::DoubleRef, Isa::Baseline}};
  for (Isa isa : compiled_isas())
    for (Path p : {Path::BatchDouble, Path::BatchExact, Path::BatchFast}) runs.push_back({p, isa});
  Rng rng{std::mt19937_64(20261215)};
  int failures = 0, out_of_scope = 0, failures_by_family[10] = {};
  for (int i = 0; i < kSamples; ++i) {
    const Sample s = draw(rng);
    const Colors ld = light_reference<LD>(s.state, s);
    REQUIRE(finite_in_unit_range(ld));  // the reference itself keeps policy 1
    if (!s.unit_eye_normal) ++out_of_scope;
    const double exponent = max_exponent(s.state);
    std::vector<Alternative> alternatives;
    for (Run& run : runs) {
      const Path path = run.path;
      const Colors c = light_path(s, path, run.isa);
      bool ok = finite_in_unit_range(c);
      const double e = distance(c, ld),
                   bound = contract(path, exponent) + fractional_exponent_allowance(s, decision_tolerance(path));
      if (ok && s.unit_eye_normal) {
        if (e <= bound) {
          ++run.in_contract;
          run.worst = std::max(run.worst, e);
          run.worst_fraction = std::max(run.worst_fraction, e / bound);
        } else if (e <= bound + 4 * input_ulp_sensitivity(s, ld)) {
          ++run.conditioned;  // a badly conditioned state: within a few input ulps' worth
        } else {
          // At a decision edge the value must be long double's with the decision taken either way.
          alternatives = edge_alternatives(s, decision_tolerance(path), exponent);
          ok = std::any_of(alternatives.begin(), alternatives.end(),
                           [&](const Alternative& alt) { return distance(c, alt.value) <= bound + alt.slack; });
          if (ok) ++run.at_edge;
        }
      }
      if (!ok) ++failures_by_family[s.family];
      if (!ok && failures++ < 10) {
        CAPTURE(i, s.family, path_name(path), isa_name(run.isa), e, bound, to_string(make_key(s.state)), s.position.x, s.position.y,
                s.position.z, s.position.w, s.normal.x, s.normal.y, s.normal.z);
        CAPTURE(c[0], c[1], c[2], ld[0], ld[1], ld[2], alternatives.size());
        std::string lights;
        for (const Light& l : s.state.lights)
          if (l.enabled)
            lights += "P(" + std::to_string(l.position.x) + "," + std::to_string(l.position.y) + "," +
                      std::to_string(l.position.z) + "," + std::to_string(l.position.w) + ") k(" +
                      std::to_string(l.constant_attenuation) + "," + std::to_string(l.linear_attenuation) + "," +
                      std::to_string(l.quadratic_attenuation) + ") cutoff " + std::to_string(l.spot_cutoff) +
                      " exp " + std::to_string(l.spot_exponent) + "; ";
        CAPTURE(lights, s.state.front.shininess, s.state.back.shininess);
        size_t worst_channel = 0;
        for (size_t k = 0; k < c.size(); ++k)
          if (std::abs(c[k] - ld[k]) > std::abs(c[worst_channel] - ld[worst_channel])) worst_channel = k;
        CAPTURE(worst_channel, c[worst_channel], ld[worst_channel]);
        FAIL_CHECK("outside the policy");
      }
    }
  }
  CAPTURE(failures_by_family[0], failures_by_family[1], failures_by_family[2], failures_by_family[3],
          failures_by_family[4], failures_by_family[5], failures_by_family[6], failures_by_family[7],
          failures_by_family[8], failures_by_family[9]);
  CHECK(failures == 0);
  for (const Run& run : runs) {
    const bool batch = run.path != Path::FloatRef && run.path != Path::DoubleRef;
    const std::string name = std::string(path_name(run.path)) + (batch ? std::string("/") + isa_name(run.isa) : "");
    CAPTURE(name, run.in_contract, run.at_edge);
    CHECK(run.in_contract > kSamples / 2);  // the edges are a minority, as drawn
    test::report_measurement("stability property test: " + name + " vs long double, max abs (100,000 near-boundary states)",
                             run.worst,
                             "fraction of contract " + std::to_string(run.worst_fraction) + "; " +
                                 std::to_string(run.conditioned) + " beyond it but within 4 input ulps' worth; " +
                                 std::to_string(run.at_edge) + " at a decision edge, either side accepted; " +
                                 std::to_string(out_of_scope) + " with non-unit eye normals checked for policy 1 only");
  }
}
