// The C API's contexts for a front end that draws geometry itself as it is specified (the live
// libGL) instead of capturing it: every fflX call then reaches its own GlApi and listener.
#pragma once

#include <functional>
#include <memory>

#include "ffl/context.h"
#include "ffl/display_lists.h"
#include "ffl/gl.h"

namespace ffl {

struct CapiFrontEnd {
  // Built once per context: stands between the display lists and `context`, and must pass
  // every call on to it. Empty: the display lists reach the context directly.
  std::function<std::unique_ptr<GlApi>(Context& context)> wrap;
  VertexListener* listener = nullptr;  // instead of the capture; must outlive the context
};

FflContext* create_capi_context(int max_lights, CapiFrontEnd front_end);
Context& capi_context(FflContext* context);
DisplayListApi& capi_lists(FflContext* context);

}  // namespace ffl
