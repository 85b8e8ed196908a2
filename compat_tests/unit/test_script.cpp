// [script]: the call-script contract of DESIGN.md section 4: C syntax, apitrace lines,
// FILE:LINE:COL errors, GL-error warnings, and GLUT/GLU helpers.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "ffl/capture.h"
#include "ffl/script.h"

using namespace ffl;

namespace {

struct Replayed {
  Context ctx;
  Capture capture;
  ReplayResult result;
};

std::unique_ptr<Replayed> run(const std::string& text) {
  const ParseResult parsed = parse_script(text, "t.glc");
  if (parsed.error) FAIL(parsed.error->format());
  auto r = std::make_unique<Replayed>();
  CaptureListener listener(r->capture);
  r->ctx.set_vertex_listener(&listener);
  r->result = replay(parsed.script, r->ctx);
  r->ctx.set_vertex_listener(nullptr);
  return r;
}

std::string parse_error(const std::string& text) {
  const ParseResult parsed = parse_script(text, "bad.glc");
  return parsed.error ? parsed.error->format() : "no error";
}

}  // namespace

TEST_CASE("C syntax: comments, several calls per line, optional semicolons, literals", "[script]") {
  const auto r = run(R"(// a comment
    # a preprocessor-looking line
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0) /* block
       comment */ glLightfv(GL_LIGHT0, GL_DIFFUSE, {0.5f, .25, 1e-1F, 0x1})
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, (GLfloat) 2.5f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, {-1, +2, -0.5e1, 1});
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  )");
  CHECK_FALSE(r->result.error);
  CHECK(r->result.warnings.empty());
  const LightingState& s = r->ctx.state();
  CHECK(s.lighting);
  CHECK(s.lights[0].enabled);
  CHECK(s.lights[0].diffuse == glm::vec4(0.5f, 0.25f, 0.1f, 1));
  CHECK(s.lights[0].spot_exponent == 2.5f);
  CHECK(s.front.ambient == glm::vec4(-1, 2, -5, 1));
  CHECK(s.model.two_side);
}

TEST_CASE("apitrace dump lines: call numbers, named arguments, &pointers and results", "[script]") {
  const auto r = run(R"(
    12 glEnable(cap = GL_LIGHTING)
    13 glLightfv(light = GL_LIGHT2, pname = GL_POSITION, params = {1, 2, 3, 0})
    14 glMaterialfv(face = GL_FRONT, pname = GL_SHININESS, params = &30)
    15 glGetError() = GL_NO_ERROR
    16 glXMakeCurrent(dpy = 0x55d0, drawable = 1, ctx = 0x5f00) = True
    17 glBegin(mode = GL_TRIANGLES)
    18 glVertex3f(x = 1, y = 2, z = 3)
    19 glEnd()
  )");
  CHECK_FALSE(r->result.error);
  CHECK(r->ctx.state().lights[2].position == glm::vec4(1, 2, 3, 0));
  CHECK(r->ctx.state().front.shininess == 30);
  REQUIRE(r->capture.vertices.size() == 1);
  CHECK(r->capture.vertices[0].position == glm::vec4(1, 2, 3, 1));
  const ParseResult parsed = parse_script("5 glBindTexture(target = GL_TEXTURE_2D, texture = 1)\n", "t.glc");
  REQUIRE(parsed.notes.size() == 1);
  CHECK(parsed.notes[0].format() == "t.glc:1: note: skipped glBindTexture: it does not affect lighting or geometry");
}

TEST_CASE("syntax errors carry FILE:LINE:COL", "[script]") {
  CHECK(parse_error("glEnable(GL_LIGHTING);\n  glEnable(GL_LIGHTNING);") ==
        "bad.glc:2:12: error: unknown identifier 'GL_LIGHTNING' (scripts take literal values: write arrays as {...} "
        "and enums by their GL_ name)");
  CHECK(parse_error("glEnable(GL_LIGHTING") == "bad.glc:1:21: error: expected ')', found 'end of file'");
  CHECK(parse_error("glLightfv(GL_LIGHT0, GL_POSITION, {1, 2 3})") ==
        "bad.glc:1:41: error: expected ',' or '}', found '3'");
  CHECK(parse_error("glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.5.2)") == "bad.glc:1:39: error: malformed number '1.5.2'");
  CHECK(parse_error("glVertex3f(1, 2, 3x)") == "bad.glc:1:18: error: malformed number '3x'");
  CHECK(parse_error("\n\n  42;") == "bad.glc:3:3: error: expected a GL call, found '42'");
  CHECK(parse_error("glEnable(@)") == "bad.glc:1:10: error: unexpected character '@'");
}

