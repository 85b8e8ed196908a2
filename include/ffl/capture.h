// Script stage: records immediate-mode geometry from a Context together with everything GL
// would light each vertex with, so any lighting path can be replayed on it later.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/context.h"

namespace ffl {

struct CapturedVertex {
  glm::vec4 position;   // object coordinates, as given to glVertex
  glm::vec3 normal;     // current normal, object coordinates
  glm::vec4 color;      // current colour
  glm::mat4 modelview;  // current at glVertex time
  std::uint32_t state;  // index into Capture::states
  std::uint32_t primitive;
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};  // texture unit 0's, current at glVertex time
  std::uint32_t element = UINT32_MAX;          // glDrawElements's element (Context::vertex_element)
};

struct CapturedPrimitive {
  GLenum mode;
  std::uint32_t first;
  std::uint32_t count;
  glm::mat4 projection;  // current at glBegin (GL forbids changing it before glEnd)
  RasterState raster;    // likewise
  // The glClear(GL_DEPTH_BUFFER_BIT) calls since the previous primitive, each as the raster
  // state it cleared under (its clear value, depth mask and scissor): drawn before this one.
  std::vector<RasterState> depth_clears;
};

struct Capture {
  std::vector<LightingState> states;  // one snapshot per distinct state seen at a vertex
  std::vector<CapturedVertex> vertices;
  std::vector<CapturedPrimitive> primitives;
  // The clear colour of the last glClear(GL_COLOR_BUFFER_BIT), the frame's background; none
  // when the colour buffer was not cleared. That clear also dropped every vertex before it.
  std::optional<glm::vec4> background;
};

// A profile without quads and polygons (GL's core profile, GLES, WebGL2) draws a captured quad,
// quad strip or polygon as these triangles: indices from `first`, split as Mesa splits them so
// that colours interpolate alike, each triangle ending with the quad's or polygon's provoking
// vertex (GL 2.1 table 2.12), which those profiles' last-vertex convention uses for GL_FLAT.
// `clipped`: needs_clipping's answer. Empty for the other modes, which those profiles draw.
std::vector<std::uint32_t> triangles_for(GLenum mode, std::uint32_t first, std::uint32_t count, bool flat, bool clipped);
// True when some vertex of the primitive lies outside the clip volume (Mesa then clips the draw).
bool needs_clipping(const Capture& capture, const CapturedPrimitive& prim);

// Two states light a vertex alike in one program when they differ at most in the material
// parameters that colour material tracks: a shader takes those from the vertex colour.
bool lit_alike(const LightingState& a, const LightingState& b);

class CaptureListener final : public VertexListener {
 public:
  explicit CaptureListener(Capture& out) : out_(out) {}
  void on_begin(const Context& ctx, GLenum mode) override;
  void on_vertex(const Context& ctx, const glm::vec4& object_position) override;
  void on_clear(const Context& ctx, GLbitfield mask) override;

 private:
  Capture& out_;
  std::uint64_t snapshot_version_ = ~0ull;
  std::vector<RasterState> depth_clears_;  // for the next primitive
};

}  // namespace ffl
