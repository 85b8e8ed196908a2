// Script stage: freeglut's shapes, vertex for vertex as Debian's freeglut 3 draws them: the same
// primitives in the same order, with the same positions and normals (freeglut draws them from
// vertex arrays; ffl issues the same vertices one by one). compat_tests/glut/check_shapes.cpp
// holds each one against freeglut's own calls.
//
// freeglut's conventions: spheres, cones and cylinders stand on the z axis and turn clockwise
// seen from +z (slice i at angle -2 pi i / slices from +x); the torus lies around the z axis and
// turns the other way; the polyhedra are centred at the origin with one flat normal per face.
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/glu.h"
#include "teaset_data.h"

namespace ffl {
namespace {

constexpr double kPi = std::numbers::pi;

struct Point {
  glm::vec3 position, normal;
};

void emit(GlApi& api, const Point& p) {
  api.Normal3f(p.normal.x, p.normal.y, p.normal.z);
  api.Vertex4f(p.position.x, p.position.y, p.position.z, 1.0f);
}

// freeglut draws every shape from vertex arrays, after which GL keeps the current normal from
// before (Mesa does; GL 2.1 leaves it indeterminate): a shape leaves the current normal as it
// found it.
class KeepNormal {
 public:
  explicit KeepNormal(GlApi& api) : api_(api) { api_.GetFloatv(gl::CURRENT_NORMAL, n_); }
  ~KeepNormal() { api_.Normal3f(n_[0], n_[1], n_[2]); }

 private:
  GlApi& api_;
  GLfloat n_[4] = {0, 0, 1, 0};
};

void primitive(GlApi& api, GLenum mode, const std::vector<Point>& points) {
  api.Begin(mode);
  for (const Point& p : points) emit(api, p);
  api.End();
}

// sin and cos of 2 pi i / n (pi i / n for a half circle) for i = 0..n, negated angles when
// `clockwise`, rounded to float as freeglut's tables are; a full circle ends where it starts.
struct Circle {
  std::vector<float> sin, cos;
  Circle(int n, bool half, bool clockwise) : sin(n + 1), cos(n + 1) {
    // The step and each angle in float, their sine and cosine in double: freeglut's rounding.
    const float step = (half ? 1.0f : 2.0f) * static_cast<float>(kPi) / static_cast<float>(clockwise ? -n : n);
    for (int i = 0; i <= n; ++i) {
      const float a = step * static_cast<float>(i);
      sin[i] = static_cast<float>(std::sin(static_cast<double>(a)));
      cos[i] = static_cast<float>(std::cos(static_cast<double>(a)));
    }
    if (!half) {
      sin[n] = sin[0];
      cos[n] = cos[0];
    }
  }
};

// A triangle strip between two rows of a grid, row a's point first in each pair.
void strip(GlApi& api, const std::vector<Point>& a, const std::vector<Point>& b) {
  api.Begin(gl::TRIANGLE_STRIP);
  for (std::size_t i = 0; i < a.size(); ++i) {
    emit(api, a[i]);
    emit(api, b[i]);
  }
  api.End();
}

// The ring of `slices` + 1 points (the last repeats the first) at radius r and height z, with
// normal (cos, sin) * xy + (0, 0, nz).
std::vector<Point> ring(const Circle& c, float r, float z, float xy, float nz) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < c.sin.size(); ++i)
    out.push_back({glm::vec3(c.cos[i] * r, c.sin[i] * r, z), glm::vec3(c.cos[i] * xy, c.sin[i] * xy, nz)});
  return out;
}

std::vector<Point> without_seam(std::vector<Point> ring_points) {
  ring_points.pop_back();
  return ring_points;
}

// The wire form of a grid: `lines[i]` drawn as GL_LINE_STRIP (or GL_LINES pairs) and rings as
// GL_LINE_LOOP, in freeglut's order.
std::vector<Point> column(const std::vector<std::vector<Point>>& rings, std::size_t i) {
  std::vector<Point> out;
  for (const auto& r : rings) out.push_back(r[i]);
  return out;
}

