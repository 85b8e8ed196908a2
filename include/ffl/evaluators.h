// State stage: GL's evaluators (GL 2.1 section 5.1): one- and two-dimensional Bezier maps of
// vertices, normals and colours, their grids, and GL_AUTO_NORMAL. Context owns one and issues
// what it evaluates as vertices; the texture-coordinate and colour-index maps are accepted
// (their enables are reported) and not evaluated, as ffl models no textures.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/gl_enums.h"

namespace ffl {

namespace gl {
inline constexpr GLenum AUTO_NORMAL = 0x0D80;
inline constexpr GLenum MAP1_COLOR_4 = 0x0D90, MAP1_NORMAL = 0x0D92, MAP1_VERTEX_3 = 0x0D97, MAP1_VERTEX_4 = 0x0D98;
inline constexpr GLenum MAP2_COLOR_4 = 0x0DB0, MAP2_NORMAL = 0x0DB2, MAP2_VERTEX_3 = 0x0DB7, MAP2_VERTEX_4 = 0x0DB8;
inline constexpr GLenum MAX_EVAL_ORDER = 0x0D30;
inline constexpr GLbitfield EVAL_BIT = 0x00010000;
}  // namespace gl

// What one glEvalCoord produces: a vertex, and the normal and colour that replace the current
// ones for that vertex alone (none where no map, and for the normal no GL_AUTO_NORMAL, gives one).
struct EvaluatedPoint {
  glm::vec4 position;
  std::optional<glm::vec3> normal;
  std::optional<glm::vec4> color;
};

class Evaluators {
 public:
  static constexpr int kMaxOrder = 30;  // GL_MAX_EVAL_ORDER, Mesa's value

  // glMap1f/glMap2f: 0, or the GL error (the map is then unchanged). `stride` counts floats.
  GLenum map1(GLenum target, float u1, float u2, int stride, int order, const float* points);
  GLenum map2(GLenum target, float u1, float u2, int ustride, int uorder, float v1, float v2, int vstride, int vorder,
              const float* points);
  // glMapGrid1f/glMapGrid2f: 0 or GL_INVALID_VALUE (n < 1).
  GLenum grid1(int n, float u1, float u2);
  GLenum grid2(int un, float u1, float u2, int vn, float v1, float v2);

  // The evaluator enables (GL_AUTO_NORMAL, GL_MAPn_VERTEX_3/4, NORMAL, COLOR_4): false for any
  // other capability.
  bool set_enabled(GLenum cap, bool on);
  std::optional<bool> enabled(GLenum cap) const;

  // glEvalCoord1/2: the vertex, or none when no vertex map of that dimension is enabled.
  std::optional<EvaluatedPoint> eval1(float u) const;
  std::optional<EvaluatedPoint> eval2(float u, float v) const;
  // The grid's domain values (glEvalPoint, glEvalMesh): u1 + i (u2 - u1) / n, and u2 exactly at i = n.
  float grid_u(int i) const;
  float grid_v(int j) const;
  float grid1_u(int i) const;

  // The values per control point of a map target of `dimensions` (1 or 2): 3 or 4, or 0 for any
  // other value. And the number of floats glMap reads for a layout (0 for an unknown target).
  static int components_of(GLenum target, int dimensions);
  // The values per point when glMap would accept this target, orders and strides (1D: vorder 1,
  // vstride ignored); 0 when it raises an error for them.
  static int layout_ok(GLenum target, int dimensions, int ustride, int uorder, int vstride = 0, int vorder = 1);
  static int floats_read(GLenum target, int ustride, int uorder, int vstride = 0, int vorder = 1);

  // glPopAttrib(GL_ENABLE_BIT): the enables alone.
  void restore_enables(const Evaluators& saved) {
    enabled1_ = saved.enabled1_;
    enabled2_ = saved.enabled2_;
    auto_normal_ = saved.auto_normal_;
  }

  bool operator==(const Evaluators&) const = default;

 private:
  struct Map {
    int components = 0;  // 0: never defined
    float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
    int uorder = 0, vorder = 1;
    std::vector<float> points;  // uorder x vorder x components, tightly packed, u-major
    bool operator==(const Map&) const = default;
  };
  // Index of a map target (vertex 3, vertex 4, normal, colour) in one dimension's maps.
  static int slot(GLenum target, int& dimensions);
  glm::vec4 evaluate(const Map& m, float u, float v, glm::vec4* du, glm::vec4* dv) const;

  std::array<Map, 4> maps1_{}, maps2_{};
  std::array<bool, 4> enabled1_{}, enabled2_{};
  bool auto_normal_ = false;
  int grid1_n_ = 1, grid2_un_ = 1, grid2_vn_ = 1;
  float grid1_u1_ = 0, grid1_u2_ = 1, grid2_u1_ = 0, grid2_u2_ = 1, grid2_v1_ = 0, grid2_v2_ = 1;
};

}  // namespace ffl
