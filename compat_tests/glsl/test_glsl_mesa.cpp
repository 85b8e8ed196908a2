// [glsl][mesa]: the generated shaders drawn on llvmpipe against Mesa's fixed function.
//  - per-vertex images, pixel by pixel, within one 8-bit level (float read-back);
//  - per-vertex shader outputs (transform feedback) against OSMesa's feedback colours, 1e-4;
//  - per-fragment: the fragment shader's colour against the CPU reference evaluated on the
//    interpolated inputs that the shader itself saw (debug passes), 1e-5;
//  - per-fragment against per-vertex, both measured against a 16x finer per-vertex mesh.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/display_lists.h"
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "harness/random_scene.h"
#include "render/osmesa_reference.h"
#include "render/render.h"
#include "render/shade.h"

using namespace ffl;

namespace {

constexpr double kOneLevel = 1.0 / 255;

struct Scene {
  std::string name;
  Script script;
};

// Every bundled image scene (those that draw surfaces) and seeded random states on a sphere.
std::vector<Scene> image_scenes(int random_count) {
  std::vector<Scene> scenes;
  for (const char* name : {"directional_sphere", "spot_attenuation", "teapot_scaled", "two_sided_torus",
                           "color_material_spheres", "eight_spots"}) {
    const ParseResult p = load_script(std::string(FFL_SOURCE_DIR "/samples/scripts/") + name + ".glc");
    REQUIRE_FALSE(p.error);
    scenes.push_back({name, p.script});
  }
  test::RandomSceneOptions options;
  options.sphere = true;
  options.avoid_mesa_departures = true;
  for (int seed = 1; seed <= random_count; ++seed) {
    const std::string name = "random seed " + std::to_string(seed);
    const ParseResult p = parse_script(test::random_scene(static_cast<std::uint64_t>(seed), options), name);
    REQUIRE_FALSE(p.error);
    scenes.push_back({name, p.script});
  }
  return scenes;
}

struct Path {
  const char* name;
  GlslRenderOptions options;
};

std::vector<Path> per_vertex_paths() {
  GlslRenderOptions o120, o330, egl, uber;
  o330.dialect = GlslDialect::Glsl330;
  egl.context = GlslContext::EglCore;
  egl.dialect = GlslDialect::Glsl330;
  uber.uber = true;
  return {{"OSMesa GLSL 1.20", o120}, {"OSMesa GLSL 3.30", o330}, {"EGL core GLSL 3.30", egl}, {"OSMesa GLSL 1.20 uber", uber}};
}

// The script drawn per vertex by each of ffl's paths: the CPU lighting and the GLSL in OSMesa
// (1.20, 3.30) and in an EGL core context, size x size.
std::vector<std::pair<std::string, RenderResult>> per_vertex_images(const Script& script, int size) {
  GlslRenderOptions o120, o330, egl;
  o330.dialect = egl.dialect = GlslDialect::Glsl330;
  egl.context = GlslContext::EglCore;
  std::vector<std::pair<std::string, RenderResult>> out;
  out.emplace_back("CPU", render_cpu(script, size, size));
  for (auto [name, o] : {std::pair{"OSMesa GLSL 1.20", o120}, std::pair{"OSMesa GLSL 3.30", o330},
                         std::pair{"EGL core GLSL 3.30", egl}}) {
    o.width = o.height = size;
    out.emplace_back(name, render_glsl(script, o));
  }
  return out;
}

// Every path's image of the script within one level of `reference` at every pixel, covering the
// same pixels (more than `min_pixels`); with `no_warnings`, drawn without a note.
void check_every_path(const Image& reference, const Script& script, int size, std::size_t min_pixels,
                      const std::string& label, bool no_warnings) {
  for (const auto& [name, ours] : per_vertex_images(script, size)) {
    INFO(name);
    REQUIRE_FALSE(ours.error);
    if (no_warnings) CHECK(ours.warnings.empty());
    const ImageDiff d = diff_images(reference, ours.image);
    CHECK(d.pixels > min_pixels);
    CHECK(d.pixels_over_1_level == 0);
    CHECK(d.coverage_mismatch == 0);
    test::report_measurement(label + " image vs OSMesa, " + name + ", max abs", d.max_abs,
                             std::to_string(d.pixels) + " pixels");
  }
}

}  // namespace

