// Rendering back end: a call script drawn to a float image, either by Mesa's fixed-function
// pipeline (OSMesa) or with ffl's generated GLSL, in OSMesa's compatibility context or in an
// EGL surfaceless core-profile context (llvmpipe here, any EGL driver elsewhere). Images are read
// back as floats so that differences below one 8-bit level are visible.
//
// The renderer owns the framebuffer: the viewport is the whole image, depth is tested with
// GL_LESS, and colour starts at (0,0,0,0). A glClear of the colour buffer clears it to the
// script's clear colour and erases what was drawn before, on every path alike, as GL does; a
// script's glViewport and the rest of glClear are ignored.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ffl/capture.h"
#include "ffl/glsl.h"
#include "ffl/script.h"
#include "render/shade.h"

namespace ffl {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // bottom row first, 4 floats per pixel
};

enum class GlslContext { Osmesa, EglCore };

struct GlslRenderOptions {
  int width = 256, height = 256;
  LightingMode mode = LightingMode::PerVertex;
  bool uber = false;
  GlslContext context = GlslContext::Osmesa;
  // Osmesa: 120 or 330; EglCore: 330. (ES 3.00 is validated offline only.)
  GlslDialect dialect = GlslDialect::Glsl120;
  DebugOutput debug = DebugOutput::None;  // per-fragment lighting inputs instead of colours
  // Every vertex is drawn as a point at the viewport's centre (the modelview-projection is
  // replaced, the lighting inputs are not): one fragment lit from that vertex alone.
  bool points_at_centre = false;
};

struct RenderResult {
  Image image;
  std::string renderer;               // GL_RENDERER | GL_VERSION
  std::vector<Diagnostic> warnings;   // GL errors while replaying; what the renderer could not honour
  std::optional<Diagnostic> error;    // nothing was drawn
  int programs = 0;                   // GLSL programs compiled (one per distinct key)
};

RenderResult render_fixed_function(const Script& script, int width, int height);
RenderResult render_glsl(const Script& script, const GlslRenderOptions& options);
// ffl's CPU reference lights every vertex; GL only rasterises the lit colours (lighting off,
// front and back faces in separate culled passes, colour sum on).
RenderResult render_cpu(const Script& script, int width, int height);

// The same from geometry captured already (the C API's fflDraw*); `file` names it in messages.
RenderResult render_capture_glsl(const Capture& capture, const GlslRenderOptions& options, const std::string& file);
RenderResult render_capture_cpu(const Capture& capture, int width, int height, const std::string& file);
// The generated per-vertex vertex shader's outputs for every glVertex, read back by transform
// feedback: front and back colours (and secondaries where the program has them), clamped.
ShadeRun shade_glsl(const Script& script, const GlslRenderOptions& options);
// The generated per-fragment program evaluated at each glVertex: the vertex drawn alone as a
// point into a 1x1 float framebuffer (the fragment's inputs are the vertex's own, with nothing
// to interpolate), its pixel read back as the front colour sum. A vertex whose point is
// clipped (w = 0) gives a row of NaN.
ShadeRun shade_glsl_per_fragment(const Script& script, const GlslRenderOptions& options);

// Throughput of the generated GLSL in OSMesa's context (llvmpipe, one thread), for `ffl bench`.
// PerVertex: the per-vertex program over `count` vertices from a VBO with GL_RASTERIZER_DISCARD,
// as OSMesa's fixed function is timed. PerFragment: the per-fragment program over a `size` x
// `size` quad, one fragment per pixel (its corners take the first four vertices' normals and
// colours). Each the best of `repetitions` draws, each to glFinish.
struct GlslThroughput {
  double best_seconds = 0;
  std::size_t items = 0;  // vertices or fragments drawn per repetition
  std::string error;
};
GlslThroughput glsl_throughput(LightingMode mode, const LightingState& state, const glm::mat4& modelview,
                               std::size_t count, const float* positions, const float* normals, const float* colors,
                               int repetitions, int size = 1024);

// `ffl glsl --precompile`: every distinct program the GLSL back end lights the script's draws
// with (all its frames), generated; for GLSL 1.20 and 3.30 also compiled, linked and drawn once
// in OSMesa's context, so that a port can build them before its first frame.
struct PrecompiledProgram {
  ShadingKey key;
  GlslOptions options;
  GlslProgram generated;
  LightingState state;                   // the first state it lights
  std::size_t vertices = 0;              // the script's vertices it lights
  double compile_seconds = 0;            // compile and link
  double first_draw_seconds = 0;         // one point drawn: when llvmpipe generates its machine code
};
struct PrecompileResult {
  std::vector<PrecompiledProgram> programs;  // in the order first drawn
  std::string renderer;
  bool compiled = false;  // false for ES 3.00 (no ES context here) and on an error
  std::vector<Diagnostic> warnings;
  std::optional<Diagnostic> error;
};
PrecompileResult precompile_glsl(const Script& script, const GlslRenderOptions& options);

// Differences over the pixels that both images cover (alpha > 0 in both); pixels that only one
// covers are counted apart, since they come from rasterisation, not lighting.
struct ImageDiff {
  double max_abs = 0, mean_abs = 0;  // float colours, 0..1, RGBA channels
  std::size_t pixels = 0;            // covered by both
  std::size_t pixels_over_1_level = 0;  // some channel differs by more than 1/255 (1.0001/255)
  std::size_t coverage_mismatch = 0;
  int worst_x = 0, worst_y = 0;
};
ImageDiff diff_images(const Image& reference, const Image& test);

// A heat map of |reference - test| (largest channel), scaled so that `full_scale` is white.
Image diff_heatmap(const Image& reference, const Image& test, double full_scale);

// Writes an 8-bit RGBA PNG (top row first, as viewers expect) through a temporary file and a
// rename, so a failed write leaves nothing behind. Returns an error message, or empty.
std::string write_png(const Image& image, const std::string& path);
// Reads an 8-bit (or 16-bit) PNG of any colour type into `image` (floats 0..1, bottom row
// first). Returns an error message, or empty.
std::string read_png(const std::string& path, Image& image);

}  // namespace ffl
