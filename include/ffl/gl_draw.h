/* Drawing what ffl's drop-in API captured (ffl/gl.h). Three ways, chosen per call: lit on the
 * CPU by ffl's reference and rasterised by GL, or drawn with the generated GLSL per vertex or
 * per fragment in an EGL surfaceless core-profile context (llvmpipe here, any EGL driver
 * elsewhere). This is the part that links GL: library ffl_draw, not the core ffl. */
#ifndef FFL_GL_DRAW_H
#define FFL_GL_DRAW_H

#include "ffl/gl.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  FFL_DRAW_CPU_PER_VERTEX = 0,
  FFL_DRAW_GLSL_PER_VERTEX = 1,
  FFL_DRAW_GLSL_PER_FRAGMENT = 2
} FflDrawPath;

/* Draws the current context's captured geometry into a width x height float RGBA image, bottom
 * row first (4 floats per pixel). The viewport is the whole image; colour clears to the colour
 * of the program's last glClear(GL_COLOR_BUFFER_BIT), or (0,0,0,0) if it cleared none.
 * Returns 0, or -1 with fflDrawError() saying why. */
int fflDrawCaptured(FflDrawPath path, int width, int height, GLfloat* rgba);
/* The same, written to an 8-bit PNG (atomically: nothing is left behind on failure). */
int fflDrawCapturedPNG(FflDrawPath path, int width, int height, const char* png_path);
/* The last error on this thread, or "". */
const char* fflDrawError(void);

#ifdef __cplusplus
}
#endif

#endif /* FFL_GL_DRAW_H */
