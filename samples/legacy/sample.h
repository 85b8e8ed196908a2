/* Shared by the classic sample programs. The one line that a port to ffl changes is the GL
 * include: the samples are built once against OSMesa's GL and once, with FFL_DROP_IN defined,
 * against ffl's drop-in API, from the same sources. */
#ifndef FFL_SAMPLE_H
#define FFL_SAMPLE_H

#ifdef FFL_DROP_IN
#include "ffl/gl_names.h"
#else
#include <GL/gl.h>
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Each sample defines these two: its name (for file names) and the frame it draws, in legacy
 * GL 1.x calls, into a square window. */
extern const char* sample_name;
void sample_display(void);

/* A sphere of `slices` x `stacks` quads with unit normals, drawn with glBegin(GL_QUAD_STRIP),
 * as many GL 1.x programs drew theirs before GLU was at hand. */
void sample_sphere(double radius, int slices, int stacks);

#ifdef __cplusplus
}
#endif

#endif