TEST_CASE("per-vertex GLSL images match OSMesa's fixed function within one 8-bit level", "[glsl][mesa]") {
  const std::vector<Scene> scenes = image_scenes(24);
  for (const Path& path : per_vertex_paths()) {
    double worst = 0;
    size_t pixels = 0, mismatched_coverage = 0;
    for (const Scene& scene : scenes) {
      const RenderResult reference = render_fixed_function(scene.script, 128, 128);
      const RenderResult ours = render_glsl(scene.script, [&] { GlslRenderOptions o = path.options; o.width = o.height = 128; return o; }());
      REQUIRE_FALSE(reference.error);
      INFO(path.name << ", " << scene.name << (ours.error ? ": " + ours.error->format() : ""));
      REQUIRE_FALSE(ours.error);
      const ImageDiff d = diff_images(reference.image, ours.image);
      CHECK(d.pixels > 500);  // the scene drew something
      CHECK(d.pixels_over_1_level == 0);
      CHECK(d.coverage_mismatch == 0);
      worst = std::max(worst, d.max_abs);
      pixels += d.pixels;
      mismatched_coverage += d.coverage_mismatch;
    }
    test::report_measurement(std::string("GLSL per-vertex images vs OSMesa, ") + path.name + ", max abs", worst,
                             std::to_string(scenes.size()) + " scenes, " + std::to_string(pixels) + " pixels");
  }
}

TEST_CASE("per-vertex shader outputs match OSMesa's feedback colours within 1e-4", "[glsl][mesa]") {
  std::vector<Scene> scenes = image_scenes(24);
  // Every bundled script, points and quads included.
  for (const auto& entry : std::filesystem::directory_iterator(FFL_SOURCE_DIR "/samples/scripts")) {
    if (entry.path().extension() != ".glc") continue;
    const ParseResult p = load_script(entry.path().string());
    REQUIRE_FALSE(p.error);
    scenes.push_back({entry.path().filename().string(), p.script});
  }
  for (const Path& path : per_vertex_paths()) {
    double worst = 0;
    size_t vertices = 0;
    for (const Scene& scene : scenes) {
      const ShadeRun ours = shade_glsl(scene.script, path.options);
      const ShadeRun mesa = shade_osmesa(scene.script);
      INFO(path.name << ", " << scene.name << (ours.error ? ": " + ours.error->format() : ""));
      REQUIRE_FALSE(ours.error);
      // Evaluated vertices are out of feedback's reach; the [eval] image test compares them.
      if (mesa.error && mesa.error->message.find("drawn inside GL") != std::string::npos) continue;
      REQUIRE(ours.rows.size() == mesa.rows.size());
      const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
      CAPTURE(d.worst_row);
      CHECK(d.max_primary <= 1e-4);
      worst = std::max(worst, d.max_primary);
      vertices += ours.rows.size();
    }
    test::report_measurement(std::string("GLSL per-vertex outputs (transform feedback) vs OSMesa feedback, ") + path.name +
                                 ", max abs", worst, std::to_string(vertices) + " vertices");
  }
}

// OSMesa's feedback has no secondary colours, so the test above cannot see them. Here all four
// of the shader's outputs go against the long double reference, on random states (half of them
// two-sided, where the specialised program lights both faces in one function and the uber one
// calls a function per face).
TEST_CASE("per-vertex shader outputs, both faces and both colours, match the long double reference within 1e-5", "[glsl]") {
  constexpr double kTolerance = 1e-5;
  test::RandomSceneOptions options;
  options.max_lights = 8;
  GlslRenderOptions specialised, uber;
  uber.uber = true;
  for (const auto& [name, path] : {std::pair{"specialised", specialised}, std::pair{"uber", uber}}) {
    double worst_primary = 0, worst_secondary = 0;
    int two_sided = 0;
    for (int seed = 1; seed <= 120; ++seed) {
      const std::string text = test::random_scene(static_cast<std::uint64_t>(seed), options);
      two_sided += text.find("GL_LIGHT_MODEL_TWO_SIDE, 1") != std::string::npos;
      const ParseResult p = parse_script(text, "random seed " + std::to_string(seed));
      REQUIRE_FALSE(p.error);
      const ShadeRun ours = shade_glsl(p.script, path);
      const ShadeRun reference = shade_ffl(p.script, Precision::LongDouble);
      INFO(name << ", seed " << seed << (ours.error ? ": " + ours.error->format() : ""));
      REQUIRE_FALSE(ours.error);
      REQUIRE(ours.rows.size() == reference.rows.size());
      const ShadeDiff d = diff_rows(ours.rows, reference.rows);
      CAPTURE(d.worst_row);
      CHECK(d.max_primary <= kTolerance);
      CHECK(d.max_secondary <= kTolerance);
      worst_primary = std::max(worst_primary, d.max_primary);
      worst_secondary = std::max(worst_secondary, d.max_secondary);
    }
    CHECK(two_sided > 30);
    test::report_measurement(std::string("GLSL per-vertex outputs vs long double, ") + name + ", max abs primary",
                             worst_primary, "120 random states, front and back");
    test::report_measurement(std::string("GLSL per-vertex outputs vs long double, ") + name + ", max abs secondary",
                             worst_secondary, "120 random states, front and back");
  }
}

