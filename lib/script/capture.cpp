// Script stage: immediate-mode capture with state snapshots taken only when the state changed.
#include "ffl/capture.h"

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
                           static_cast<std::uint32_t>(out_.primitives.size() - 1)});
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

}  // namespace ffl
