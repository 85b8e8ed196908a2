// ffl/glut.h: GLUT's window and callbacks without a window. The program's GL calls go to an
// ffl context (the C API); each frame it draws is drawn by ffl_draw and written to a PNG.
#include "ffl/glut.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

#include "ffl/gl_draw.h"

namespace {

struct Window {
  std::string program = "ffl_glut";  // argv[0]'s base name: the default output name
  int width = 300, height = 300;     // freeglut's default window size
  int x = -1, y = -1;
  unsigned int display_mode = 0;
  FflContext* context = nullptr;
  void (*display)() = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*idle)() = nullptr;
  std::multimap<double, std::pair<void (*)(int), int>> timers;  // due time (ms) -> callback
  double clock_ms = 0;  // advances one 60 Hz frame per frame drawn
  int frame = 0, frames = 1;
  bool frame_written = false;  // by glutSwapBuffers, during the current display callback
  int status = 0;
};

Window& window() {
  static Window w;
  return w;
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// Draws the frame captured so far to its PNG and starts an empty capture.
void write_frame() {
  Window& w = window();
  const std::string path_name = env_or("FFL_GLUT_PATH", "glsl-vertex");
  FflDrawPath path = FFL_DRAW_GLSL_PER_VERTEX;
  if (path_name == "cpu") path = FFL_DRAW_CPU_PER_VERTEX;
  else if (path_name == "glsl-fragment") path = FFL_DRAW_GLSL_PER_FRAGMENT;
  else if (path_name != "glsl-vertex") std::fprintf(stderr, "ffl glut: FFL_GLUT_PATH=%s is not cpu, glsl-vertex or glsl-fragment; drawing glsl-vertex\n", path_name.c_str());
  std::string out = env_or("FFL_GLUT_OUT", w.program + ".png");
  if (w.frames > 1) {
    const std::size_t dot = out.rfind(".png");
    const std::string stem = dot == std::string::npos ? out : out.substr(0, dot);
    out = stem + "-" + std::to_string(w.frame) + ".png";
  }
  if (fflDrawCapturedPNG(path, w.width, w.height, out.c_str()) != 0) {
    std::fprintf(stderr, "ffl glut: frame %d: %s\n", w.frame, fflDrawError());
    w.status = 2;
  }
  fflClearCapture();
}

void run_due_timers() {
  Window& w = window();
  while (!w.timers.empty() && w.timers.begin()->first <= w.clock_ms) {
    const auto [callback, value] = w.timers.begin()->second;
    w.timers.erase(w.timers.begin());
    callback(value);  // may register further timers
  }
}

}  // namespace

extern "C" {

void fflglutInit(int* argc, char** argv) {
  if (argc && *argc > 0 && argv && argv[0]) {
    const std::string name = argv[0];
    window().program = name.substr(name.find_last_of('/') + 1);
  }
  if (const char* n = std::getenv("FFL_GLUT_FRAMES")) {
    const int frames = std::atoi(n);
    window().frames = frames > 0 ? frames : 1;
  }
}
void fflglutInitDisplayMode(unsigned int mode) { window().display_mode = mode; }
void fflglutInitWindowSize(int width, int height) {
  if (width > 0 && height > 0) window().width = width, window().height = height;
}
void fflglutInitWindowPosition(int x, int y) { window().x = x, window().y = y; }

int fflglutCreateWindow(const char*) {
  Window& w = window();
  if (!w.context) {
    w.context = fflCreateContext(8);
    fflMakeCurrent(w.context);
  }
  return 1;  // one window
}
void fflglutDestroyWindow(int) {}
int fflglutGetWindow(void) { return window().context ? 1 : 0; }
void fflglutSetWindowTitle(const char*) {}
void fflglutReshapeWindow(int width, int height) { fflglutInitWindowSize(width, height); }
void fflglutPositionWindow(int x, int y) { fflglutInitWindowPosition(x, y); }
void fflglutFullScreen(void) {}

void fflglutDisplayFunc(void (*func)(void)) { window().display = func; }
void fflglutReshapeFunc(void (*func)(int, int)) { window().reshape = func; }
void fflglutKeyboardFunc(void (*)(unsigned char, int, int)) {}
void fflglutSpecialFunc(void (*)(int, int, int)) {}
void fflglutMouseFunc(void (*)(int, int, int, int)) {}
void fflglutMotionFunc(void (*)(int, int)) {}
void fflglutPassiveMotionFunc(void (*)(int, int)) {}
void fflglutVisibilityFunc(void (*func)(int)) { window().visibility = func; }
void fflglutIdleFunc(void (*func)(void)) { window().idle = func; }
void fflglutTimerFunc(unsigned int milliseconds, void (*func)(int), int value) {
  if (func) window().timers.emplace(window().clock_ms + milliseconds, std::make_pair(func, value));
}
void fflglutPostRedisplay(void) {}  // every frame is drawn anyway

void fflglutSwapBuffers(void) {
  Window& w = window();
  if (w.frame_written) return;  // a second swap in one display callback: nothing new to show
  write_frame();
  w.frame_written = true;
}

int fflglutGet(GLenum what) {
  const Window& w = window();
  switch (what) {
    case GLUT_WINDOW_X: case GLUT_INIT_WINDOW_X: return w.x;
    case GLUT_WINDOW_Y: case GLUT_INIT_WINDOW_Y: return w.y;
    case GLUT_WINDOW_WIDTH: case GLUT_INIT_WINDOW_WIDTH: return w.width;
    case GLUT_WINDOW_HEIGHT: case GLUT_INIT_WINDOW_HEIGHT: return w.height;
    case GLUT_SCREEN_WIDTH: return 1920;
    case GLUT_SCREEN_HEIGHT: return 1080;
    case GLUT_INIT_DISPLAY_MODE: return static_cast<int>(w.display_mode);
    case GLUT_ELAPSED_TIME: return static_cast<int>(w.clock_ms);
    default: return 0;
  }
}

void fflglutMainLoop(void) {
  Window& w = window();
  if (!w.context) fflglutCreateWindow("");
  if (!w.display) {
    std::fprintf(stderr, "ffl glut: glutMainLoop without a display callback (glutDisplayFunc)\n");
    std::exit(2);
  }
  if (w.reshape) w.reshape(w.width, w.height);
  else glViewport(0, 0, w.width, w.height);
  if (w.visibility) w.visibility(GLUT_VISIBLE);
  for (w.frame = 0; w.frame < w.frames; ++w.frame) {
    if (w.frame > 0) {
      w.clock_ms = w.frame * 1000.0 / 60.0;
      run_due_timers();
      if (w.idle) w.idle();
    }
    fflClearCapture();
    w.frame_written = false;
    w.display();
    if (!w.frame_written) write_frame();  // single-buffered: the frame is what display drew
  }
  if (const std::string accepted = fflAcceptedCalls(); !accepted.empty())
    std::fprintf(stderr, "ffl glut: note: called but not modelled (no effect on ffl's frames): %s\n", accepted.c_str());
  std::exit(w.status);
}

}  // extern "C"
