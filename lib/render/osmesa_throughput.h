// Reference back end: OSMesa's fixed-function vertex throughput, for `ffl bench`.
#pragma once

#include <cstddef>
#include <string>

#include "ffl/script.h"

namespace ffl {

struct ThroughputResult {
  double best_seconds = 0;  // best of the repetitions
  std::string error;        // non-empty when OSMesa could not be measured
};

// Sets the state of `state_script` (no geometry) in a fresh OSMesa context, uploads the
// vertices into one VBO (positions xyz, normals, optional RGBA colours, all float), and times
// glDrawArrays(GL_POINTS) with GL_RASTERIZER_DISCARD, then glFinish, best of `repetitions`.
ThroughputResult osmesa_vertex_throughput(const Script& state_script, std::size_t count, const float* positions,
                                          const float* normals, const float* colors, int repetitions);

// One VBO of the vertices' positions (xyz), normals and optional RGBA colours, all float, bound
// as the fixed function's vertex, normal and colour arrays in the current context. Returns it.
unsigned vertex_array_buffer(std::size_t count, const float* positions, const float* normals, const float* colors);

}  // namespace ffl
