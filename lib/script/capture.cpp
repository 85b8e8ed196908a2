// Script stage: immediate-mode capture with state snapshots taken only when the state changed.
#include "ffl/capture.h"

#include <cmath>

namespace ffl {

void CaptureListener::on_begin(const Context& ctx, GLenum mode) {
  out_.primitives.push_back({mode, static_cast<std::uint32_t>(out_.vertices.size()), 0, ctx.projection(), ctx.raster(),
                             std::move(depth_clears_)});
  depth_clears_.clear();
}

void CaptureListener::on_vertex(const Context& ctx, const glm::vec4& object_position) {
  if (ctx.state_version() != snapshot_version_ || out_.states.empty()) {
    out_.states.push_back(ctx.state());
    snapshot_version_ = ctx.state_version();
  }
  out_.vertices.push_back({object_position, ctx.current_normal(), ctx.current_color(), ctx.modelview(),
                           static_cast<std::uint32_t>(out_.states.size() - 1),
                           static_cast<std::uint32_t>(out_.primitives.size() - 1), ctx.current_texcoord(),
                           ctx.vertex_element()});
  ++out_.primitives.back().count;
}

void CaptureListener::on_clear(const Context& ctx, GLbitfield mask) {
  if (mask & gl::COLOR_BUFFER_BIT) {
    // A colour clear erases what was drawn before it: the frame is what follows.
    out_.vertices.clear();
    out_.primitives.clear();
    depth_clears_.clear();
    out_.background = ctx.clear_color();
  }
  if (mask & gl::DEPTH_BUFFER_BIT) depth_clears_.push_back(ctx.raster());
}

std::vector<std::uint32_t> triangles_for(GLenum mode, std::uint32_t first, std::uint32_t count, bool flat, bool clipped) {
  std::vector<std::uint32_t> idx;
  if (mode == gl::QUADS) {
    // Mesa splits a quad along 0 to 2, and along 1 to 3 when the draw needs clipping (its
    // clipper takes the quads apart itself). GL_FLAT: along 1 to 3, so that both triangles end
    // with the quad's provoking vertex; one colour fills the quad either way.
    static constexpr std::uint32_t kInside[] = {0, 1, 2, 0, 2, 3}, kClipped[] = {0, 1, 3, 1, 2, 3};
    for (std::uint32_t q = 0; q + 4 <= count; q += 4)
      for (std::uint32_t k : flat || clipped ? kClipped : kInside) idx.push_back(first + q + k);
  } else if (mode == gl::QUAD_STRIP) {
    // Quad i is (2i, 2i+1, 2i+3, 2i+2); split along 2i to 2i+3, as Mesa splits it.
    for (std::uint32_t q = 0; q + 4 <= count; q += 2)
      for (std::uint32_t k : {0u, 1u, 3u, 2u, 0u, 3u}) idx.push_back(first + q + k);
  } else if (mode == gl::POLYGON) {
    for (std::uint32_t k = 1; k + 1 < count; ++k) idx.insert(idx.end(), {first + k, first + k + 1, first});
  }
  return idx;
}

bool needs_clipping(const Capture& capture, const CapturedPrimitive& prim) {
  for (std::uint32_t i = prim.first; i < prim.first + prim.count; ++i) {
    const glm::vec4 c = prim.projection * capture.vertices[i].modelview * capture.vertices[i].position;
    if (std::abs(c.x) > c.w || std::abs(c.y) > c.w || std::abs(c.z) > c.w) return true;
  }
  return false;
}

bool lit_alike(const LightingState& a, const LightingState& b_in) {
  if (!(a.color_material == b_in.color_material)) return false;
  LightingState b = b_in;
  for (bool back : {false, true}) {
    const ColorMaterialTargets t = color_material_targets(a.color_material, back);
    Material& m = back ? b.back : b.front;
    const Material& n = a.material(back);
    if (t.ambient) m.ambient = n.ambient;
    if (t.diffuse) m.diffuse = n.diffuse;
    if (t.specular) m.specular = n.specular;
    if (t.emission) m.emission = n.emission;
  }
  return a == b;
}

}  // namespace ffl
