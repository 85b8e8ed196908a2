// `ffl render` and `ffl compare` (DESIGN.md section 5): a script drawn to PNG by OSMesa's fixed
// function or by ffl's generated GLSL, and the two compared pixel by pixel.
#pragma once

#include <string_view>
#include <vector>

namespace ffl {

int run_render(const std::vector<std::string_view>& args);
int run_compare(const std::vector<std::string_view>& args);

}  // namespace ffl