TEST_CASE("per-fragment colours match the CPU reference on the interpolated inputs within 1e-5", "[glsl]") {
  double worst = 0;
  size_t pixels = 0;
  for (const Scene& scene : image_scenes(16)) {
    // The reference needs one state for the whole image.
    Context ctx;
    Capture capture;
    CaptureListener listener(capture);
    ctx.set_vertex_listener(&listener);
    REQUIRE_FALSE(replay(scene.script, ctx).error);
    if (capture.states.size() != 1) continue;
    const LightingState& state = capture.states[0];

    for (bool uber : {false, true}) {
      GlslRenderOptions o;
      o.width = o.height = 96;
      o.mode = LightingMode::PerFragment;
      o.uber = uber;
      auto pass = [&](DebugOutput debug) {
        o.debug = debug;
        const RenderResult r = render_glsl(scene.script, o);
        REQUIRE_FALSE(r.error);
        return r.image;
      };
      const Image color = pass(DebugOutput::None), eye = pass(DebugOutput::EyePosition),
                  normal = pass(DebugOutput::EyeNormal), vertex_color = pass(DebugOutput::Color);
      double scene_worst = 0;
      for (size_t i = 0; i < color.rgba.size(); i += 4) {
        if (eye.rgba[i + 3] == 0) continue;  // not covered
        VertexInput<float> in;
        in.position = {eye.rgba[i], eye.rgba[i + 1], eye.rgba[i + 2], 1};
        in.normal = {normal.rgba[i], normal.rgba[i + 1], normal.rgba[i + 2]};
        in.color = {vertex_color.rgba[i], vertex_color.rgba[i + 1], vertex_color.rgba[i + 2], vertex_color.rgba[i + 3]};
        in.modelview = glm::mat4(1.0f);  // the inputs are in eye space already
        const LitColors<float> c = light_vertex(state, in);
        const bool front = normal.rgba[i + 3] == 1.0f;
        const glm::vec4 primary = front ? c.front_primary : c.back_primary;
        const glm::vec3 secondary = front ? c.front_secondary : c.back_secondary;
        const glm::vec4 expected = glm::clamp(glm::vec4(glm::vec3(primary) + secondary, primary.a), 0.0f, 1.0f);
        for (int k = 0; k < 4; ++k) scene_worst = std::max(scene_worst, double(std::abs(expected[k] - color.rgba[i + k])));
        ++pixels;
      }
      INFO(scene.name << (uber ? " (uber)" : ""));
      CHECK(scene_worst <= 1e-5);
      worst = std::max(worst, scene_worst);
    }
  }
  CHECK(pixels > 10000);
  test::report_measurement("GLSL per-fragment vs CPU reference on the same inputs, max abs", worst,
                           std::to_string(pixels) + " pixels");
}

namespace {

std::string sphere_script(const std::string& light, int slices) {
  return "glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(30, 1, 1, 20);\n"
         "glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -5);\n"
         "glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);\n" + light +
         "glMaterialfv(GL_FRONT, GL_SPECULAR, {0.8, 0.8, 0.8, 1}); glMaterialf(GL_FRONT, GL_SHININESS, 50);\n"
         "glutSolidSphere(1.5, " + std::to_string(slices) + ", " + std::to_string(slices / 2) + ");\n";
}

// RMS of |a - b| (RGB) over the pixels that all three images cover.
double rms(const Image& a, const Image& b, const Image& c) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    if (a.rgba[i + 3] == 0 || b.rgba[i + 3] == 0 || c.rgba[i + 3] == 0) continue;
    for (int k = 0; k < 3; ++k) sum += std::pow(double(a.rgba[i + k]) - double(b.rgba[i + k]), 2);
    n += 3;
  }
  return n ? std::sqrt(sum / n) : INFINITY;
}

}  // namespace

TEST_CASE("per-fragment lighting on an N-segment sphere is closer to a 16x finer mesh than per-vertex", "[glsl][mesa]") {
  const std::pair<const char*, std::string> lights[] = {
      {"directional", "glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 2, 0});\n"},
      {"positional, attenuated", "glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 2, 1}); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3);\n"},
      {"spot (cutoff 25, exponent 10)",
       "glLightfv(GL_LIGHT0, GL_POSITION, {0.3, 0.3, 3, 1}); glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0, -1});\n"
       "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10);\n"}};
  constexpr int kSize = 192;
  for (const auto& [name, light] : lights) {
    for (int n : {8, 16, 32}) {
      auto script = [&](int slices) { return parse_script(sphere_script(light, slices), "sphere.glc").script; };
      const Image fine = render_fixed_function(script(16 * n), kSize, kSize).image;
      const Image per_vertex = render_fixed_function(script(n), kSize, kSize).image;
      GlslRenderOptions o;
      o.width = o.height = kSize;
      o.mode = LightingMode::PerFragment;
      const RenderResult per_fragment = render_glsl(script(n), o);
      REQUIRE_FALSE(per_fragment.error);
      const double pv = rms(fine, per_vertex, per_fragment.image), pf = rms(fine, per_fragment.image, per_vertex);
      INFO(name << ", N = " << n << ": per-vertex RMS " << pv << ", per-fragment RMS " << pf);
      CHECK(pf < pv);
      test::report_measurement(std::string("sphere RMS vs 16N per-vertex, ") + name + ", N = " + std::to_string(n),
                               pf, "per-fragment; per-vertex " + std::to_string(pv));
    }
  }
}

