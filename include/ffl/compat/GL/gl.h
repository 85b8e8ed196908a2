/* <GL/gl.h> for a program ported to ffl without editing it: put ffl's include/ffl/compat
 * directory first on the include path. */
#include "ffl/gl_names.h"
