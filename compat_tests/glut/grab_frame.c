/* Preloaded (LD_PRELOAD) into a GLUT program built against freeglut and libGL: each
 * glutSwapBuffers first reads the back buffer back from the program's window, as the program
 * drew it, and writes it to FFL_GRAB_OUT as an RGB PNG; after FFL_GRAB_FRAMES frames (default
 * 1) the program exits with status 0. Until then each swap asks for another redisplay, so that a
 * program that draws only on demand draws the frames asked for. With FFL_GRAB_CLOCK=1 it prints,
 * at exit, the wall and process CPU time of the frames after the first (from the end of the first
 * swap to the end of the last), which live_bench.sh turns into frame rates; FFL_GRAB_OUT may then
 * be left unset, so that no frame is read back.
 * A program that swaps with glXSwapBuffers itself (Xlib and GLX, no GLUT) is grabbed there, its
 * frame the size of its viewport; preloaded before libffl_gl, whose glXSwapBuffers counts frames. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/glut.h>
#include <png.h>

static int frames_written;
static struct timespec wall_start, cpu_start;

static double seconds_since(clockid_t clock, const struct timespec* start) {
  struct timespec now;
  clock_gettime(clock, &now);
  return (double)(now.tv_sec - start->tv_sec) + 1e-9 * (double)(now.tv_nsec - start->tv_nsec);
}

static int write_frame(const char* path, int w, int h) {
  unsigned char* pixels = malloc((size_t)w * (size_t)h * 3);
  png_image image = {0};
  int ok;
  if (!pixels) return 0;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
  image.version = PNG_IMAGE_VERSION;
  image.width = (png_uint_32)w;
  image.height = (png_uint_32)h;
  image.format = PNG_FORMAT_RGB;
  /* A negative stride: GL's rows run bottom to top. */
  ok = png_image_write_to_file(&image, path, 0, pixels, -(png_int_32)(w * 3), NULL);
  if (!ok) fprintf(stderr, "grab_frame: cannot write %s: %s\n", path, image.message);
  free(pixels);
  return ok;
}

static int in_glut_swap;  /* glutSwapBuffers's own glXSwapBuffers is not a frame of its own */

/* After each frame's swap: the clock, and the exit after the frames asked for. 1 while more are
 * wanted. */
static int frame_done(void) {
  const char* frames = getenv("FFL_GRAB_FRAMES");
  const int wanted = frames ? atoi(frames) : 1;
  const int clocked = getenv("FFL_GRAB_CLOCK") != NULL;
  if (clocked && frames_written == 0) {
    clock_gettime(CLOCK_MONOTONIC, &wall_start);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu_start);
  }
  if (++frames_written >= wanted) {
    if (clocked)
      fprintf(stderr, "grab_frame: %d frames after the first: %.6f s wall, %.6f s cpu\n", frames_written - 1,
              seconds_since(CLOCK_MONOTONIC, &wall_start), seconds_since(CLOCK_PROCESS_CPUTIME_ID, &cpu_start));
    exit(0);
  }
  return 1;
}

void glutSwapBuffers(void) {
  static void (*real_swap)(void);
  if (!real_swap) real_swap = (void (*)(void))dlsym(RTLD_NEXT, "glutSwapBuffers");
  const char* out = getenv("FFL_GRAB_OUT");
  if (out && !write_frame(out, glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))) exit(2);
  in_glut_swap = 1;
  real_swap();
  in_glut_swap = 0;
  if (frame_done()) glutPostRedisplay();
}

void glXSwapBuffers(Display* display, GLXDrawable drawable) {
  static void (*real_swap)(Display*, GLXDrawable);
  if (!real_swap) real_swap = (void (*)(Display*, GLXDrawable))dlsym(RTLD_NEXT, "glXSwapBuffers");
  if (in_glut_swap) {
    real_swap(display, drawable);
    return;
  }
  const char* out = getenv("FFL_GRAB_OUT");
  GLint viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_VIEWPORT, viewport);
  if (out && !write_frame(out, viewport[2], viewport[3])) exit(2);
  real_swap(display, drawable);
  frame_done();
}
