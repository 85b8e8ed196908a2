// [lists]: display lists (GL 2.1 section 5.4) in front of ffl's Context, through the C API and
// in call scripts: what a list records, when its state calls take effect, nesting, glCallLists'
// types, and GL's errors.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/display_lists.h"
#include "ffl/gl.h"
#include "ffl/script.h"

using namespace ffl;

static_assert(GL_COMPILE == gl::COMPILE);
static_assert(GL_COMPILE_AND_EXECUTE == gl::COMPILE_AND_EXECUTE);
static_assert(GL_LIST_BASE == gl::LIST_BASE);
static_assert(GL_LIST_INDEX == gl::LIST_INDEX);
static_assert(GL_LIST_MODE == gl::LIST_MODE);
static_assert(GL_MAX_LIST_NESTING == gl::MAX_LIST_NESTING);
static_assert(GL_BYTE == gl::BYTE && GL_UNSIGNED_BYTE == gl::UNSIGNED_BYTE && GL_SHORT == gl::SHORT);
static_assert(GL_UNSIGNED_SHORT == gl::UNSIGNED_SHORT && GL_INT == gl::INT && GL_UNSIGNED_INT == gl::UNSIGNED_INT);
static_assert(GL_FLOAT == gl::FLOAT && GL_2_BYTES == gl::TWO_BYTES && GL_3_BYTES == gl::THREE_BYTES);
static_assert(GL_4_BYTES == gl::FOUR_BYTES);

namespace {

// A Context with its vertices captured, and the display-list layer in front of it.
struct Rig {
  Context ctx;
  Capture capture;
  CaptureListener listener{capture};
  DisplayListApi gl{ctx};
  Rig() { ctx.set_vertex_listener(&listener); }

  // One point at x, to tell calls apart in the capture.
  void point(float x) {
    gl.Begin(gl::POINTS);
    gl.Vertex4f(x, 0, 0, 1);
    gl.End();
  }
  std::vector<float> xs() const {
    std::vector<float> out;
    for (const CapturedVertex& v : capture.vertices) out.push_back(v.position.x);
    return out;
  }
  const LightingState& state_of(size_t vertex) const { return capture.states[capture.vertices[vertex].state]; }
};

}  // namespace

TEST_CASE("GL_COMPILE records without executing; glCallList replays under the state current then", "[lists]") {
  Rig r;
  const GLuint list = r.gl.GenLists(1);
  REQUIRE(list == 1);
  r.gl.NewList(list, gl::COMPILE);
  const float red[4] = {1, 0, 0, 1};
  r.gl.Materialfv(gl::FRONT, gl::DIFFUSE, red);
  r.gl.Lightfv(gl::LIGHT0, gl::POSITION, std::array<float, 4>{0, 0, 1, 0}.data());
  r.point(1);
  r.gl.EndList();
  CHECK(r.capture.vertices.empty());
  CHECK(r.ctx.state().front.diffuse == glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));  // untouched: only compiled

  // The light's position is transformed by the modelview current when the list runs.
  r.gl.MatrixMode(gl::MODELVIEW);
  r.gl.Rotatef(90, 0, 1, 0);
  r.gl.CallList(list);
  REQUIRE(r.xs() == std::vector<float>{1});
  CHECK(r.state_of(0).front.diffuse == glm::vec4(1, 0, 0, 1));
  CHECK(r.state_of(0).lights[0].position.x == Approx(1.0f));
  CHECK(r.state_of(0).lights[0].position.z == Approx(0.0f).margin(1e-6));
  CHECK(r.gl.GetError() == gl::NO_ERROR);
}

TEST_CASE("GL_COMPILE_AND_EXECUTE runs each call as it records it", "[lists]") {
  Rig r;
  r.gl.NewList(5, gl::COMPILE_AND_EXECUTE);
  r.point(2);
  r.gl.EndList();
  r.gl.CallList(5);
  CHECK(r.xs() == std::vector<float>{2, 2});
  CHECK(r.gl.IsList(5));
}

