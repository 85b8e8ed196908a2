// Every GLU quadric and every freeglut shape, vertex for vertex against what Debian's libGLU and
// freeglut emit. This program defines the GL entry points those libraries call (glBegin,
// glNormal3f, glVertexPointer, glDrawElements, ...): an executable's symbols come first in the
// dynamic lookup, so libGLU's and freeglut's calls land here and are recorded, arrays expanded
// into the vertices they draw. ffl's own quadrics and shapes are recorded from a Context. Both
// sides start each shape with the normal (7, 7, 7), so a normal a shape leaves unset, or sets
// late, shows; and both end it with one point, so the normal it leaves behind is compared too.
//
// Compared: the primitives' modes and vertex counts exactly, positions and normals within
// kTolerance (libGLU and freeglut round their sine tables in float, ffl in its own order).
// freeglut's shapes need a window (it reads the current one): run under Xvfb, or pass --glu-only.
// --verbose prints every case; FFL_SHAPES_FIRST_INEXACT=1 also each case's first vertex that is
// not bit for bit the reference's.
#include <GL/freeglut.h>
#include <GL/glu.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/glu.h"

namespace {

constexpr float kTolerance = 2e-6f;

struct Vertex {
  glm::vec3 position, normal;
};
struct Primitive {
  GLenum mode;
  std::vector<Vertex> vertices;
};
using Geometry = std::vector<Primitive>;

// What libGLU and freeglut sent to the GL entry points below.
struct Recorded {
  Geometry geometry;
  glm::vec3 normal{7.0f};
  bool vertex_array = false, normal_array = false;
  const char* vertices = nullptr;
  const char* normals = nullptr;
  GLsizei vertex_stride = 0, normal_stride = 0;
  GLint vertex_size = 3;
  bool unexpected = false;  // a call this recorder does not model
} g_recorded;

void record_vertex(glm::vec3 position) {
  if (g_recorded.geometry.empty()) { g_recorded.unexpected = true; return; }
  g_recorded.geometry.back().vertices.push_back({position, g_recorded.normal});
}

void record_element(GLint i) {
  const auto* v = reinterpret_cast<const GLfloat*>(
      g_recorded.vertices + i * (g_recorded.vertex_stride ? g_recorded.vertex_stride : g_recorded.vertex_size * 4));
  if (g_recorded.normal_array) {
    const auto* n = reinterpret_cast<const GLfloat*>(g_recorded.normals + i * (g_recorded.normal_stride ? g_recorded.normal_stride : 12));
    g_recorded.normal = glm::vec3(n[0], n[1], n[2]);
  }
  record_vertex(glm::vec3(v[0], v[1], g_recorded.vertex_size > 2 ? v[2] : 0.0f));
}

}  // namespace

extern "C" {
void glBegin(GLenum mode) { g_recorded.geometry.push_back({mode, {}}); }
void glEnd(void) {}
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { g_recorded.normal = glm::vec3(x, y, z); }
void glNormal3fv(const GLfloat* v) { glNormal3f(v[0], v[1], v[2]); }
void glVertex2f(GLfloat x, GLfloat y) { record_vertex(glm::vec3(x, y, 0.0f)); }
void glVertex2fv(const GLfloat* v) { glVertex2f(v[0], v[1]); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { record_vertex(glm::vec3(x, y, z)); }
void glVertex3fv(const GLfloat* v) { glVertex3f(v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat, GLfloat) {}
void glEnableClientState(GLenum array) {
  if (array == GL_VERTEX_ARRAY) g_recorded.vertex_array = true;
  if (array == GL_NORMAL_ARRAY) g_recorded.normal_array = true;
}
void glDisableClientState(GLenum array) {
  if (array == GL_VERTEX_ARRAY) g_recorded.vertex_array = false;
  if (array == GL_NORMAL_ARRAY) g_recorded.normal_array = false;
}
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  if (type != GL_FLOAT) g_recorded.unexpected = true;
  g_recorded.vertex_size = size;
  g_recorded.vertex_stride = stride;
  g_recorded.vertices = static_cast<const char*>(pointer);
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* pointer) {
  if (type != GL_FLOAT) g_recorded.unexpected = true;
  g_recorded.normal_stride = stride;
  g_recorded.normals = static_cast<const char*>(pointer);
}
void glTexCoordPointer(GLint, GLenum, GLsizei, const GLvoid*) {}
// After an array draw GL keeps the current normal from before it (Mesa does; GL 2.1 leaves it
// indeterminate), so the normal a shape leaves behind is that one.
void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (!g_recorded.vertex_array) { g_recorded.unexpected = true; return; }
  const glm::vec3 kept = g_recorded.normal;
  glBegin(mode);
  for (GLint i = first; i < first + count; ++i) record_element(i);
  g_recorded.normal = kept;
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  if (!g_recorded.vertex_array || type != GL_UNSIGNED_SHORT) { g_recorded.unexpected = true; return; }
  const glm::vec3 kept = g_recorded.normal;
  glBegin(mode);
  for (GLsizei i = 0; i < count; ++i) record_element(static_cast<const GLushort*>(indices)[i]);
  g_recorded.normal = kept;
}
}

