// A sample built against OSMesa's real GL: draws the sample's frame with Mesa's fixed function
// and writes DIR/NAME.osmesa.png.
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <string>

#include "render/osmesa_reference.h"
#include "render/render.h"
#include "sample.h"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  constexpr int kSize = 256;
  ffl::OsmesaContext context(kSize, kSize);
  if (!context.ok()) {
    std::fprintf(stderr, "%s: could not create an OSMesa context\n", sample_name);
    return 2;
  }
  context.begin_frame();  // as render_fixed_function draws its reference
  glEnable(GL_DEPTH_TEST);  // what the samples' window would have set up
  sample_display();
  const ffl::Image image{kSize, kSize, context.clamped_pixels()};
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) std::fprintf(stderr, "%s: GL error 0x%04x\n", sample_name, e);
  const std::string path = dir + "/" + sample_name + ".osmesa.png";
  if (const std::string e = ffl::write_png(image, path); !e.empty()) {
    std::fprintf(stderr, "%s: %s\n", sample_name, e.c_str());
    return 2;
  }
  std::printf("%s\n", path.c_str());
  return 0;
}
