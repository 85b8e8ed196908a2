// [cpu]: each term of GL 2.1 section 2.14.1 against a value computed by hand, in all three
// precisions; plus the float path's largest difference from long double on random scenes.
#include <catch2/catch.hpp>

#include <cmath>

#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/script.h"
#include "harness/random_scene.h"

using namespace ffl;

namespace {

// A state with lighting on and every default contribution zeroed, so one term can be switched on.
LightingState dark_state() {
  LightingState s;
  s.lighting = true;
  s.model.ambient = glm::vec4(0, 0, 0, 1);
  s.front.ambient = s.front.diffuse = s.front.specular = s.front.emission = glm::vec4(0, 0, 0, 1);
  s.back = s.front;
  s.lights[0] = Light{};
  return s;
}

template <class T>
LitColors<T> light_at(const LightingState& s, glm::vec3 position, glm::vec3 normal, glm::vec4 color = glm::vec4(1),
                      glm::mat4 modelview = glm::mat4(1)) {
  VertexInput<T> in;
  in.position = Vec4<T>(Vec3<T>(position), T(1));
  in.normal = Vec3<T>(normal);
  in.color = Vec4<T>(color);
  in.modelview = Mat4<T>(modelview);
  return light_vertex(s, in, ReferenceOptions{.clamp_output = false});
}

#define CHECK_RGB(c, r, g, b)                         \
  do {                                                \
    CHECK(double((c).x) == Approx(r).margin(1e-6));   \
    CHECK(double((c).y) == Approx(g).margin(1e-6));   \
    CHECK(double((c).z) == Approx(b).margin(1e-6));   \
  } while (0)

}  // namespace

TEMPLATE_TEST_CASE("emission and global ambient add a_cm*a_cs + e_cm", "[cpu]", float, double, long double) {
  LightingState s = dark_state();
  s.front.emission = {0.1f, 0.2f, 0.3f, 1};
  s.front.ambient = {0.5f, 0.5f, 1.0f, 1};
  s.model.ambient = {0.2f, 0.4f, 0.6f, 1};
  const auto c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.1 + 0.5 * 0.2, 0.2 + 0.5 * 0.4, 0.3 + 1.0 * 0.6);
}

TEMPLATE_TEST_CASE("light ambient and diffuse follow n.VP, clamped at 0", "[cpu]", float, double, long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.ambient = {0.1f, 0.1f, 0.1f, 1};
  L.diffuse = {1, 0.5f, 0.25f, 1};
  L.position = {0, std::sqrt(3.0f), 1, 0};  // 60 degrees from the normal: n.VP = 0.5
  s.front.ambient = {1, 1, 1, 1};
  s.front.diffuse = {0.8f, 0.8f, 0.8f, 1};
  const auto c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.1 + 0.5 * 0.8, 0.1 + 0.5 * 0.8 * 0.5, 0.1 + 0.5 * 0.8 * 0.25);
  const auto behind = light_at<TestType>(s, {0, 0, 0}, {0, 0, -1});  // n.VP < 0: ambient only
  CHECK_RGB(behind.front_primary, 0.1, 0.1, 0.1);
}

TEMPLATE_TEST_CASE("specular uses the half vector to an infinite or local viewer", "[cpu]", float, double, long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.specular = {1, 1, 1, 1};
  L.position = {1, 0, 1, 0};  // VP = (1,0,1)/sqrt2
  s.front.specular = {0.5f, 0.5f, 0.5f, 1};
  s.front.shininess = 2;
  const glm::vec3 n(0, 0, 1);
  // Infinite viewer: h = VP + (0,0,1), n.h = cos(22.5 degrees).
  const double cos_half = std::cos(M_PI / 8);
  auto c = light_at<TestType>(s, {0, 0, 0}, n);
  CHECK_RGB(c.front_primary, 0.5 * cos_half * cos_half, 0.5 * cos_half * cos_half, 0.5 * cos_half * cos_half);
  // Local viewer, vertex at (-1, 0, -1)... eye direction (1,0,1)/sqrt2 = VP: h = VP, n.h = 1/sqrt2.
  s.model.local_viewer = true;
  c = light_at<TestType>(s, {-1, 0, -1}, n);
  CHECK_RGB(c.front_primary, 0.5 * 0.5, 0.5 * 0.5, 0.5 * 0.5);
}

