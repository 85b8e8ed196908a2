/* <GL/glut.h> for a program ported to ffl without editing it (see compat/GL/gl.h). */
#include "ffl/glut.h"