TEST_CASE("a list copies its array arguments when compiled", "[lists]") {
  Rig r;
  float diffuse[4] = {0.1f, 0.2f, 0.3f, 1};
  r.gl.NewList(1, gl::COMPILE);
  r.gl.Materialfv(gl::FRONT, gl::DIFFUSE, diffuse);
  r.point(0);
  r.gl.EndList();
  diffuse[0] = 0.9f;
  r.gl.CallList(1);
  CHECK(r.state_of(0).front.diffuse.x == 0.1f);
  // A pointer that GL reads one value through is read for one value alone (ASan sees it).
  const float shininess = 7;
  r.gl.NewList(2, gl::COMPILE);
  r.gl.Materialfv(gl::FRONT, gl::SHININESS, &shininess);
  r.point(0);
  r.gl.EndList();
  r.gl.CallList(2);
  CHECK(r.state_of(1).front.shininess == 7);
}

TEST_CASE("lists call lists by name when they run, and nesting stops at GL_MAX_LIST_NESTING", "[lists]") {
  Rig r;
  r.gl.NewList(1, gl::COMPILE);
  r.point(1);
  r.gl.CallList(2);  // not defined yet: resolved when list 1 runs
  r.gl.EndList();
  r.gl.NewList(2, gl::COMPILE);
  r.point(2);
  r.gl.EndList();
  r.gl.CallList(1);
  CHECK(r.xs() == std::vector<float>{1, 2});

  // A list that calls itself runs kMaxNesting times and ends, with no error.
  r.capture = {};
  r.gl.NewList(3, gl::COMPILE);
  r.point(3);
  r.gl.CallList(3);
  r.gl.EndList();
  r.gl.CallList(3);
  CHECK(r.capture.vertices.size() == DisplayListApi::kMaxNesting);
  CHECK(r.gl.GetError() == gl::NO_ERROR);

  // An unknown name does nothing, silently.
  r.capture = {};
  r.gl.CallList(999);
  CHECK(r.capture.vertices.empty());
  CHECK(r.gl.GetError() == gl::NO_ERROR);
}

TEST_CASE("redefining a list replaces it at glEndList; the old one may be called while compiling", "[lists]") {
  Rig r;
  r.gl.NewList(1, gl::COMPILE);
  r.point(1);
  r.gl.EndList();
  r.gl.NewList(1, gl::COMPILE_AND_EXECUTE);
  r.gl.CallList(1);  // runs the old list 1
  r.point(2);
  r.gl.EndList();
  CHECK(r.xs() == std::vector<float>{1, 2});
  r.capture = {};
  r.gl.CallList(1);  // the new list: old 1 is gone, so this is (new 1 -> new 1 ...) nested
  CHECK(r.capture.vertices.size() == DisplayListApi::kMaxNesting);
}