// A polyhedron: its vertices, and per face the corners (counter-clockwise seen from outside) and
// the normal freeglut gives it.
struct Face {
  std::vector<int> corners;
  glm::vec3 normal;
};

void polyhedron(GlApi& api, bool wire, const std::vector<glm::vec3>& vertices, const std::vector<Face>& faces) {
  auto point = [&](const Face& f, int k) { return Point{vertices[f.corners[k]], f.normal}; };
  if (wire) {
    for (const Face& f : faces) {
      std::vector<Point> loop;
      for (std::size_t k = 0; k < f.corners.size(); ++k) loop.push_back(point(f, static_cast<int>(k)));
      primitive(api, gl::LINE_LOOP, loop);
    }
    return;
  }
  // One GL_TRIANGLES primitive for the whole solid; quads split as (0 1 2)(0 2 3), pentagons
  // as (0 1 2)(0 2 4)(4 2 3), freeglut's split.
  static const std::vector<int> kSplit[6] = {{}, {}, {}, {0, 1, 2}, {0, 1, 2, 0, 2, 3}, {0, 1, 2, 0, 2, 4, 4, 2, 3}};
  api.Begin(gl::TRIANGLES);
  for (const Face& f : faces)
    for (int k : kSplit[f.corners.size()]) emit(api, point(f, k));
  api.End();
}

// glutSolidTetrahedron's vertices: on the unit sphere, one on +x.
std::vector<glm::vec3> tetrahedron_vertices() {
  const float third = static_cast<float>(1.0 / 3.0), a = static_cast<float>(2.0 * std::sqrt(2.0) / 3.0),
              b = static_cast<float>(std::sqrt(2.0) / 3.0), c = static_cast<float>(std::sqrt(6.0) / 3.0);
  return {{1, 0, 0}, {-third, a, 0}, {-third, -b, c}, {-third, -b, -c}};
}

std::vector<Face> tetrahedron_faces() {
  const std::vector<glm::vec3> v = tetrahedron_vertices();
  // Each face's normal points away from the vertex it does not hold.
  return {{{1, 3, 2}, -v[0]}, {{0, 2, 3}, -v[1]}, {{0, 3, 1}, -v[2]}, {{0, 1, 2}, -v[3]}};
}

// The sponge's tetrahedra, each as (offset, scale): four half-size sponges, one at each vertex.
// Each offset is its parent's (double) plus a float step, and the corners are placed in float,
// as freeglut does.
void sponge(int levels, glm::dvec3 offset, float scale, const std::vector<glm::vec3>& vertices,
            std::vector<std::pair<glm::dvec3, float>>& out) {
  if (levels == 0) return out.push_back({offset, scale});
  const float half = 0.5f * scale;
  for (const glm::vec3& v : vertices) sponge(levels - 1, offset + glm::dvec3(half * v), half, vertices, out);
}

// The teaset: each model's patches, how they are copied, and where it sits (freeglut's values).
struct TeasetModel {
  const float (*points)[3];
  const int (*patches)[16];
  int patch_count;
  int quartered;         // the first `quartered` patches are turned into all four quadrants, the rest mirrored
  float z_offset;        // subtracted from the data's height before it is turned y-up
  float size_divisor;    // the model's size is size / size_divisor
  bool fix_pole_normals; // the teapot's lid top and bottom centre, where the patch normal vanishes
};

const TeasetModel kTeapot{teaset::kTeapotPoints, teaset::kTeapotPatches, 10, 6, 1.575f, 1.0f, true};
const TeasetModel kTeacup{teaset::kTeacupPoints, teaset::kTeacupPatches, 7, 6, 1.5121f, 2.5f, false};
const TeasetModel kTeaspoon{teaset::kTeaspoonPoints, teaset::kTeaspoonPatches, 16, 0, -0.0315f, 2.5f, false};

// The cubic Bernstein polynomials at t, and their derivatives.
void bernstein(float t, float b[4], float d[4]) {
  const float s = 1.0f - t, ss = s * s, tt = t * t;
  b[0] = s * ss;
  b[1] = 3 * t * ss;
  b[2] = 3 * tt * s;
  b[3] = t * tt;
  d[0] = -3 * ss;
  d[1] = 3 * ss - 6 * t * s;
  d[2] = 6 * t * s - 3 * tt;
  d[3] = 3 * tt;
}

