// [attrib]: glPushAttrib/glPopAttrib (GL 2.1 section 6.1.14): each group restores its own state
// and nothing else, the stack's depth and errors; and, against OSMesa, lighting through nested
// pushes and pops.
#include <catch2/catch.hpp>

#include <glm/gtc/type_ptr.hpp>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/gl.h"
#include "render/shade.h"

using namespace ffl;

static_assert(GL_CURRENT_BIT == gl::CURRENT_BIT && GL_POLYGON_BIT == gl::POLYGON_BIT);
static_assert(GL_LIGHTING_BIT == gl::LIGHTING_BIT && GL_VIEWPORT_BIT == gl::VIEWPORT_BIT);
static_assert(GL_TRANSFORM_BIT == gl::TRANSFORM_BIT && GL_ENABLE_BIT == gl::ENABLE_BIT);
static_assert(GL_ALL_ATTRIB_BITS == gl::ALL_ATTRIB_BITS && GL_ATTRIB_STACK_DEPTH == gl::ATTRIB_STACK_DEPTH);
static_assert(GL_MAX_ATTRIB_STACK_DEPTH == gl::MAX_ATTRIB_STACK_DEPTH);

namespace {

// Changes something in every group ffl holds.
void change_everything(Context& c) {
  const float red[4] = {1, 0, 0, 1};
  c.Color4f(0.1f, 0.2f, 0.3f, 0.4f);
  c.Normal3f(0, 1, 0);
  c.Materialfv(gl::FRONT, gl::DIFFUSE, red);
  c.Lightfv(gl::LIGHT1, gl::SPECULAR, red);
  c.LightModeli(gl::LIGHT_MODEL_TWO_SIDE, 1);
  c.ColorMaterial(gl::BACK, gl::EMISSION);
  c.ShadeModel(gl::FLAT);
  c.Enable(gl::LIGHTING);
  c.Enable(gl::LIGHT3);
  c.Enable(gl::NORMALIZE);
  c.Enable(gl::CULL_FACE);
  c.Enable(gl::DEPTH_TEST);
  c.FrontFace(gl::CW);
  c.MatrixMode(gl::PROJECTION);
  c.Viewport(1, 2, 3, 4);
}

}  // namespace

TEST_CASE("glPopAttrib(GL_ALL_ATTRIB_BITS) restores every value ffl holds", "[attrib]") {
  Context c;
  const Context fresh;
  c.PushAttrib(gl::ALL_ATTRIB_BITS);
  change_everything(c);
  c.PopAttrib();
  CHECK(c.GetError() == gl::NO_ERROR);
  CHECK(c.state() == fresh.state());
  CHECK(c.current_color() == fresh.current_color());
  CHECK(c.current_normal() == fresh.current_normal());
  CHECK(c.viewport() == fresh.viewport());
  CHECK_FALSE(c.IsEnabled(gl::CULL_FACE));
  CHECK_FALSE(c.IsEnabled(gl::DEPTH_TEST));
  GLint mode = 0;
  c.GetIntegerv(gl::MATRIX_MODE, &mode);
  CHECK(mode == static_cast<GLint>(gl::MODELVIEW));
}