TEST_CASE("glCallLists reads every type GL names, offset by glListBase", "[lists]") {
  Rig r;
  for (GLuint name : {1u, 2u, 3u, 258u, 0x10203u, 0x1020304u}) {
    r.gl.NewList(name, gl::COMPILE);
    r.point(static_cast<float>(name));
    r.gl.EndList();
  }
  auto run = [&](GLenum type, const void* data, GLsizei n) {
    r.capture = {};
    r.gl.CallLists(n, type, data);
    return r.xs();
  };
  const std::int8_t bytes[] = {1, 2};
  const std::uint8_t ubytes[] = {2, 3};
  const std::int16_t shorts[] = {3, 258};
  const std::uint16_t ushorts[] = {258, 1};
  const std::int32_t ints[] = {0x10203, 1};
  const std::uint32_t uints[] = {0x1020304, 2};
  const float floats[] = {2.75f, 3.0f};  // truncated toward zero
  const std::uint8_t two[] = {1, 2, 0, 3};       // 0x0102 = 258, then 3
  const std::uint8_t three[] = {1, 2, 3};        // 0x010203
  const std::uint8_t four[] = {1, 2, 3, 4};      // 0x01020304
  CHECK(run(gl::BYTE, bytes, 2) == std::vector<float>{1, 2});
  CHECK(run(gl::UNSIGNED_BYTE, ubytes, 2) == std::vector<float>{2, 3});
  CHECK(run(gl::SHORT, shorts, 2) == std::vector<float>{3, 258});
  CHECK(run(gl::UNSIGNED_SHORT, ushorts, 2) == std::vector<float>{258, 1});
  CHECK(run(gl::INT, ints, 2) == std::vector<float>{float(0x10203), 1});
  CHECK(run(gl::UNSIGNED_INT, uints, 2) == std::vector<float>{float(0x1020304), 2});
  CHECK(run(gl::FLOAT, floats, 2) == std::vector<float>{2, 3});
  CHECK(run(gl::TWO_BYTES, two, 2) == std::vector<float>{258, 3});
  CHECK(run(gl::THREE_BYTES, three, 1) == std::vector<float>{float(0x10203)});
  CHECK(run(gl::FOUR_BYTES, four, 1) == std::vector<float>{float(0x1020304)});

  // The base is added as the names run; a negative byte wraps as GL's unsigned sum does.
  r.gl.ListBase(2);
  const std::int8_t offsets[] = {0, 1, -1};
  CHECK(run(gl::BYTE, offsets, 3) == std::vector<float>{2, 3, 1});
  GLint base = 0;
  REQUIRE(r.gl.get_list_state(gl::LIST_BASE, &base));
  CHECK(base == 2);
  CHECK(r.gl.GetError() == gl::NO_ERROR);

  CHECK(run(0x1234, ubytes, 2).empty());
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  CHECK(run(gl::UNSIGNED_BYTE, ubytes, -1).empty());
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
}

TEST_CASE("glGenLists, glDeleteLists and glIsList run at once, even while compiling", "[lists]") {
  Rig r;
  CHECK(r.gl.GenLists(0) == 0);
  CHECK(r.gl.GenLists(3) == 1);  // names 1-3, empty lists that glIsList knows
  CHECK(r.gl.IsList(2));
  CHECK_FALSE(r.gl.IsList(4));
  r.gl.NewList(7, gl::COMPILE);
  GLint index = 0, mode = 0;
  REQUIRE(r.gl.get_list_state(gl::LIST_INDEX, &index));
  REQUIRE(r.gl.get_list_state(gl::LIST_MODE, &mode));
  CHECK(index == 7);
  CHECK(mode == static_cast<GLint>(gl::COMPILE));
  CHECK(r.gl.GenLists(2) == 4);  // above every name used so far (Mesa's rule)
  r.gl.DeleteLists(2, 2);
  CHECK_FALSE(r.gl.IsList(2));
  CHECK_FALSE(r.gl.IsList(3));
  CHECK(r.gl.IsList(1));
  r.gl.EndList();
  CHECK(r.gl.IsList(7));
  CHECK(r.gl.GenLists(1) == 8);
  r.gl.DeleteLists(0xFFFFFFFFu, 5);  // a range past the last name: nothing to delete, no error
  CHECK(r.gl.GetError() == gl::NO_ERROR);
}