// One patch on an n x n grid (row u, column v, row-major), with normals from the cross product
// of the two tangents.
std::vector<Point> evaluate_patch(const glm::vec3 cp[4][4], int n) {
  std::vector<float> b(4 * n), d(4 * n);
  for (int k = 0; k < n; ++k) bernstein(static_cast<float>(k) / static_cast<float>(n - 1), &b[4 * k], &d[4 * k]);
  std::vector<Point> grid;
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v) {
      glm::vec3 position(0), along_v(0), along_u(0);
      for (int i = 0; i < 4; ++i) {
        glm::vec3 row(0), row_slope(0);
        for (int j = 0; j < 4; ++j) {
          row += b[4 * v + j] * cp[i][j];
          row_slope += d[4 * v + j] * cp[i][j];
        }
        position += b[4 * u + i] * row;
        along_v += b[4 * u + i] * row_slope;
        along_u += d[4 * u + i] * row;
      }
      const glm::vec3 n_raw = glm::cross(along_v, along_u);
      grid.push_back({position, n_raw / std::sqrt(glm::dot(n_raw, n_raw))});
    }
  return grid;
}

// The model's patches on n x n grids, in freeglut's order: each input patch followed by its
// copies (turned by 90, 180 and 270 degrees about y, or mirrored in z with its rows reversed
// so that it keeps its winding).
// The normals are those of size 1 at every size: freeglut keeps the normals of its first call's
// size, which at other sizes differ from these by rounding alone (1e-5).
std::vector<std::vector<Point>> teaset_patches(const TeasetModel& model, double size, int n) {
  auto control_points = [&](int p, float scale, glm::vec3 cp[4][4]) {
    const float half = scale / model.size_divisor / 2.0f;
    for (int k = 0; k < 16; ++k) {
      const float* q = model.points[model.patches[p][k]];
      cp[k / 4][k % 4] = glm::vec3(q[0] * half, (q[2] - model.z_offset) * half, -q[1] * half);  // z up to y up
    }
  };
  std::vector<std::vector<Point>> out;
  for (int p = 0; p < model.patch_count; ++p) {
    glm::vec3 cp[4][4], unit[4][4];
    control_points(p, static_cast<float>(size), cp);
    control_points(p, 1.0f, unit);
    std::vector<Point> grid = evaluate_patch(cp, n);
    const std::vector<Point> unit_grid = evaluate_patch(unit, n);
    for (std::size_t k = 0; k < grid.size(); ++k) grid[k].normal = unit_grid[k].normal;
    if (model.fix_pole_normals && (p == 3 || p == 5))  // the lid's knob top, the bottom's centre
      for (int v = 0; v < n; ++v) grid[v].normal = glm::vec3(0, p == 3 ? 1 : -1, 0);
    out.push_back(grid);
    if (p < model.quartered) {
      for (auto turn : {+[](glm::vec3 a) { return glm::vec3(a.z, a.y, -a.x); }, +[](glm::vec3 a) { return glm::vec3(-a.x, a.y, -a.z); },
                        +[](glm::vec3 a) { return glm::vec3(-a.z, a.y, a.x); }}) {
        std::vector<Point> copy = grid;
        for (Point& q : copy) q = {turn(q.position), turn(q.normal)};
        out.push_back(std::move(copy));
      }
    } else if (model.quartered > 0) {
      std::vector<Point> copy;
      for (int u = n - 1; u >= 0; --u)
        for (int v = 0; v < n; ++v) {
          const Point& q = grid[u * n + v];
          copy.push_back({q.position * glm::vec3(1, 1, -1), q.normal * glm::vec3(1, 1, -1)});
        }
      out.push_back(std::move(copy));
    }
  }
  return out;
}