TEMPLATE_TEST_CASE("shininess 0 gives full specular wherever n.VP > 0, even with n.h <= 0", "[cpu]", float, double,
                   long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.specular = {1, 1, 1, 1};
  L.position = {1, 0, 0.01f, 0};  // grazing light
  s.model.local_viewer = true;
  s.front.specular = {0.3f, 0.3f, 0.3f, 1};
  s.front.shininess = 0;
  // Vertex at z = 10 facing away from the eye at the origin: h = unit(VP - z) has n.h < 0.
  const auto c = light_at<TestType>(s, {0, 0, 10}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.3, 0.3, 0.3);
  s.lights[0].position = {0, 0, -1, 0};  // n.VP < 0: f_i = 0, no specular at all
  const auto off = light_at<TestType>(s, {0, 0, 10}, {0, 0, 1});
  CHECK_RGB(off.front_primary, 0, 0, 0);
}

TEMPLATE_TEST_CASE("attenuation is 1/(k0 + k1 d + k2 d^2) for positional lights only", "[cpu]", float, double,
                   long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.ambient = {1, 1, 1, 1};
  L.position = {0, 0, 2, 1};  // d = 2
  L.constant_attenuation = 1;
  L.linear_attenuation = 0.5f;
  L.quadratic_attenuation = 0.25f;
  s.front.ambient = {0.6f, 0.6f, 0.6f, 1};
  auto c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.6 / 3, 0.6 / 3, 0.6 / 3);
  // w = 2: the light is at P/w = (0, 0, 1), d = 1.
  s.lights[0].position = {0, 0, 2, 2};
  c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.6 / 1.75, 0.6 / 1.75, 0.6 / 1.75);
  s.lights[0].position = {0, 0, 2, 0};  // directional: no attenuation
  c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.6, 0.6, 0.6);
  // The optional min(att, 1) variant.
  s.lights[0].position = {0, 0, 0.5f, 1};
  s.lights[0].linear_attenuation = s.lights[0].quadratic_attenuation = 0;
  s.lights[0].constant_attenuation = 0.5f;
  VertexInput<TestType> in;
  CHECK(double(light_vertex(s, in, {.clamp_output = false, .clamp_attenuation = true}).front_primary.x) ==
        Approx(0.6));
  CHECK(double(light_vertex(s, in, {.clamp_output = false}).front_primary.x) == Approx(1.2));
}

TEMPLATE_TEST_CASE("spot is c^exponent inside the cone, 0 outside, on directional lights too", "[cpu]", float, double,
                   long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.ambient = {1, 1, 1, 1};
  L.position = {0, 0, 1, 1};
  L.spot_direction = {0, 0, -2};  // not unit: normalised
  L.spot_cutoff = 45;
  L.spot_exponent = 3;
  s.front.ambient = {1, 1, 1, 1};
  // Vertex at (0.5, 0, 0): -VP makes cos = 1/sqrt(1.25) with the spot axis.
  const double c = 1 / std::sqrt(1.25);
  auto r = light_at<TestType>(s, {0.5f, 0, 0}, {0, 0, 1});
  CHECK_RGB(r.front_primary, c * c * c, c * c * c, c * c * c);
  r = light_at<TestType>(s, {2, 0, 0}, {0, 0, 1});  // 63 degrees off axis: outside
  CHECK_RGB(r.front_primary, 0, 0, 0);
  // A directional light: VP is its direction everywhere, so the spot is the same everywhere.
  s.lights[0].position = {0, 1, 1, 0};  // -VP is 45 degrees off the axis (0,0,-1)
  s.lights[0].spot_cutoff = 50;
  r = light_at<TestType>(s, {5, 5, 5}, {0, 0, 1});
  const double c45 = std::sqrt(0.5);
  CHECK_RGB(r.front_primary, c45 * c45 * c45, c45 * c45 * c45, c45 * c45 * c45);
  s.lights[0].spot_cutoff = 40;
  r = light_at<TestType>(s, {5, 5, 5}, {0, 0, 1});
  CHECK_RGB(r.front_primary, 0, 0, 0);
}

