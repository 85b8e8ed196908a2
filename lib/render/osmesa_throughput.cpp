// Reference back end: llvmpipe's fixed-function vertex stage timed in isolation.
#include "render/osmesa_throughput.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>
#include <vector>

#include "render/osmesa_reference.h"
#include "render/timing.h"

namespace ffl {

ThroughputResult osmesa_vertex_throughput(const Script& state_script, std::size_t count, const float* positions,
                                          const float* normals, const float* colors, int repetitions) {
  ThroughputResult result;
  // llvmpipe's vertex stage runs on the calling thread; keep its rasteriser threads out of it.
  setenv("LP_NUM_THREADS", "1", 0);
  OsmesaContext context;
  if (!context.ok()) {
    result.error = "could not create an OSMesa context";
    return result;
  }
  FeedbackRecorder state_sink;  // forwards the state calls to GL as they are
  const ReplayResult replayed = replay(state_script, state_sink);
  if (replayed.error) {
    result.error = replayed.error->format();
    return result;
  }
  const unsigned vbo = vertex_array_buffer(count, positions, normals, colors);
  glEnable(GL_RASTERIZER_DISCARD);
  glDrawArrays(GL_POINTS, 0, 1024);  // compile the fixed-function program outside the timing
  glFinish();
  result.best_seconds = best_seconds_of(repetitions, [&] {
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count));
    glFinish();
  });
  if (glGetError() != GL_NO_ERROR) result.error = "GL error while drawing";
  glDeleteBuffers(1, &vbo);
  return result;
}

unsigned vertex_array_buffer(std::size_t count, const float* positions, const float* normals, const float* colors) {
  const std::size_t n_off = count * 3 * sizeof(float), c_off = count * 6 * sizeof(float);
  GLuint vbo = 0;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * (colors ? 10 : 6) * sizeof(float)), nullptr,
               GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n_off), positions);
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(n_off), static_cast<GLsizeiptr>(n_off), normals);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, reinterpret_cast<const void*>(n_off));
  if (colors) {
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(c_off), static_cast<GLsizeiptr>(count * 4 * sizeof(float)),
                    colors);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, reinterpret_cast<const void*>(c_off));
  }
  return vbo;
}

}  // namespace ffl