TEST_CASE("nesting is bounded, comments must close, and a file must be a readable script", "[script]") {
  auto braces = [](int depth) {
    return "glLightfv(GL_LIGHT0, GL_POSITION, " + std::string(depth, '{') + "1, 1, 1, 0" + std::string(depth, '}') + ")";
  };
  // 256 levels are C's initialisers flattened; one more is refused where it opens, and a
  // hostile depth is refused as cleanly (it used to overflow the stack).
  REQUIRE(!parse_script(braces(256), "deep.glc").error);
  CHECK(parse_script(braces(256), "deep.glc").script.calls.at(0).args.at(2).values.size() == 4);
  CHECK(parse_error(braces(257)) == "bad.glc:1:291: error: '{' arrays nested deeper than 256 levels");
  CHECK(parse_error(braces(100000)) == "bad.glc:1:291: error: '{' arrays nested deeper than 256 levels");
  std::string casts = "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, ";
  for (int i = 0; i < 100000; ++i) casts += "(GLfloat)";
  CHECK(parse_error(casts + "2)") == "bad.glc:1:2343: error: casts nested deeper than 256 levels");

  CHECK(parse_error("glEnable(GL_LIGHTING);\n  /* never closed\nglEnable(GL_LIGHT0);") ==
        "bad.glc:2:3: error: unterminated /* comment");
  CHECK(parse_error("glEnable(GL_LIGHTING); /**/") == "no error");

  const ParseResult directory = load_script(FFL_SOURCE_DIR "/samples");
  REQUIRE(directory.error);
  CHECK(directory.error->format() == FFL_SOURCE_DIR "/samples: error: is a directory, not a script");
  const ParseResult missing = load_script(FFL_SOURCE_DIR "/samples/no-such.glc");
  REQUIRE(missing.error);
  CHECK(missing.error->format() ==
        FFL_SOURCE_DIR "/samples/no-such.glc: error: cannot read it: No such file or directory");
}

TEST_CASE("argument errors are reported at the argument and stop the replay", "[script]") {
  const ParseResult parsed = parse_script("glEnable(GL_LIGHTING)\nglLightfv(GL_LIGHT0, GL_POSITION, {1, 2, 3})\n", "a.glc");
  REQUIRE_FALSE(parsed.error);
  Context ctx;
  const ReplayResult r = replay(parsed.script, ctx);
  REQUIRE(r.error);
  CHECK(r.error->format() == "a.glc:2:35: error: glLightfv reads 4 values here, the array has 3");
  const ParseResult count = parse_script("glNormal3f(1, 2)", "a.glc");
  REQUIRE(replay(count.script, ctx).error->format() == "a.glc:1:1: error: glNormal3f takes 3 arguments, got 2");
  const ParseResult kind = parse_script("glLightfv(GL_LIGHT0, GL_POSITION, 1)", "a.glc");
  REQUIRE(replay(kind.script, ctx).error->format() ==
          "a.glc:1:35: error: argument 3 of glLightfv must be an array {...}");
}

TEST_CASE("GL errors become FILE:LINE warnings and the call is ignored", "[script]") {
  const auto r = run("glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100)\nglLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30)\n"
                     "glPopMatrix()\n");
  REQUIRE(r->result.warnings.size() == 2);
  CHECK(r->result.warnings[0].format() == "t.glc:1: warning: GL_INVALID_VALUE in glLightf");
  CHECK(r->result.warnings[1].format() == "t.glc:3: warning: GL_STACK_UNDERFLOW in glPopMatrix");
  CHECK(r->ctx.state().lights[0].spot_cutoff == 30);
}

