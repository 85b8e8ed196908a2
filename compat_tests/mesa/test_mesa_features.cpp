// [mesa]: every lighting feature alone and in pairs, diffed per vertex against OSMesa's
// fixed-function pipeline through GL_FEEDBACK, tolerance 1e-4 absolute per channel.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>

#include "harness/random_scene.h"
#include "render/shade.h"

using namespace ffl;

namespace {

constexpr double kTolerance = 1e-4;
// Mesa's two departures from the spec are reproduced here so that every other term is still
// diffed; each departure is pinned by its own test below.
constexpr ReferenceOptions kMatchMesa{.match_mesa = true};

// A fixed spread of vertices and normals over the upper hemisphere and beyond, under a
// modelview with rotation, translation and non-uniform scale.
const char* const kGeometry = R"(
glMatrixMode(GL_MODELVIEW); glLoadIdentity();
glTranslatef(0.2, -0.1, -3); glRotatef(25, 1, 0.5, 0); glScalef(1.0, 1.3, 0.8);
glBegin(GL_TRIANGLES);
  glColor4f(0.9, 0.3, 0.2, 0.7); glNormal3f(0, 0, 1);      glVertex3f(0, 0, 0);
  glColor4f(0.2, 0.8, 0.4, 0.5); glNormal3f(0.3, 0.2, 1);  glVertex3f(0.8, 0.1, 0.2);
  glColor4f(0.1, 0.2, 0.9, 1.0); glNormal3f(-0.5, 0.4, 0.7); glVertex3f(-0.6, 0.7, -0.3);
  glColor4f(1.2, 0.5, -0.1, 0.3); glNormal3f(0.9, -0.2, 0.1); glVertex3f(0.4, -0.8, 0.6);
  glColor4f(0.6, 0.6, 0.6, 0.9); glNormal3f(-0.1, -0.9, 0.3); glVertex3f(-0.9, -0.4, -0.8);
  glColor4f(0.3, 0.9, 0.9, 0.2); glNormal3f(0.2, 0.6, -0.7); glVertex3f(1.1, 0.9, -0.5);
glEnd();
)";

const char* const kBase = R"(
glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
glLightfv(GL_LIGHT0, GL_POSITION, {0.4, 0.8, 1.0, 0});
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0.7, 0.7, 0.7, 1});
glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
)";

// Each feature as a fragment that turns it on.
const std::map<std::string, std::string>& features() {
  static const std::map<std::string, std::string> f = {
      {"positional", "glLightfv(GL_LIGHT0, GL_POSITION, {1, 1.5, 1, 1});"},
      {"positional_w2", "glLightfv(GL_LIGHT0, GL_POSITION, {2, 3, 2, 2});"},
      {"attenuation", "glLightfv(GL_LIGHT0, GL_POSITION, {1, 1.5, 1, 1}); glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5);"
                      "glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.4); glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.2);"},
      {"spot", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1, 1}); glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0.1, -3});"
               "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);"},
      {"spot_directional", "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {-0.3, -0.8, -1}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);"
                           "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3);"},
      {"spot_exponent_128", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1, 1}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 89);"
                            "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128);"},
      {"local_viewer", "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);"},
      {"two_side", "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); glMaterialfv(GL_BACK, GL_DIFFUSE, {0.2, 0.9, 0.3, 0.6});"},
      {"separate_specular", "glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);"},
      {"global_ambient", "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0.3, -0.1, 0.5, 0.5});"},
      {"emission", "glMaterialfv(GL_FRONT, GL_EMISSION, {0.2, 0.1, 0.05, 1}); glMaterialfv(GL_BACK, GL_EMISSION, {0, 0.3, 0, 1});"},
      {"bright_colors", "glLightfv(GL_LIGHT0, GL_DIFFUSE, {1.8, -0.4, 0.6, 1}); glLightfv(GL_LIGHT0, GL_AMBIENT, {0.3, 0.2, -0.2, 1});"
                        "glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, {1.5, 0.5, -0.3, 1});"},
      {"shininess_0", "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);"},
      {"shininess_0_front_only", "glMaterialf(GL_FRONT, GL_SHININESS, 0); glMaterialf(GL_BACK, GL_SHININESS, 40);"},
      {"vertex_w", "glMatrixMode(GL_MODELVIEW); glBegin(GL_POINTS); glNormal3f(0.2, 0.3, 0.9); glVertex4f(0.4, 0.2, 0.3, 2);"
                   "glVertex4f(-0.3, 0.5, -0.2, 0.5); glEnd();"},
      {"shininess_128", "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);"},
      {"eight_lights", "glEnable(GL_LIGHT1); glEnable(GL_LIGHT2); glEnable(GL_LIGHT3); glEnable(GL_LIGHT4); glEnable(GL_LIGHT5);"
                       "glEnable(GL_LIGHT6); glEnable(GL_LIGHT7);"
                       "glLightfv(GL_LIGHT3, GL_DIFFUSE, {0.3, 0.2, 0.1, 1}); glLightfv(GL_LIGHT3, GL_POSITION, {-1, 0, 1, 1});"
                       "glLightfv(GL_LIGHT7, GL_SPECULAR, {0.5, 0.5, 0.9, 1}); glLightfv(GL_LIGHT7, GL_POSITION, {0, -1, 1, 0});"},
      {"light_moved_by_modelview", "glPushMatrix(); glRotatef(70, 0, 1, 0); glTranslatef(0, 1, 0);"
                                   "glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 1, 1}); glPopMatrix();"},
      {"normalize", "glEnable(GL_NORMALIZE);"},
      {"rescale_normal", "glEnable(GL_RESCALE_NORMAL);"},
      {"color_material", "glEnable(GL_COLOR_MATERIAL);"},
      {"color_material_back_specular", "glColorMaterial(GL_BACK, GL_SPECULAR); glEnable(GL_COLOR_MATERIAL);"},
      {"color_material_front_emission", "glColorMaterial(GL_FRONT, GL_EMISSION); glEnable(GL_COLOR_MATERIAL);"},
      {"color_material_diffuse", "glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE); glEnable(GL_COLOR_MATERIAL);"},
      {"color_material_ambient", "glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT); glEnable(GL_COLOR_MATERIAL);"},
      {"front_face_cw", "glFrontFace(GL_CW);"},
  };
  return f;
}