TEST_CASE("display-list errors are GL's", "[lists]") {
  Rig r;
  r.gl.EndList();  // no list open
  CHECK(r.gl.GetError() == gl::INVALID_OPERATION);
  r.gl.NewList(0, gl::COMPILE);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  r.gl.NewList(1, gl::LIGHTING);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  CHECK(r.gl.GenLists(-1) == 0);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  r.gl.DeleteLists(1, -1);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);

  r.gl.NewList(1, gl::COMPILE);
  r.gl.NewList(2, gl::COMPILE);  // inside a list
  CHECK(r.gl.GetError() == gl::INVALID_OPERATION);
  r.gl.EndList();
  CHECK(r.gl.GetError() == gl::NO_ERROR);

  r.gl.Begin(gl::TRIANGLES);
  r.gl.NewList(3, gl::COMPILE);
  CHECK(r.gl.GetError() == gl::INVALID_OPERATION);
  CHECK(r.gl.GenLists(1) == 0);
  CHECK(r.gl.GetError() == gl::INVALID_OPERATION);
  r.gl.CallList(1);  // allowed between glBegin and glEnd
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  r.gl.End();

  // A call that is wrong inside a list is an error when the list runs, as GL validates it then.
  r.gl.NewList(4, gl::COMPILE);
  r.gl.Lightf(gl::LIGHT0, gl::SPOT_CUTOFF, 100);
  r.gl.EndList();
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  r.gl.CallList(4);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);

  // One error flag over both: the first error stays and later ones are dropped, whether the
  // Context or the list layer found them.
  r.gl.Enable(0x1234);  // the Context's
  r.gl.EndList();       // the list layer's
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  r.gl.EndList();
  r.gl.Enable(0x1234);
  CHECK(r.gl.GetError() == gl::INVALID_OPERATION);
  CHECK(r.gl.GetError() == gl::NO_ERROR);
}

TEST_CASE("display lists through the C API, glGet of their state included", "[lists][capi]") {
  FflContext* context = fflCreateContext(8);
  fflMakeCurrent(context);
  const GLuint first = fflGenLists(2);
  REQUIRE(first == 1);
  fflNewList(first, GL_COMPILE);
  fflColor3f(0.25f, 0.5f, 0.75f);
  fflBegin(GL_TRIANGLES);
  fflVertex3f(0, 0, 0);
  fflVertex3f(1, 0, 0);
  fflVertex3f(0, 1, 0);
  fflEnd();
  GLint index = 0;
  fflGetIntegerv(GL_LIST_INDEX, &index);
  CHECK(index == 1);
  fflEndList();
  CHECK(fflCapturedVertexCount() == 0);
  const GLubyte names[] = {0, 0};
  fflListBase(first);
  fflCallLists(2, GL_UNSIGNED_BYTE, names);
  CHECK(fflCapturedVertexCount() == 6);
  GLfloat color[4] = {};
  fflGetFloatv(GL_CURRENT_COLOR, color);
  CHECK(color[2] == 0.75f);
  GLint nesting = 0;
  fflGetIntegerv(GL_MAX_LIST_NESTING, &nesting);
  CHECK(nesting == 64);
  CHECK(fflIsList(first));
  fflDeleteLists(first, 2);
  CHECK_FALSE(fflIsList(first));
  CHECK(fflGetError() == GL_NO_ERROR);
  fflDestroyContext(context);
  CHECK(fflGenLists(1) == 0);  // no context: nothing
}

TEST_CASE("display lists in call scripts, as C and as an apitrace dump", "[lists][script]") {
  const char* text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glGenLists(range = 2) = 1
    glNewList(list = 1, mode = GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, {0.5, 0.25, 0, 1});
    glBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd();
    glEndList()
    glNewList(2, GL_COMPILE); glCallList(1); glCallList(1); glEndList();
    glCallList(2);
    glListBase(1);
    glCallLists(3, GL_UNSIGNED_BYTE, {0, 1, 0});
    glCallLists(1, GL_2_BYTES, {0, 1});
    glIsList(1);
    glDeleteLists(1, 2);
    glCallList(1);
  )";
  const ParseResult parsed = parse_script(text, "lists.glc");
  REQUIRE_FALSE(parsed.error);
  CHECK(parsed.notes.empty());
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  const ReplayResult replayed = replay(parsed.script, ctx);
  REQUIRE_FALSE(replayed.error);
  CHECK(replayed.warnings.empty());
  // 2 from list 2; 1 + 2 + 1 from the base-1 names 1, 2, 1; 2 from name 1 + 1 = list 2.
  CHECK(capture.vertices.size() == 8);
  CHECK(capture.states[capture.vertices.back().state].front.diffuse == glm::vec4(0.5f, 0.25f, 0, 1));

  const ParseResult short_array = parse_script("glCallLists(3, GL_2_BYTES, {0, 1, 0});", "short.glc");
  REQUIRE_FALSE(short_array.error);
  Context other;
  const ReplayResult refused = replay(short_array.script, other);
  REQUIRE(refused.error);
  CHECK(refused.error->format() == "short.glc:1:28: error: glCallLists reads 6 values here, the array has 3");
}

