// Evaluators in ffl's Context: the maps' values, GL_AUTO_NORMAL, the grids and meshes GL 2.1
// section 5.1 defines, GL's errors, display lists and the attribute stack. Pictures against
// Mesa's evaluators are in compat_tests/glsl/test_glsl_mesa.cpp ([eval]).
#include <catch2/catch.hpp>

#include <vector>

#include <glm/glm.hpp>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/display_lists.h"
#include "ffl/evaluators.h"

using namespace ffl;

namespace {

struct Recorded {
  Context ctx;
  Capture capture;
  CaptureListener listener{capture};
  Recorded() { ctx.set_vertex_listener(&listener); }
};

// A saddle z = x y over [-1, 1]^2 as a bilinear patch (order 2 x 2).
const GLfloat kSaddle[] = {-1, -1, 1, 1, -1, -1, -1, 1, -1, 1, 1, 1};

}  // namespace

TEST_CASE("a map evaluates its Bernstein polynomials over its own domain", "[eval]") {
  Recorded r;
  // A cubic curve over [2, 4]: its ends are the first and last control points, its middle the
  // Bernstein average (P0 + 3 P1 + 3 P2 + P3) / 8.
  const GLfloat curve[] = {0, 0, 0, 1, 2, 0, 3, 2, 0, 4, 0, 0};
  r.ctx.Map1f(gl::MAP1_VERTEX_3, 2, 4, 3, 4, curve);
  r.ctx.Enable(gl::MAP1_VERTEX_3);
  r.ctx.Begin(gl::POINTS);
  r.ctx.EvalCoord1f(2);
  r.ctx.EvalCoord1f(3);
  r.ctx.EvalCoord1f(4);
  r.ctx.End();
  REQUIRE(r.capture.vertices.size() == 3);
  CHECK(r.capture.vertices[0].position == glm::vec4(0, 0, 0, 1));
  CHECK(r.capture.vertices[1].position.x == Approx(2.0f));
  CHECK(r.capture.vertices[1].position.y == Approx(1.5f));
  CHECK(r.capture.vertices[2].position == glm::vec4(4, 0, 0, 1));
  CHECK(r.ctx.GetError() == gl::NO_ERROR);
}

TEST_CASE("GL_AUTO_NORMAL gives the unit normal of the surface, and evaluated values do not become current", "[eval]") {
  Recorded r;
  r.ctx.Map2f(gl::MAP2_VERTEX_3, -1, 1, 3, 2, -1, 1, 6, 2, kSaddle);
  r.ctx.Enable(gl::MAP2_VERTEX_3);
  r.ctx.Enable(gl::AUTO_NORMAL);
  r.ctx.Normal3f(0.25f, 0.5f, 0.75f);
  r.ctx.Begin(gl::POINTS);
  r.ctx.EvalCoord2f(0.5f, -0.25f);
  r.ctx.Vertex3f(0, 0, 0);
  r.ctx.End();
  REQUIRE(r.capture.vertices.size() == 2);
  // z = x y: dp/du = (1, 0, y), dp/dv = (0, 1, x), normal (-y, -x, 1) normalised.
  const glm::vec3 n = r.capture.vertices[0].normal, want = glm::normalize(glm::vec3(0.25f, -0.5f, 1));
  CHECK(n.x == Approx(want.x));
  CHECK(n.y == Approx(want.y));
  CHECK(n.z == Approx(want.z));
  CHECK(r.capture.vertices[0].position.z == Approx(-0.125f));
  CHECK(r.capture.vertices[1].normal == glm::vec3(0.25f, 0.5f, 0.75f));  // the current normal, untouched
  CHECK(r.ctx.current_normal() == glm::vec3(0.25f, 0.5f, 0.75f));

  // An evaluated colour colours its vertex alone (and, through colour material, lights it).
  const GLfloat colors[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1};
  r.ctx.Map2f(gl::MAP2_COLOR_4, -1, 1, 4, 2, -1, 1, 8, 2, colors);
  r.ctx.Enable(gl::MAP2_COLOR_4);
  r.ctx.Enable(gl::COLOR_MATERIAL);
  r.ctx.Color4f(0.3f, 0.4f, 0.5f, 0.6f);
  r.ctx.Begin(gl::POINTS);
  r.ctx.EvalCoord2f(1, 1);
  r.ctx.End();
  CHECK(r.capture.vertices.back().color == glm::vec4(1, 1, 0, 1));
  CHECK(r.capture.states[r.capture.vertices.back().state].front.diffuse == glm::vec4(1, 1, 0, 1));
  CHECK(r.ctx.current_color() == glm::vec4(0.3f, 0.4f, 0.5f, 0.6f));
  CHECK(r.ctx.state().front.diffuse == glm::vec4(0.3f, 0.4f, 0.5f, 0.6f));  // tracking the current colour again
}

