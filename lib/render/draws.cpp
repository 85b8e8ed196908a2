// Small draws with state changes between them, timed in OSMesa's fixed function.
#include "render/draws.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>

#include "render/osmesa_reference.h"
#include "render/osmesa_throughput.h"
#include "render/timing.h"

namespace ffl {

void apply(const StateChange& c, GlApi& gl) {
  switch (c.call) {
    case StateChange::Call::Enable: gl.Enable(c.target); break;
    case StateChange::Call::Disable: gl.Disable(c.target); break;
    case StateChange::Call::Lightfv: gl.Lightfv(c.target, c.pname, c.values); break;
    case StateChange::Call::Lightf: gl.Lightf(c.target, c.pname, c.values[0]); break;
    case StateChange::Call::Materialfv: gl.Materialfv(c.target, c.pname, c.values); break;
    case StateChange::Call::Materialf: gl.Materialf(c.target, c.pname, c.values[0]); break;
  }
}

std::string to_script(const StateChange& c) {
  const std::string target = enum_name(c.target), pname = enum_name(c.pname);
  char values[160];
  std::snprintf(values, sizeof values, "{%.9g, %.9g, %.9g, %.9g}", c.values[0], c.values[1], c.values[2], c.values[3]);
  char scalar[32];
  std::snprintf(scalar, sizeof scalar, "%.9g", c.values[0]);
  switch (c.call) {
    case StateChange::Call::Enable: return "glEnable(" + target + ");";
    case StateChange::Call::Disable: return "glDisable(" + target + ");";
    case StateChange::Call::Lightfv: return "glLightfv(" + target + ", " + pname + ", " + values + ");";
    case StateChange::Call::Lightf: return "glLightf(" + target + ", " + pname + ", " + scalar + ");";
    case StateChange::Call::Materialfv: return "glMaterialfv(" + target + ", " + pname + ", " + values + ");";
    case StateChange::Call::Materialf: return "glMaterialf(" + target + ", " + pname + ", " + scalar + ");";
  }
  return {};
}

DrawsTiming osmesa_draws_throughput(const Script& setup, const std::vector<Draw>& draws, std::size_t count,
                                    const float* positions, const float* normals, const float* colors,
                                    Submission submission, int repetitions) {
  DrawsTiming result;
  setenv("LP_NUM_THREADS", "1", 0);  // as every OSMesa figure of the bench: one core
  OsmesaContext context;
  if (!context.ok()) {
    result.error = "could not create an OSMesa context";
    return result;
  }
  FeedbackRecorder state_calls;  // forwards the state calls to GL as they are
  if (const ReplayResult replayed = replay(setup, state_calls); replayed.error) {
    result.error = replayed.error->format();
    return result;
  }
  const GLuint vbo = submission == Submission::Vbo ? vertex_array_buffer(count, positions, normals, colors) : 0;
  glEnable(GL_RASTERIZER_DISCARD);
  auto immediate = [&](const Draw& d) {
    glBegin(GL_POINTS);
    for (std::size_t i = d.first; i < d.first + d.count; ++i) {
      if (colors) glColor4fv(colors + 4 * i);
      glNormal3fv(normals + 3 * i);
      glVertex3fv(positions + 3 * i);
    }
    glEnd();
  };
  const GLuint lists = submission == Submission::Lists ? glGenLists(static_cast<GLsizei>(draws.size())) : 0;
  for (std::size_t k = 0; lists && k < draws.size(); ++k) {
    glNewList(lists + static_cast<GLuint>(k), GL_COMPILE);
    for (const StateChange& c : draws[k].changes) apply(c, state_calls);
    immediate(draws[k]);
    glEndList();
  }
  auto frame = [&] {
    for (std::size_t k = 0; k < draws.size(); ++k) {
      const Draw& d = draws[k];
      if (submission == Submission::Lists) {
        glCallList(lists + static_cast<GLuint>(k));
        continue;
      }
      for (const StateChange& c : d.changes) apply(c, state_calls);
      if (submission == Submission::Immediate) immediate(d);
      else glDrawArrays(GL_POINTS, static_cast<GLint>(d.first), static_cast<GLsizei>(d.count));
    }
    glFinish();
  };
  frame();  // Mesa's fixed-function programs for every state, compiled outside the timing
  result.best_seconds = best_seconds_of(repetitions, frame);
  if (glGetError() != GL_NO_ERROR) result.error = "GL error while drawing";
  if (vbo) glDeleteBuffers(1, &vbo);
  if (lists) glDeleteLists(lists, static_cast<GLsizei>(draws.size()));
  return result;
}

}  // namespace ffl