namespace {

Geometry reference_geometry(const std::function<void()>& draw) {
  g_recorded.geometry.clear();
  g_recorded.normal = glm::vec3(7.0f);
  draw();
  glBegin(GL_POINTS);
  glVertex3f(0, 0, 0);
  return g_recorded.geometry;
}

Geometry ffl_geometry(const std::function<void(ffl::GlApi&)>& draw) {
  ffl::Context context;
  ffl::Capture capture;
  ffl::CaptureListener listener(capture);
  context.set_vertex_listener(&listener);
  context.Normal3f(7, 7, 7);
  draw(context);
  context.Begin(GL_POINTS);
  context.Vertex4f(0, 0, 0, 1);
  context.End();
  Geometry out;
  for (const ffl::CapturedPrimitive& p : capture.primitives) {
    out.push_back({p.mode, {}});
    for (std::uint32_t i = p.first; i < p.first + p.count; ++i) {
      const ffl::CapturedVertex& v = capture.vertices[i];
      out.back().vertices.push_back({glm::vec3(v.position), v.normal});
    }
  }
  return out;
}

// The largest component difference; a NaN matches only a NaN (freeglut's teaspoon has NaN
// normals at its tip, where the patch's tangents vanish; ffl issues the same).
float largest(glm::vec3 a, glm::vec3 b) {
  float d = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::isnan(a[k]) || std::isnan(b[k])) {
      if (std::isnan(a[k]) != std::isnan(b[k])) return INFINITY;
      continue;
    }
    d = std::max(d, std::fabs(a[k] - b[k]));
  }
  return d;
}
bool same(glm::vec3 a, glm::vec3 b) { return largest(a, b) == 0.0f; }

// The first difference, or "" when the two agree; `worst` gets the largest value difference.
std::size_t g_inexact = 0;  // vertices not bit for bit the reference's (printed with --verbose)

std::string compare(const Geometry& want, const Geometry& got, bool normals, float& worst) {
  worst = 0;
  g_inexact = 0;
  if (want.size() != got.size())
    return std::to_string(want.size()) + " primitives in the reference, " + std::to_string(got.size()) + " in ffl";
  for (std::size_t p = 0; p < want.size(); ++p) {
    const std::string where = "primitive " + std::to_string(p);
    if (want[p].mode != got[p].mode)
      return where + ": mode " + std::to_string(want[p].mode) + " in the reference, " + std::to_string(got[p].mode) + " in ffl";
    if (want[p].vertices.size() != got[p].vertices.size())
      return where + ": " + std::to_string(want[p].vertices.size()) + " vertices in the reference, " +
             std::to_string(got[p].vertices.size()) + " in ffl";
    for (std::size_t v = 0; v < want[p].vertices.size(); ++v) {
      const Vertex& a = want[p].vertices[v];
      const Vertex& b = got[p].vertices[v];
      const float d = std::max(largest(a.position, b.position), normals ? largest(a.normal, b.normal) : 0.0f);
      worst = std::max(worst, d);
      if (!same(a.position, b.position) || (normals && !same(a.normal, b.normal))) {
        if (g_inexact++ == 0 && std::getenv("FFL_SHAPES_FIRST_INEXACT"))
          std::printf("  first inexact: reference (%.9g %.9g %.9g) n (%.9g %.9g %.9g), ffl (%.9g %.9g %.9g) n (%.9g %.9g %.9g)\n",
                      a.position.x, a.position.y, a.position.z, a.normal.x, a.normal.y, a.normal.z, b.position.x,
                      b.position.y, b.position.z, b.normal.x, b.normal.y, b.normal.z);
      }
      if (!(d <= kTolerance)) {
        char text[320];
        std::snprintf(text, sizeof text, "%s vertex %zu: reference (%.7g %.7g %.7g) n (%.7g %.7g %.7g), ffl (%.7g %.7g %.7g) n (%.7g %.7g %.7g)",
                      where.c_str(), v, a.position.x, a.position.y, a.position.z, a.normal.x, a.normal.y, a.normal.z,
                      b.position.x, b.position.y, b.position.z, b.normal.x, b.normal.y, b.normal.z);
        return text;
      }
    }
  }
  return "";
}

