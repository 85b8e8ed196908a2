// [capi]: the C drop-in API (ffl/gl.h) against the C++ Context it forwards to: the same
// results, GL's argument conversions, null pointers and missing contexts handled as errors or
// no-ops, and the header's enum values equal to ffl's.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "ffl/context.h"
#include "ffl/glu.h"
#include "ffl/cpu.h"
#include "ffl/gl.h"
#include "ffl/script.h"
#include "ffl/capture.h"

// Every enum the C header defines has ffl's value.
static_assert(GL_NO_ERROR == ffl::gl::NO_ERROR);
static_assert(GL_INVALID_ENUM == ffl::gl::INVALID_ENUM);
static_assert(GL_INVALID_VALUE == ffl::gl::INVALID_VALUE);
static_assert(GL_INVALID_OPERATION == ffl::gl::INVALID_OPERATION);
static_assert(GL_STACK_OVERFLOW == ffl::gl::STACK_OVERFLOW);
static_assert(GL_STACK_UNDERFLOW == ffl::gl::STACK_UNDERFLOW);
static_assert(GL_OUT_OF_MEMORY == ffl::gl::OUT_OF_MEMORY);
static_assert(GL_LIGHTING == ffl::gl::LIGHTING);
static_assert(GL_LIGHT0 == ffl::gl::LIGHT0);
static_assert(GL_LIGHT1 == ffl::gl::LIGHT1);
static_assert(GL_LIGHT2 == ffl::gl::LIGHT2);
static_assert(GL_LIGHT3 == ffl::gl::LIGHT3);
static_assert(GL_LIGHT4 == ffl::gl::LIGHT4);
static_assert(GL_LIGHT5 == ffl::gl::LIGHT5);
static_assert(GL_LIGHT6 == ffl::gl::LIGHT6);
static_assert(GL_LIGHT7 == ffl::gl::LIGHT7);
static_assert(GL_NORMALIZE == ffl::gl::NORMALIZE);
static_assert(GL_RESCALE_NORMAL == ffl::gl::RESCALE_NORMAL);
static_assert(GL_COLOR_MATERIAL == ffl::gl::COLOR_MATERIAL);
static_assert(GL_CULL_FACE == ffl::gl::CULL_FACE);
static_assert(GL_DEPTH_TEST == ffl::gl::DEPTH_TEST);
static_assert(GL_AMBIENT == ffl::gl::AMBIENT);
static_assert(GL_DIFFUSE == ffl::gl::DIFFUSE);
static_assert(GL_SPECULAR == ffl::gl::SPECULAR);
static_assert(GL_POSITION == ffl::gl::POSITION);
static_assert(GL_SPOT_DIRECTION == ffl::gl::SPOT_DIRECTION);
static_assert(GL_SPOT_EXPONENT == ffl::gl::SPOT_EXPONENT);
static_assert(GL_SPOT_CUTOFF == ffl::gl::SPOT_CUTOFF);
static_assert(GL_CONSTANT_ATTENUATION == ffl::gl::CONSTANT_ATTENUATION);
static_assert(GL_LINEAR_ATTENUATION == ffl::gl::LINEAR_ATTENUATION);
static_assert(GL_QUADRATIC_ATTENUATION == ffl::gl::QUADRATIC_ATTENUATION);
static_assert(GL_EMISSION == ffl::gl::EMISSION);
static_assert(GL_SHININESS == ffl::gl::SHININESS);
static_assert(GL_AMBIENT_AND_DIFFUSE == ffl::gl::AMBIENT_AND_DIFFUSE);
static_assert(GL_COLOR_INDEXES == ffl::gl::COLOR_INDEXES);
static_assert(GL_FRONT == ffl::gl::FRONT);
static_assert(GL_BACK == ffl::gl::BACK);
static_assert(GL_FRONT_AND_BACK == ffl::gl::FRONT_AND_BACK);
static_assert(GL_LIGHT_MODEL_LOCAL_VIEWER == ffl::gl::LIGHT_MODEL_LOCAL_VIEWER);
static_assert(GL_LIGHT_MODEL_TWO_SIDE == ffl::gl::LIGHT_MODEL_TWO_SIDE);
static_assert(GL_LIGHT_MODEL_AMBIENT == ffl::gl::LIGHT_MODEL_AMBIENT);
static_assert(GL_LIGHT_MODEL_COLOR_CONTROL == ffl::gl::LIGHT_MODEL_COLOR_CONTROL);
static_assert(GL_SINGLE_COLOR == ffl::gl::SINGLE_COLOR);
static_assert(GL_SEPARATE_SPECULAR_COLOR == ffl::gl::SEPARATE_SPECULAR_COLOR);
static_assert(GL_FLAT == ffl::gl::FLAT);
static_assert(GL_SMOOTH == ffl::gl::SMOOTH);
static_assert(GL_CW == ffl::gl::CW);
static_assert(GL_CCW == ffl::gl::CCW);
static_assert(GL_MODELVIEW == ffl::gl::MODELVIEW);
static_assert(GL_PROJECTION == ffl::gl::PROJECTION);
static_assert(GL_TEXTURE == ffl::gl::TEXTURE);
static_assert(GL_POINTS == ffl::gl::POINTS);
static_assert(GL_LINES == ffl::gl::LINES);
static_assert(GL_LINE_LOOP == ffl::gl::LINE_LOOP);
static_assert(GL_LINE_STRIP == ffl::gl::LINE_STRIP);
static_assert(GL_TRIANGLES == ffl::gl::TRIANGLES);
static_assert(GL_TRIANGLE_STRIP == ffl::gl::TRIANGLE_STRIP);
static_assert(GL_TRIANGLE_FAN == ffl::gl::TRIANGLE_FAN);
static_assert(GL_QUADS == ffl::gl::QUADS);
static_assert(GL_QUAD_STRIP == ffl::gl::QUAD_STRIP);
static_assert(GL_POLYGON == ffl::gl::POLYGON);
static_assert(GL_CURRENT_COLOR == ffl::gl::CURRENT_COLOR);
static_assert(GL_CURRENT_NORMAL == ffl::gl::CURRENT_NORMAL);
static_assert(GL_SHADE_MODEL == ffl::gl::SHADE_MODEL);
static_assert(GL_COLOR_MATERIAL_FACE == ffl::gl::COLOR_MATERIAL_FACE);
static_assert(GL_COLOR_MATERIAL_PARAMETER == ffl::gl::COLOR_MATERIAL_PARAMETER);
static_assert(GL_FRONT_FACE == ffl::gl::FRONT_FACE);
static_assert(GL_MATRIX_MODE == ffl::gl::MATRIX_MODE);
static_assert(GL_MODELVIEW_STACK_DEPTH == ffl::gl::MODELVIEW_STACK_DEPTH);
static_assert(GL_PROJECTION_STACK_DEPTH == ffl::gl::PROJECTION_STACK_DEPTH);
static_assert(GL_TEXTURE_STACK_DEPTH == ffl::gl::TEXTURE_STACK_DEPTH);
static_assert(GL_MODELVIEW_MATRIX == ffl::gl::MODELVIEW_MATRIX);
static_assert(GL_PROJECTION_MATRIX == ffl::gl::PROJECTION_MATRIX);
static_assert(GL_TEXTURE_MATRIX == ffl::gl::TEXTURE_MATRIX);
static_assert(GL_MAX_LIGHTS == ffl::gl::MAX_LIGHTS);
static_assert(GL_MAX_MODELVIEW_STACK_DEPTH == ffl::gl::MAX_MODELVIEW_STACK_DEPTH);
static_assert(GL_MAX_PROJECTION_STACK_DEPTH == ffl::gl::MAX_PROJECTION_STACK_DEPTH);
static_assert(GL_MAX_TEXTURE_STACK_DEPTH == ffl::gl::MAX_TEXTURE_STACK_DEPTH);
static_assert(GL_VIEWPORT == ffl::gl::VIEWPORT);
static_assert(GL_DEPTH_BUFFER_BIT == ffl::gl::DEPTH_BUFFER_BIT);
static_assert(GL_STENCIL_BUFFER_BIT == ffl::gl::STENCIL_BUFFER_BIT);
static_assert(GL_COLOR_BUFFER_BIT == ffl::gl::COLOR_BUFFER_BIT);