TEST_CASE("each attribute group restores its own state and leaves the others", "[attrib]") {
  const Context fresh;
  auto pushed_changed_popped = [](GLbitfield mask) {
    Context c;
    c.PushAttrib(mask);
    change_everything(c);
    c.PopAttrib();
    REQUIRE(c.GetError() == gl::NO_ERROR);
    return c;
  };
  SECTION("GL_CURRENT_BIT: the current colour and normal") {
    Context c = pushed_changed_popped(gl::CURRENT_BIT);
    CHECK(c.current_color() == fresh.current_color());
    CHECK(c.current_normal() == fresh.current_normal());
    CHECK(c.state().lighting);  // not this group's
  }
  SECTION("GL_LIGHTING_BIT: lights, materials, light model, colour material, shade model, lighting enables") {
    Context c = pushed_changed_popped(gl::LIGHTING_BIT);
    CHECK(c.state().lights == fresh.state().lights);
    CHECK(c.state().front == fresh.state().front);
    CHECK(c.state().model == fresh.state().model);
    CHECK(c.state().color_material == fresh.state().color_material);
    CHECK(c.state().shade_model == gl::SMOOTH);
    CHECK_FALSE(c.state().lighting);
    CHECK(c.state().normalize);                 // GL_ENABLE_BIT and GL_TRANSFORM_BIT hold it
    CHECK(c.state().front_face == gl::CW);      // GL_POLYGON_BIT holds it
    CHECK(c.current_color().r == 0.1f);         // GL_CURRENT_BIT holds it
  }
  SECTION("GL_ENABLE_BIT: every enable, and no values") {
    Context c = pushed_changed_popped(gl::ENABLE_BIT);
    CHECK_FALSE(c.state().lighting);
    CHECK_FALSE(c.state().lights[3].enabled);
    CHECK_FALSE(c.state().normalize);
    CHECK_FALSE(c.IsEnabled(gl::CULL_FACE));
    CHECK_FALSE(c.IsEnabled(gl::DEPTH_TEST));
    CHECK(c.state().front.diffuse == glm::vec4(1, 0, 0, 1));  // a value, kept
    CHECK(c.state().shade_model == gl::FLAT);
  }
  SECTION("GL_TRANSFORM_BIT: matrix mode, GL_NORMALIZE and GL_RESCALE_NORMAL") {
    Context c = pushed_changed_popped(gl::TRANSFORM_BIT);
    GLint mode = 0;
    c.GetIntegerv(gl::MATRIX_MODE, &mode);
    CHECK(mode == static_cast<GLint>(gl::MODELVIEW));
    CHECK_FALSE(c.state().normalize);
    CHECK(c.IsEnabled(gl::CULL_FACE));
  }
  SECTION("GL_POLYGON_BIT: culling and the front face") {
    Context c = pushed_changed_popped(gl::POLYGON_BIT);
    CHECK(c.state().front_face == gl::CCW);
    CHECK_FALSE(c.IsEnabled(gl::CULL_FACE));
    CHECK(c.IsEnabled(gl::DEPTH_TEST));
  }
  SECTION("GL_DEPTH_BUFFER_BIT and GL_VIEWPORT_BIT") {
    Context c = pushed_changed_popped(gl::DEPTH_BUFFER_BIT | gl::VIEWPORT_BIT);
    CHECK_FALSE(c.IsEnabled(gl::DEPTH_TEST));
    CHECK(c.viewport() == fresh.viewport());
    CHECK(c.IsEnabled(gl::CULL_FACE));
  }
}

TEST_CASE("the attribute stack is 16 deep, with GL's overflow, underflow and glBegin errors", "[attrib]") {
  Context c;
  GLint depth = -1, max_depth = 0;
  c.GetIntegerv(gl::MAX_ATTRIB_STACK_DEPTH, &max_depth);
  CHECK(max_depth == 16);
  for (int i = 0; i < 16; ++i) c.PushAttrib(gl::LIGHTING_BIT);
  CHECK(c.GetError() == gl::NO_ERROR);
  c.GetIntegerv(gl::ATTRIB_STACK_DEPTH, &depth);
  CHECK(depth == 16);
  c.PushAttrib(gl::LIGHTING_BIT);
  CHECK(c.GetError() == gl::STACK_OVERFLOW);
  for (int i = 0; i < 16; ++i) c.PopAttrib();
  CHECK(c.GetError() == gl::NO_ERROR);
  c.PopAttrib();
  CHECK(c.GetError() == gl::STACK_UNDERFLOW);
  c.Begin(gl::TRIANGLES);
  c.PushAttrib(gl::ALL_ATTRIB_BITS);
  CHECK(c.GetError() == gl::INVALID_OPERATION);
  c.End();
  c.GetIntegerv(gl::ATTRIB_STACK_DEPTH, &depth);
  CHECK(depth == 0);
}

TEST_CASE("glPushAttrib and glPopAttrib through the C API and inside a display list", "[attrib][capi]") {
  FflContext* context = fflCreateContext(8);
  fflMakeCurrent(context);
  const GLfloat green[4] = {0, 1, 0, 1};
  fflNewList(1, GL_COMPILE);
  fflPushAttrib(GL_LIGHTING_BIT);
  fflMaterialfv(GL_FRONT, GL_DIFFUSE, green);
  fflBegin(GL_POINTS);
  fflVertex3f(0, 0, 0);
  fflEnd();
  fflPopAttrib();
  fflEndList();
  fflCallList(1);
  GLfloat diffuse[4] = {};
  fflGetMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  CHECK(diffuse[0] == 0.8f);  // restored after the list's vertex
  CHECK(fflCapturedVertexCount() == 1);
  CHECK(ffl::current_capture()->states[0].front.diffuse == glm::vec4(0, 1, 0, 1));
  CHECK(fflGetError() == GL_NO_ERROR);
  fflDestroyContext(context);
}

