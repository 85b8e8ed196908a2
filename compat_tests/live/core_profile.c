/* A legacy lighting program with no window of its own, built twice from this one source: against
 * OSMesa (Mesa's fixed function draws it) and against libffl_gl.so in an EGL surfaceless
 * core-profile context, where the driver has no glBegin, glLight or glMaterial and ffl supplies
 * them. Each build draws the same frame into a WIDTH x HEIGHT RGBA8 buffer and writes it to the
 * PNG it is given; the test compares the two. The ffl build also checks GL's answers to bad
 * input: ffl's errors for the state it owns, the driver's for the rest, and, given THREADS,
 * draws the frame again in that many contexts on as many threads at once.
 * usage: core_profile OUT.png [THREADS] */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef FFL_LIVE_OSMESA
#include <GL/osmesa.h>
#else
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <pthread.h>
#endif
#include <GL/gl.h>
#include <GL/glext.h>

enum { WIDTH = 160, HEIGHT = 120 };

/* A lit strip along the bottom with an 8 x 8 checkerboard on texture unit 0 in GL_MODULATE (as
 * the glPopAttrib before put it back), its coordinates scaled by the texture matrix; the quad is
 * compiled into a display list, and the texture enable is undone by glPopAttrib. */
static void draw_textured_strip(void) {
  static unsigned char texels[8 * 8 * 4];
  for (int i = 0; i < 8 * 8; ++i) {
    const int dark = ((i % 8) + (i / 8)) % 2;
    texels[4 * i + 0] = dark ? 60 : 250;
    texels[4 * i + 1] = dark ? 90 : 240;
    texels[4 * i + 2] = dark ? 200 : 120;
    texels[4 * i + 3] = 255;
  }
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  const GLfloat white[] = {1, 1, 1, 1};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_QUADS);
  glNormal3f(0, 0.6f, 0.8f);
  glTexCoord2f(0, 0);
  glVertex3f(-2.1f, -1.75f, 0.3f);
  glTexCoord2f(1, 0);
  glVertex3f(2.1f, -1.75f, 0.3f);
  glTexCoord2f(1, 0.25f);
  glVertex3f(2.1f, -1.1f, -0.2f);
  glTexCoord2f(0, 0.25f);
  glVertex3f(-2.1f, -1.1f, -0.2f);
  glEnd();
  glEndList();
  glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT);
  glEnable(GL_TEXTURE_2D); /* GL_MODULATE: draw_environments's modes were popped */
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(2, 2, 1);
  glMatrixMode(GL_MODELVIEW);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);
  glCallList(list);
  glPopAttrib();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDeleteLists(list, 1);
  glDeleteTextures(1, &texture);
}

/* A row of lit quads across the top, each textured on unit 0 in another environment and over
 * another base format, and blended by the alpha that gives: GL_REPLACE over an RGB texture (the
 * fragment's alpha, 0.6, stays) and over an RGBA one (the texture's), GL_DECAL over RGBA (the
 * texel laid over the lit colour by its alpha) and GL_ADD over RGB. 2 x 2 textures filtered
 * linearly, so that each quad is a smooth blend of four texels. */
static void draw_environments(void) {
  static const unsigned char rgb[2 * 2 * 3] = {250, 40, 40, 40, 250, 40, 40, 40, 250, 230, 230, 60};
  static const unsigned char rgba[2 * 2 * 4] = {250, 200, 40, 30, 60, 220, 250, 250, 240, 90, 200, 140, 20, 20, 20, 200};
  const GLfloat material[] = {0.3f, 0.5f, 0.9f, 0.6f};
  const struct {
    GLenum env;
    int textured_rgba;
  } quads[] = {{GL_REPLACE, 0}, {GL_REPLACE, 1}, {GL_DECAL, 1}, {GL_ADD, 0}};
  GLuint textures[2];
  glGenTextures(2, textures);
  for (int t = 0; t < 2; ++t) {
    glBindTexture(GL_TEXTURE_2D, textures[t]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (t) glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    else glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  }
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT | GL_TEXTURE_BIT);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, material);
  for (int i = 0; i < 4; ++i) {
    const float x = -2.2f + 1.12f * (float)i;
    glBindTexture(GL_TEXTURE_2D, textures[quads[i].textured_rgba]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)quads[i].env);
    glBegin(GL_QUADS);
    glNormal3f(0.2f, 0.3f, 0.9f);
    glTexCoord2f(0.25f, 0.25f);
    glVertex3f(x, 1.15f, 0);
    glTexCoord2f(0.75f, 0.25f);
    glVertex3f(x + 1.0f, 1.15f, 0);
    glTexCoord2f(0.75f, 0.75f);
    glVertex3f(x + 1.0f, 1.65f, 0);
    glTexCoord2f(0.25f, 0.75f);
    glVertex3f(x, 1.65f, 0);
    glEnd();
  }
  glPopAttrib(); /* and with it GL_TEXTURE_ENV_MODE, back to GL_MODULATE */
  glDeleteTextures(2, textures);
}

