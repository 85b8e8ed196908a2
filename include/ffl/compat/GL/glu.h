/* <GL/glu.h> for a program ported to ffl without editing it (see compat/GL/gl.h). */
#include "ffl/gl_names.h"