double compare(const std::string& text, const std::string& name) {
  const ParseResult parsed = parse_script(text, name + ".glc");
  REQUIRE_FALSE(parsed.error);
  const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact, kMatchMesa);
  const ShadeRun mesa = shade_osmesa(parsed.script);
  REQUIRE_FALSE(ours.error);
  REQUIRE_FALSE(mesa.error);
  REQUIRE(ours.warnings.size() == mesa.warnings.size());
  REQUIRE(ours.rows.size() == mesa.rows.size());
  REQUIRE_FALSE(ours.rows.empty());
  const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
  CAPTURE(name, text, d.worst_row);
  CHECK(d.max_primary <= kTolerance);
  return d.max_primary;
}

}  // namespace

TEST_CASE("each feature alone matches OSMesa per vertex within 1e-4", "[mesa]") {
  double worst = 0;
  worst = std::max(worst, compare(std::string(kBase) + kGeometry, "base"));
  for (const auto& [name, fragment] : features()) worst = std::max(worst, compare(kBase + fragment + kGeometry, name));
  test::report_measurement("features alone vs OSMesa, max abs", worst, std::to_string(features().size() + 1) + " scenes");
}

TEST_CASE("every pair of features matches OSMesa per vertex within 1e-4", "[mesa]") {
  double worst = 0;
  int scenes = 0;
  for (auto a = features().begin(); a != features().end(); ++a)
    for (auto b = std::next(a); b != features().end(); ++b) {
      worst = std::max(worst, compare(kBase + a->second + b->second + kGeometry, a->first + "+" + b->first));
      ++scenes;
    }
  test::report_measurement("feature pairs vs OSMesa, max abs", worst, std::to_string(scenes) + " scenes");
}