TEST_CASE("lighting through nested glPushAttrib/glPopAttrib matches OSMesa per vertex within 1e-4", "[attrib][mesa]") {
  const char* text = R"(
    glMatrixMode(GL_MODELVIEW); glTranslatef(0, 0, -3);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 2, 1});
    glMaterialfv(GL_FRONT, GL_SPECULAR, {0.6, 0.6, 0.6, 1}); glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glColor3f(0.2, 0.5, 0.9);
    glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT);
      glEnable(GL_LIGHT1); glLightfv(GL_LIGHT1, GL_DIFFUSE, {0.9, 0.2, 0.1, 1});
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
      glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE); glEnable(GL_COLOR_MATERIAL);
      glColor3f(0.9, 0.9, 0.1);
      glPushAttrib(GL_ENABLE_BIT);
        glDisable(GL_LIGHT0); glEnable(GL_NORMALIZE);
        glBegin(GL_TRIANGLES);
          glNormal3f(0, 0, 2); glVertex3f(0, 0, 0); glVertex3f(1, 0, 0); glVertex3f(0, 1, 0);
        glEnd();
      glPopAttrib();
      glBegin(GL_TRIANGLES);
        glNormal3f(0, 0.3, 0.6); glVertex3f(0, 0, 0); glVertex3f(1, 0, 0); glVertex3f(0, 1, 0);
      glEnd();
    glPopAttrib();
    glBegin(GL_TRIANGLES);
      glNormal3f(0.3, 0, 1); glVertex3f(0, 0, 0); glVertex3f(1, 0, 0); glVertex3f(0, 1, 0);
    glEnd();
    glPopAttrib();
  )";
  const ParseResult parsed = parse_script(text, "attrib.glc");
  REQUIRE_FALSE(parsed.error);
  // Mesa keeps the GL_LIGHTi enables at glPopAttrib(GL_ENABLE_BIT) (the next test): matched here
  // so that every other restored value is diffed.
  const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact, ReferenceOptions{.match_mesa = true});
  const ShadeRun mesa = shade_osmesa(parsed.script);
  REQUIRE_FALSE(ours.error);
  REQUIRE_FALSE(mesa.error);
  REQUIRE(ours.rows.size() == 9);
  REQUIRE(mesa.rows.size() == 9);
  // The last glPopAttrib has nothing to pop: both say GL_STACK_UNDERFLOW.
  REQUIRE(ours.warnings.size() == 1);
  REQUIRE(mesa.warnings.size() == 1);
  CHECK(ours.warnings[0].message == mesa.warnings[0].message);
  const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
  CHECK(d.max_primary <= 1e-4);
  // The three triangles are lit differently, so each pop did something.
  CHECK(ours.rows[0].front != ours.rows[3].front);
  CHECK(ours.rows[3].front != ours.rows[6].front);
}

TEST_CASE("Mesa's glPopAttrib(GL_ENABLE_BIT) keeps GL_LIGHTi as it is, where GL 2.1 restores it", "[attrib][mesa]") {
  const ParseResult parsed = load_script(FFL_SOURCE_DIR "/docs/mesa_differences/pop_enable_lights.glc");
  REQUIRE_FALSE(parsed.error);
  const ShadeRun spec = shade_ffl(parsed.script, Precision::Exact);
  const ShadeRun matched = shade_ffl(parsed.script, Precision::Exact, ReferenceOptions{.match_mesa = true});
  const ShadeRun mesa = shade_osmesa(parsed.script);
  REQUIRE(spec.rows.size() == 3);
  REQUIRE(mesa.rows.size() == 3);
  CHECK(spec.rows[0].front.x == Approx(0.84));   // GL_LIGHT0 on again: 0.2 * 0.2 + 0.8 * 1
  CHECK(mesa.rows[0].front.x == Approx(0.04));   // ambient alone: GL_LIGHT0 still off
  CHECK(diff_rows(matched.rows, mesa.rows).max_primary <= 1e-6);
  // GL_LIGHTING_BIT restores the enable in Mesa too.
  std::string text = "glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glPushAttrib(GL_LIGHTING_BIT); glDisable(GL_LIGHT0);"
                     "glPopAttrib(); glBegin(GL_POINTS); glNormal3f(0, 0, 1); glVertex3f(0, 0, -2); glEnd();";
  const Script lighting_bit = parse_script(text, "lighting_bit.glc").script;
  CHECK(shade_osmesa(lighting_bit).rows[0].front.x == Approx(0.84));
}