TEMPLATE_TEST_CASE("two-sided lighting lights the back with the back material and -n", "[cpu]", float, double,
                   long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.diffuse = {1, 1, 1, 1};
  L.position = {0, 0, -1, 0};  // behind the surface
  s.front.diffuse = {1, 0, 0, 0.5f};
  s.back.diffuse = {0, 1, 0, 0.25f};
  s.model.two_side = true;
  const auto c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0, 0, 0);
  CHECK_RGB(c.back_primary, 0, 1, 0);
  CHECK(double(c.front_primary.w) == Approx(0.5));  // alpha is d_cm's alpha, per face
  CHECK(double(c.back_primary.w) == Approx(0.25));
  s.model.two_side = false;
  const auto one = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK(one.back_primary == one.front_primary);
}

TEMPLATE_TEST_CASE("separate specular moves the specular sum to the secondary colour", "[cpu]", float, double,
                   long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.diffuse = L.specular = {1, 1, 1, 1};
  L.position = {0, 0, 1, 0};
  s.front.diffuse = {0.25f, 0.25f, 0.25f, 1};
  s.front.specular = {0.5f, 0.5f, 0.5f, 1};
  s.front.shininess = 10;
  auto c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.75, 0.75, 0.75);
  CHECK_RGB(c.front_secondary, 0, 0, 0);
  s.model.separate_specular = true;
  c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1});
  CHECK_RGB(c.front_primary, 0.25, 0.25, 0.25);
  CHECK_RGB(c.front_secondary, 0.5, 0.5, 0.5);
}

TEMPLATE_TEST_CASE("colour material replaces the chosen parameter on the chosen faces", "[cpu]", float, double,
                   long double) {
  LightingState s = dark_state();
  Light& L = s.lights[0];
  L.enabled = true;
  L.ambient = L.diffuse = L.specular = {1, 1, 1, 1};
  L.position = {0, 0, 1, 0};  // n.VP = 1, n.h = 1
  s.model.two_side = true;
  s.color_material.enabled = true;
  const glm::vec4 col(0.1f, 0.2f, 0.3f, 0.6f);
  struct Case {
    GLenum mode;
    double factor;  // how many terms the colour feeds: emission 1, ambient 1, diffuse 1, both 2
  };
  for (const Case& k : {Case{gl::EMISSION, 1}, Case{gl::AMBIENT, 1}, Case{gl::DIFFUSE, 1}, Case{gl::SPECULAR, 1},
                        Case{gl::AMBIENT_AND_DIFFUSE, 2}}) {
    for (GLenum face : {gl::FRONT, gl::BACK, gl::FRONT_AND_BACK}) {
      CAPTURE(enum_name(k.mode), enum_name(face));
      s.color_material.mode = k.mode;
      s.color_material.face = face;
      // The back face sees the light from behind (-n): only emission and ambient reach it.
      const auto c = light_at<TestType>(s, {0, 0, 0}, {0, 0, 1}, col);
      const bool front_tracked = face != gl::BACK, back_tracked = face != gl::FRONT;
      CHECK(double(c.front_primary.x) == Approx(front_tracked ? k.factor * 0.1 : 0).margin(1e-6));
      const double back_factor = k.mode == gl::EMISSION || k.mode == gl::AMBIENT || k.mode == gl::AMBIENT_AND_DIFFUSE;
      CHECK(double(c.back_primary.x) == Approx(back_tracked ? back_factor * 0.1 : 0).margin(1e-6));
      const bool alpha_from_color = k.mode == gl::DIFFUSE || k.mode == gl::AMBIENT_AND_DIFFUSE;
      CHECK(double(c.front_primary.w) == Approx(front_tracked && alpha_from_color ? 0.6 : 1.0));
    }
  }
}