TEST_CASE("spot cone: GL 2.1 lights c >= cos(cutoff), Mesa only c > cos(cutoff)", "[mesa]") {
  const std::string text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_AMBIENT, {1, 1, 1, 1});
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45);
    glMaterialfv(GL_FRONT, GL_AMBIENT, {1, 1, 1, 1});
    glBegin(GL_POINTS); glVertex3f(0.5, 0, -1); glVertex3f(2, 0, -1); glEnd();
  )";
  compare(text, "spot_inside_outside");
  const ShadeRun ours = shade_ffl(parse_script(text, "e.glc").script, Precision::Exact);
  CHECK(ours.rows[0].front.x > 0.5);  // inside
  CHECK(ours.rows[1].front.x == 0);   // outside

  // Cutoff 0: cos(0) = 1 exactly, and a vertex on the axis has c = 1 exactly. GL 2.1 lights it;
  // Mesa does not.
  const std::string on_axis = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_AMBIENT, {1, 1, 1, 1});
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, {1, 1, 1, 1});
    glBegin(GL_POINTS); glVertex3f(0, 0, -2); glEnd();
  )";
  const Script axis = parse_script(on_axis, "cutoff0.glc").script;
  CHECK(shade_ffl(axis, Precision::Exact).rows[0].front.x == 1.0);
  CHECK(shade_ffl(axis, Precision::Exact, kMatchMesa).rows[0].front.x == 0.0);
  CHECK(shade_osmesa(axis).rows[0].front.x == 0.0);
}

TEST_CASE("bundled scene scripts match OSMesa per vertex within 1e-4", "[mesa]") {
  double worst = 0;
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FFL_SOURCE_DIR "/samples/scripts")) {
    if (entry.path().extension() != ".glc") continue;
    const ParseResult parsed = load_script(entry.path().string());
    REQUIRE_FALSE(parsed.error);
    const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact);  // the spec, exactly as `ffl shade`
    const ShadeRun mesa = shade_osmesa(parsed.script);
    // Evaluated vertices are drawn inside GL, out of feedback's reach: the [eval] image test
    // compares that scene.
    if (mesa.error && mesa.error->message.find("drawn inside GL") != std::string::npos) continue;
    REQUIRE(ours.rows.size() == mesa.rows.size());
    const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
    CAPTURE(entry.path().string(), d.worst_row);
    CHECK(d.max_primary <= kTolerance);
    test::report_measurement("scene " + entry.path().filename().string() + " vs OSMesa, max abs", d.max_primary,
                             std::to_string(ours.rows.size()) + " vertices");
    worst = std::max(worst, d.max_primary);
    ++scenes;
  }
  CHECK(scenes >= 5);
}

TEST_CASE("ffl shade --precision fast keeps the fast tier's contract on every bundled scene", "[batch]") {
  constexpr double kFastContract = 0.5 / 255;  // ffl/batch.h, Tier::Fast
  for (const auto& entry : std::filesystem::directory_iterator(FFL_SOURCE_DIR "/samples/scripts")) {
    if (entry.path().extension() != ".glc") continue;
    const ParseResult parsed = load_script(entry.path().string());
    REQUIRE_FALSE(parsed.error);
    const ShadeRun fast = shade_ffl(parsed.script, Precision::Fast);
    const ShadeRun reference = shade_ffl(parsed.script, Precision::LongDouble);
    REQUIRE(fast.rows.size() == reference.rows.size());
    const ShadeDiff d = diff_rows(fast.rows, reference.rows);
    CAPTURE(entry.path().string(), d.worst_row);
    CHECK(d.max_primary <= kFastContract);
    CHECK(d.max_secondary <= kFastContract);
    test::report_measurement("shade --precision fast, scene " + entry.path().filename().string() + " vs long double, max abs",
                             std::max(d.max_primary, d.max_secondary));
  }
}

TEST_CASE("Mesa's shininess-0 shortcut: (n.VP)^(n.VP) for attenuated lights where GL 2.1 says 1", "[mesa]") {
  // GL 2.1 section 2.14.1: the specular term is f_i (n.h)^s_rm, which is f_i when s_rm = 0.
  // Mesa's fixed-function vertex program, when the shininess is 0, fills every lane of LIT's
  // input with n.VP; lights with a spot or distance attenuation go through LIT and get
  // (n.VP)^(n.VP). ffl follows the spec by default and reproduces Mesa on request.
  const std::string text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 2, 1});
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5);
    glMaterialfv(GL_FRONT, GL_AMBIENT, {0, 0, 0, 1});
    glMaterialfv(GL_FRONT, GL_DIFFUSE, {0, 0, 0, 1});
    glMaterialfv(GL_FRONT, GL_SPECULAR, {0.5, 0.5, 0.5, 1});
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    glBegin(GL_POINTS); glNormal3f(0, 0, 1); glVertex3f(1, 0, 0); glEnd();
  )";
  const Script script = parse_script(text, "shininess0.glc").script;
  const ShadeRun spec = shade_ffl(script, Precision::Double);
  const ShadeRun quirk = shade_ffl(script, Precision::Double, kMatchMesa);
  const ShadeRun mesa = shade_osmesa(script);
  const double d = std::sqrt(5.0), n_dot_VP = 2 / d, att = 1 / (1 + 0.5 * d);
  CHECK(spec.rows[0].front.x == Approx(0.5 * att).epsilon(1e-12));
  CHECK(quirk.rows[0].front.x == Approx(0.5 * att * std::pow(n_dot_VP, n_dot_VP)).epsilon(1e-12));
  CHECK(std::abs(mesa.rows[0].front.x - quirk.rows[0].front.x) < kTolerance);
  CHECK(std::abs(mesa.rows[0].front.x - spec.rows[0].front.x) > 0.01);
  test::report_measurement("Mesa shininess-0 shortcut, |Mesa - spec| at n.VP = 0.894", std::abs(mesa.rows[0].front.x - spec.rows[0].front.x));
}