TEST_CASE("lists that multiply stop at the call budget with GL_OUT_OF_MEMORY, never hanging", "[lists]") {
  Rig r;
  // List 1 calls itself twice: 2^64 calls in GL. ffl stops after kMaxExecutedCalls.
  r.gl.NewList(1, gl::COMPILE);
  r.gl.Normal3f(0, 0, 1);
  r.gl.CallList(1);
  r.gl.CallList(1);
  r.gl.EndList();
  r.gl.CallList(1);
  CHECK(r.gl.GetError() == gl::OUT_OF_MEMORY);
  // The next outermost call has a budget of its own, and a list within it runs whole.
  r.gl.NewList(2, gl::COMPILE);
  r.point(5);
  r.gl.EndList();
  r.gl.CallList(2);
  CHECK(r.xs() == std::vector<float>{5});
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  // Names glCallLists would copy past its bound, and a type GL does not take even with n = 0.
  r.gl.CallLists(DisplayListApi::kMaxCallListsNames + 1, gl::UNSIGNED_BYTE, "x");
  CHECK(r.gl.GetError() == gl::OUT_OF_MEMORY);
  r.gl.CallLists(0, 0x140A /* GL_DOUBLE */, nullptr);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
}

TEST_CASE("a replay's list call limit stops each outermost glCallList after that many calls", "[lists]") {
  const char* text = R"(
    glNewList(1, GL_COMPILE); glBegin(GL_POINTS); glVertex3f(1, 2, 3); glEnd(); glCallList(1); glCallList(1); glEndList();
    glCallList(1);
    glCallList(1);
  )";
  const ParseResult parsed = parse_script(text, "limit.glc");
  REQUIRE_FALSE(parsed.error);
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  const ReplayResult replayed = replay(parsed.script, ctx, {.list_call_limit = 100});
  REQUIRE_FALSE(replayed.error);
  // Depth first, each nested run of list 1 starts with glBegin, glVertex, glEnd and glCallList:
  // the 100 calls of an outermost call draw the points of 25 nested runs, then it stops with
  // GL_OUT_OF_MEMORY (before the nesting limit of 64 is reached).
  CHECK(capture.vertices.size() == 50);
  REQUIRE(replayed.warnings.size() == 2);
  CHECK(replayed.warnings[0].message.find("GL_OUT_OF_MEMORY") != std::string::npos);
}

namespace {

// Keeps every list primitive after its first run, as the live libGL does, and records the calls.
struct KeepingHandler final : ListPrimitiveHandler {
  std::vector<ListPrimitive> asked;
  std::vector<std::uint64_t> forgotten;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> kept;
  bool draw_kept(const ListPrimitive& p) override {
    asked.push_back(p);
    for (const auto& k : kept)
      if (k == std::pair{p.list, p.index}) return true;
    kept.emplace_back(p.list, p.index);
    return false;
  }
  void forget(std::uint64_t list) override { forgotten.push_back(list); }
  // Runs: recorded, and drawn when draw_runs is set.
  std::vector<std::vector<ListPrimitive>> runs;
  bool draw_runs = false;
  bool draw_kept_run(std::span<const ListPrimitive> members) override {
    runs.emplace_back(members.begin(), members.end());
    return draw_runs;
  }
};

}  // namespace

