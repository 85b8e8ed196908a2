// `ffl report`: the side-by-side HTML report that `./run demo` writes (out/report.html).
#pragma once

#include <string_view>
#include <vector>

namespace ffl {

int run_report(const std::vector<std::string_view>& args);

}  // namespace ffl