TEST_CASE("Mesa lights a vertex with w != 1 at its eye xyz, where GL 2.1 uses xyz/w", "[mesa]") {
  // Section 2.14.1 defines VP between homogeneous points, i.e. between V/w and P/w. Mesa divides
  // the light position by its w but uses the vertex's eye-space xyz as it is.
  const std::string text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_POSITION, {2, 0, 2, 2});
    glMaterialfv(GL_FRONT, GL_AMBIENT, {0, 0, 0, 1});
    glMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 1, 1, 1});
    glBegin(GL_POINTS); glNormal3f(0, 0, 1); glVertex4f(1, 0, 0, 2); glVertex4f(0.5, 0, 0, 1); glEnd();
  )";
  const Script script = parse_script(text, "vertex_w.glc").script;
  const ShadeRun spec = shade_ffl(script, Precision::Double);
  const ShadeRun quirk = shade_ffl(script, Precision::Double, kMatchMesa);
  const ShadeRun mesa = shade_osmesa(script);
  // Light at (1,0,1). Spec: V = (0.5,0,0), the same as the second vertex, n.VP = 1/sqrt(1.25).
  CHECK(spec.rows[0].front.x == Approx(1 / std::sqrt(1.25)).epsilon(1e-12));
  CHECK(spec.rows[0].front.x == Approx(spec.rows[1].front.x).epsilon(1e-12));
  // Mesa: V = (1,0,0), so VP = (0,0,1) and n.VP = 1.
  CHECK(quirk.rows[0].front.x == Approx(1.0).epsilon(1e-12));
  CHECK(std::abs(mesa.rows[0].front.x - 1.0) < kTolerance);
  CHECK(std::abs(mesa.rows[1].front.x - spec.rows[1].front.x) < kTolerance);  // w = 1: no difference
}

TEST_CASE("llvmpipe's LIT gives pow(0, 0) = 0 for a face with shininess 0 beside one without", "[mesa]") {
  // Two-sided, front shininess 0, back 10: Mesa's shortcut is off and LIT evaluates
  // max(n.h, 0)^0. Where n.VP > 0 but n.h <= 0 that is 0^0: GL 2.1 (and ffl) give 1, llvmpipe 0.
  const std::string text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 0, 0});
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, {0, 0, 0, 1});
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {0.25, 0.25, 0.25, 1});
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0.5, 0.5, 0.5, 1});
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    glMaterialf(GL_BACK, GL_SHININESS, 10);
    glBegin(GL_POINTS);
      glNormal3f(0.6, 0, -0.8); glVertex3f(0, 0, 0);   // n.VP = 0.6, n.h < 0
      glNormal3f(0.6, 0, 0.8); glVertex3f(0, 0, 0);    // n.h > 0: both give 1
    glEnd();
  )";
  const Script script = parse_script(text, "pow00.glc").script;
  const ShadeRun spec = shade_ffl(script, Precision::Double);
  const ShadeRun mesa = shade_osmesa(script);
  CHECK(spec.rows[0].front.x == Approx(0.25 * 0.6 + 0.5).epsilon(1e-6));  // inputs are floats
  CHECK(std::abs(mesa.rows[0].front.x - 0.25 * 0.6) < kTolerance);
  CHECK(std::abs(mesa.rows[1].front.x - spec.rows[1].front.x) < kTolerance);
  CHECK(diff_rows(shade_ffl(script, Precision::Exact, kMatchMesa).rows, mesa.rows).max_primary < kTolerance);
}

