// ffl/gl_draw.h: the C API's capture drawn by the rendering back end (lib/render/render.h).
#include "ffl/gl_draw.h"

#include <algorithm>
#include <string>

#include "ffl/capture.h"
#include "render/render.h"

namespace {

thread_local std::string g_error;

int fail(const std::string& message) {
  g_error = message;
  return -1;
}

// Renders into `image`; 0 or -1.
int draw(FflDrawPath path, int width, int height, ffl::Image& image) {
  g_error.clear();
  const ffl::Capture* capture = ffl::current_capture();
  if (!capture) return fail("no current ffl context (fflMakeCurrent)");
  if (width < 1 || height < 1 || width > 4096 || height > 4096) return fail("width and height must lie in [1, 4096]");
  ffl::RenderResult r;
  if (path == FFL_DRAW_CPU_PER_VERTEX) {
    r = ffl::render_capture_cpu(*capture, width, height, "ffl capture");
  } else if (path == FFL_DRAW_GLSL_PER_VERTEX || path == FFL_DRAW_GLSL_PER_FRAGMENT) {
    ffl::GlslRenderOptions o;
    o.width = width;
    o.height = height;
    o.context = ffl::GlslContext::EglCore;
    o.dialect = ffl::GlslDialect::Glsl330;
    o.mode = path == FFL_DRAW_GLSL_PER_FRAGMENT ? ffl::LightingMode::PerFragment : ffl::LightingMode::PerVertex;
    r = ffl::render_capture_glsl(*capture, o, "ffl capture");
  } else {
    return fail("unknown FflDrawPath " + std::to_string(static_cast<int>(path)));
  }
  if (r.error) return fail(r.error->message);
  image = std::move(r.image);
  return 0;
}

}  // namespace

extern "C" {

int fflDrawCaptured(FflDrawPath path, int width, int height, GLfloat* rgba) {
  if (!rgba) return fail("rgba is null");
  ffl::Image image;
  if (draw(path, width, height, image) != 0) return -1;
  std::copy(image.rgba.begin(), image.rgba.end(), rgba);
  return 0;
}

int fflDrawCapturedPNG(FflDrawPath path, int width, int height, const char* png_path) {
  if (!png_path) return fail("png_path is null");
  ffl::Image image;
  if (draw(path, width, height, image) != 0) return -1;
  const std::string e = ffl::write_png(image, png_path);
  return e.empty() ? 0 : fail(e);
}

const char* fflDrawError(void) { return g_error.c_str(); }

}  // extern "C"
