/* Preloaded (LD_PRELOAD) into a GLUT program built against freeglut and libGL: each
 * glutSwapBuffers first reads the back buffer back from the program's window, as the program
 * drew it, and writes it to FFL_GRAB_OUT as a binary PPM (top row first); after
 * FFL_GRAB_FRAMES frames (default 1) the program exits with status 0. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

#include <GL/gl.h>
#include <GL/glut.h>

static int frames_written;

static int write_frame(const char* path) {
  const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
  unsigned char* pixels = malloc((size_t)w * (size_t)h * 3);
  FILE* f = fopen(path, "wb");
  if (!pixels || !f) {
    fprintf(stderr, "grab_frame: cannot write %s\n", path);
    return 0;
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
  fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (int row = h - 1; row >= 0; --row) fwrite(pixels + (size_t)row * (size_t)w * 3, 1, (size_t)w * 3, f);
  fclose(f);
  free(pixels);
  return 1;
}

void glutSwapBuffers(void) {
  static void (*real_swap)(void);
  if (!real_swap) real_swap = (void (*)(void))dlsym(RTLD_NEXT, "glutSwapBuffers");
  const char* out = getenv("FFL_GRAB_OUT");
  const char* frames = getenv("FFL_GRAB_FRAMES");
  const int wanted = frames ? atoi(frames) : 1;
  if (out && !write_frame(out)) exit(2);
  real_swap();
  if (++frames_written >= wanted) exit(0);
}