TEST_CASE("every primitive mode and vertex form is captured with current normal, colour and modelview", "[script]") {
  const auto r = run(R"(
    glTranslatef(0, 0, -2)
    glBegin(GL_POINTS) glVertex2f(1, 2) glEnd()
    glBegin(GL_LINES) glVertex3d(1, 2, 3) glVertex4f(1, 2, 3, 2) glEnd()
    glBegin(GL_LINE_LOOP) glVertex2fv({1, 1}) glEnd()
    glBegin(GL_LINE_STRIP) glVertex3fv({1, 1, 1}) glEnd()
    glBegin(GL_TRIANGLES) glNormal3b(127, -128, 0) glVertex4dv({0, 0, 0, 1}) glEnd()
    glBegin(GL_TRIANGLE_STRIP) glColor4ub(255, 0, 51, 255) glVertex3f(0, 0, 0) glEnd()
    glBegin(GL_TRIANGLE_FAN) glColor3f(0.5, 0.5, 0.5) glNormal3s(32767, 0, 0) glVertex3f(0, 0, 0) glEnd()
    glBegin(GL_QUADS) glNormal3i(0, 0, -2147483648) glVertex3f(0, 0, 0) glEnd()
    glBegin(GL_QUAD_STRIP) glColor4fv({0.1, 0.2, 0.3, 0.4}) glVertex3f(0, 0, 0) glEnd()
    glBegin(GL_POLYGON) glNormal3dv({0, 1, 0}) glVertex3f(0, 0, 0) glEnd()
  )");
  CHECK_FALSE(r->result.error);
  CHECK(r->result.warnings.empty());
  const Capture& c = r->capture;
  REQUIRE(c.primitives.size() == 10);
  for (GLenum mode = gl::POINTS; mode <= gl::POLYGON; ++mode) CHECK(c.primitives[mode].mode == mode);
  REQUIRE(c.vertices.size() == 11);
  CHECK(c.vertices[0].position == glm::vec4(1, 2, 0, 1));
  CHECK(c.vertices[2].position == glm::vec4(1, 2, 3, 2));
  CHECK(c.vertices[0].modelview == glm::translate(glm::mat4(1), glm::vec3(0, 0, -2)));
  CHECK(c.vertices[5].normal.x == 1.0f);  // (2*127+1)/255
  CHECK(c.vertices[5].normal.y == -1.0f);
  CHECK(c.vertices[6].color == glm::vec4(1, 0, 0.2f, 1));
  CHECK(c.vertices[7].normal.x == 1.0f);
  CHECK(c.vertices[8].normal.z == -1.0f);
  CHECK(c.vertices[9].color == glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
}

TEST_CASE("gluPerspective and gluLookAt build GLU's matrices", "[script]") {
  const auto r = run("glMatrixMode(GL_PROJECTION) gluPerspective(60, 1.5, 0.5, 40)\n"
                     "glMatrixMode(GL_MODELVIEW) gluLookAt(1, 2, 3, 0, 0, 0, 0, 1, 0)");
  const glm::mat4 p = glm::perspective(glm::radians(60.0f), 1.5f, 0.5f, 40.0f);
  const glm::mat4 v = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      CHECK(r->ctx.projection()[i][j] == Approx(p[i][j]).margin(1e-6));
      CHECK(r->ctx.modelview()[i][j] == Approx(v[i][j]).margin(1e-6));
    }
}

TEST_CASE("transpose matrix calls load the transpose", "[script]") {
  const auto r = run("glLoadTransposeMatrixf({1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1})");
  CHECK(r->ctx.modelview() == glm::translate(glm::mat4(1), glm::vec3(5, 6, 7)));
}

TEST_CASE("GLUT solids in scripts have unit outward normals, wound CCW outside but for freeglut's teaset", "[script]") {
  // freeglut's teapot and teacup wind their triangles clockwise seen from outside (and do not
  // set glFrontFace): ffl draws what freeglut draws.
  const std::pair<const char*, bool> shapes[] = {
      {"glutSolidSphere(1.5, 16, 8)", true}, {"glutSolidCube(2)", true}, {"glutSolidTorus(0.3, 1, 8, 16)", true},
      {"glutSolidCone(1, 2, 12, 3)", true}, {"glutSolidCylinder(1, 2, 12, 3)", true}, {"glutSolidOctahedron()", true},
      {"glutSolidDodecahedron()", true}, {"glutSolidTeapot(1)", false}, {"glutSolidTeacup(1)", false}};
  for (const auto& [call, ccw_outside] : shapes) {
    CAPTURE(call);
    const auto r = run(std::string("glBegin(GL_POINTS) glEnd() ") + call);
    const Capture& c = r->capture;
    REQUIRE(c.vertices.size() > 20);
    size_t checked = 0, outward = 0;
    for (const CapturedPrimitive& p : c.primitives) {
      if (p.mode != gl::TRIANGLE_STRIP && p.mode != gl::TRIANGLES) continue;
      for (uint32_t i = p.first; i < p.first + p.count; ++i)
        CHECK(glm::length(c.vertices[i].normal) == Approx(1.0f).margin(1e-5));
      // Triangle k of a strip is (k, k+1, k+2) for even k and (k+1, k, k+2) for odd k; the
      // triangles of GL_TRIANGLES are (3k, 3k+1, 3k+2).
      const bool strip = p.mode == gl::TRIANGLE_STRIP;
      for (uint32_t k = 0; k + 2 < p.count; k += strip ? 1 : 3) {
        const auto& a = c.vertices[p.first + k + (strip ? k % 2 : 0)];
        const auto& b = c.vertices[p.first + k + 1 - (strip ? k % 2 : 0)];
        const auto& d = c.vertices[p.first + k + 2];
        const glm::vec3 n = glm::cross(glm::vec3(b.position - a.position), glm::vec3(d.position - a.position));
        if (glm::length(n) < 1e-6f) continue;  // degenerate at poles and apexes
        ++checked;
        if (glm::dot(n, a.normal + b.normal + d.normal) > 0) ++outward;
      }
    }
    REQUIRE(checked >= 8);  // the octahedron's eight faces
    // The teapot's patches meet at creases where a few triangles' normals disagree with their winding.
    const double share = static_cast<double>(outward) / static_cast<double>(checked);
    CHECK((ccw_outside ? share : 1.0 - share) > 0.97);
  }
}