TEST_CASE("Mesa leaves the colour sum unclamped in a float buffer, even with GL_CLAMP_FRAGMENT_COLOR", "[glsl][mesa]") {
  // GL 2.1 section 3.9 clamps primary + secondary to [0, 1]. llvmpipe's fixed-function fragment
  // stage stores the raw sum in a float colour buffer; render_fixed_function clamps on read-back
  // (docs/MESA_DIFFERENCES.md). If Mesa changes, this test says so.
  OsmesaContext context(4, 4);
  REQUIRE(context.ok());
  glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float three[] = {3, 3, 3, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, three);
  glLightfv(GL_LIGHT0, GL_SPECULAR, three);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, three);
  glMaterialfv(GL_FRONT, GL_SPECULAR, three);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, 1);
  glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3);
  glEnd();
  glFinish();
  CHECK(context.pixels()[0] == 2.0f);  // primary 1 (clamped) + secondary 1 (clamped), not clamped again
}

TEST_CASE("GL_FLAT: every primitive type takes its provoking vertex's colour, as Mesa's fixed function", "[glsl][mesa][flat]") {
  const ParseResult parsed = load_script(FFL_SOURCE_DIR "/samples/scripts/flat_shading.glc");
  REQUIRE_FALSE(parsed.error);
  constexpr int kSize = 128;
  const RenderResult reference = render_fixed_function(parsed.script, kSize, kSize);
  REQUIRE_FALSE(reference.error);
  check_every_path(reference.image, parsed.script, kSize, 4000, "GL_FLAT", false);
  // Smooth shading differs, so the comparison above sees the provoking vertex.
  Script smooth = parsed.script;
  std::erase_if(smooth.calls, [](const ScriptCall& c) { return c.name == "glShadeModel"; });
  CHECK(diff_images(reference.image, render_fixed_function(smooth, kSize, kSize).image).pixels_over_1_level > 1000);

  // Per fragment, GLSL 1.20 has no flat varyings: it draws smooth and says so.
  GlslRenderOptions fragment120;
  fragment120.width = fragment120.height = kSize;
  fragment120.mode = LightingMode::PerFragment;
  const RenderResult legacy = render_glsl(parsed.script, fragment120);
  REQUIRE_FALSE(legacy.error);
  CHECK(std::any_of(legacy.warnings.begin(), legacy.warnings.end(),
                    [](const Diagnostic& d) { return d.message.find("GL_FLAT is drawn smooth") != std::string::npos; }));
}

TEST_CASE("glMaterial between glBegin and glEnd: each vertex lit with its own material, on every GLSL path", "[glsl][mesa][flat]") {
  const std::string text = R"(
    glMatrixMode(GL_PROJECTION); glOrtho(-1, 1, -1, 1, -1, 1);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightfv(GL_LIGHT0, GL_POSITION, {0.3, 0.5, 1, 1});
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0.6, 0.6, 0.6, 1}); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glBegin(GL_TRIANGLE_STRIP);
      glMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1}); glNormal3f(-0.3, 0, 1); glVertex2f(-0.9, -0.9);
      glMaterialfv(GL_FRONT, GL_DIFFUSE, {0, 1, 0, 1}); glNormal3f(-0.3, 0.3, 1); glVertex2f(-0.9, 0.9);
      glMaterialfv(GL_FRONT, GL_EMISSION, {0, 0, 0.4, 1}); glNormal3f(0, 0, 1); glVertex2f(0, -0.9);
      glMaterialf(GL_FRONT, GL_SHININESS, 80); glNormal3f(0.2, 0.3, 1); glVertex2f(0, 0.9);
      glMaterialfv(GL_BACK, GL_DIFFUSE, {1, 1, 0, 1}); glNormal3f(0.3, 0, 1); glVertex2f(0.9, -0.9);
      glVertex2f(0.9, 0.9);
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
      glMaterialfv(GL_FRONT, GL_DIFFUSE, {0, 0, 1, 1}); glVertex3f(-0.5, -0.5, 0.5);
      glMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 0, 1, 1}); glVertex3f(0.5, -0.5, 0.5);
      glMaterialfv(GL_FRONT, GL_DIFFUSE, {0, 1, 1, 1}); glVertex3f(0, 0.2, 0.5);
    glEnd();
  )";
  const Script script = parse_script(text, "material_in_begin.glc").script;
  constexpr int kSize = 96;
  const RenderResult reference = render_fixed_function(script, kSize, kSize);
  REQUIRE_FALSE(reference.error);
  GlslRenderOptions o120, o330, egl;
  o330.dialect = egl.dialect = GlslDialect::Glsl330;
  egl.context = GlslContext::EglCore;
  for (auto [name, o] : {std::pair{"OSMesa GLSL 1.20", o120}, {"OSMesa GLSL 3.30", o330}, {"EGL core GLSL 3.30", egl}}) {
    INFO(name);
    o.width = o.height = kSize;
    const RenderResult ours = render_glsl(script, o);
    REQUIRE_FALSE(ours.error);
    for (const Diagnostic& w : ours.warnings) CHECK(w.message.find("first vertex") == std::string::npos);
    const ImageDiff d = diff_images(reference.image, ours.image);
    CHECK(d.pixels > 4000);
    CHECK(d.pixels_over_1_level == 0);
  }
  // The shader's own outputs, vertex by vertex, against Mesa's feedback.
  const ShadeRun glsl = shade_glsl(script, o330), mesa = shade_osmesa(script);
  REQUIRE(glsl.rows.size() == mesa.rows.size());
  CHECK(diff_rows(glsl.rows, mesa.rows).max_primary <= 1e-4);
}

