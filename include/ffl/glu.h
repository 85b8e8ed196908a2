// Script stage: the GLU matrix helpers and quadrics and the GLUT shapes, issued as plain GL calls
// to any GlApi (ffl's Context, the OSMesa back ends). The call-script replayer and the C drop-in
// API both use them. The quadrics are vertex for vertex what Debian's libGLU draws.
#pragma once

#include "ffl/gl_api.h"

namespace ffl {

// gluPerspective and gluLookAt: computed in double as GLU does and issued as one glMultMatrixd.
// Degenerate arguments (zero depth range, aspect or field of view) do nothing, as in GLU.
void glu_perspective(GlApi& api, double fovy_degrees, double aspect, double z_near, double z_far);
void glu_look_at(GlApi& api, double eye_x, double eye_y, double eye_z, double center_x, double center_y,
                 double center_z, double up_x, double up_y, double up_z);

// GLU's quadric enums, with glu.h's values.
namespace glu {
inline constexpr GLenum SMOOTH = 100000, FLAT = 100001, NONE = 100002;
inline constexpr GLenum POINT = 100010, LINE = 100011, FILL = 100012, SILHOUETTE = 100013;
inline constexpr GLenum OUTSIDE = 100020, INSIDE = 100021;
inline constexpr GLenum INVALID_ENUM = 100900, INVALID_VALUE = 100901;
}  // namespace glu

// A GLU quadric's drawing settings (gluQuadricNormals, gluQuadricOrientation,
// gluQuadricDrawStyle). Texture coordinates are not modelled.
struct Quadric {
  GLenum normals = glu::SMOOTH;
  GLenum orientation = glu::OUTSIDE;
  GLenum draw_style = glu::FILL;
};

// gluSphere, gluCylinder, gluDisk and gluPartialDisk. Each returns 0, or the GLU error that
// libGLU reports to the quadric's error callback (then nothing is drawn): GLU_INVALID_VALUE for
// fewer than 2 slices, fewer than 1 stack or loop, or a negative radius or height (a disk's
// inner radius above its outer too). Counts above 239 are clamped to 239, as in libGLU.
// Under GLU_FLAT, lines and points (which have no faces) take the smooth normal.
GLenum glu_sphere(GlApi& api, const Quadric& q, double radius, int slices, int stacks);
GLenum glu_cylinder(GlApi& api, const Quadric& q, double base, double top, double height, int slices, int stacks);
GLenum glu_disk(GlApi& api, const Quadric& q, double inner, double outer, int slices, int loops);
GLenum glu_partial_disk(GlApi& api, const Quadric& q, double inner, double outer, int slices, int loops,
                        double start_degrees, double sweep_degrees);

// freeglut's shapes, vertex for vertex as Debian's freeglut 3 draws them (glutSolid* and, with
// `wire`, glutWire*). Counts below 1 draw nothing.
void glut_sphere(GlApi& api, bool wire, double radius, int slices, int stacks);
void glut_cone(GlApi& api, bool wire, double base, double height, int slices, int stacks);
void glut_cylinder(GlApi& api, bool wire, double radius, double height, int slices, int stacks);
void glut_torus(GlApi& api, bool wire, double inner_radius, double outer_radius, int sides, int rings);
void glut_cube(GlApi& api, bool wire, double size);
void glut_tetrahedron(GlApi& api, bool wire);
void glut_octahedron(GlApi& api, bool wire);
void glut_dodecahedron(GlApi& api, bool wire);
void glut_icosahedron(GlApi& api, bool wire);
void glut_rhombic_dodecahedron(GlApi& api, bool wire);
// 4^levels tetrahedra; a negative level draws nothing.
void glut_sierpinski_sponge(GlApi& api, bool wire, int levels, const double offset[3], double scale);
// The Newell teaset: bicubic patches on an 8 x 8 grid (10 x 10 for the wire forms).
void glut_teapot(GlApi& api, bool wire, double size);
void glut_teacup(GlApi& api, bool wire, double size);
void glut_teaspoon(GlApi& api, bool wire, double size);

// A signed integer component of `bits` bits as GL converts it to float (GL 2.1 table 2.9):
// (2c + 1) / (2^bits - 1), so that the range maps onto [-1, 1].
float signed_to_float(double c, int bits);

}  // namespace ffl