TEST_CASE("the sphere's normals point away from its centre", "[script]") {
  const auto r = run("glutSolidSphere(2, 12, 6)");
  for (const CapturedVertex& v : r->capture.vertices) {
    CHECK(glm::length(glm::vec3(v.position)) == Approx(2.0f).margin(1e-5));
    CHECK(glm::dot(glm::vec3(v.position), v.normal) == Approx(2.0f).margin(1e-5));
  }
}

TEST_CASE("frames split at buffer swaps; later frames see earlier frames' state and lists", "[script][frames]") {
  const char* text = R"(
    12 glNewList(list = 1, mode = GL_COMPILE)
    13 glBegin(mode = GL_POINTS)
    14 glVertex3f(x = 1, y = 0, z = 0)
    15 glEnd()
    16 glEndList()
    17 glCallList(list = 1)
    18 glXSwapBuffers(dpy = 0x55d4c1e2a2a0, drawable = 79691778)
    19 glColor3f(red = 0.5, green = 0.25, blue = 1)
    20 glCallList(list = 1)
    21 glBegin(mode = GL_POINTS)
    22 glVertex3f(x = 2, y = 0, z = 0)
    23 glEnd()
    24 eglSwapBuffers(dpy = 0x1, surface = 0x2) = EGL_TRUE
    25 glCallList(list = 1)
  )";
  ParseResult parsed = parse_script(text, "frames.glc");
  REQUIRE_FALSE(parsed.error);
  CHECK(parsed.notes.empty());
  CHECK(frame_count(parsed.script) == 3);
  auto xs = [&](FrameRange frames) {
    parsed.script.frames = frames;
    Context ctx;
    Capture capture;
    CaptureListener listener(capture);
    ctx.set_vertex_listener(&listener);
    REQUIRE_FALSE(replay(parsed.script, ctx).error);
    std::vector<float> out;
    for (const CapturedVertex& v : capture.vertices) out.push_back(v.position.x);
    return std::make_pair(out, capture);
  };
  CHECK(xs({}).first == std::vector<float>{1, 1, 2, 1});
  CHECK(xs({0, 0}).first == std::vector<float>{1});
  const auto [frame1, capture1] = xs({1, 1});
  CHECK(frame1 == std::vector<float>{1, 2});  // the list compiled in frame 0, called in frame 1
  CHECK(capture1.vertices[0].color == glm::vec4(0.5f, 0.25f, 1, 1));
  CHECK(xs({1, 2}).first == std::vector<float>{1, 2, 1});
  CHECK(xs({3, 9}).first.empty());

  const std::optional<FrameRange> one = parse_frame_range("7");
  REQUIRE(one);
  CHECK((one->first == 7 && one->last == 7));
  const std::optional<FrameRange> range = parse_frame_range("2-5");
  REQUIRE(range);
  CHECK(range->first == 2);
  CHECK(range->last == 5);
  for (const char* bad : {"", "-1", "5-2", "a", "1-", "1-2-3", "9999999999"}) CHECK_FALSE(parse_frame_range(bad));
  CHECK(frame_count(parse_script("glEnable(GL_LIGHTING);", "one.glc").script) == 1);
  CHECK(frame_count(parse_script("glutSwapBuffers();", "swap.glc").script) == 1);
}

TEST_CASE("skipped calls: a note when they change nothing ffl models, a warning when vertices are lost", "[script]") {
  const ParseResult parsed = parse_script("glBindTexture(GL_TEXTURE_2D, 1);\nglRectf(0, 0, 1, 1);\n", "s.glc");
  REQUIRE_FALSE(parsed.error);
  REQUIRE(parsed.notes.size() == 2);
  CHECK(parsed.notes[0].format() == "s.glc:1: note: skipped glBindTexture: it does not affect lighting or geometry");
  CHECK(parsed.notes[1].format() ==
        "s.glc:2: warning: not replayed: glRectf draws or feeds geometry that call scripts do not model, so its vertices are missing");
}