TEST_CASE("a list primitive of attributes and vertices only can be drawn by a handler, which the list then skips", "[lists]") {
  Rig r;
  KeepingHandler handler;
  r.gl.set_primitive_handler(&handler);
  r.gl.NewList(1, gl::COMPILE);
  // Kept: the colour is set before the first vertex, the normal and texture coordinates inherited.
  r.gl.Begin(gl::TRIANGLES);
  r.gl.Color4f(1, 0, 0, 1);
  r.gl.Vertex4f(1, 0, 0, 1);
  r.gl.Normal3f(0, 1, 0);
  r.gl.Vertex4f(2, 0, 0, 1);
  r.gl.Color4f(0, 0, 1, 1);
  r.gl.Vertex4f(3, 0, 0, 1);
  r.gl.End();
  // Not kept: a glMaterial between glBegin and glEnd; and a primitive with no vertex.
  r.gl.Begin(gl::POINTS);
  r.gl.Vertex4f(4, 0, 0, 1);
  r.gl.Materialf(gl::FRONT, gl::SHININESS, 10);
  r.gl.Vertex4f(5, 0, 0, 1);
  r.gl.End();
  r.gl.Begin(gl::POINTS);
  r.gl.End();
  // Kept: the second primitive of this list that can be.
  r.point(6);
  r.gl.EndList();
  REQUIRE(handler.asked.empty());

  r.gl.CallList(1);  // the first run: the handler keeps both, the list's calls all run
  CHECK(r.xs() == std::vector<float>{1, 2, 3, 4, 5, 6});
  REQUIRE(handler.asked.size() == 2);
  const ListPrimitive first = handler.asked[0];
  CHECK(first.index == 0);
  CHECK(first.mode == gl::TRIANGLES);
  CHECK(first.vertices == 3);
  CHECK_FALSE(first.inherits_color);
  CHECK(first.inherits_normal);
  CHECK(first.inherits_texcoord);
  CHECK(handler.asked[1].index == 1);
  CHECK(handler.asked[1].list == first.list);
  CHECK(handler.asked[1].vertices == 1);

  r.gl.Normal3f(1, 0, 0);
  r.gl.Color4f(0.5f, 0.5f, 0.5f, 1);
  r.capture.vertices.clear();
  r.gl.CallList(1);  // the second: the handler draws both, the list draws only what it did not keep
  CHECK(r.xs() == std::vector<float>{4, 5});
  CHECK(handler.asked.size() == 4);
  // The current attributes are what the skipped calls would have left: the last normal and colour
  // they set; the texture coordinates, which they do not set, stay.
  CHECK(r.ctx.current_normal() == glm::vec3(0, 1, 0));
  CHECK(r.ctx.current_color() == glm::vec4(0, 0, 1, 1));
  CHECK(r.ctx.current_texcoord() == glm::vec4(0, 0, 0, 1));
  CHECK(r.gl.GetError() == gl::NO_ERROR);

  // Inside glBegin and glEnd the list's first glBegin is GL's error and the handler is not asked
  // for it; the list's glEnd then ends the primitive, and the handler is asked for the next.
  r.gl.Begin(gl::POINTS);
  r.gl.CallList(1);
  r.gl.End();
  CHECK(handler.asked.size() == 5);
  CHECK(handler.asked.back().index == 1);
  CHECK(r.gl.GetError() == gl::INVALID_OPERATION);

  // A definition compiled anew, or deleted, is forgotten; a list with nothing kept is not reported.
  r.gl.NewList(1, gl::COMPILE);
  r.point(7);
  r.gl.EndList();
  REQUIRE(handler.forgotten == std::vector<std::uint64_t>{first.list});
  r.gl.NewList(2, gl::COMPILE);
  r.gl.Enable(gl::LIGHTING);
  r.gl.EndList();
  r.gl.DeleteLists(1, 2);
  REQUIRE(handler.forgotten.size() == 2);
  CHECK(handler.forgotten[1] != first.list);
}