/* The legacy code: two lights, two materials, a smooth sphere of quad strips and a flat-shaded
 * fan, all in immediate mode, with a display list and push/pop attrib on the way, and then the
 * row of texture environments and the textured strip. */
static void sphere(float radius, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    const float a0 = (float)M_PI * i / stacks - (float)M_PI / 2, a1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const float b = 2 * (float)M_PI * j / slices;
      glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
      glVertex3f(radius * cosf(a1) * cosf(b), radius * sinf(a1), radius * cosf(a1) * sinf(b));
      glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
      glVertex3f(radius * cosf(a0) * cosf(b), radius * sinf(a0), radius * cosf(a0) * sinf(b));
    }
    glEnd();
  }
}

static void draw_scene(void) {
  const GLfloat white[] = {1, 1, 1, 1}, warm[] = {1.0f, 0.7f, 0.4f, 1}, position0[] = {2, 3, 4, 0};
  const GLfloat position1[] = {-3, -1, 2, 1}, red[] = {0.8f, 0.1f, 0.1f, 1}, blue[] = {0.1f, 0.2f, 0.9f, 1};
  const GLfloat grey[] = {0.2f, 0.2f, 0.2f, 1};
  glViewport(0, 0, WIDTH, HEIGHT);
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -6);
  glLightfv(GL_LIGHT0, GL_POSITION, position0);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT1, GL_POSITION, position1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);

  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  sphere(1.0f, 24, 16);
  glEndList();

  glPushMatrix();
  glTranslatef(-1.1f, 0, 0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
  glCallList(list);
  glPopMatrix();

  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_FLAT);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, grey);
  glPushMatrix();
  glTranslatef(1.2f, 0, 0);
  glRotatef(30, 1, 0, 0);
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0, 0, 1);
  glVertex3f(0, 0, 0.6f);
  for (int k = 0; k <= 8; ++k) {
    const float a = 2 * (float)M_PI * k / 8;
    glNormal3f(cosf(a), sinf(a), 0.4f);
    glVertex3f(0.9f * cosf(a), 0.9f * sinf(a), 0);
  }
  glEnd();
  glPopMatrix();
  glPopAttrib();
  glDeleteLists(list, 1);
  draw_environments();
  draw_textured_strip();
}

static int write_png(const char* path, const unsigned char* rgba) {
  png_image image;
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = WIDTH;
  image.height = HEIGHT;
  image.format = PNG_FORMAT_RGBA;
  if (!png_image_write_to_file(&image, path, 0, rgba, -(png_int_32)(WIDTH * 4), NULL)) {
    fprintf(stderr, "core_profile: cannot write %s: %s\n", path, image.message);
    return 0;
  }
  return 1;
}

#ifdef FFL_LIVE_OSMESA
int main(int argc, char** argv) {
  static unsigned char pixels[WIDTH * HEIGHT * 4];
  if (argc != 2) return fprintf(stderr, "usage: core_profile OUT.png\n"), 2;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) return fprintf(stderr, "no OSMesa context\n"), 1;
  OSMesaPixelStore(OSMESA_Y_UP, 1);
  draw_scene();
  glFinish();
  const int ok = write_png(argv[1], pixels);
  OSMesaDestroyContext(ctx);
  return ok ? 0 : 1;
}
#else
static int failures;
static void expect_error(const char* what, GLenum want) {
  const GLenum got = glGetError();
  if (got != want) {
    fprintf(stderr, "FAIL %s: glGetError 0x%04x, expected 0x%04x\n", what, got, want);
    ++failures;
  }
}