TEST_CASE("glMaterial on a parameter that GL_COLOR_MATERIAL tracks is ignored, as in Mesa", "[mesa]") {
  // GL 2.1 leaves this open; Mesa keeps the current colour in control of tracked parameters.
  const std::string text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLES);
      glColor3f(1, 0, 0); glNormal3f(0, 0, 1);
      glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {0, 0, 1, 1});  // front tracked: ignored there
      glMaterialfv(GL_FRONT, GL_AMBIENT, {0, 1, 0, 1});           // not tracked: applies
      glVertex3f(0, 0, 0);
      glDisable(GL_COLOR_MATERIAL);  // GL_INVALID_OPERATION inside glBegin/glEnd: ignored
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, {0, 0, 1, 1});  // no longer tracked: applies
    glBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd();
  )";
  const double d = compare(text, "material_while_tracked");
  const ShadeRun ours = shade_ffl(parse_script(text, "t.glc").script, Precision::Exact);
  REQUIRE(ours.rows.size() == 2);
  CHECK(ours.rows[0].front.x == Approx(1.0).margin(1e-6));  // red diffuse from the colour
  CHECK(ours.rows[0].front.y == Approx(0.2).margin(1e-6));  // green ambient * global 0.2
  CHECK(ours.rows[0].front.z == Approx(0.0).margin(1e-6));
  CHECK(ours.rows[1].front.z == Approx(1.0).margin(1e-6));
  CHECK(d <= kTolerance);
}

TEST_CASE("glRotate: a zero axis leaves the matrix alone, a tiny axis still rotates, as in Mesa", "[mesa]") {
  const std::string text = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glPushMatrix(); glRotatef(90, 0, 0, 0); glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 1, 0}); glPopMatrix();
    glBegin(GL_POINTS); glNormal3f(1, 0, 0); glVertex3f(0, 0, 0); glEnd();
    glPushMatrix(); glRotatef(90, 0, 0, 1e-30); glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 1, 0}); glPopMatrix();
    glBegin(GL_POINTS); glNormal3f(1, 0, 0); glVertex3f(0, 0, 0); glEnd();
  )";
  compare(text, "rotate_axes");
  const ShadeRun ours = shade_ffl(parse_script(text, "r.glc").script, Precision::Exact);
  CHECK(ours.rows[0].front.x > 0.5);                  // unrotated light: n.VP = 0.707
  CHECK(ours.rows[1].front.x == Approx(0.04).margin(1e-6));  // rotated to (0, 1, 1): ambient only
}

TEST_CASE("Mesa starts colour-material tracking at the next glColor that changes the colour, not at glEnable", "[mesa]") {
  // GL 2.1 section 2.14.3: while GL_COLOR_MATERIAL is enabled the tracked parameters always
  // match the current colour, so enabling it applies the colour at once (ffl). Mesa 22.3 copies
  // the colour only when a glColor call changes it while tracking is on.
  auto red = [](const std::string& calls, bool mesa) {
    const std::string text = "glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);"
                             "glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, {0.5, 0.5, 0.5, 1});" + calls +
                             "glBegin(GL_POINTS); glNormal3f(0, 0, 1); glVertex3f(0, 0, -1); glEnd();";
    const Script s = parse_script(text, "cm.glc").script;
    return mesa ? shade_osmesa(s).rows.at(0).front : shade_ffl(s, Precision::Exact).rows.at(0).front;
  };
  // glColor, then tracking: GL applies (0.9, 0.3, 0.1) to ambient and diffuse; Mesa keeps 0.5.
  const std::string before = "glColor3f(0.9, 0.3, 0.1); glEnable(GL_COLOR_MATERIAL);";
  CHECK(red(before, false).y == Approx(0.36));  // 0.2 * 0.3 + 0.3
  CHECK(red(before, true).y == Approx(0.6));    // 0.2 * 0.5 + 0.5
  // The same colour again after enabling changes nothing in Mesa either...
  CHECK(red(before + "glColor3f(0.9, 0.3, 0.1);", true).y == Approx(0.6));
  // ...a different one is applied, and then both agree.
  const std::string after = "glEnable(GL_COLOR_MATERIAL); glColor3f(0.9, 0.3, 0.1);";
  CHECK(red(after, true).y == Approx(0.36));
  CHECK(red(after, false).y == Approx(0.36));
}