namespace {

// Two strips, one wound each way (so both faces show), two-sided with a local light and a
// specular term; `before_vertex[i]` is issued before vertex i.
std::string material_strips(const std::string& prelude, const std::vector<std::string>& before_vertex) {
  std::string text = R"(
    glMatrixMode(GL_PROJECTION); glOrtho(-1, 1, -1, 1, -1, 1);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightfv(GL_LIGHT0, GL_POSITION, {0.3, 0.5, 1, 1});
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0.6, 0.6, 0.6, 1}); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  )" + prelude;
  const float x[] = {-0.9f, -0.9f, -0.1f, -0.1f};
  const float y[] = {-0.9f, 0.9f, -0.9f, 0.9f};
  for (int strip = 0; strip < 2; ++strip) {
    text += "glBegin(GL_TRIANGLE_STRIP);\n";
    for (int i = 0; i < 4; ++i) {
      const int k = strip == 0 ? i : (i ^ 1);  // the second strip's vertices pairwise swapped: wound the other way
      text += before_vertex[(4 * strip + i) % before_vertex.size()];
      text += " glNormal3f(" + std::to_string(0.3 * (k - 1.5)) + ", " + std::to_string(0.2 * (k & 1)) + ", 1);";
      text += " glVertex2f(" + std::to_string(x[k] + strip) + ", " + std::to_string(y[k]) + ");\n";
    }
    text += "glEnd();\n";
  }
  return text;
}

}  // namespace

TEST_CASE("glMaterial between glBegin and glEnd, per fragment: the materials interpolate as the colour does under colour material",
          "[glsl][flat]") {
  // The same colours given per vertex either as the material or as the colour that colour
  // material tracks: per fragment, both interpolate the same vec4, so the pictures are alike.
  const char* const colours[] = {"{1, 0, 0, 1}", "{0, 1, 0, 0.5}", "{0.2, 0.2, 1, 1}", "{1, 1, 0, 0.8}"};
  GlslRenderOptions o120, o330, egl, uber;
  o330.dialect = egl.dialect = uber.dialect = GlslDialect::Glsl330;
  egl.context = GlslContext::EglCore;
  uber.uber = true;
  double worst = 0;
  for (const char* mode : {"GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_AMBIENT_AND_DIFFUSE"}) {
    for (const char* face : {"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"}) {
      std::vector<std::string> as_material, as_colour;
      for (const char* c : colours) {
        if (std::string(mode) == "GL_AMBIENT_AND_DIFFUSE")  // glMaterial takes it too: one call
          as_material.push_back(std::string("glMaterialfv(") + face + ", GL_AMBIENT_AND_DIFFUSE, " + c + ");");
        else
          as_material.push_back(std::string("glMaterialfv(") + face + ", " + mode + ", " + c + ");");
        as_colour.push_back(std::string("glColor4fv(") + c + ");");
      }
      const Script material = parse_script(material_strips("", as_material), "material.glc").script;
      const Script colour = parse_script(material_strips(std::string("glColorMaterial(") + face + ", " + mode +
                                                             "); glEnable(GL_COLOR_MATERIAL);",
                                                         as_colour),
                                         "colour.glc")
                                .script;
      for (auto [name, o] : {std::pair{"OSMesa GLSL 1.20", o120}, {"OSMesa GLSL 3.30", o330}, {"EGL core GLSL 3.30", egl},
                             {"OSMesa GLSL 3.30 uber", uber}}) {
        INFO(mode << " " << face << ", " << name);
        o.width = o.height = 64;
        o.mode = LightingMode::PerFragment;
        const RenderResult m = render_glsl(material, o), c = render_glsl(colour, o);
        REQUIRE_FALSE(m.error);
        REQUIRE_FALSE(c.error);
        for (const Diagnostic& w : m.warnings) CHECK(w.message.find("first vertex") == std::string::npos);
        const ImageDiff d = diff_images(c.image, m.image);
        CHECK(d.pixels > 2000);
        CHECK(d.coverage_mismatch == 0);
        CHECK(d.max_abs <= 2e-6);
        worst = std::max(worst, d.max_abs);
      }
    }
  }
  test::report_measurement("per fragment, glMaterial inside glBegin vs the same colours by colour material, max abs", worst,
                           "5 modes x 3 faces x 4 paths");

  // Interpolated, not the first vertex's: the picture differs from the strips drawn with the
  // first vertex's material throughout.
  const std::vector<std::string> diffuse{"glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {1, 0, 0, 1});",
                                         "glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {0, 0, 1, 1});"};
  o330.width = o330.height = 64;
  o330.mode = LightingMode::PerFragment;
  const RenderResult varying = render_glsl(parse_script(material_strips("", diffuse), "a.glc").script, o330);
  const RenderResult first = render_glsl(parse_script(material_strips("", {diffuse[0]}), "b.glc").script, o330);
  CHECK(diff_images(first.image, varying.image).pixels_over_1_level > 1000);
}