struct Case {
  std::string name;
  std::function<void()> reference;
  std::function<void(ffl::GlApi&)> ffl;
  // Under GLU_FLAT, libGLU's spheres and cylinders drawn as lines or points read normal tables
  // it fills only for GLU_SMOOTH (it issues whatever memory holds); ffl gives the smooth
  // normal. There the positions and primitives are compared, not the normals.
  bool normals = true;
};

std::vector<Case> quadric_cases() {
  std::vector<Case> cases;
  const GLenum normal_modes[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
  const GLenum orientations[] = {GLU_OUTSIDE, GLU_INSIDE};
  const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
  struct Tessellation { int slices, stacks; };
  const Tessellation tessellations[] = {{3, 1}, {5, 2}, {7, 4}, {16, 9}};
  for (GLenum normals : normal_modes)
    for (GLenum orientation : orientations)
      for (GLenum style : styles)
        for (Tessellation t : tessellations) {
          const std::string mode = std::string(normals == GLU_SMOOTH ? "smooth" : normals == GLU_FLAT ? "flat" : "none") +
                                   (orientation == GLU_OUTSIDE ? ",outside" : ",inside") +
                                   (style == GLU_FILL ? ",fill" : style == GLU_LINE ? ",line" : style == GLU_SILHOUETTE ? ",silhouette" : ",point") +
                                   "," + std::to_string(t.slices) + "x" + std::to_string(t.stacks);
          const ffl::Quadric quadric{normals, orientation, style};
          auto glu = [=](const std::function<void(GLUquadric*)>& draw) {
            return [=] {
              GLUquadric* q = gluNewQuadric();
              gluQuadricNormals(q, normals);
              gluQuadricOrientation(q, orientation);
              gluQuadricDrawStyle(q, style);
              draw(q);
              gluDeleteQuadric(q);
            };
          };
          const int sl = t.slices, st = t.stacks;
          const bool defined_normals = !(normals == GLU_FLAT && style != GLU_FILL);
          cases.push_back({"gluSphere " + mode, glu([=](GLUquadric* q) { gluSphere(q, 1.5, sl, st); }),
                           [=](ffl::GlApi& api) { ffl::glu_sphere(api, quadric, 1.5, sl, st); }, defined_normals});
          cases.push_back({"gluCylinder " + mode, glu([=](GLUquadric* q) { gluCylinder(q, 1.0, 0.5, 2.0, sl, st); }),
                           [=](ffl::GlApi& api) { ffl::glu_cylinder(api, quadric, 1.0, 0.5, 2.0, sl, st); }, defined_normals});
          cases.push_back({"gluCylinder cone " + mode, glu([=](GLUquadric* q) { gluCylinder(q, 0.0, 1.0, 1.0, sl, st); }),
                           [=](ffl::GlApi& api) { ffl::glu_cylinder(api, quadric, 0.0, 1.0, 1.0, sl, st); }, defined_normals});
          cases.push_back({"gluDisk " + mode, glu([=](GLUquadric* q) { gluDisk(q, 0.5, 1.25, sl, st); }),
                           [=](ffl::GlApi& api) { ffl::glu_disk(api, quadric, 0.5, 1.25, sl, st); }});
          cases.push_back({"gluDisk solid " + mode, glu([=](GLUquadric* q) { gluDisk(q, 0.0, 1.25, sl, st); }),
                           [=](ffl::GlApi& api) { ffl::glu_disk(api, quadric, 0.0, 1.25, sl, st); }});
          cases.push_back({"gluPartialDisk " + mode, glu([=](GLUquadric* q) { gluPartialDisk(q, 0.5, 1.0, sl, st, 30, 120); }),
                           [=](ffl::GlApi& api) { ffl::glu_partial_disk(api, quadric, 0.5, 1.0, sl, st, 30, 120); }});
          cases.push_back({"gluPartialDisk solid " + mode, glu([=](GLUquadric* q) { gluPartialDisk(q, 0.0, 1.0, sl, st, -45, 90); }),
                           [=](ffl::GlApi& api) { ffl::glu_partial_disk(api, quadric, 0.0, 1.0, sl, st, -45, 90); }});
          cases.push_back({"gluPartialDisk backwards " + mode, glu([=](GLUquadric* q) { gluPartialDisk(q, 0.25, 1.0, sl, st, 200, -150); }),
                           [=](ffl::GlApi& api) { ffl::glu_partial_disk(api, quadric, 0.25, 1.0, sl, st, 200, -150); }});
          cases.push_back({"gluPartialDisk full " + mode, glu([=](GLUquadric* q) { gluPartialDisk(q, 0.5, 1.0, sl, st, 10, 400); }),
                           [=](ffl::GlApi& api) { ffl::glu_partial_disk(api, quadric, 0.5, 1.0, sl, st, 10, 400); }});
        }
  // GLU's limits: too few slices or stacks, or a negative radius, draw nothing.
  const ffl::Quadric plain{};
  cases.push_back({"gluSphere 1 slice", [] { GLUquadric* q = gluNewQuadric(); gluSphere(q, 1, 1, 4); gluDeleteQuadric(q); },
                   [=](ffl::GlApi& api) { ffl::glu_sphere(api, plain, 1, 1, 4); }});
  cases.push_back({"gluSphere 0 stacks", [] { GLUquadric* q = gluNewQuadric(); gluSphere(q, 1, 6, 0); gluDeleteQuadric(q); },
                   [=](ffl::GlApi& api) { ffl::glu_sphere(api, plain, 1, 6, 0); }});
  cases.push_back({"gluCylinder negative", [] { GLUquadric* q = gluNewQuadric(); gluCylinder(q, -1, 1, 1, 6, 2); gluDeleteQuadric(q); },
                   [=](ffl::GlApi& api) { ffl::glu_cylinder(api, plain, -1, 1, 1, 6, 2); }});
  cases.push_back({"gluDisk inner > outer", [] { GLUquadric* q = gluNewQuadric(); gluDisk(q, 2, 1, 6, 2); gluDeleteQuadric(q); },
                   [=](ffl::GlApi& api) { ffl::glu_disk(api, plain, 2, 1, 6, 2); }});
  cases.push_back({"gluSphere 300 slices", [] { GLUquadric* q = gluNewQuadric(); gluSphere(q, 1, 300, 300); gluDeleteQuadric(q); },
                   [=](ffl::GlApi& api) { ffl::glu_sphere(api, plain, 1, 300, 300); }});
  return cases;
}

std::vector<Case> glut_cases() {
  std::vector<Case> cases;
  struct Tessellation { int a, b; };
  const Tessellation tessellations[] = {{1, 1}, {2, 1}, {3, 2}, {4, 3}, {7, 4}, {12, 4}, {16, 9}, {0, 5}};
  for (const bool wire : {false, true}) {
    const std::string form = wire ? "glutWire" : "glutSolid";
    for (Tessellation t : tessellations) {
      const std::string n = " " + std::to_string(t.a) + "x" + std::to_string(t.b);
      const int a = t.a, b = t.b;
      cases.push_back({form + "Sphere" + n, [=] { (wire ? glutWireSphere : glutSolidSphere)(1.25, a, b); },
                       [=](ffl::GlApi& api) { ffl::glut_sphere(api, wire, 1.25, a, b); }});
      cases.push_back({form + "Cone" + n, [=] { (wire ? glutWireCone : glutSolidCone)(0.75, 1.5, a, b); },
                       [=](ffl::GlApi& api) { ffl::glut_cone(api, wire, 0.75, 1.5, a, b); }});
      cases.push_back({form + "Cylinder" + n, [=] { (wire ? glutWireCylinder : glutSolidCylinder)(0.5, 2.0, a, b); },
                       [=](ffl::GlApi& api) { ffl::glut_cylinder(api, wire, 0.5, 2.0, a, b); }});
      cases.push_back({form + "Torus" + n, [=] { (wire ? glutWireTorus : glutSolidTorus)(0.3, 1.1, a, b); },
                       [=](ffl::GlApi& api) { ffl::glut_torus(api, wire, 0.3, 1.1, a, b); }});
    }
    cases.push_back({form + "Cube", [=] { (wire ? glutWireCube : glutSolidCube)(1.5); },
                     [=](ffl::GlApi& api) { ffl::glut_cube(api, wire, 1.5); }});
    cases.push_back({form + "Tetrahedron", [=] { (wire ? glutWireTetrahedron : glutSolidTetrahedron)(); },
                     [=](ffl::GlApi& api) { ffl::glut_tetrahedron(api, wire); }});
    cases.push_back({form + "Octahedron", [=] { (wire ? glutWireOctahedron : glutSolidOctahedron)(); },
                     [=](ffl::GlApi& api) { ffl::glut_octahedron(api, wire); }});
    cases.push_back({form + "Dodecahedron", [=] { (wire ? glutWireDodecahedron : glutSolidDodecahedron)(); },
                     [=](ffl::GlApi& api) { ffl::glut_dodecahedron(api, wire); }});
    cases.push_back({form + "Icosahedron", [=] { (wire ? glutWireIcosahedron : glutSolidIcosahedron)(); },
                     [=](ffl::GlApi& api) { ffl::glut_icosahedron(api, wire); }});
    cases.push_back({form + "RhombicDodecahedron", [=] { (wire ? glutWireRhombicDodecahedron : glutSolidRhombicDodecahedron)(); },
                     [=](ffl::GlApi& api) { ffl::glut_rhombic_dodecahedron(api, wire); }});
    for (double size : {1.0, 0.4}) {
      const std::string n = " " + std::to_string(size).substr(0, 3);
      cases.push_back({form + "Teapot" + n, [=] { (wire ? glutWireTeapot : glutSolidTeapot)(size); },
                       [=](ffl::GlApi& api) { ffl::glut_teapot(api, wire, size); }});
      cases.push_back({form + "Teacup" + n, [=] { (wire ? glutWireTeacup : glutSolidTeacup)(size); },
                       [=](ffl::GlApi& api) { ffl::glut_teacup(api, wire, size); }});
      cases.push_back({form + "Teaspoon" + n, [=] { (wire ? glutWireTeaspoon : glutSolidTeaspoon)(size); },
                       [=](ffl::GlApi& api) { ffl::glut_teaspoon(api, wire, size); }});
    }
    for (int levels : {0, 1, 2, 3}) {
      cases.push_back({form + "SierpinskiSponge " + std::to_string(levels),
                       [=] {
                         GLdouble offset[3] = {0.25, -0.5, 0.125};
                         (wire ? glutWireSierpinskiSponge : glutSolidSierpinskiSponge)(levels, offset, 1.5);
                       },
                       [=](ffl::GlApi& api) {
                         const double offset[3] = {0.25, -0.5, 0.125};
                         ffl::glut_sierpinski_sponge(api, wire, levels, offset, 1.5);
                       }});
    }
  }
  return cases;
}

}  // namespace