/* GL's answers to bad input, with a core-profile driver behind ffl. */
static void check_bad_input(void) {
  const GLfloat red[] = {1, 0, 0, 1};
  GLfloat got[4] = {0};
  GLint value = 0;
  expect_error("a fresh context", GL_NO_ERROR);
  glBegin(GL_TRIANGLES);
  glBegin(GL_TRIANGLES);
  expect_error("glBegin inside glBegin", GL_INVALID_OPERATION);
  glEnd();
  expect_error("glEnd of the first glBegin", GL_NO_ERROR);
  glLightfv(GL_LIGHT0, 0x1234, red);
  expect_error("glLightfv of an unknown parameter", GL_INVALID_ENUM);
  glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, red);
  expect_error("glLightfv of GL_LIGHT8", GL_INVALID_ENUM);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
  if (got[0] != 1 || got[1] != 0 || got[3] != 1) fprintf(stderr, "FAIL glGetMaterialfv: %g %g %g %g\n", got[0], got[1], got[2], got[3]), ++failures;
  glGetIntegerv(GL_MAX_LIGHTS, &value);
  if (value != 8) fprintf(stderr, "FAIL glGetIntegerv(GL_MAX_LIGHTS) = %d\n", value), ++failures;
  glGetIntegerv(GL_MATRIX_MODE, &value);
  if (value != GL_MODELVIEW) fprintf(stderr, "FAIL glGetIntegerv(GL_MATRIX_MODE) = 0x%x\n", value), ++failures;
  value = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &value);  /* not ffl's: the driver answers */
  if (value < 64) fprintf(stderr, "FAIL glGetIntegerv(GL_MAX_TEXTURE_SIZE) = %d (the driver's answer)\n", value), ++failures;
  glEnable(0x9999);
  expect_error("glEnable of an unknown capability (the driver's error)", GL_INVALID_ENUM);
  glPopMatrix();
  expect_error("glPopMatrix of an empty stack", GL_STACK_UNDERFLOW);
  /* Errors in call order, the driver's and ffl's: one flag each, the earlier returned first. */
  glEnable(0x9999);
  glPopMatrix();
  expect_error("a driver error before one of ffl's", GL_INVALID_ENUM);
  expect_error("ffl's error after the driver's", GL_STACK_UNDERFLOW);
  glPopMatrix();
  glEnable(0x9999);
  expect_error("an error of ffl's before the driver's", GL_STACK_UNDERFLOW);
  expect_error("the driver's error after ffl's", GL_INVALID_ENUM);
  expect_error("both flags read", GL_NO_ERROR);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (const GLfloat[]){0.8f, 0.8f, 0.8f, 1});
}

static EGLDisplay dpy;
static EGLConfig config;
static EGLint have_config;
static struct {
  PFNGLGENFRAMEBUFFERSPROC gen_framebuffers;
  PFNGLBINDFRAMEBUFFERPROC bind_framebuffer;
  PFNGLGENRENDERBUFFERSPROC gen_renderbuffers;
  PFNGLBINDRENDERBUFFERPROC bind_renderbuffer;
  PFNGLRENDERBUFFERSTORAGEPROC storage;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC attach;
  void (*read_pixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
  const GLubyte* (*get_string)(GLenum);
} gl;

/* A 3.3 core context of its own, made current on the calling thread, drawing into a
 * WIDTH x HEIGHT colour and depth framebuffer object. */
static EGLContext core_context(void) {
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  eglBindAPI(EGL_OPENGL_API); /* the bound API is per thread */
  EGLContext ctx = eglCreateContext(dpy, have_config > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) return EGL_NO_CONTEXT;
  GLuint fbo, rb[2];
  gl.gen_framebuffers(1, &fbo);
  gl.bind_framebuffer(GL_FRAMEBUFFER, fbo);
  gl.gen_renderbuffers(2, rb);
  gl.bind_renderbuffer(GL_RENDERBUFFER, rb[0]);
  gl.storage(GL_RENDERBUFFER, GL_RGBA8, WIDTH, HEIGHT);
  gl.attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  gl.bind_renderbuffer(GL_RENDERBUFFER, rb[1]);
  gl.storage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, WIDTH, HEIGHT);
  gl.attach(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  return ctx;
}

static void draw_frame(unsigned char* pixels) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  draw_scene();
  gl.read_pixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

/* Contexts on several threads at once: each thread draws the scene FRAMES times in a context of
 * its own while the others draw theirs, and every frame must be the main thread's, byte for byte,
 * with no GL error. A current context or ffl state shared between threads would mix their
 * glBegin/glEnd and state calls. */
enum { FRAMES_PER_THREAD = 8 };
static const unsigned char* reference;
static pthread_barrier_t start_together;
struct Job {
  int index, failed_context, frames_differing, errors;
  unsigned char pixels[WIDTH * HEIGHT * 4];
};
static void* thread_main(void* arg) {
  struct Job* job = arg;
  EGLContext ctx = core_context();
  job->failed_context = ctx == EGL_NO_CONTEXT;
  pthread_barrier_wait(&start_together);
  if (job->failed_context) return NULL;
  for (int f = 0; f < FRAMES_PER_THREAD; ++f) {
    draw_frame(job->pixels);
    if (memcmp(job->pixels, reference, sizeof job->pixels) != 0) ++job->frames_differing;
    while (glGetError() != GL_NO_ERROR) ++job->errors;
  }
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, ctx);
  return NULL;
}
static int check_threads(int count) {
  struct Job* jobs = calloc((size_t)count, sizeof *jobs);
  pthread_t* threads = calloc((size_t)count, sizeof *threads);
  int bad = 0;
  if (!jobs || !threads) return fprintf(stderr, "core_profile: out of memory\n"), 1;
  pthread_barrier_init(&start_together, NULL, (unsigned)count);
  for (int t = 0; t < count; ++t) {
    jobs[t].index = t;
    pthread_create(&threads[t], NULL, thread_main, &jobs[t]);
  }
  for (int t = 0; t < count; ++t) {
    pthread_join(threads[t], NULL);
    if (jobs[t].failed_context) fprintf(stderr, "FAIL thread %d: no core context\n", t), ++bad;
    if (jobs[t].frames_differing) fprintf(stderr, "FAIL thread %d: %d of %d frames differ from the main thread's\n", t, jobs[t].frames_differing, FRAMES_PER_THREAD), ++bad;
    if (jobs[t].errors) fprintf(stderr, "FAIL thread %d: %d GL errors\n", t, jobs[t].errors), ++bad;
  }
  printf("core_profile: %d threads, each its own context, %d frames each at once: %s\n", count, FRAMES_PER_THREAD,
         bad ? "FAILED" : "every frame the main thread's, no GL error");
  pthread_barrier_destroy(&start_together);
  free(jobs);
  free(threads);
  return bad;
}