TEST_CASE("glMaterial between glBegin and glEnd, per fragment with GL_FLAT: each primitive has its provoking vertex's material",
          "[glsl][flat]") {
  // Separate triangles, whose provoking vertex is each one's last (GL 2.1 table 2.12): drawn
  // with a material per vertex, shininess included, and drawn with the last vertex's material
  // set before each triangle, the pictures are alike.
  const char* const materials[] = {
      "glMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1}); glMaterialf(GL_FRONT, GL_SHININESS, 5);",
      "glMaterialfv(GL_FRONT, GL_SPECULAR, {0.2, 0.9, 0.2, 1}); glMaterialf(GL_FRONT, GL_SHININESS, 60);",
      "glMaterialfv(GL_FRONT, GL_EMISSION, {0, 0, 0.3, 1}); glMaterialfv(GL_FRONT, GL_AMBIENT, {0.5, 0.5, 0, 1});",
      "glMaterialfv(GL_FRONT, GL_DIFFUSE, {0.3, 0.8, 1, 1}); glMaterialf(GL_FRONT, GL_SHININESS, 128);"};
  const std::string prelude = R"(
    glMatrixMode(GL_PROJECTION); glOrtho(-1, 1, -1, 1, -1, 1);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glShadeModel(GL_FLAT);
    glLightfv(GL_LIGHT0, GL_POSITION, {0.2, 0.4, 0.8, 1}); glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glMaterialfv(GL_FRONT, GL_SPECULAR, {0.7, 0.7, 0.7, 1});
  )";
  std::string per_vertex = prelude + "glBegin(GL_TRIANGLES);\n", per_triangle = prelude;
  int next = 0;
  for (int t = 0; t < 4; ++t) {
    const float x0 = -0.95f + 0.48f * t;
    const std::string corners[] = {std::to_string(x0) + ", -0.8", std::to_string(x0 + 0.44f) + ", -0.8", std::to_string(x0 + 0.2f) + ", 0.8"};
    std::string triangle;
    for (int i = 0; i < 3; ++i) {
      const char* m = materials[next++ % 4];
      per_vertex += std::string(m) + " glNormal3f(0.1, 0.2, 1); glVertex2f(" + corners[i] + ");\n";
      per_triangle += std::string(m);  // each later call overrides: the last vertex's material wins
      triangle += "glVertex2f(" + corners[i] + ");";
    }
    per_triangle += "\nglBegin(GL_TRIANGLES); glNormal3f(0.1, 0.2, 1); " + triangle + " glEnd();\n";
  }
  per_vertex += "glEnd();\n";
  GlslRenderOptions o330, egl;
  o330.dialect = egl.dialect = GlslDialect::Glsl330;
  egl.context = GlslContext::EglCore;
  for (auto [name, o] : {std::pair{"OSMesa GLSL 3.30", o330}, {"EGL core GLSL 3.30", egl}}) {
    INFO(name);
    o.width = o.height = 64;
    o.mode = LightingMode::PerFragment;
    const RenderResult a = render_glsl(parse_script(per_vertex, "per_vertex.glc").script, o);
    const RenderResult b = render_glsl(parse_script(per_triangle, "per_triangle.glc").script, o);
    REQUIRE_FALSE(a.error);
    REQUIRE_FALSE(b.error);
    const ImageDiff d = diff_images(b.image, a.image);
    CHECK(d.pixels > 1000);
    CHECK(d.max_abs <= 2e-6);
  }
}

