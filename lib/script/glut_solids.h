// Script stage: the GLUT solids as immediate-mode geometry with normals, issued to a GlApi.
// Shapes and parameters follow GLUT's documentation; the tessellation is ffl's own.
#pragma once

#include "ffl/gl_api.h"

namespace ffl {

void glut_solid_sphere(GlApi& api, double radius, int slices, int stacks);
void glut_solid_cube(GlApi& api, double size);
void glut_solid_torus(GlApi& api, double inner_radius, double outer_radius, int sides, int rings);
void glut_solid_cone(GlApi& api, double base, double height, int slices, int stacks);
void glut_solid_teapot(GlApi& api, double size);

}  // namespace ffl