// Solid: every patch as triangles in one GL_TRIANGLES, on an 8 x 8 grid. Wire: line strips on a
// 10 x 10 grid, first along each patch's rows' columns, then along its rows.
void draw_teaset(GlApi& api, bool wire, const TeasetModel& model, double size) {
  const KeepNormal keep(api);
  const int n = wire ? 10 : 8;
  const std::vector<std::vector<Point>> patches = teaset_patches(model, size, n);
  if (!wire) {
    api.Begin(gl::TRIANGLES);
    for (const auto& g : patches)
      for (int r = 0; r + 1 < n; ++r)
        for (int c = 0; c + 1 < n; ++c) {
          const int a = r * n + c, b = a + n;
          for (int k : {a, b, b + 1, a, b + 1, a + 1}) emit(api, g[k]);
        }
    api.End();
    return;
  }
  for (const auto& g : patches)
    for (int c = 0; c < n; ++c) {
      std::vector<Point> line;
      for (int r = 0; r < n; ++r) line.push_back(g[r * n + c]);
      primitive(api, gl::LINE_STRIP, line);
    }
  for (const auto& g : patches)
    for (int r = 0; r < n; ++r) primitive(api, gl::LINE_STRIP, std::vector<Point>(g.begin() + r * n, g.begin() + (r + 1) * n));
}

}  // namespace

void glut_sphere(GlApi& api, bool wire, double radius, int slices, int stacks) {
  const KeepNormal keep(api);
  if (slices < 1 || stacks < 2) return;  // freeglut's limits
  const auto r = static_cast<float>(radius);
  const Circle around(slices, false, true), down(stacks, true, false);
  // Ring j = 0..stacks from the north pole; the poles are single points, repeated per slice.
  std::vector<std::vector<Point>> rings;
  for (int j = 0; j <= stacks; ++j) {
    if (j == 0 || j == stacks) {
      const float z = j == 0 ? 1.0f : -1.0f;
      rings.emplace_back(slices + 1, Point{glm::vec3(0, 0, z * r), glm::vec3(0, 0, z)});
    } else {
      const float s = down.sin[j], c = down.cos[j];
      std::vector<Point> points = ring(around, 1.0f, c, s, c);  // the unit sphere's ring, then scaled
      for (Point& p : points) p.position = p.normal * r;
      rings.push_back(std::move(points));
    }
  }
  if (!wire) {
    for (int j = 0; j < stacks; ++j) strip(api, rings[j + 1], rings[j]);
    return;
  }
  for (int i = 0; i < slices; ++i) primitive(api, gl::LINE_STRIP, column(rings, i));
  for (int j = 1; j < stacks; ++j) primitive(api, gl::LINE_LOOP, without_seam(rings[j]));
}

void glut_cone(GlApi& api, bool wire, double base, double height, int slices, int stacks) {
  const KeepNormal keep(api);
  if (slices < 1 || stacks < 1) return;
  const Circle around(slices, false, true);
  const double slant = std::hypot(base, height);
  const auto xy = static_cast<float>(slant > 0 ? height / slant : 0), nz = static_cast<float>(slant > 0 ? base / slant : 0);
  std::vector<std::vector<Point>> rings;  // from the base (j = 0) to the apex (j = stacks)
  // Radius and height stepped in float from ring to ring, as freeglut steps them.
  const float z_step = static_cast<float>(height) / static_cast<float>(stacks);
  const float r_step = static_cast<float>(base) / static_cast<float>(stacks);
  float z = 0.0f, r = static_cast<float>(base);
  for (int j = 0; j <= stacks; ++j, z += z_step, r -= r_step) rings.push_back(ring(around, r, z, xy, nz));
  if (!wire) {
    std::vector<Point> bottom = ring(around, static_cast<float>(base), 0, 0, -1);
    for (Point& p : bottom) p.normal = glm::vec3(0, 0, -1);
    strip(api, std::vector<Point>(slices + 1, Point{glm::vec3(0), glm::vec3(0, 0, -1)}), bottom);
    for (int j = 0; j < stacks; ++j) strip(api, rings[j], rings[j + 1]);
    return;
  }
  std::vector<Point> lines;  // from each base point to the apex
  for (int i = 0; i < slices; ++i) {
    lines.push_back(rings[0][i]);
    lines.push_back(rings[stacks][i]);
  }
  primitive(api, gl::LINES, lines);
  for (int j = 0; j < stacks; ++j) primitive(api, gl::LINE_LOOP, without_seam(rings[j]));
}

