// A sample built against OSMesa's real GL: draws the sample's frame with Mesa's fixed function
// and writes DIR/NAME.osmesa.png.
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "osmesa_reference.h"
#include "render.h"
#include "sample.h"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  constexpr int kSize = 256;
  ffl::OsmesaContext context(kSize, kSize);
  if (!context.ok()) {
    std::fprintf(stderr, "%s: could not create an OSMesa context\n", sample_name);
    return 2;
  }
  glViewport(0, 0, kSize, kSize);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  sample_display();
  glFinish();
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) std::fprintf(stderr, "%s: GL error 0x%04x\n", sample_name, e);
  ffl::Image image{kSize, kSize, context.pixels()};
  for (float& c : image.rgba) c = std::clamp(c, 0.0f, 1.0f);  // as render_fixed_function (colour sum)
  const std::string path = dir + "/" + sample_name + ".osmesa.png";
  if (const std::string e = ffl::write_png(image, path); !e.empty()) {
    std::fprintf(stderr, "%s: %s\n", sample_name, e.c_str());
    return 2;
  }
  std::printf("%s\n", path.c_str());
  return 0;
}