int main(int argc, char** argv) {
  static unsigned char pixels[WIDTH * HEIGHT * 4];
  if (argc != 2 && argc != 3) return fprintf(stderr, "usage: core_profile OUT.png [THREADS]\n"), 2;
  const int thread_count = argc == 3 ? atoi(argv[2]) : 0;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_display = (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  dpy = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL) : EGL_NO_DISPLAY;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL)) return fprintf(stderr, "no EGL surfaceless display\n"), 1;
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  eglChooseConfig(dpy, config_attribs, &config, 1, &have_config);

  /* What the program needs beyond legacy GL, from the driver through eglGetProcAddress. */
  gl.gen_framebuffers = (PFNGLGENFRAMEBUFFERSPROC)eglGetProcAddress("glGenFramebuffers");
  gl.bind_framebuffer = (PFNGLBINDFRAMEBUFFERPROC)eglGetProcAddress("glBindFramebuffer");
  gl.gen_renderbuffers = (PFNGLGENRENDERBUFFERSPROC)eglGetProcAddress("glGenRenderbuffers");
  gl.bind_renderbuffer = (PFNGLBINDRENDERBUFFERPROC)eglGetProcAddress("glBindRenderbuffer");
  gl.storage = (PFNGLRENDERBUFFERSTORAGEPROC)eglGetProcAddress("glRenderbufferStorage");
  gl.attach = (PFNGLFRAMEBUFFERRENDERBUFFERPROC)eglGetProcAddress("glFramebufferRenderbuffer");
  gl.read_pixels = (void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*))eglGetProcAddress("glReadPixels");
  gl.get_string = (const GLubyte* (*)(GLenum))eglGetProcAddress("glGetString");
  EGLContext ctx = core_context();
  if (ctx == EGL_NO_CONTEXT) return fprintf(stderr, "no core context\n"), 1;
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  printf("core_profile: %s, %s\n", gl.get_string(GL_VERSION), (profile & GL_CONTEXT_CORE_PROFILE_BIT) ? "core profile" : "NOT a core profile");
  if (!(profile & GL_CONTEXT_CORE_PROFILE_BIT)) return 1;

  check_bad_input();
  draw_frame(pixels);
  expect_error("the scene", GL_NO_ERROR);
  const int ok = write_png(argv[1], pixels);
  reference = pixels;
  if (thread_count > 0) failures += check_threads(thread_count);
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, ctx);
  eglTerminate(dpy);
  if (failures) fprintf(stderr, "core_profile: %d checks failed\n", failures);
  return ok && !failures ? 0 : 1;
}
#endif