TEST_CASE("GL_FLAT per fragment lights each primitive with its provoking vertex's normal and colour", "[glsl][flat]") {
  // With a directional light, an infinite viewer and no specular term, the lit colour depends
  // on the normal and colour alone: per fragment with flat inputs it is then the per-vertex
  // flat colour at every pixel. (GL_NORMALIZE: per fragment the normal is always renormalised.)
  const std::string text = R"(
    glMatrixMode(GL_PROJECTION); glOrtho(-1, 1, -1, 1, -1, 1);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, {0.3, 0.5, 1, 0});
    glLightfv(GL_LIGHT0, GL_SPECULAR, {0, 0, 0, 1});
    glEnable(GL_COLOR_MATERIAL);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
      glColor3f(1, 0, 0); glNormal3f(-0.5, 0, 1); glVertex2f(-0.9, -0.9);
      glColor3f(0, 1, 0); glNormal3f(-0.5, 0.3, 1); glVertex2f(-0.9, 0.9);
      glColor3f(0, 0, 1); glNormal3f(0, 0, 1); glVertex2f(0, -0.9);
      glColor3f(1, 1, 0); glNormal3f(0.2, 0.4, 1); glVertex2f(0, 0.9);
      glColor3f(0, 1, 1); glNormal3f(0.5, 0, 1); glVertex2f(0.9, -0.9);
      glColor3f(1, 0, 1); glNormal3f(0.5, -0.3, 1); glVertex2f(0.9, 0.9);
    glEnd();
  )";
  const Script script = parse_script(text, "flat_per_fragment.glc").script;
  GlslRenderOptions per_vertex, per_fragment;
  per_vertex.dialect = per_fragment.dialect = GlslDialect::Glsl330;
  per_vertex.width = per_vertex.height = per_fragment.width = per_fragment.height = 96;
  per_fragment.mode = LightingMode::PerFragment;
  const RenderResult pv = render_glsl(script, per_vertex), pf = render_glsl(script, per_fragment);
  REQUIRE_FALSE(pv.error);
  REQUIRE_FALSE(pf.error);
  const ImageDiff d = diff_images(pv.image, pf.image);
  CHECK(d.pixels > 3000);
  CHECK(d.pixels_over_1_level == 0);
  CHECK(diff_images(render_fixed_function(script, 96, 96).image, pf.image).pixels_over_1_level == 0);
}

TEST_CASE("Mesa's GL_BYTE normal arrays convert c / 127, where GL 2.1 and Mesa's glNormal3b give (2c + 1) / 255", "[mesa][arrays]") {
  // A light along x and the normal (0, 0, 127): the lit red is the normal's x, the conversion of 0.
  OsmesaContext context(8, 8);
  REQUIRE(context.ok());
  const float light[] = {1, 0, 0, 0}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  const GLbyte normals[] = {0, 0, 127, 0, 0, 127, 0, 0, 127};
  const GLfloat positions[] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0, 0.5f, 0};
  std::vector<GLfloat> feedback(64);
  auto first_red = [&](const std::function<void()>& draw) {
    glFeedbackBuffer(static_cast<GLsizei>(feedback.size()), GL_3D_COLOR, feedback.data());
    glRenderMode(GL_FEEDBACK);
    draw();
    const GLint n = glRenderMode(GL_RENDER);
    REQUIRE(n >= 2 + 7);
    REQUIRE(feedback[0] == GL_POLYGON_TOKEN);
    return feedback[2 + 3];  // the first vertex: x, y, z, then r
  };
  const float mesa_array = first_red([&] {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_BYTE, 0, normals);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  });
  const float mesa_immediate = first_red([&] {
    glBegin(GL_TRIANGLES);
    glNormal3b(0, 0, 127);
    for (int i = 0; i < 3; ++i) glVertex3fv(positions + 3 * i);
    glEnd();
  });
  CHECK(mesa_array == 0.0f);
  CHECK(mesa_immediate == Approx(1.0 / 255).epsilon(1e-4));
  // ffl: GL 2.1's table 2.9 for both.
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  DisplayListApi gl(ctx);
  gl.arrays().EnableClientState(gl, GL_VERTEX_ARRAY, true);
  gl.arrays().EnableClientState(gl, GL_NORMAL_ARRAY, true);
  gl.arrays().VertexPointer(gl, 3, GL_FLOAT, 0, positions);
  gl.arrays().NormalPointer(gl, GL_BYTE, 0, normals);
  REQUIRE(gl.arrays().DrawArrays(gl, GL_TRIANGLES, 0, 3).empty());
  CHECK(capture.vertices.at(0).normal.x == static_cast<float>(1.0 / 255));
  // --match-mesa converts the array as Mesa does, and lights what Mesa lights.
  const ParseResult script = parse_script(R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 0, 0});
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, {0, 0, 0, 1}); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {1, 1, 1, 1});
    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, {-0.5, -0.5, 0, 0.5, -0.5, 0, 0, 0.5, 0});
    glNormalPointer(GL_BYTE, 0, {-128, 0, 127, 0, 0, 127, 0, 0, 127});
    glDrawArrays(GL_TRIANGLES, 0, 3);)", "byte_normals.glc");
  REQUIRE_FALSE(script.error);
  const ShadeRun spec = shade_ffl(script.script, Precision::Exact), matched = shade_ffl(script.script, Precision::Exact, ReferenceOptions{.match_mesa = true});
  REQUIRE(matched.rows.size() == 3);
  CHECK(spec.rows[1].front.x == Approx(1.0 / 255).epsilon(1e-4));
  CHECK(matched.rows[1].front.x == mesa_array);
  CHECK(matched.rows[0].front.x == 0.0);  // -128 clamps to -1: the normal faces away from the light
}

