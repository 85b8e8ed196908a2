// State stage: GL's evaluators. A map of order k is a Bezier curve (or, in two dimensions, a
// tensor-product patch) of degree k - 1 over [u1, u2] (x [v1, v2]), evaluated by its Bernstein
// polynomials (GL 2.1 section 5.1).
#include "ffl/evaluators.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ffl {
namespace {

constexpr GLenum kTargets[4][2] = {{gl::MAP1_VERTEX_3, gl::MAP2_VERTEX_3},
                                   {gl::MAP1_VERTEX_4, gl::MAP2_VERTEX_4},
                                   {gl::MAP1_NORMAL, gl::MAP2_NORMAL},
                                   {gl::MAP1_COLOR_4, gl::MAP2_COLOR_4}};
constexpr int kComponents[4] = {3, 4, 3, 4};
constexpr int kVertex3 = 0, kVertex4 = 1, kNormal = 2, kColor = 3;

// The Bernstein polynomials of degree n = order - 1 at t, built up degree by degree in place,
// and their derivatives in t: n (B[i-1] - B[i]) of degree n - 1.
void bernstein(int order, float t, float* b, float* d) {
  const int n = order - 1;
  std::array<float, Evaluators::kMaxOrder> lower{};
  b[0] = 1.0f;
  for (int degree = 1; degree <= n; ++degree) {
    if (degree == n) std::copy(b, b + degree, lower.begin());
    b[degree] = t * b[degree - 1];
    for (int i = degree - 1; i > 0; --i) b[i] = (1.0f - t) * b[i] + t * b[i - 1];
    b[0] *= 1.0f - t;
  }
  for (int i = 0; i <= n; ++i)
    d[i] = n == 0 ? 0.0f : static_cast<float>(n) * ((i > 0 ? lower[i - 1] : 0.0f) - (i < n ? lower[i] : 0.0f));
}

glm::vec3 unit_or_zero(glm::vec3 n) {
  const float length = glm::length(n);
  return length > 0.0f ? n / length : n;
}

}  // namespace

int Evaluators::slot(GLenum target, int& dimensions) {
  for (int s = 0; s < 4; ++s)
    for (int d = 0; d < 2; ++d)
      if (kTargets[s][d] == target) {
        dimensions = d + 1;
        return s;
      }
  return -1;
}

int Evaluators::components_of(GLenum target, int dimensions) {
  int d = 0;
  const int s = slot(target, d);
  return s >= 0 && d == dimensions ? kComponents[s] : 0;
}

int Evaluators::layout_ok(GLenum target, int dimensions, int ustride, int uorder, int vstride, int vorder) {
  const int k = components_of(target, dimensions);
  const bool ok = k > 0 && uorder >= 1 && uorder <= kMaxOrder && vorder >= 1 && vorder <= kMaxOrder && ustride >= k &&
                  (dimensions == 1 || vstride >= k);
  return ok ? k : 0;
}

int Evaluators::floats_read(GLenum target, int ustride, int uorder, int vstride, int vorder) {
  int dimensions = 0;
  const int s = slot(target, dimensions);
  if (s < 0 || uorder < 1 || vorder < 1) return 0;
  return (uorder - 1) * ustride + (vorder - 1) * vstride + kComponents[s];
}

GLenum Evaluators::map1(GLenum target, float u1, float u2, int stride, int order, const float* points) {
  int dimensions = 0;
  const int s = slot(target, dimensions);
  if (s < 0 || dimensions != 1) return gl::INVALID_ENUM;
  if (u1 == u2 || order < 1 || order > kMaxOrder || stride < kComponents[s] || !points) return gl::INVALID_VALUE;
  Map m{kComponents[s], u1, u2, 0, 1, order, 1, {}};
  for (int i = 0; i < order; ++i) m.points.insert(m.points.end(), points + i * stride, points + i * stride + m.components);
  maps1_[s] = std::move(m);
  return 0;
}

GLenum Evaluators::map2(GLenum target, float u1, float u2, int ustride, int uorder, float v1, float v2, int vstride,
                        int vorder, const float* points) {
  int dimensions = 0;
  const int s = slot(target, dimensions);
  if (s < 0 || dimensions != 2) return gl::INVALID_ENUM;
  if (u1 == u2 || v1 == v2 || uorder < 1 || uorder > kMaxOrder || vorder < 1 || vorder > kMaxOrder ||
      ustride < kComponents[s] || vstride < kComponents[s] || !points)
    return gl::INVALID_VALUE;
  Map m{kComponents[s], u1, u2, v1, v2, uorder, vorder, {}};
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j) {
      const float* p = points + i * ustride + j * vstride;
      m.points.insert(m.points.end(), p, p + m.components);
    }
  maps2_[s] = std::move(m);
  return 0;
}

GLenum Evaluators::grid1(int n, float u1, float u2) {
  if (n < 1) return gl::INVALID_VALUE;
  grid1_n_ = n;
  grid1_u1_ = u1;
  grid1_u2_ = u2;
  return 0;
}

GLenum Evaluators::grid2(int un, float u1, float u2, int vn, float v1, float v2) {
  if (un < 1 || vn < 1) return gl::INVALID_VALUE;
  grid2_un_ = un;
  grid2_vn_ = vn;
  grid2_u1_ = u1;
  grid2_u2_ = u2;
  grid2_v1_ = v1;
  grid2_v2_ = v2;
  return 0;
}

