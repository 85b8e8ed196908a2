// `ffl stability`: the numerical edge-case catalogue (docs/STABILITY.md).
#pragma once

#include <string_view>
#include <vector>

namespace ffl {

int run_stability(const std::vector<std::string_view>& args);

}  // namespace ffl