void glut_cylinder(GlApi& api, bool wire, double radius, double height, int slices, int stacks) {
  const KeepNormal keep(api);
  if (slices < 1 || stacks < 1) return;
  const Circle around(slices, false, true);
  const auto r = static_cast<float>(radius), h = static_cast<float>(height);
  std::vector<std::vector<Point>> rings;
  for (int j = 0; j <= stacks; ++j) rings.push_back(ring(around, r, static_cast<float>(height * j / stacks), 1, 0));
  if (!wire) {
    auto cap = [&](float z, float nz) {
      std::vector<Point> edge = ring(around, r, z, 0, nz);
      return std::pair{std::vector<Point>(slices + 1, Point{glm::vec3(0, 0, z), glm::vec3(0, 0, nz)}), edge};
    };
    const auto [bottom_centre, bottom_edge] = cap(0, -1);
    strip(api, bottom_centre, bottom_edge);
    for (int j = 0; j < stacks; ++j) strip(api, rings[j], rings[j + 1]);
    const auto [top_centre, top_edge] = cap(h, 1);
    strip(api, top_edge, top_centre);
    return;
  }
  std::vector<Point> lines;  // bottom to top, one per slice
  for (int i = 0; i < slices; ++i) {
    lines.push_back(rings[0][i]);
    lines.push_back(rings[stacks][i]);
  }
  primitive(api, gl::LINES, lines);
  for (int j = 0; j <= stacks; ++j) primitive(api, gl::LINE_LOOP, without_seam(rings[j]));
}

void glut_torus(GlApi& api, bool wire, double inner_radius, double outer_radius, int sides, int rings_count) {
  const KeepNormal keep(api);
  if (sides < 2 || rings_count < 2) return;  // freeglut's limits
  const Circle around(rings_count, false, false), tube(sides, false, true);
  const auto r = static_cast<float>(inner_radius), big = static_cast<float>(outer_radius);
  // Row j = 0..sides: one circle of the tube's surface around the z axis, rings_count + 1 points.
  std::vector<std::vector<Point>> rows;
  for (int j = 0; j <= sides; ++j) {
    std::vector<Point> row;
    for (int i = 0; i <= rings_count; ++i) {
      const float d = big + r * tube.cos[j];
      row.push_back({glm::vec3(around.cos[i] * d, around.sin[i] * d, r * tube.sin[j]),
                     glm::vec3(around.cos[i] * tube.cos[j], around.sin[i] * tube.cos[j], tube.sin[j])});
    }
    rows.push_back(std::move(row));
  }
  if (!wire) {
    for (int j = 0; j < sides; ++j) strip(api, rows[j], rows[j + 1]);
    return;
  }
  rows.pop_back();
  for (int i = 0; i < rings_count; ++i) primitive(api, gl::LINE_LOOP, column(rows, i));
  for (const auto& row : rows) primitive(api, gl::LINE_LOOP, without_seam(row));
}

void glut_cube(GlApi& api, bool wire, double size) {
  const KeepNormal keep(api);
  const auto h = static_cast<float>(size / 2);
  const std::vector<glm::vec3> v = {{h, h, h},   {-h, h, h},  {-h, -h, h}, {h, -h, h},
                                    {h, -h, -h}, {h, h, -h},  {-h, h, -h}, {-h, -h, -h}};
  polyhedron(api, wire, v,
             {{{0, 1, 2, 3}, {0, 0, 1}}, {{0, 3, 4, 5}, {1, 0, 0}}, {{0, 5, 6, 1}, {0, 1, 0}},
              {{1, 6, 7, 2}, {-1, 0, 0}}, {{7, 4, 3, 2}, {0, -1, 0}}, {{4, 7, 6, 5}, {0, 0, -1}}});
}

void glut_tetrahedron(GlApi& api, bool wire) {
  const KeepNormal keep(api);
  polyhedron(api, wire, tetrahedron_vertices(), tetrahedron_faces());
}

