// Many small draws with state changes between them, as old programs draw a frame: the workload
// of `ffl bench`'s draws100, draws24 and keys64, timed in OSMesa's fixed function (immediate
// mode and VBO draws) and with ffl's generated GLSL in the same llvmpipe.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/gl_api.h"
#include "ffl/script.h"
#include "ffl/state.h"

namespace ffl {

// One state call made between draws.
struct StateChange {
  enum class Call { Enable, Disable, Lightfv, Lightf, Materialfv, Materialf };
  Call call = Call::Enable;
  GLenum target = 0;  // the capability, light or face
  GLenum pname = 0;
  float values[4] = {};
};

// The call made on any GL-shaped API (ffl's Context, or OSMesa through FeedbackRecorder).
void apply(const StateChange& change, GlApi& gl);
// The call as call-script text, for the back ends that read colours back per vertex.
std::string to_script(const StateChange& change);

struct Draw {
  std::vector<StateChange> changes;  // made before the draw
  std::size_t first = 0, count = 0;  // its vertices, drawn as GL_POINTS
};

struct DrawsTiming {
  double best_seconds = 0;     // all the draws, state changes included, best of the repetitions
  // GLSL: the first frame, untimed: its programs generated, compiled and linked, then each draw
  // made once (when llvmpipe generates a program's machine code, unless Mesa's shader cache has it).
  double compile_seconds = 0;
  int programs = 0;  // distinct programs: one per key, or one uber program for all
  std::string error;
};

// How OSMesa is handed the draws: glBegin/glNormal3fv/glColor4fv/glVertex3fv/glEnd per draw;
// glDrawArrays from one VBO of all vertices; or one display list per draw, its changes and its
// immediate-mode vertices compiled into it once, then glCallList per draw.
enum class Submission { Immediate, Vbo, Lists };

// OSMesa's fixed function: the setup script's state, then each draw's changes and vertices,
// with GL_RASTERIZER_DISCARD and a glFinish at the end.
DrawsTiming osmesa_draws_throughput(const Script& setup, const std::vector<Draw>& draws, std::size_t count,
                                    const float* positions, const float* normals, const float* colors,
                                    Submission submission, int repetitions);

// ffl's per-vertex GLSL in OSMesa's context: for each draw, the program for its state's key
// (generated and compiled once per key, before the timing: compile_seconds), its uniforms made
// and uploaded, and glDrawArrays from one VBO. `states[i]` is the state draw i is lit with.
// With `uber`, one uber program (options.uber) lights every draw, whatever its key.
DrawsTiming glsl_draws_throughput(const std::vector<LightingState>& states, const glm::mat4& modelview,
                                  const std::vector<Draw>& draws, std::size_t count, const float* positions,
                                  const float* normals, const float* colors, int repetitions, bool uber = false);

}  // namespace ffl
