// The bench's baseline: the per-vertex loop a user would write with GLM from the GL 2.1
// formulas, branching on the state inside the loop. Float, front face only unless two-sided.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "ffl/state.h"

namespace ffl {

void glm_light_vertices(const LightingState& state, const glm::mat4& modelview, std::size_t count,
                        const float* positions, const float* normals, const float* colors, float* front_rgba,
                        float* back_rgba);

}  // namespace ffl