void glut_octahedron(GlApi& api, bool wire) {
  const KeepNormal keep(api);
  const float k = static_cast<float>(1.0 / std::sqrt(3.0));
  const std::vector<glm::vec3> v = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  std::vector<Face> faces;
  const int triangles[8][3] = {{0, 1, 2}, {0, 5, 1}, {0, 2, 4}, {0, 4, 5}, {3, 2, 1}, {3, 1, 5}, {3, 4, 2}, {3, 5, 4}};
  for (const auto& t : triangles) faces.push_back({{t[0], t[1], t[2]}, k * (v[t[0]] + v[t[1]] + v[t[2]])});
  polyhedron(api, wire, v, faces);
}

void glut_dodecahedron(GlApi& api, bool wire) {
  const KeepNormal keep(api);
  // The cube's corners and three golden rectangles: (0, +-phi, +-1/phi) and its rotations.
  const auto p = static_cast<float>((1 + std::sqrt(5.0)) / 2), q = static_cast<float>((std::sqrt(5.0) - 1) / 2);
  const std::vector<glm::vec3> v = {
      {0, p, q},  {0, p, -q},  {0, -p, q}, {0, -p, -q}, {q, 0, p},  {-q, 0, p},  {q, 0, -p}, {-q, 0, -p}, {p, q, 0},
      {p, -q, 0}, {-p, q, 0},  {-p, -q, 0}, {1, 1, 1},  {1, 1, -1}, {1, -1, 1}, {1, -1, -1}, {-1, 1, 1}, {-1, 1, -1},
      {-1, -1, 1}, {-1, -1, -1}};
  const int pentagons[12][5] = {{0, 16, 5, 4, 12},  {1, 13, 6, 7, 17},  {2, 14, 4, 5, 18},  {3, 19, 7, 6, 15},
                                {4, 14, 9, 8, 12},  {5, 16, 10, 11, 18}, {6, 13, 8, 9, 15}, {7, 19, 11, 10, 17},
                                {8, 13, 1, 0, 12},  {9, 14, 2, 3, 15},  {10, 16, 0, 1, 17}, {11, 19, 3, 2, 18}};
  // The face normals are the icosahedron's vertices: (0, +-a, +-b) and rotations.
  const auto a = static_cast<float>(1 / std::sqrt(1 + p * p)), b = static_cast<float>(p / std::sqrt(1 + p * p));
  const glm::vec3 normals[12] = {{0, a, b},  {0, a, -b},  {0, -a, b},  {0, -a, -b}, {b, 0, a}, {-b, 0, a},
                                 {b, 0, -a}, {-b, 0, -a}, {a, b, 0},   {a, -b, 0},  {-a, b, 0}, {-a, -b, 0}};
  std::vector<Face> faces;
  for (int f = 0; f < 12; ++f) faces.push_back({{pentagons[f], pentagons[f] + 5}, normals[f]});
  polyhedron(api, wire, v, faces);
}

void glut_icosahedron(GlApi& api, bool wire) {
  const KeepNormal keep(api);
  // Two poles on the x axis and two pentagons of latitude +-atan(1/2), in double.
  const double c = 1 / std::sqrt(5.0), s = 2 / std::sqrt(5.0);
  std::vector<glm::dvec3> exact = {{1, 0, 0}};
  for (int k = 0; k < 5; ++k) exact.push_back({c, s * std::cos(2 * kPi * k / 5), s * std::sin(2 * kPi * k / 5)});
  for (int k = 0; k < 5; ++k) exact.push_back({-c, s * std::cos(2 * kPi * (k + 0.5) / 5), s * std::sin(2 * kPi * (k + 0.5) / 5)});
  exact.push_back({-1, 0, 0});
  auto snapped = [](glm::dvec3 p) {  // cos(pi / 2) is 6e-17, freeglut's tables hold 0
    for (int k = 0; k < 3; ++k)
      if (std::fabs(p[k]) < 1e-12) p[k] = 0;
    return p;
  };
  for (glm::dvec3& p : exact) p = snapped(p);
  const int triangles[20][3] = {{0, 1, 2},  {0, 2, 3},  {0, 3, 4},  {0, 4, 5},  {0, 5, 1},  {1, 6, 2},   {2, 7, 3},
                                {3, 8, 4},  {4, 9, 5},  {5, 10, 1}, {1, 10, 6}, {2, 6, 7},  {3, 7, 8},   {4, 8, 9},
                                {5, 9, 10}, {11, 10, 9}, {11, 6, 10}, {11, 7, 6}, {11, 8, 7}, {11, 9, 8}};
  // freeglut's normals here are the edges' cross product, not normalised (length 0.96).
  std::vector<Face> faces;
  for (const auto& t : triangles) {
    const glm::dvec3 &a = exact[t[0]], &b = exact[t[1]], &d = exact[t[2]];
    faces.push_back({{t[0], t[1], t[2]}, glm::vec3(snapped(glm::cross(b - a, d - a)))});
  }
  polyhedron(api, wire, std::vector<glm::vec3>(exact.begin(), exact.end()), faces);
}