TEST_CASE("kept list primitives with only attribute calls between them form a run, which a handler may draw at once", "[lists]") {
  Rig r;
  KeepingHandler handler;
  r.gl.set_primitive_handler(&handler);
  r.gl.NewList(1, gl::COMPILE);
  r.gl.Normal3f(0, 0, 1);  // before the run: its first two members take this normal from before it
  r.gl.Begin(gl::QUAD_STRIP);
  for (float x : {1, 2, 3, 4}) r.gl.Vertex4f(x, 0, 0, 1);
  r.gl.End();
  r.gl.Begin(gl::TRIANGLES);
  for (float x : {5, 6, 7}) r.gl.Vertex4f(x, 0, 0, 1);
  r.gl.End();
  r.gl.Normal3f(0, 0, -1);  // between members: the third member's normal is the list's own
  r.gl.Color4f(1, 0, 0, 1);
  r.gl.Begin(gl::QUADS);
  for (float x : {8, 9, 10, 11}) r.gl.Vertex4f(x, 0, 0, 1);
  r.gl.End();
  r.gl.TexCoord4f(1, 1, 0, 1);   // after the last member: not the run's
  r.gl.ShadeModel(gl::FLAT);     // a state call ends the run
  r.point(12);
  r.gl.Begin(gl::POINTS);        // and the next one is a run of one, which the handler is not asked for
  r.gl.End();
  r.point(13);
  r.gl.EndList();

  r.gl.CallList(1);  // the first run: the run is offered, then each primitive, whose calls run
  REQUIRE(handler.runs.size() == 1);
  const std::vector<ListPrimitive>& run = handler.runs[0];
  REQUIRE(run.size() == 3);
  CHECK(run[0].index == 0);
  CHECK(run[1].index == 1);
  CHECK(run[2].index == 2);
  CHECK(run[2].vertices == 4);
  // Inherited from before the run: the normal by the first two, the colour by none but the
  // first two, the texture coordinates by all.
  CHECK(run[0].inherits_normal);
  CHECK(run[1].inherits_normal);
  CHECK_FALSE(run[2].inherits_normal);
  CHECK(run[1].inherits_color);
  CHECK_FALSE(run[2].inherits_color);
  CHECK(run[2].inherits_texcoord);
  CHECK(r.xs().size() == 13);
  CHECK(handler.asked.size() == 5);

  r.gl.Color4f(0, 1, 0, 1);
  r.gl.TexCoord4f(0, 0, 0, 1);
  r.capture.vertices.clear();
  handler.draw_runs = true;
  r.gl.CallList(1);  // the run is drawn at once; the primitives after it as before
  CHECK(handler.runs.size() == 2);
  CHECK(r.xs() == std::vector<float>{});  // the two kept points were drawn by the handler too
  CHECK(handler.asked.size() == 7);
  CHECK(handler.asked[5].index == 3);
  // The current attributes are what the run's calls and those after it left.
  CHECK(r.ctx.current_normal() == glm::vec3(0, 0, -1));
  CHECK(r.ctx.current_color() == glm::vec4(1, 0, 0, 1));
  CHECK(r.ctx.current_texcoord() == glm::vec4(1, 1, 0, 1));
  CHECK(r.ctx.state().shade_model == gl::FLAT);

  // Declined, the run's primitives go one by one, each kept by now.
  handler.draw_runs = false;
  r.gl.ShadeModel(gl::SMOOTH);
  r.gl.CallList(1);
  CHECK(handler.runs.size() == 3);
  CHECK(handler.asked.size() == 12);
  CHECK(r.xs().empty());
  CHECK(r.gl.GetError() == gl::NO_ERROR);
}
