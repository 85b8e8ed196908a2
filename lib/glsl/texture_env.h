// GLSL stage (internal): texture unit 0's environment where ffl's fragment shader textures, for
// the generated programs (generator.cpp) and the CPU path's pass-through (pass_through.cpp).
#pragma once

#include <string>
#include <vector>

#include "ffl/glsl.h"

namespace ffl {

// Statements that apply `env` to the vec4 `color` (the primary colour) with the vec4 `texel`
// sampled from a texture of base format `base`, as GL 2.1 table 3.22 gives Cv and Av. GLSL
// samples an RGB texture as (r, g, b, 1), luminance as (L, L, L, 1), alpha as (0, 0, 0, A) and
// intensity as (I, I, I, I). Decal is defined for RGB and RGBA alone; elsewhere it leaves the
// colour as it is.
std::vector<std::string> texture_env_statements(TextureEnv env, TextureBase base, const std::string& color, const std::string& texel);

}  // namespace ffl
