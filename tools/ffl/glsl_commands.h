// `ffl glsl` and `ffl explain` (DESIGN.md section 5): the generated shaders and the shading key
// for the state at a script's first draw (or at its end when it draws nothing).
#pragma once

#include <string_view>
#include <vector>

namespace ffl {

int run_glsl(const std::vector<std::string_view>& args);
int run_explain(const std::vector<std::string_view>& args);

}  // namespace ffl
