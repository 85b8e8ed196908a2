// Script stage: the GLU matrix helpers and the GLUT solids, issued as plain GL calls to any
// GlApi (ffl's Context, the OSMesa back ends). The call-script replayer and the C drop-in API
// both use them. Shapes and parameters follow GLU's and GLUT's documentation; the tessellation
// is ffl's own.
#pragma once

#include "ffl/gl_api.h"

namespace ffl {

// gluPerspective and gluLookAt: computed in double as GLU does and issued as one glMultMatrixd.
// Degenerate arguments (zero depth range, aspect or field of view) do nothing, as in GLU.
void glu_perspective(GlApi& api, double fovy_degrees, double aspect, double z_near, double z_far);
void glu_look_at(GlApi& api, double eye_x, double eye_y, double eye_z, double center_x, double center_y,
                 double center_z, double up_x, double up_y, double up_z);

void glut_solid_sphere(GlApi& api, double radius, int slices, int stacks);
void glut_solid_cube(GlApi& api, double size);
void glut_solid_torus(GlApi& api, double inner_radius, double outer_radius, int sides, int rings);
void glut_solid_cone(GlApi& api, double base, double height, int slices, int stacks);
void glut_solid_teapot(GlApi& api, double size);

// A signed integer component of `bits` bits as GL converts it to float (GL 2.1 table 2.9):
// (2c + 1) / (2^bits - 1), so that the range maps onto [-1, 1].
float signed_to_float(double c, int bits);

}  // namespace ffl