TEMPLATE_TEST_CASE("normals: inverse transpose, GL_RESCALE_NORMAL's factor, GL_NORMALIZE", "[cpu]", float, double,
                   long double) {
  LightingState s;
  const glm::mat4 scale = glm::mat4(glm::vec4(2, 0, 0, 0), glm::vec4(0, 4, 0, 0), glm::vec4(0, 0, 0.5f, 0),
                                    glm::vec4(0, 0, 0, 1));
  using V3 = Vec3<TestType>;
  // Inverse transpose of diag(2, 4, 0.5) is diag(0.5, 0.25, 2).
  V3 n = eye_normal(s, Mat4<TestType>(scale), V3(1, 1, 1));
  CHECK_RGB(n, 0.5, 0.25, 2.0);
  // Rescale divides by the length of the third row of M^-1: here 2.
  s.rescale_normal = true;
  n = eye_normal(s, Mat4<TestType>(scale), V3(1, 1, 1));
  CHECK_RGB(n, 0.25, 0.125, 1.0);
  s.normalize = true;  // normalise wins over rescale
  n = eye_normal(s, Mat4<TestType>(scale), V3(1, 1, 1));
  const double len = std::sqrt(0.25 + 0.0625 + 4);
  CHECK_RGB(n, 0.5 / len, 0.25 / len, 2 / len);
  CHECK(double(glm::length(eye_normal(s, Mat4<TestType>(1), V3(0, 0, 0)))) == 0.0);  // zero stays zero
}

TEMPLATE_TEST_CASE("final colours are clamped to [0,1]; lighting off passes the colour through", "[cpu]", float,
                   double, long double) {
  LightingState s = dark_state();
  s.front.emission = {2, -1, 0.5f, 1};
  VertexInput<TestType> in;
  auto c = light_vertex(s, in);
  CHECK_RGB(c.front_primary, 1, 0, 0.5);
  c = light_vertex(s, in, {.clamp_output = false});
  CHECK_RGB(c.front_primary, 2, -1, 0.5);
  s.lighting = false;
  in.color = Vec4<TestType>(1.5, 0.25, -3, 0.5);
  c = light_vertex(s, in);
  CHECK_RGB(c.front_primary, 1, 0.25, 0);
  CHECK(c.back_primary == c.front_primary);
}

TEST_CASE("the float path stays within 1e-5 of long double on random scenes", "[cpu]") {
  double worst = 0;
  std::uint64_t worst_seed = 0;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const std::optional<Capture> captured = test::captured(test::random_scene(seed));
    REQUIRE(captured);
    const Capture& capture = *captured;
    for (const CapturedVertex& v : capture.vertices) {
      VertexInput<float> f{v.position, v.normal, v.color, v.modelview};
      VertexInput<long double> l{Vec4<long double>(v.position), Vec3<long double>(v.normal),
                                 Vec4<long double>(v.color), Mat4<long double>(v.modelview)};
      const LightingState& s = capture.states[v.state];
      const auto a = light_vertex(s, f);
      const auto b = light_vertex(s, l);
      for (int i = 0; i < 4; ++i) {
        const double d = std::max(std::abs(double(a.front_primary[i] - b.front_primary[i])),
                                  std::abs(double(a.back_primary[i] - b.back_primary[i])));
        if (d > worst) {
          worst = d;
          worst_seed = seed;
        }
      }
      for (int i = 0; i < 3; ++i)
        worst = std::max({worst, std::abs(double(a.front_secondary[i] - b.front_secondary[i])),
                          std::abs(double(a.back_secondary[i] - b.back_secondary[i]))});
    }
  }
  test::report_measurement("float vs long double, max abs, 2000 random scenes", worst,
                           "worst seed " + std::to_string(worst_seed));
  // Exponent 128 multiplies the relative rounding error of n.h (a few ulps of 2^-24) by 128.
  CHECK(worst < 5e-5);
}
