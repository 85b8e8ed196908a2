// A sample built against ffl's drop-in API: the same frame captured by ffl, then drawn three
// ways, DIR/NAME.{cpu,glsl-vertex,glsl-fragment}.png.
#include <cstdio>
#include <string>

#include "ffl/gl_draw.h"
#include "sample.h"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  FflContext* context = fflCreateContext(8);
  fflMakeCurrent(context);
  fflEnable(GL_DEPTH_TEST);  // what the samples' window would have set up
  sample_display();
  int status = 0;
  if (const GLenum e = fflGetError(); e != GL_NO_ERROR) std::fprintf(stderr, "%s: GL error 0x%04x\n", sample_name, e);
  const std::pair<FflDrawPath, const char*> paths[] = {
      {FFL_DRAW_CPU_PER_VERTEX, "cpu"}, {FFL_DRAW_GLSL_PER_VERTEX, "glsl-vertex"}, {FFL_DRAW_GLSL_PER_FRAGMENT, "glsl-fragment"}};
  for (const auto& [path, suffix] : paths) {
    const std::string file = dir + "/" + sample_name + "." + suffix + ".png";
    if (fflDrawCapturedPNG(path, 256, 256, file.c_str()) != 0) {
      std::fprintf(stderr, "%s: %s\n", sample_name, fflDrawError());
      status = 2;
    } else {
      std::printf("%s\n", file.c_str());
    }
  }
  fflDestroyContext(context);
  return status;
}