TEST_CASE("rasterisation state: depth, culling, polygon modes, viewport, scissor, depth clears and sizes, as Mesa's fixed function",
          "[glsl][mesa][raster]") {
  const ParseResult parsed = load_script(FFL_SOURCE_DIR "/samples/scripts/raster_state.glc");
  REQUIRE_FALSE(parsed.error);
  constexpr int kSize = 128;
  const RenderResult reference = render_fixed_function(parsed.script, kSize, kSize);
  REQUIRE_FALSE(reference.error);
  CHECK(reference.warnings.empty());
  check_every_path(reference.image, parsed.script, kSize, 2000, "raster state", true);
  // Each group of calls changes the picture, so the comparison above sees it honoured.
  for (const char* group : {"glDepthFunc", "glDepthMask", "glCullFace", "glPolygonMode", "glScissor", "glPointSize", "glViewport",
                            "glClear", "glClearDepth"}) {
    INFO(group);
    Script without = parsed.script;
    std::erase_if(without.calls, [&](const ScriptCall& c) { return c.name == group; });
    const ImageDiff d = diff_images(reference.image, render_cpu(without, kSize, kSize).image);
    CHECK(d.pixels_over_1_level + d.coverage_mismatch > 20);
  }
}

TEST_CASE("evaluators: glEvalMesh, glEvalCoord and GL_AUTO_NORMAL draw what Mesa's evaluators draw", "[glsl][mesa][eval]") {
  const ParseResult parsed = load_script(FFL_SOURCE_DIR "/samples/scripts/evaluators.glc");
  REQUIRE_FALSE(parsed.error);
  constexpr int kSize = 128;
  const RenderResult reference = render_fixed_function(parsed.script, kSize, kSize);
  REQUIRE_FALSE(reference.error);
  check_every_path(reference.image, parsed.script, kSize, 4000, "evaluators", false);
  // The analytic normals light the patches: without them the picture changes.
  Script without = parsed.script;
  std::erase_if(without.calls, [](const ScriptCall& c) { return c.name == "glEnable" && c.args[0].values[0] == 0x0D80; });
  const ImageDiff d = diff_images(reference.image, render_cpu(without, kSize, kSize).image);
  CHECK(d.pixels_over_1_level > 1000);

  // GL_FLAT: GL 2.1's glEvalMesh2 strip is a GL_QUAD_STRIP (one colour per quad); Mesa draws a
  // GL_TRIANGLE_STRIP (two per quad). --match-mesa draws Mesa's.
  Script flat = parsed.script;
  flat.calls.insert(flat.calls.begin(), parse_script("glShadeModel(GL_FLAT);", "flat").script.calls[0]);
  const RenderResult mesa_flat = render_fixed_function(flat, kSize, kSize);
  CHECK(diff_images(mesa_flat.image, render_cpu(flat, kSize, kSize).image).pixels_over_1_level > 100);
  Context matching;
  matching.set_match_mesa(true);
  Capture capture;
  CaptureListener listener(capture);
  matching.set_vertex_listener(&listener);
  REQUIRE_FALSE(replay(flat, matching).error);
  const ImageDiff matched = diff_images(mesa_flat.image, render_capture_cpu(capture, kSize, kSize, "flat").image);
  CHECK(matched.pixels_over_1_level == 0);
  CHECK(matched.coverage_mismatch == 0);
}

TEST_CASE("a core profile splits quads as Mesa does, so smooth colours interpolate alike", "[glsl][mesa]") {
  // Strongly different corner colours show the diagonal a quad is split along: Mesa's differs
  // for a quad that needs clipping (a corner past the right side, or past the near plane).
  for (const char* corner : {"0.8, -0.9, 0", "1.3, -0.9, 0", "0.8, -0.9, 1.5"})
  for (const char* lighting : {"", "glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_COLOR_MATERIAL);"}) {
    const std::string text = std::string(lighting) + R"(
      glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1);
      glBegin(GL_QUADS);
        glColor3f(1, 0, 0); glVertex3f(-0.9, -0.7, 0); glColor3f(0, 1, 0); glVertex3f()" + corner + R"();
        glColor3f(0, 0, 1); glVertex3f(0.7, 0.8, 0);   glColor3f(1, 1, 1); glVertex3f(-0.8, 0.6, 0);
      glEnd();)";
    const ParseResult parsed = parse_script(text, "quad.glc");
    REQUIRE_FALSE(parsed.error);
    INFO(text);
    GlslRenderOptions egl;
    egl.context = GlslContext::EglCore;
    egl.dialect = GlslDialect::Glsl330;
    egl.width = egl.height = 64;
    const RenderResult ours = render_glsl(parsed.script, egl);
    REQUIRE_FALSE(ours.error);
    const ImageDiff d = diff_images(render_fixed_function(parsed.script, 64, 64).image, ours.image);
    CHECK(d.pixels > 2000);
    CHECK(d.pixels_over_1_level == 0);
    CHECK(d.coverage_mismatch == 0);
  }
}