namespace {

// A context made current for one test, released after.
struct Current {
  FflContext* context = fflCreateContext(8);
  Current() { fflMakeCurrent(context); }
  ~Current() { fflDestroyContext(context); }
};

}  // namespace

TEST_CASE("the C API lights what it captured exactly as the C++ Context and reference do", "[capi]") {
  const char* script = R"(
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(45, 1, 0.5, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -4); glRotatef(30, 1, 1, 0);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, {1, 2, 3, 1}); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, {0.2, 0.4, 0.9, 1}); glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, {0, 0, -1});
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0.7, 0.7, 0.7, 1}); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glutSolidSphere(1, 12, 6);
  )";
  // The C++ side: the script replayed into a Context with a capture.
  ffl::Context cpp;
  ffl::Capture capture;
  ffl::CaptureListener listener(capture);
  cpp.set_vertex_listener(&listener);
  REQUIRE_FALSE(ffl::replay(ffl::parse_script(script, "capi.glc").script, cpp).error);

  // The C side: the same calls through ffl/gl.h.
  Current current;
  fflMatrixMode(GL_PROJECTION); fflLoadIdentity(); fflgluPerspective(45, 1, 0.5, 20);
  fflMatrixMode(GL_MODELVIEW); fflLoadIdentity(); fflTranslatef(0, 0, -4); fflRotatef(30, 1, 1, 0);
  fflEnable(GL_LIGHTING); fflEnable(GL_LIGHT0); fflEnable(GL_LIGHT1);
  const GLfloat p0[] = {1, 2, 3, 1}, d1[] = {0.2f, 0.4f, 0.9f, 1}, s1[] = {0, 0, -1}, spec[] = {0.7f, 0.7f, 0.7f, 1};
  fflLightfv(GL_LIGHT0, GL_POSITION, p0); fflLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
  fflLightfv(GL_LIGHT1, GL_DIFFUSE, d1); fflLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, s1); fflLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40);
  fflLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  fflMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec); fflMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  fflglutSolidSphere(1, 12, 6);
  REQUIRE(fflGetError() == GL_NO_ERROR);

  const size_t n = fflCapturedVertexCount();
  REQUIRE(n == capture.vertices.size());
  REQUIRE(n > 100);
  std::vector<GLfloat> front(4 * n), back(4 * n);
  REQUIRE(fflLightCaptured(front.data(), back.data(), nullptr, nullptr, n) == n);
  for (size_t i = 0; i < n; ++i) {
    const ffl::CapturedVertex& v = capture.vertices[i];
    const ffl::LitColors<float> c =
        ffl::light_vertex(capture.states[v.state], ffl::VertexInput<float>{v.position, v.normal, v.color, v.modelview});
    for (int k = 0; k < 4; ++k) {
      CHECK(front[4 * i + k] == c.front_primary[k]);  // bit for bit: the same path
      CHECK(back[4 * i + k] == c.back_primary[k]);
    }
  }
}

