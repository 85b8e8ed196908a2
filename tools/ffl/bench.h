// `ffl bench` (DESIGN.md section 5): every precision tier, the GLM loop and OSMesa on the same
// vertices in one run, with each one's largest error against the long double reference.
#pragma once

#include <string_view>
#include <vector>

namespace ffl {

int run_bench(const std::vector<std::string_view>& args);

}  // namespace ffl