bool Evaluators::set_enabled(GLenum cap, bool on) {
  if (cap == gl::AUTO_NORMAL) {
    auto_normal_ = on;
    return true;
  }
  int dimensions = 0;
  const int s = slot(cap, dimensions);
  if (s < 0) return false;
  (dimensions == 1 ? enabled1_ : enabled2_)[s] = on;
  return true;
}

std::optional<bool> Evaluators::enabled(GLenum cap) const {
  if (cap == gl::AUTO_NORMAL) return auto_normal_;
  int dimensions = 0;
  const int s = slot(cap, dimensions);
  if (s < 0) return std::nullopt;
  return (dimensions == 1 ? enabled1_ : enabled2_)[s];
}

glm::vec4 Evaluators::evaluate(const Map& m, float u, float v, glm::vec4* du, glm::vec4* dv) const {
  // The domain mapped onto [0, 1]; derivatives come back in the map's own u and v.
  const float s = (u - m.u1) / (m.u2 - m.u1), t = (v - m.v1) / (m.v2 - m.v1);
  std::array<float, kMaxOrder> bu, dbu, bv, dbv;
  bernstein(m.uorder, s, bu.data(), dbu.data());
  bernstein(m.vorder, t, bv.data(), dbv.data());
  glm::vec4 p(0), ps(0), pt(0);
  for (int i = 0; i < m.uorder; ++i)
    for (int j = 0; j < m.vorder; ++j) {
      glm::vec4 r(0, 0, 0, 1);
      for (int c = 0; c < m.components; ++c) r[c] = m.points[(i * m.vorder + j) * m.components + c];
      if (m.components == 3) r.w = 0;  // no w: its derivative parts stay 0
      p += bu[i] * bv[j] * r;
      ps += dbu[i] * bv[j] * r;
      pt += bu[i] * dbv[j] * r;
    }
  if (m.components == 3) p.w = 1;
  if (du) *du = ps / (m.u2 - m.u1);
  if (dv) *dv = pt / (m.v2 - m.v1);
  return p;
}

std::optional<EvaluatedPoint> Evaluators::eval1(float u) const {
  // The map that gives more coordinates wins when both vertex maps are on (section 5.1).
  const int vertex = enabled1_[kVertex4] && maps1_[kVertex4].components ? kVertex4
                     : enabled1_[kVertex3] && maps1_[kVertex3].components ? kVertex3 : -1;
  if (vertex < 0) return std::nullopt;
  EvaluatedPoint out{evaluate(maps1_[vertex], u, 0, nullptr, nullptr), std::nullopt, std::nullopt};
  if (enabled1_[kNormal] && maps1_[kNormal].components) out.normal = glm::vec3(evaluate(maps1_[kNormal], u, 0, nullptr, nullptr));
  if (enabled1_[kColor] && maps1_[kColor].components) out.color = evaluate(maps1_[kColor], u, 0, nullptr, nullptr);
  return out;
}

std::optional<EvaluatedPoint> Evaluators::eval2(float u, float v) const {
  const int vertex = enabled2_[kVertex4] && maps2_[kVertex4].components ? kVertex4
                     : enabled2_[kVertex3] && maps2_[kVertex3].components ? kVertex3 : -1;
  if (vertex < 0) return std::nullopt;
  glm::vec4 du(0), dv(0);
  EvaluatedPoint out{evaluate(maps2_[vertex], u, v, &du, &dv), std::nullopt, std::nullopt};
  if (auto_normal_) {
    // The normal is (dp/du x dp/dv), normalised; for a rational map, of p's projection xyz / w.
    glm::vec3 a(du), b(dv);
    if (vertex == kVertex4) {
      const glm::vec4& p = out.position;
      a = (glm::vec3(du) * p.w - glm::vec3(p) * du.w) / (p.w * p.w);
      b = (glm::vec3(dv) * p.w - glm::vec3(p) * dv.w) / (p.w * p.w);
    }
    out.normal = unit_or_zero(glm::cross(a, b));
  } else if (enabled2_[kNormal] && maps2_[kNormal].components) {
    out.normal = glm::vec3(evaluate(maps2_[kNormal], u, v, nullptr, nullptr));
  }
  if (enabled2_[kColor] && maps2_[kColor].components) out.color = evaluate(maps2_[kColor], u, v, nullptr, nullptr);
  return out;
}

float Evaluators::grid1_u(int i) const {
  return i == grid1_n_ ? grid1_u2_ : grid1_u1_ + static_cast<float>(i) * (grid1_u2_ - grid1_u1_) / static_cast<float>(grid1_n_);
}
float Evaluators::grid_u(int i) const {
  return i == grid2_un_ ? grid2_u2_ : grid2_u1_ + static_cast<float>(i) * (grid2_u2_ - grid2_u1_) / static_cast<float>(grid2_un_);
}
float Evaluators::grid_v(int j) const {
  return j == grid2_vn_ ? grid2_v2_ : grid2_v1_ + static_cast<float>(j) * (grid2_v2_ - grid2_v1_) / static_cast<float>(grid2_vn_);
}

}  // namespace ffl