TEST_CASE("the C API converts arguments as GL does", "[capi]") {
  Current current;
  GLfloat v[16];
  fflNormal3b(127, 0, -128);
  fflGetFloatv(GL_CURRENT_NORMAL, v);
  CHECK(v[0] == 1.0f);  // (2c + 1) / (2^8 - 1)
  CHECK(v[1] == Approx(1.0 / 255));
  CHECK(v[2] == -1.0f);
  fflColor4ub(255, 0, 51, 255);
  fflGetFloatv(GL_CURRENT_COLOR, v);
  CHECK(v[0] == 1.0f);
  CHECK(v[2] == Approx(0.2));
  const GLfloat m[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  GLfloat t[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t[r * 4 + c] = m[c * 4 + r];
  fflLoadTransposeMatrixf(t);
  fflGetFloatv(GL_MODELVIEW_MATRIX, v);
  for (int k = 0; k < 16; ++k) CHECK(v[k] == m[k]);
  CHECK(fflGetError() == GL_NO_ERROR);
}

TEST_CASE("C API: the other component types of glVertex, glColor and glTexCoord, and glRect", "[capi]") {
  Current current;
  GLfloat v[4];
  // Colours: signed types by (2c + 1) / (2^b - 1), unsigned ones by c / (2^b - 1) (table 2.9).
  fflColor3b(127, 0, -128);
  fflGetFloatv(GL_CURRENT_COLOR, v);
  CHECK(v[0] == 1.0f);
  CHECK(v[1] == Approx(1.0 / 255));
  CHECK(v[2] == -1.0f);
  CHECK(v[3] == 1.0f);
  const GLushort us[4] = {65535, 0, 13107, 32768};
  fflColor4usv(us);
  fflGetFloatv(GL_CURRENT_COLOR, v);
  CHECK(v[0] == 1.0f);
  CHECK(v[1] == 0.0f);
  CHECK(v[2] == Approx(0.2));
  CHECK(v[3] == Approx(32768.0 / 65535));
  fflColor4i(2147483647, -2147483647 - 1, 0, 2147483647);
  fflGetFloatv(GL_CURRENT_COLOR, v);
  CHECK(v[0] == 1.0f);
  CHECK(v[1] == -1.0f);
  CHECK(v[2] == Approx(1.0 / 4294967295.0).margin(1e-12));
  fflColor3ui(4294967295u, 0, 2147483648u);
  fflGetFloatv(GL_CURRENT_COLOR, v);
  CHECK(v[0] == 1.0f);
  CHECK(v[2] == Approx(0.5));
  fflColor4s(32767, -32768, 0, 32767);
  fflGetFloatv(GL_CURRENT_COLOR, v);
  CHECK(v[0] == 1.0f);
  CHECK(v[1] == -1.0f);
  // Texture coordinates convert directly; the missing ones are (0, 0, 1).
  fflTexCoord1i(3);
  fflGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
  CHECK((v[0] == 3 && v[1] == 0 && v[2] == 0 && v[3] == 1));
  const GLshort st[3] = {-2, 5, 7};
  fflTexCoord3sv(st);
  fflGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
  CHECK((v[0] == -2 && v[1] == 5 && v[2] == 7 && v[3] == 1));
  fflTexCoord4d(0.25, 0.5, 0.75, 2.0);
  fflGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
  CHECK((v[0] == 0.25f && v[1] == 0.5f && v[2] == 0.75f && v[3] == 2.0f));
  CHECK(fflGetError() == GL_NO_ERROR);

  // Vertices of integer types, and a rectangle, light exactly as the float calls that say the
  // same: glRect is the polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2).
  const GLfloat position[4] = {0.5f, 1.0f, 2.0f, 1.0f};
  fflLightfv(GL_LIGHT0, GL_POSITION, position);
  fflEnable(GL_LIGHTING);
  fflEnable(GL_LIGHT0);
  fflNormal3f(0.0f, 0.6f, 0.8f);
  fflBegin(GL_TRIANGLES);
  fflVertex2i(1, 2);
  fflVertex3s(-3, 4, 5);
  const GLint corner[4] = {6, -7, 8, 2};
  fflVertex4iv(corner);
  fflEnd();
  fflBegin(GL_TRIANGLES);
  fflVertex2f(1, 2);
  fflVertex3f(-3, 4, 5);
  fflVertex4f(6, -7, 8, 2);
  fflEnd();
  fflRecti(-1, -2, 3, 4);
  fflBegin(GL_POLYGON);
  fflVertex2f(-1, -2);
  fflVertex2f(3, -2);
  fflVertex2f(3, 4);
  fflVertex2f(-1, 4);
  fflEnd();
  const GLdouble from[2] = {0.5, 0.25}, to[2] = {-0.5, 1.5};
  fflRectdv(from, to);
  fflRectf(0.5f, 0.25f, -0.5f, 1.5f);
  REQUIRE(fflCapturedVertexCount() == 3 + 3 + 4 + 4 + 4 + 4);
  std::vector<GLfloat> lit(4 * 22);
  fflLightCaptured(lit.data(), nullptr, nullptr, nullptr, 22);
  auto same = [&](std::size_t a, std::size_t b, std::size_t n) {
    for (std::size_t k = 0; k < 4 * n; ++k) CHECK(lit[4 * a + k] == lit[4 * b + k]);
  };
  same(0, 3, 3);
  same(6, 10, 4);
  same(14, 18, 4);
  CHECK(lit[4 * 6] != lit[4 * 8]);  // the corners are lit apart: a positional light
  CHECK(fflGetError() == GL_NO_ERROR);

  // A null array is GL_INVALID_VALUE, as for the other calls that read one.
  fflTexCoord2fv(nullptr);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  fflColor4uiv(nullptr);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  fflRectsv(nullptr, nullptr);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  CHECK(fflCapturedVertexCount() == 22);

  // Between glBegin and glEnd a rectangle is an error and adds nothing.
  fflBegin(GL_POINTS);
  fflRects(0, 0, 1, 1);
  CHECK(fflGetError() == GL_INVALID_OPERATION);
  fflEnd();
  CHECK(fflCapturedVertexCount() == 22);
}

TEST_CASE("C API: null pointers and out-of-range GLUT counts are errors that change nothing", "[capi]") {
  Current current;
  GLfloat before[4], after[4];
  fflGetLightfv(GL_LIGHT0, GL_DIFFUSE, before);
  fflLightfv(GL_LIGHT0, GL_DIFFUSE, nullptr);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  fflGetLightfv(GL_LIGHT0, GL_DIFFUSE, after);
  for (int k = 0; k < 4; ++k) CHECK(before[k] == after[k]);

  fflBegin(GL_TRIANGLES);
  fflVertex3fv(nullptr);
  fflNormal3sv(nullptr);
  fflColor4ubv(nullptr);
  fflEnd();
  CHECK(fflGetError() == GL_INVALID_VALUE);
  CHECK(fflCapturedVertexCount() == 0);

  fflglutSolidSphere(1, 5000, 10);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  fflglutSolidTorus(0.2, 1, -1, 10);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  CHECK(fflCapturedVertexCount() == 0);
  fflglutSolidCube(1);
  CHECK(fflCapturedVertexCount() > 0);
  fflBegin(GL_POINTS);
  fflClearCapture();  // refused inside glBegin/glEnd
  CHECK(fflCapturedVertexCount() > 0);
  fflEnd();
  CHECK(fflGetError() == GL_INVALID_OPERATION);
  fflClearCapture();
  CHECK(fflCapturedVertexCount() == 0);
}

TEST_CASE("C API without a current context: calls do nothing and queries give 0", "[capi]") {
  fflMakeCurrent(nullptr);
  fflEnable(GL_LIGHTING);
  fflVertex3f(1, 2, 3);
  CHECK(fflIsEnabled(GL_LIGHTING) == 0);
  CHECK(fflGetError() == GL_NO_ERROR);
  CHECK(fflCapturedVertexCount() == 0);
  GLfloat out[4] = {-1, -1, -1, -1};
  CHECK(fflLightCaptured(out, nullptr, nullptr, nullptr, 1) == 0);
  CHECK(out[0] == -1);
  FflContext* a = fflCreateContext(3);
  fflMakeCurrent(a);
  GLint lights = 0;
  fflGetIntegerv(GL_MAX_LIGHTS, &lights);
  CHECK(lights == 3);
  fflDestroyContext(a);  // releases it too
  CHECK(fflGetCurrentContext() == nullptr);
}

TEST_CASE("the GL 1.x calls ffl does not model compile, do nothing and are named once", "[capi]") {
  FflContext* context = fflCreateContext(8);
  fflMakeCurrent(context);
  CHECK(std::string(fflAcceptedCalls()).empty());
  fflEnable(GL_BLEND);
  fflEnable(GL_TEXTURE_2D);
  fflEnable(GL_AUTO_NORMAL);
  CHECK(fflGetError() == GL_NO_ERROR);
  CHECK(fflIsEnabled(GL_BLEND));
  CHECK_FALSE(fflIsEnabled(GL_FOG));
  fflPushAttrib(GL_ENABLE_BIT);
  fflDisable(GL_BLEND);
  fflPopAttrib();
  CHECK(fflIsEnabled(GL_BLEND));
  fflEnable(0x1234);
  CHECK(fflGetError() == GL_INVALID_ENUM);  // still an error for a value GL does not name

  fflDepthRange(0.0, 1.0);
  fflBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  fflDepthRange(0.0, 0.5);
  fflHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  GLuint textures[2] = {};
  fflGenTextures(2, textures);
  CHECK(textures[0] == 1);
  CHECK(textures[1] == 2);
  CHECK(fflIsTexture(2));
  CHECK(fflRenderMode(GL_RENDER) == 0);
  CHECK(std::string(fflAcceptedCalls()) == "glBlendFunc glDepthRange glGenTextures glHint glIsTexture glRenderMode");
  CHECK(fflGetError() == GL_NO_ERROR);

  CHECK(std::string(reinterpret_cast<const char*>(fflGetString(GL_VENDOR))) == "ffl");
  CHECK(std::string(reinterpret_cast<const char*>(fflGetString(GL_VERSION))).rfind("2.1 ffl ", 0) == 0);
  CHECK(std::string(reinterpret_cast<const char*>(fflGetString(GL_EXTENSIONS))).empty());
  CHECK(fflGetString(0x1234) == nullptr);
  CHECK(fflGetError() == GL_INVALID_ENUM);

  // The clear colour of the last colour clear is the frame's background.
  CHECK_FALSE(ffl::current_capture()->background);
  fflClearColor(0.25f, 0.5f, 2.0f, 1.0f);
  fflClear(GL_DEPTH_BUFFER_BIT);
  CHECK_FALSE(ffl::current_capture()->background);
  fflClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  REQUIRE(ffl::current_capture()->background);
  CHECK(*ffl::current_capture()->background == glm::vec4(0.25f, 0.5f, 1.0f, 1.0f));  // clamped as GL clamps it
  GLfloat clear[4] = {};
  fflGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  CHECK(clear[2] == 1.0f);
  fflDestroyContext(context);
}

TEST_CASE("call scripts and traces name every GL 1.x enum", "[script]") {
  const ffl::ParseResult parsed = ffl::parse_script(
      "glEnable(cap = GL_BLEND); glEnable(GL_TEXTURE_2D); glDisable(GL_FOG); glEnable(GL_LIGHTING);", "enums.glc");
  REQUIRE_FALSE(parsed.error);
  ffl::Context ctx;
  const ffl::ReplayResult r = ffl::replay(parsed.script, ctx);
  CHECK(r.warnings.empty());
  CHECK(ctx.IsEnabled(GL_BLEND));
  CHECK(ffl::enum_name(GL_FOG) == "GL_FOG");
  CHECK(ffl::enum_name(GL_LIGHT0) == "GL_LIGHT0");  // the canonical name of a shared value stays
  CHECK(*ffl::enum_from_name("GL_ONE_MINUS_SRC_ALPHA") == 0x0303u);
}

TEST_CASE("gluOrtho2D is glOrtho with depth [-1, 1], in the C API and in scripts", "[capi][script]") {
  FflContext* context = fflCreateContext(8);
  fflMakeCurrent(context);
  fflMatrixMode(GL_PROJECTION);
  fflgluOrtho2D(0, 4, -2, 2);
  GLfloat m[16];
  fflGetFloatv(GL_PROJECTION_MATRIX, m);
  const glm::mat4 expected = glm::ortho(0.0f, 4.0f, -2.0f, 2.0f, -1.0f, 1.0f);
  for (int i = 0; i < 16; ++i) CHECK(m[i] == Approx((&expected[0][0])[i]).margin(1e-7));
  fflDestroyContext(context);
  ffl::Context ctx;
  REQUIRE_FALSE(ffl::replay(ffl::parse_script("glMatrixMode(GL_PROJECTION); gluOrtho2D(0, 4, -2, 2);", "o.glc").script, ctx).error);
  CHECK(ctx.projection() == expected);
}

TEST_CASE("C API: every freeglut shape draws what ffl::glut_* draws; an over-deep sponge is an error", "[capi][glu]") {
  Current current;
  GLdouble offset[3] = {0, 0, 0};
  fflglutWireCube(1.0);
  fflglutSolidIcosahedron();
  fflglutSolidSierpinskiSponge(2, offset, 1.0);
  fflglutWireTeacup(1.0);
  CHECK(std::string(fflAcceptedCalls()).empty());

  ffl::Context ctx;
  ffl::Capture capture;
  ffl::CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  ffl::glut_cube(ctx, true, 1.0);
  ffl::glut_icosahedron(ctx, false);
  ffl::glut_sierpinski_sponge(ctx, false, 2, offset, 1.0);
  ffl::glut_teacup(ctx, true, 1.0);
  CHECK(fflCapturedVertexCount() == capture.vertices.size());
  CHECK(capture.vertices.size() == 6 * 4 + 20 * 3 + 16 * 12 + 26 * 2 * 10 * 10);

  const size_t before = fflCapturedVertexCount();
  fflglutSolidSierpinskiSponge(9, offset, 1.0);  // 262,144 tetrahedra
  CHECK(fflGetError() == GL_INVALID_VALUE);
  fflglutSolidSierpinskiSponge(1, nullptr, 1.0);
  CHECK(fflGetError() == GL_INVALID_VALUE);
  CHECK(fflCapturedVertexCount() == before);
}

namespace {
GLenum g_glu_error = 0;
void record_glu_error(GLenum error) { g_glu_error = error; }
}  // namespace

TEST_CASE("C API: GLU quadrics draw what ffl::glu_* draws, compile into lists and report errors to their callback",
          "[capi][glu]") {
  Current current;
  GLUquadric* q = fflgluNewQuadric();
  REQUIRE(q);
  fflgluQuadricCallback(q, GLU_ERROR, reinterpret_cast<FflGluCallback>(record_glu_error));
  fflgluQuadricNormals(q, GLU_FLAT);
  fflgluQuadricOrientation(q, GLU_INSIDE);
  fflgluSphere(q, 2.0, 9, 5);

  ffl::Context ctx;
  ffl::Capture capture;
  ffl::CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  REQUIRE(ffl::glu_sphere(ctx, ffl::Quadric{ffl::glu::FLAT, ffl::glu::INSIDE, ffl::glu::FILL}, 2.0, 9, 5) == 0);
  REQUIRE(fflCapturedVertexCount() == capture.vertices.size());
  REQUIRE(capture.vertices.size() == 2 * 11 + 3 * 20);  // two fans of 11, three strips of 20
  GLfloat normal[3];
  fflGetFloatv(GL_CURRENT_NORMAL, normal);
  CHECK(glm::vec3(normal[0], normal[1], normal[2]) == ctx.current_normal());  // the normal GLU leaves behind
  CHECK(g_glu_error == 0);

  // Errors go to the callback and draw nothing.
  const size_t before = fflCapturedVertexCount();
  fflgluSphere(q, 1.0, 1, 4);
  CHECK(g_glu_error == GLU_INVALID_VALUE);
  g_glu_error = 0;
  fflgluCylinder(q, -1.0, 1.0, 1.0, 8, 2);
  CHECK(g_glu_error == GLU_INVALID_VALUE);
  g_glu_error = 0;
  fflgluQuadricDrawStyle(q, GL_LINE);  // a GL enum, not GLU's
  CHECK(g_glu_error == GLU_INVALID_ENUM);
  CHECK(fflCapturedVertexCount() == before);
  CHECK(fflGetError() == GL_NO_ERROR);

  // A quadric in a display list is compiled as its GL calls.
  const GLuint list = fflGenLists(1);
  fflNewList(list, GL_COMPILE);
  fflgluDisk(q, 0.0, 1.0, 6, 2);
  fflEndList();
  CHECK(fflCapturedVertexCount() == before);
  fflCallList(list);
  fflCallList(list);
  CHECK(fflCapturedVertexCount() == before + 2 * (8 + 14));  // a fan and a strip, twice
  fflgluDeleteQuadric(q);
}
