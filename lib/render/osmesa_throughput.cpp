// Reference back end: llvmpipe's fixed-function vertex stage timed in isolation.
#include "render/osmesa_throughput.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/draws.h"

namespace ffl {

ThroughputResult osmesa_vertex_throughput(const Script& state_script, std::size_t count, const float* positions,
                                          const float* normals, const float* colors, int repetitions) {
  // One draw of every vertex from a VBO, with no state change before it.
  const DrawsTiming t = osmesa_draws_throughput(state_script, {Draw{{}, 0, count}}, count, positions, normals, colors,
                                                Submission::Vbo, repetitions);
  return {t.best_seconds, t.error};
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