int main(int argc, char** argv) {
  bool glu_only = false, verbose = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--glu-only")) glu_only = true;
    else if (!std::strcmp(argv[i], "--verbose")) verbose = true;
    else {
      std::fprintf(stderr, "usage: %s [--glu-only] [--verbose]\n", argv[0]);
      return 2;
    }
  }
  std::vector<Case> cases = quadric_cases();
  if (!glu_only) {
    // freeglut draws only into a window of its own.
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(16, 16);
    glutCreateWindow("ffl_shape_check");
    for (Case& c : glut_cases()) cases.push_back(std::move(c));
  }
  int failures = 0;
  float worst_all = 0;
  std::size_t vertices = 0, glu_inexact = 0, glut_inexact = 0;
  for (const Case& c : cases) {
    const Geometry want = reference_geometry(c.reference);
    const Geometry got = ffl_geometry(c.ffl);
    float worst = 0;
    std::string diff = g_recorded.unexpected ? "the reference made a call this recorder does not model" : compare(want, got, c.normals, worst);
    g_recorded.unexpected = false;
    for (const Primitive& p : want) vertices += p.vertices.size();
    (c.name.rfind("glut", 0) == 0 ? glut_inexact : glu_inexact) += g_inexact;
    worst_all = std::max(worst_all, worst);
    if (!diff.empty()) {
      ++failures;
      std::printf("FAIL %s: %s\n", c.name.c_str(), diff.c_str());
    } else if (verbose) {
      std::printf("ok   %s: %zu primitives, largest difference %.3g, %zu vertices not bit for bit\n", c.name.c_str(), want.size(),
                  worst, g_inexact);
    }
  }
  std::printf("shapes: %zu cases, %zu reference vertices, %d failures, largest difference %.3g (tolerance %.3g)\n",
              cases.size(), vertices, failures, worst_all, kTolerance);
  std::printf("not bit for bit: %zu libGLU vertices, %zu freeglut vertices\n", glu_inexact, glut_inexact);
  return failures == 0 ? 0 : 1;
}