void glut_rhombic_dodecahedron(GlApi& api, bool wire) {
  const KeepNormal keep(api);
  const auto r = static_cast<float>(std::sqrt(0.5)), n = static_cast<float>(std::sqrt(2.0) / 4);
  const std::vector<glm::vec3> v = {{0, 0, 1},  {r, 0, 0.5f},  {0, r, 0.5f},   {-r, 0, 0.5f}, {0, -r, 0.5f},
                                    {r, r, 0},  {-r, r, 0},    {-r, -r, 0},    {r, -r, 0},    {r, 0, -0.5f},
                                    {0, r, -0.5f}, {-r, 0, -0.5f}, {0, -r, -0.5f}, {0, 0, -1}};
  // freeglut's normals for the eight slanted faces are not unit length: (+-n, +-n, +-1/2).
  polyhedron(api, wire, v,
             {{{0, 1, 5, 2}, {n, n, 0.5f}},    {{0, 2, 6, 3}, {-n, n, 0.5f}},   {{0, 3, 7, 4}, {-n, -n, 0.5f}},
              {{0, 4, 8, 1}, {n, -n, 0.5f}},   {{5, 10, 6, 2}, {0, 1, 0}},      {{6, 11, 7, 3}, {-1, 0, 0}},
              {{7, 12, 8, 4}, {0, -1, 0}},     {{8, 9, 5, 1}, {1, 0, 0}},       {{5, 9, 13, 10}, {n, n, -0.5f}},
              {{6, 10, 13, 11}, {-n, n, -0.5f}}, {{7, 11, 13, 12}, {-n, -n, -0.5f}}, {{8, 12, 13, 9}, {n, -n, -0.5f}}});
}

void glut_sierpinski_sponge(GlApi& api, bool wire, int levels, const double offset[3], double scale) {
  const KeepNormal keep(api);
  if (levels < 0 || !offset) return;
  const std::vector<glm::vec3> v = tetrahedron_vertices();
  const std::vector<Face> faces = tetrahedron_faces();
  std::vector<std::pair<glm::dvec3, float>> tetrahedra;
  sponge(levels, glm::dvec3(offset[0], offset[1], offset[2]), static_cast<float>(scale), v, tetrahedra);
  // freeglut draws the whole solid sponge as one GL_TRIANGLES primitive: one mesh of all faces.
  std::vector<glm::vec3> all;
  std::vector<Face> all_faces;
  for (const auto& [at, size] : tetrahedra) {
    const int first = static_cast<int>(all.size());
    for (const glm::vec3& p : v) all.push_back(glm::vec3(at) + size * p);  // the corners in float
    for (Face f : faces) {
      for (int& k : f.corners) k += first;
      all_faces.push_back(f);
    }
  }
  polyhedron(api, wire, all, all_faces);
}

void glut_teapot(GlApi& api, bool wire, double size) { draw_teaset(api, wire, kTeapot, size); }
void glut_teacup(GlApi& api, bool wire, double size) { draw_teaset(api, wire, kTeacup, size); }
void glut_teaspoon(GlApi& api, bool wire, double size) { draw_teaset(api, wire, kTeaspoon, size); }

}  // namespace ffl
