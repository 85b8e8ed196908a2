// [mesa]: every lighting feature alone and in pairs, diffed per vertex against OSMesa's
// fixed-function pipeline through GL_FEEDBACK, tolerance 1e-4 absolute per channel.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>

#include "harness/random_scene.h"
#include "shade.h"

using namespace ffl;

namespace {

constexpr double kTolerance = 1e-4;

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
  const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact);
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

TEST_CASE("Mesa lights a spot only strictly inside the cone", "[mesa]") {
  // Light at the origin pointing along -z with cutoff 45: a vertex at (1, 0, -1) sits exactly on
  // the cone (cos = cos 45 in float to within rounding). Mesa and ffl both use c > cos(cutoff).
  const std::string on_cone = R"(
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_AMBIENT, {1, 1, 1, 1});
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45);
    glMaterialfv(GL_FRONT, GL_AMBIENT, {1, 1, 1, 1});
    glBegin(GL_POINTS); glVertex3f(0.5, 0, -1); glVertex3f(2, 0, -1); glEnd();
  )";
  compare(on_cone, "spot_cutoff_edge");
  const ShadeRun ours = shade_ffl(parse_script(on_cone, "e.glc").script, Precision::Exact);
  CHECK(ours.rows[0].front.x > 0.5);  // inside
  CHECK(ours.rows[1].front.x == 0);   // outside
}

TEST_CASE("bundled scene scripts match OSMesa per vertex within 1e-4", "[mesa]") {
  double worst = 0;
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FFL_SOURCE_DIR "/samples/scripts")) {
    if (entry.path().extension() != ".glc") continue;
    const ParseResult parsed = load_script(entry.path().string());
    REQUIRE_FALSE(parsed.error);
    const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact);
    const ShadeRun mesa = shade_osmesa(parsed.script);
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
