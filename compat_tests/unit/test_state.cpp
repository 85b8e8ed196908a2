// [state]: GL 2.1 defaults (tables 6.5-6.11) and every validation rule of the lighting calls;
// each rejected call is checked to leave the whole state unchanged.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "ffl/context.h"

using namespace ffl;

namespace {

glm::vec4 light4(Context& c, GLenum light, GLenum pname) {
  glm::vec4 v(-99.0f);
  c.GetLightfv(light, pname, glm::value_ptr(v));
  return v;
}
float light1(Context& c, GLenum light, GLenum pname) {
  float v = -99.0f;
  c.GetLightfv(light, pname, &v);
  return v;
}
glm::vec4 material4(Context& c, GLenum face, GLenum pname) {
  glm::vec4 v(-99.0f);
  c.GetMaterialfv(face, pname, glm::value_ptr(v));
  return v;
}
float get1(Context& c, GLenum pname) {
  float v[16] = {-99.0f};
  c.GetFloatv(pname, v);
  return v[0];
}

// Everything a call could change, for "a rejected call changes nothing".
struct Snapshot {
  LightingState state;
  glm::mat4 modelview, projection;
  glm::vec3 normal;
  glm::vec4 color;
  float mv_depth, proj_depth, mode;
  explicit Snapshot(Context& c)
      : state(c.state()), modelview(c.modelview()), projection(c.projection()), normal(c.current_normal()),
        color(c.current_color()), mv_depth(get1(c, gl::MODELVIEW_STACK_DEPTH)),
        proj_depth(get1(c, gl::PROJECTION_STACK_DEPTH)), mode(get1(c, gl::MATRIX_MODE)) {}
  bool operator==(const Snapshot& o) const {
    return state == o.state && modelview == o.modelview && projection == o.projection && normal == o.normal &&
           color == o.color && mv_depth == o.mv_depth && proj_depth == o.proj_depth && mode == o.mode;
  }
};

// A context with non-default state everywhere, so "unchanged" means something.
Context busy_context() {
  Context c;
  c.Enable(gl::LIGHTING);
  c.Enable(gl::LIGHT1);
  const float pos[] = {1, 2, 3, 1}, col[] = {0.1f, 0.2f, 0.3f, 0.4f};
  c.Lightfv(gl::LIGHT1, gl::POSITION, pos);
  c.Lightfv(gl::LIGHT1, gl::DIFFUSE, col);
  c.Lightf(gl::LIGHT1, gl::SPOT_CUTOFF, 45.0f);
  c.Materialfv(gl::FRONT, gl::SPECULAR, col);
  c.Materialf(gl::BACK, gl::SHININESS, 12.0f);
  c.LightModeli(gl::LIGHT_MODEL_TWO_SIDE, 1);
  c.Translatef(1, 2, 3);
  c.PushMatrix();
  c.Color4f(0.5f, 0.6f, 0.7f, 0.8f);
  c.Normal3f(0.0f, 1.0f, 0.0f);
  REQUIRE(c.GetError() == gl::NO_ERROR);
  return c;
}

// Runs `call` on a busy context and checks it raised `error` and changed nothing.
void check_rejected(const std::function<void(Context&)>& call, GLenum error) {
  Context c = busy_context();
  const Snapshot before(c);
  call(c);
  CHECK(enum_name(c.GetError()) == enum_name(error));
  CHECK(Snapshot(c) == before);
}

void check_accepted(const std::function<void(Context&)>& call) {
  Context c = busy_context();
  call(c);
  CHECK(enum_name(c.GetError()) == "GL_NO_ERROR");
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

}  // namespace

TEST_CASE("light defaults follow GL 2.1 table 6.10, GL_LIGHT0 alone white", "[state]") {
  Context c;
  CHECK(get1(c, gl::MAX_LIGHTS) == 8);
  for (int i = 0; i < 8; ++i) {
    const GLenum L = gl::LIGHT0 + i;
    const glm::vec4 white = i == 0 ? glm::vec4(1) : glm::vec4(0, 0, 0, 1);
    CHECK(light4(c, L, gl::AMBIENT) == glm::vec4(0, 0, 0, 1));
    CHECK(light4(c, L, gl::DIFFUSE) == white);
    CHECK(light4(c, L, gl::SPECULAR) == white);
    CHECK(light4(c, L, gl::POSITION) == glm::vec4(0, 0, 1, 0));
    glm::vec4 dir(-99);
    c.GetLightfv(L, gl::SPOT_DIRECTION, glm::value_ptr(dir));
    CHECK(glm::vec3(dir) == glm::vec3(0, 0, -1));
    CHECK(dir.w == -99);  // exactly three values written
    CHECK(light1(c, L, gl::SPOT_EXPONENT) == 0);
    CHECK(light1(c, L, gl::SPOT_CUTOFF) == 180);
    CHECK(light1(c, L, gl::CONSTANT_ATTENUATION) == 1);
    CHECK(light1(c, L, gl::LINEAR_ATTENUATION) == 0);
    CHECK(light1(c, L, gl::QUADRATIC_ATTENUATION) == 0);
    CHECK_FALSE(c.IsEnabled(L));
  }
  CHECK(c.GetError() == gl::NO_ERROR);
}

TEST_CASE("material, light model and enable defaults follow GL 2.1 tables 6.5, 6.6, 6.9, 6.11", "[state]") {
  Context c;
  for (GLenum face : {gl::FRONT, gl::BACK}) {
    CHECK(material4(c, face, gl::AMBIENT) == glm::vec4(0.2f, 0.2f, 0.2f, 1));
    CHECK(material4(c, face, gl::DIFFUSE) == glm::vec4(0.8f, 0.8f, 0.8f, 1));
    CHECK(material4(c, face, gl::SPECULAR) == glm::vec4(0, 0, 0, 1));
    CHECK(material4(c, face, gl::EMISSION) == glm::vec4(0, 0, 0, 1));
    float s = -1;
    c.GetMaterialfv(face, gl::SHININESS, &s);
    CHECK(s == 0);
  }
  float ambient[4];
  c.GetFloatv(gl::LIGHT_MODEL_AMBIENT, ambient);
  CHECK(glm::make_vec4(ambient) == glm::vec4(0.2f, 0.2f, 0.2f, 1));
  CHECK(get1(c, gl::LIGHT_MODEL_LOCAL_VIEWER) == 0);
  CHECK(get1(c, gl::LIGHT_MODEL_TWO_SIDE) == 0);
  CHECK(get1(c, gl::LIGHT_MODEL_COLOR_CONTROL) == gl::SINGLE_COLOR);
  CHECK(get1(c, gl::COLOR_MATERIAL_FACE) == gl::FRONT_AND_BACK);
  CHECK(get1(c, gl::COLOR_MATERIAL_PARAMETER) == gl::AMBIENT_AND_DIFFUSE);
  CHECK(get1(c, gl::SHADE_MODEL) == gl::SMOOTH);
  CHECK(get1(c, gl::FRONT_FACE) == gl::CCW);
  CHECK(get1(c, gl::MATRIX_MODE) == gl::MODELVIEW);
  CHECK(get1(c, gl::MODELVIEW_STACK_DEPTH) == 1);
  CHECK(get1(c, gl::PROJECTION_STACK_DEPTH) == 1);
  for (GLenum cap : {gl::LIGHTING, gl::NORMALIZE, gl::RESCALE_NORMAL, gl::COLOR_MATERIAL}) CHECK_FALSE(c.IsEnabled(cap));
  float color[4], normal[3];
  c.GetFloatv(gl::CURRENT_COLOR, color);
  c.GetFloatv(gl::CURRENT_NORMAL, normal);
  CHECK(glm::make_vec4(color) == glm::vec4(1));
  CHECK(glm::make_vec3(normal) == glm::vec3(0, 0, 1));
  float m[16];
  c.GetFloatv(gl::MODELVIEW_MATRIX, m);
  CHECK(glm::make_mat4(m) == glm::mat4(1));
  c.GetFloatv(gl::PROJECTION_MATRIX, m);
  CHECK(glm::make_mat4(m) == glm::mat4(1));
  CHECK(c.GetError() == gl::NO_ERROR);
}

TEST_CASE("the light count is configurable and reported as GL_MAX_LIGHTS", "[state]") {
  Context c(ContextLimits{.max_lights = 12});
  CHECK(get1(c, gl::MAX_LIGHTS) == 12);
  c.Enable(gl::LIGHT0 + 11);
  CHECK(c.GetError() == gl::NO_ERROR);
  CHECK(c.IsEnabled(gl::LIGHT0 + 11));
  CHECK(light4(c, gl::LIGHT0 + 11, gl::DIFFUSE) == glm::vec4(0, 0, 0, 1));
  c.Enable(gl::LIGHT0 + 12);
  CHECK(c.GetError() == gl::INVALID_ENUM);
  c.Lightf(gl::LIGHT0 + 12, gl::SPOT_EXPONENT, 1.0f);
  CHECK(c.GetError() == gl::INVALID_ENUM);
}

TEST_CASE("GL_SPOT_EXPONENT accepts [0,128] and nothing else", "[state]") {
  for (float ok : {0.0f, 1.0f, 127.9f, 128.0f}) check_accepted([=](Context& c) { c.Lightf(gl::LIGHT1, gl::SPOT_EXPONENT, ok); });
  for (float bad : {-0.001f, 128.001f, -1e30f, 1e30f})
    check_rejected([=](Context& c) { c.Lightf(gl::LIGHT1, gl::SPOT_EXPONENT, bad); }, gl::INVALID_VALUE);
}

TEST_CASE("GL_SPOT_CUTOFF accepts 180 and [0,90] and nothing else", "[state]") {
  for (float ok : {0.0f, 45.0f, 90.0f, 180.0f}) check_accepted([=](Context& c) { c.Lightf(gl::LIGHT1, gl::SPOT_CUTOFF, ok); });
  for (float bad : {-0.5f, 90.001f, 120.0f, 179.999f, 180.001f, 360.0f})
    check_rejected([=](Context& c) { c.Lightf(gl::LIGHT1, gl::SPOT_CUTOFF, bad); }, gl::INVALID_VALUE);
  check_rejected([](Context& c) { const float v[4] = {91, 0, 0, 0}; c.Lightfv(gl::LIGHT1, gl::SPOT_CUTOFF, v); },
                 gl::INVALID_VALUE);
  check_rejected([](Context& c) { c.Lighti(gl::LIGHT1, gl::SPOT_CUTOFF, 100); }, gl::INVALID_VALUE);
}

TEST_CASE("attenuation factors must not be negative", "[state]") {
  for (GLenum p : {gl::CONSTANT_ATTENUATION, gl::LINEAR_ATTENUATION, gl::QUADRATIC_ATTENUATION}) {
    check_accepted([=](Context& c) { c.Lightf(gl::LIGHT1, p, 0.0f); });
    check_accepted([=](Context& c) { c.Lightf(gl::LIGHT1, p, 1e30f); });
    check_rejected([=](Context& c) { c.Lightf(gl::LIGHT1, p, -1e-6f); }, gl::INVALID_VALUE);
    check_rejected([=](Context& c) { c.Lighti(gl::LIGHT1, p, -1); }, gl::INVALID_VALUE);
  }
}

TEST_CASE("GL_SHININESS accepts [0,128] and nothing else, on every face", "[state]") {
  for (GLenum face : {gl::FRONT, gl::BACK, gl::FRONT_AND_BACK}) {
    check_accepted([=](Context& c) { c.Materialf(face, gl::SHININESS, 128.0f); });
    check_accepted([=](Context& c) { c.Materialf(face, gl::SHININESS, 0.0f); });
    for (float bad : {-0.01f, 128.01f})
      check_rejected([=](Context& c) { c.Materialf(face, gl::SHININESS, bad); }, gl::INVALID_VALUE);
    check_rejected([=](Context& c) { const float v[4] = {200, 0, 0, 0}; c.Materialfv(face, gl::SHININESS, v); },
                   gl::INVALID_VALUE);
  }
}

TEST_CASE("bad names are GL_INVALID_ENUM and change nothing", "[state]") {
  const float v[4] = {1, 1, 1, 1};
  const GLint iv[4] = {1, 1, 1, 1};
  check_rejected([&](Context& c) { c.Lightfv(gl::LIGHT0 + 8, gl::DIFFUSE, v); }, gl::INVALID_ENUM);
  check_rejected([&](Context& c) { c.Lightfv(gl::LIGHTING, gl::DIFFUSE, v); }, gl::INVALID_ENUM);
  check_rejected([&](Context& c) { c.Lightfv(gl::LIGHT1, gl::SHININESS, v); }, gl::INVALID_ENUM);
  check_rejected([&](Context& c) { c.Lightiv(gl::LIGHT1, gl::EMISSION, iv); }, gl::INVALID_ENUM);
  // The scalar forms take only scalar parameters.
  check_rejected([](Context& c) { c.Lightf(gl::LIGHT1, gl::POSITION, 1.0f); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.Lighti(gl::LIGHT1, gl::DIFFUSE, 1); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.Materialf(gl::FRONT, gl::DIFFUSE, 1.0f); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.LightModelf(gl::LIGHT_MODEL_AMBIENT, 1.0f); }, gl::INVALID_ENUM);
  check_rejected([&](Context& c) { c.Materialfv(gl::FRONT_FACE, gl::DIFFUSE, v); }, gl::INVALID_ENUM);
  check_rejected([&](Context& c) { c.Materialfv(gl::FRONT, gl::POSITION, v); }, gl::INVALID_ENUM);
  check_rejected([&](Context& c) { c.LightModelfv(gl::LIGHTING, v); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.LightModeli(gl::LIGHT_MODEL_COLOR_CONTROL, gl::FRONT); }, gl::INVALID_ENUM);
  // Found by fuzz_context: a negative (or NaN, or huge) float used to be converted to GLenum first.
  check_rejected([](Context& c) { c.LightModelf(gl::LIGHT_MODEL_COLOR_CONTROL, -32768.0f); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.LightModelf(gl::LIGHT_MODEL_COLOR_CONTROL, kNaN); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.LightModelf(gl::LIGHT_MODEL_COLOR_CONTROL, 1e30f); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.ColorMaterial(gl::FRONT, gl::SHININESS); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.ColorMaterial(gl::CCW, gl::DIFFUSE); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.ShadeModel(gl::CCW); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.FrontFace(gl::FLAT); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.MatrixMode(gl::LIGHTING); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.Enable(gl::AMBIENT); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.Disable(gl::LIGHT0 + 8); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { c.Begin(gl::POLYGON + 1); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { float out[4]; c.GetMaterialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, out); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { float out[4]; c.GetMaterialfv(gl::FRONT, gl::AMBIENT_AND_DIFFUSE, out); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { float out[4]; c.GetLightfv(gl::LIGHT1, gl::EMISSION, out); }, gl::INVALID_ENUM);
  check_rejected([](Context& c) { float out[16]; c.GetFloatv(gl::AMBIENT, out); }, gl::INVALID_ENUM);
}

TEST_CASE("matrix stacks raise overflow and underflow and keep their matrices", "[state]") {
  Context c;
  c.Translatef(1, 0, 0);
  for (int depth = 1; depth < 32; ++depth) c.PushMatrix();
  CHECK(c.GetError() == gl::NO_ERROR);
  CHECK(get1(c, gl::MODELVIEW_STACK_DEPTH) == 32);
  const Snapshot full(c);
  c.PushMatrix();
  CHECK(c.GetError() == gl::STACK_OVERFLOW);
  CHECK(Snapshot(c) == full);
  for (int i = 0; i < 31; ++i) c.PopMatrix();
  CHECK(c.GetError() == gl::NO_ERROR);
  c.PopMatrix();
  CHECK(c.GetError() == gl::STACK_UNDERFLOW);
  CHECK(c.modelview() == glm::translate(glm::mat4(1), glm::vec3(1, 0, 0)));
  c.MatrixMode(gl::PROJECTION);
  c.PopMatrix();
  CHECK(c.GetError() == gl::STACK_UNDERFLOW);
  c.MatrixMode(gl::TEXTURE);
  for (int i = 1; i < 10; ++i) c.PushMatrix();
  CHECK(c.GetError() == gl::NO_ERROR);
  c.PushMatrix();
  CHECK(c.GetError() == gl::STACK_OVERFLOW);
}

TEST_CASE("glFrustum and glOrtho reject degenerate volumes", "[state]") {
  check_rejected([](Context& c) { c.Frustum(-1, 1, -1, 1, 0, 10); }, gl::INVALID_VALUE);
  check_rejected([](Context& c) { c.Frustum(-1, 1, -1, 1, 1, -10); }, gl::INVALID_VALUE);
  check_rejected([](Context& c) { c.Frustum(1, 1, -1, 1, 1, 10); }, gl::INVALID_VALUE);
  check_rejected([](Context& c) { c.Frustum(-1, 1, -1, 1, 2, 2); }, gl::INVALID_VALUE);
  check_rejected([](Context& c) { c.Ortho(-1, 1, 2, 2, 1, 10); }, gl::INVALID_VALUE);
  check_rejected([](Context& c) { c.Ortho(-1, 1, -1, 1, 3, 3); }, gl::INVALID_VALUE);
  check_accepted([](Context& c) { c.Ortho(-1, 1, -1, 1, -1, 1); });
}

TEST_CASE("state calls between glBegin and glEnd are GL_INVALID_OPERATION; glMaterial is allowed", "[state]") {
  const float v[4] = {0.5f, 0.5f, 0.5f, 1};
  const std::vector<std::function<void(Context&)>> forbidden = {
      [](Context& c) { c.Enable(gl::LIGHT2); },
      [&](Context& c) { c.Lightfv(gl::LIGHT1, gl::DIFFUSE, v); },
      [&](Context& c) { c.LightModelfv(gl::LIGHT_MODEL_AMBIENT, v); },
      [](Context& c) { c.ColorMaterial(gl::FRONT, gl::DIFFUSE); },
      [](Context& c) { c.ShadeModel(gl::FLAT); },
      [](Context& c) { c.FrontFace(gl::CW); },
      [](Context& c) { c.Translatef(1, 1, 1); },
      [](Context& c) { c.PushMatrix(); },
      [](Context& c) { c.LoadIdentity(); },
      [](Context& c) { c.Begin(gl::TRIANGLES); },
  };
  for (const auto& call : forbidden)
    check_rejected([&](Context& c) { c.Begin(gl::POINTS); call(c); c.End(); }, gl::INVALID_OPERATION);
  check_rejected([](Context& c) { c.End(); }, gl::INVALID_OPERATION);

  Context c;
  c.Begin(gl::TRIANGLES);
  c.Materialfv(gl::FRONT, gl::DIFFUSE, v);
  c.Normal3f(1, 0, 0);
  c.End();
  CHECK(c.GetError() == gl::NO_ERROR);
  CHECK(c.state().front.diffuse == glm::make_vec4(v));
}

TEST_CASE("glGetError keeps the first error until it is read", "[state]") {
  Context c;
  c.Lightf(gl::LIGHT0, gl::SPOT_CUTOFF, 100.0f);
  c.Enable(gl::AMBIENT);
  CHECK(c.GetError() == gl::INVALID_VALUE);
  CHECK(c.GetError() == gl::NO_ERROR);
}

TEST_CASE("light position and spot direction are transformed by the modelview current at glLight time", "[state]") {
  Context c;
  c.Translatef(1, 2, 3);
  c.Rotatef(90, 0, 0, 1);
  const float p[4] = {1, 0, 0, 1}, d[4] = {1, 0, 0, 0}, dir_light[4] = {1, 0, 0, 0};
  c.Lightfv(gl::LIGHT0, gl::POSITION, p);
  c.Lightfv(gl::LIGHT0, gl::SPOT_DIRECTION, d);
  c.Lightfv(gl::LIGHT1, gl::POSITION, dir_light);
  c.LoadIdentity();  // later changes do not move the light
  const glm::vec4 pos = light4(c, gl::LIGHT0, gl::POSITION);
  CHECK(pos.x == Approx(1.0f));
  CHECK(pos.y == Approx(3.0f));
  CHECK(pos.z == Approx(3.0f));
  CHECK(pos.w == 1.0f);
  glm::vec4 dir(0);
  c.GetLightfv(gl::LIGHT0, gl::SPOT_DIRECTION, glm::value_ptr(dir));
  CHECK(dir.x == Approx(0.0f).margin(1e-6));  // rotated, not translated
  CHECK(dir.y == Approx(1.0f));
  const glm::vec4 l1 = light4(c, gl::LIGHT1, gl::POSITION);  // w = 0: the translation drops out
  CHECK(l1.x == Approx(0.0f).margin(1e-6));
  CHECK(l1.y == Approx(1.0f));
  CHECK(l1.w == 0.0f);
}

TEST_CASE("GL_COLOR_MATERIAL tracks the current colour and owns the tracked parameters", "[state]") {
  Context c;
  c.Color4f(0.1f, 0.2f, 0.3f, 0.4f);
  c.ColorMaterial(gl::BACK, gl::SPECULAR);
  CHECK(c.state().back.specular == glm::vec4(0, 0, 0, 1));  // not enabled yet
  c.Enable(gl::COLOR_MATERIAL);  // applies the current colour at once
  CHECK(c.state().back.specular == glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  CHECK(c.state().front.specular == glm::vec4(0, 0, 0, 1));
  c.Color4f(1, 0, 0, 1);
  CHECK(c.state().back.specular == glm::vec4(1, 0, 0, 1));
  const float green[4] = {0, 1, 0, 1};
  c.Materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, green);  // tracked on the back: Mesa ignores it there
  CHECK(c.state().back.specular == glm::vec4(1, 0, 0, 1));
  CHECK(c.state().front.specular == glm::vec4(0, 1, 0, 1));
  c.ColorMaterial(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE);
  CHECK(c.state().front.ambient == glm::vec4(1, 0, 0, 1));
  CHECK(c.state().back.diffuse == glm::vec4(1, 0, 0, 1));
  c.Disable(gl::COLOR_MATERIAL);  // the material keeps the last tracked colour
  c.Color4f(0, 0, 1, 1);
  CHECK(c.state().front.diffuse == glm::vec4(1, 0, 0, 1));
  CHECK(c.GetError() == gl::NO_ERROR);
}

TEST_CASE("integer forms map colours by GL 2.1 table 2.9 and convert the rest directly", "[state]") {
  Context c;
  const GLint color[4] = {2147483647, 0, -2147483647 - 1, 2147483647};
  c.Lightiv(gl::LIGHT1, gl::AMBIENT, color);
  const glm::vec4 a = light4(c, gl::LIGHT1, gl::AMBIENT);
  CHECK(a.x == 1.0f);
  CHECK(a.y == Approx(0.0f).margin(1e-9));
  CHECK(a.z == -1.0f);
  const GLint pos[4] = {2, 3, 4, 1};
  c.Lightiv(gl::LIGHT1, gl::POSITION, pos);
  CHECK(light4(c, gl::LIGHT1, gl::POSITION) == glm::vec4(2, 3, 4, 1));
  c.Lighti(gl::LIGHT1, gl::SPOT_EXPONENT, 7);
  CHECK(light1(c, gl::LIGHT1, gl::SPOT_EXPONENT) == 7.0f);
  GLint back[4];
  c.GetLightiv(gl::LIGHT1, gl::AMBIENT, back);
  CHECK(back[0] == 2147483647);
  CHECK(back[2] == -2147483647 - 1);
  c.Materiali(gl::FRONT, gl::SHININESS, 64);
  CHECK(c.state().front.shininess == 64.0f);
  CHECK(c.GetError() == gl::NO_ERROR);
}

TEST_CASE("NaN parameters pass GL's range checks as they do in Mesa", "[state]") {
  // GL 2.1 gives no rule for NaN; Mesa's comparisons let it through, and so do ours.
  check_accepted([](Context& c) { c.Lightf(gl::LIGHT1, gl::SPOT_EXPONENT, kNaN); });
  check_accepted([](Context& c) { c.Materialf(gl::FRONT, gl::SHININESS, kNaN); });
}

TEST_CASE("integer queries of NaN or huge values saturate instead of converting undefinedly", "[state]") {
  Context c;
  c.Color4f(kNaN, 1e30f, -1e30f, 0.5f);
  GLint color[4];
  c.GetIntegerv(gl::CURRENT_COLOR, color);
  CHECK(color[0] == 0);
  CHECK(color[1] == 2147483647);
  CHECK(color[2] == -2147483647 - 1);
  c.Normal3f(kNaN, 3e9f, -3e9f);
  GLint normal[3];
  c.GetIntegerv(gl::CURRENT_NORMAL, normal);
  CHECK(normal[0] == 0);
  CHECK(normal[1] == 2147483647);
  CHECK(normal[2] == -2147483647 - 1);
  CHECK(c.GetError() == gl::NO_ERROR);
}

TEST_CASE("enum names round-trip, GL_LIGHTi for any i", "[state]") {
  CHECK(enum_from_name("GL_LIGHT0") == gl::LIGHT0);
  CHECK(enum_from_name("GL_LIGHT15") == gl::LIGHT0 + 15);
  CHECK_FALSE(enum_from_name("GL_LIGHT"));
  CHECK_FALSE(enum_from_name("GL_LIGHTx"));
  CHECK_FALSE(enum_from_name("GL_NOT_A_THING"));
  CHECK(enum_name(gl::INVALID_VALUE) == "GL_INVALID_VALUE");
  CHECK(enum_name(gl::LIGHT0 + 3) == "GL_LIGHT3");
  CHECK(enum_name(0x1234) == "0x1234");
}
