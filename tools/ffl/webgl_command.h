// `ffl webgl SCRIPT --out DIR`: the script drawn in the browser by WebGL2 and ffl's
// WebAssembly build, as one self-contained page.
#pragma once

#include <string_view>
#include <vector>

namespace ffl {

int run_webgl(const std::vector<std::string_view>& args);

}  // namespace ffl