TEST_CASE("glEvalMesh2 draws the grid as GL 2.1 defines it", "[eval]") {
  Recorded r;
  r.ctx.Map2f(gl::MAP2_VERTEX_3, -1, 1, 3, 2, -1, 1, 6, 2, kSaddle);
  r.ctx.Enable(gl::MAP2_VERTEX_3);
  r.ctx.MapGrid2f(4, -1, 1, 3, -1, 1);
  r.ctx.EvalMesh2(gl::FILL, 1, 4, 0, 3);  // 3 strips of 4 columns x 2
  REQUIRE(r.capture.primitives.size() == 3);
  for (const CapturedPrimitive& p : r.capture.primitives) CHECK(p.count == 8);
  // The first pair: grid (1, 0) then (1, 1), at u = -1 + 2/4, v = -1 and -1 + 2/3.
  CHECK(r.capture.vertices[0].position.x == Approx(-0.5f));
  CHECK(r.capture.vertices[0].position.y == Approx(-1.0f));
  CHECK(r.capture.vertices[1].position.y == Approx(-1.0f / 3));
  CHECK(r.capture.vertices.back().position.x == 1.0f);  // the grid's end is u2 exactly
  r.capture.vertices.clear();
  r.capture.primitives.clear();
  r.ctx.EvalMesh2(gl::LINE, 0, 4, 0, 3);  // 4 rows, then 5 columns
  CHECK(r.capture.primitives.size() == 9);
  r.ctx.EvalMesh2(gl::POINT, 0, 1, 0, 1);
  CHECK(r.capture.primitives.back().count == 4);
  // GL_FLAT keeps GL's quad strip (one colour per quad); smooth draws the triangle strip.
  CHECK(r.capture.primitives[0].mode == gl::LINE_STRIP);
  r.ctx.ShadeModel(gl::FLAT);
  r.ctx.EvalMesh2(gl::FILL, 0, 1, 0, 1);
  CHECK(r.capture.primitives.back().mode == gl::QUAD_STRIP);
  CHECK(r.ctx.GetError() == gl::NO_ERROR);
}

TEST_CASE("evaluators raise GL's errors and change nothing then", "[eval]") {
  Context ctx;
  const GLfloat points[64] = {};
  ctx.Map1f(0x1234, 0, 1, 3, 2, points);
  CHECK(ctx.GetError() == gl::INVALID_ENUM);
  ctx.Map1f(gl::MAP2_VERTEX_3, 0, 1, 3, 2, points);  // a 2D target for a 1D map
  CHECK(ctx.GetError() == gl::INVALID_ENUM);
  ctx.Map1f(gl::MAP1_VERTEX_3, 1, 1, 3, 2, points);  // an empty domain
  CHECK(ctx.GetError() == gl::INVALID_VALUE);
  ctx.Map1f(gl::MAP1_VERTEX_3, 0, 1, 2, 2, points);  // a stride below the point's size
  CHECK(ctx.GetError() == gl::INVALID_VALUE);
  ctx.Map2f(gl::MAP2_VERTEX_3, 0, 1, 3, Evaluators::kMaxOrder + 1, 0, 1, 3, 2, points);
  CHECK(ctx.GetError() == gl::INVALID_VALUE);
  ctx.Map1f(gl::MAP1_VERTEX_3, 0, 1, 3, 2, nullptr);
  CHECK(ctx.GetError() == gl::INVALID_VALUE);
  ctx.MapGrid2f(0, 0, 1, 4, 0, 1);
  CHECK(ctx.GetError() == gl::INVALID_VALUE);
  ctx.EvalMesh2(gl::LINE_STRIP, 0, 1, 0, 1);
  CHECK(ctx.GetError() == gl::INVALID_ENUM);
  ctx.EvalMesh2(gl::FILL, 0, 2000000000, 0, 2000000000);  // a grid no memory holds
  CHECK(ctx.GetError() == gl::OUT_OF_MEMORY);
  ctx.EvalMesh1(gl::LINE, -2000000000, 2000000000);
  CHECK(ctx.GetError() == gl::OUT_OF_MEMORY);
  ctx.Begin(gl::POINTS);
  ctx.Map1f(gl::MAP1_VERTEX_3, 0, 1, 3, 2, points);
  ctx.End();
  CHECK(ctx.GetError() == gl::INVALID_OPERATION);
  GLfloat order = 0;
  ctx.GetFloatv(gl::MAX_EVAL_ORDER, &order);
  CHECK(order == Evaluators::kMaxOrder);
  // Nothing was defined: evaluating draws nothing.
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  ctx.Enable(gl::MAP1_VERTEX_3);
  ctx.EvalMesh1(gl::LINE, 0, 4);
  CHECK(capture.vertices.empty());
}

TEST_CASE("a display list keeps a copy of a map's points; glPushAttrib(GL_EVAL_BIT) keeps the maps", "[eval][lists]") {
  Recorded r;
  DisplayListApi gl(r.ctx);
  std::vector<GLfloat> points(kSaddle, kSaddle + 12);
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, 0x1300 /* GL_COMPILE */);
  gl.Map2f(gl::MAP2_VERTEX_3, -1, 1, 3, 2, -1, 1, 6, 2, points.data());
  gl.Enable(gl::MAP2_VERTEX_3);
  gl.MapGrid2f(1, -1, 1, 1, -1, 1);
  gl.EvalMesh2(gl::POINT, 0, 1, 0, 1);
  gl.EndList();
  std::fill(points.begin(), points.end(), 9.0f);  // the list holds its own copy
  CHECK(r.capture.vertices.empty());
  gl.CallList(list);
  REQUIRE(r.capture.vertices.size() == 4);
  CHECK(r.capture.vertices[3].position == glm::vec4(1, 1, 1, 1));

  r.ctx.PushAttrib(gl::EVAL_BIT);
  r.ctx.Disable(gl::MAP2_VERTEX_3);
  r.ctx.Map2f(gl::MAP2_VERTEX_3, -1, 1, 3, 2, -1, 1, 6, 2, points.data());
  r.ctx.PopAttrib();
  CHECK(r.ctx.IsEnabled(gl::MAP2_VERTEX_3));
  r.capture.vertices.clear();
  r.ctx.Begin(gl::POINTS);
  r.ctx.EvalCoord2f(1, 1);
  r.ctx.End();
  REQUIRE(r.capture.vertices.size() == 1);
  CHECK(r.capture.vertices[0].position == glm::vec4(1, 1, 1, 1));  // the saddle again, not the 9s
  CHECK(r.ctx.GetError() == gl::NO_ERROR);
}
