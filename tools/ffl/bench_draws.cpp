// `ffl bench`'s draw-by-draw configurations: where old programs spend their time, in many small
// draws with a glMaterial or glLight between them. Each is timed for OSMesa's fixed function in
// immediate mode and from VBOs (the ratio's base), ffl's batch lighter with prepare() per draw,
// ffl's C API (captured, then lit), and ffl's per-vertex GLSL in the same llvmpipe.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "bench_rows.h"
#include "ffl/batch.h"
#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/gl.h"
#include "ffl/key.h"
#include "ffl/script.h"
#include "render/draws.h"
#include "render/render.h"
#include "render/shade.h"
#include "render/timing.h"

namespace ffl::bench {
namespace {

using Call = StateChange::Call;

StateChange enable(GLenum cap) { return {Call::Enable, cap, 0, {}}; }
StateChange disable(GLenum cap) { return {Call::Disable, cap, 0, {}}; }
StateChange lightfv(int light, GLenum pname, float a, float b, float c, float d) {
  return {Call::Lightfv, GLenum(gl::LIGHT0 + light), pname, {a, b, c, d}};
}
StateChange lightf(int light, GLenum pname, float v) { return {Call::Lightf, GLenum(gl::LIGHT0 + light), pname, {v}}; }
StateChange materialfv(GLenum pname, float a, float b, float c, float d = 1) {
  return {Call::Materialfv, gl::FRONT, pname, {a, b, c, d}};
}
StateChange shininess(float s) { return {Call::Materialf, gl::FRONT, gl::SHININESS, {s}}; }

struct DrawConfig {
  std::string name, description;
  std::vector<StateChange> setup;  // after the modelview glTranslatef(0, 0, -4)
  std::vector<Draw> draws;
  std::vector<float> positions, normals;  // every draw's vertices, one draw after another
  // Each draw compiled once into a display list with its changes, then called per frame: OSMesa's
  // own lists are the ratio's base, and ffl's C API draws through its lists.
  bool lists = false;
};

// Points in [-1, 1]^3 with unit normals, as the single-state configurations light.
void random_vertices(std::size_t n, std::vector<float>& positions, std::vector<float>& normals) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-1, 1);
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec3 nrm;
    do nrm = glm::vec3(u(rng), u(rng), u(rng));
    while (glm::dot(nrm, nrm) < 1e-4f || glm::dot(nrm, nrm) > 1);
    nrm = glm::normalize(nrm);
    positions.insert(positions.end(), {u(rng), u(rng), u(rng)});
    normals.insert(normals.end(), {nrm.x, nrm.y, nrm.z});
  }
}

// draws100: 10,000 draws of 100 vertices, 2 lights (one directional, one positional and
// attenuated), the diffuse colour and the shininess changed before every draw.
DrawConfig draws100(std::size_t vertices) {
  DrawConfig c{"draws100", "draws of 100 vertices, diffuse colour and shininess changed between them, 2 lights", {}, {}, {}, {}};
  c.setup = {enable(gl::LIGHTING), enable(gl::LIGHT0), enable(gl::LIGHT1),
             lightfv(0, gl::POSITION, 1, 1, 1, 0),
             lightfv(1, gl::POSITION, 0.5f, 2, 1, 1), lightfv(1, gl::DIFFUSE, 0.6f, 0.6f, 0.5f, 1),
             lightfv(1, gl::SPECULAR, 0.5f, 0.5f, 0.5f, 1), lightf(1, gl::LINEAR_ATTENUATION, 0.5f),
             materialfv(gl::SPECULAR, 0.7f, 0.7f, 0.7f)};
  const std::size_t draws = std::max<std::size_t>(1, vertices / 100);
  for (std::size_t i = 0; i < draws; ++i) {
    const float t = float(i % 37) / 37;
    c.draws.push_back({{materialfv(gl::DIFFUSE, 0.2f + 0.6f * t, 0.8f - 0.5f * t, 0.3f + 0.4f * t),
                        shininess(float(8 + (i * 13) % 57))},
                       100 * i, 100});
  }
  random_vertices(100 * draws, c.positions, c.normals);
  return c;
}

// draws24: the 24 materials' teapots, each a draw of a 1,000-vertex teapot, 1 light.
DrawConfig draws24(std::size_t vertices) {
  DrawConfig c{"draws24", "24 draws of a 1,000-vertex teapot, each with another material, 1 light", {}, {}, {}, {}};
  c.setup = {enable(gl::LIGHTING), enable(gl::LIGHT0), lightfv(0, gl::POSITION, 1, 2, 3, 0)};
  const std::size_t per_draw = std::clamp<std::size_t>(vertices / 24, 1, 1000);
  const ParseResult teapot = parse_script("glutSolidTeapot(1.0);", "teapot");
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  replay(teapot.script, ctx);
  for (std::size_t d = 0; d < 24; ++d) {
    const float t = float(d) / 23;
    c.draws.push_back({{materialfv(gl::AMBIENT, 0.05f + 0.2f * t, 0.1f, 0.2f - 0.15f * t),
                        materialfv(gl::DIFFUSE, 0.8f - 0.6f * t, 0.3f + 0.5f * t, 0.2f + 0.3f * t),
                        materialfv(gl::SPECULAR, 0.3f + 0.6f * t, 0.4f, 0.9f - 0.5f * t),
                        shininess(float(d % 3 == 0 ? 10 : 10 + 4 * d))},
                       per_draw * d, per_draw});
    for (std::size_t i = 0; i < per_draw; ++i) {
      const CapturedVertex& v = capture.vertices[(d * 997 + i) % capture.vertices.size()];
      c.positions.insert(c.positions.end(), {v.position.x, v.position.y, v.position.z});
      c.normals.insert(c.normals.end(), {v.normal.x, v.normal.y, v.normal.z});
    }
  }
  return c;
}

// keys64: 64 draws, each with another key: 1 to 8 lights, directional, positional, attenuated
// and spot lights mixed.
DrawConfig keys64(std::size_t vertices) {
  DrawConfig c{"keys64", "64 draws of up to 1,000 vertices, each with another key (1-8 lights of mixed kinds)", {}, {}, {}, {}};
  c.setup = {enable(gl::LIGHTING), materialfv(gl::SPECULAR, 0.6f, 0.6f, 0.6f), shininess(24)};
  const std::size_t per_draw = std::clamp<std::size_t>(vertices / 64, 1, 1000);
  // Each candidate draw's changes are made on a Context, whose key decides whether it is new.
  std::set<std::vector<std::uint64_t>> keys;
  Context ctx;
  for (const StateChange& s : c.setup) apply(s, ctx);
  for (std::uint32_t seed = 1; c.draws.size() < 64; ++seed) {
    std::mt19937 rng(seed);
    const int lights = 1 + int(rng() % 8);
    Draw d{{}, per_draw * c.draws.size(), per_draw};
    for (int j = 0; j < 8; ++j) {
      if (j >= lights) {
        d.changes.push_back(disable(GLenum(gl::LIGHT0 + j)));
        continue;
      }
      const unsigned kind = rng() % 4;  // directional, positional, attenuated, spot
      const float a = 0.785398f * float(j);
      d.changes.push_back(enable(GLenum(gl::LIGHT0 + j)));
      d.changes.push_back(lightfv(j, gl::DIFFUSE, 0.4f, 0.4f, 0.35f, 1));
      d.changes.push_back(lightfv(j, gl::SPECULAR, 0.5f, 0.5f, 0.5f, 1));
      d.changes.push_back(lightfv(j, gl::POSITION, 2.5f * std::cos(a), 2.5f * std::sin(a), 1.5f, kind == 0 ? 0.0f : 1.0f));
      d.changes.push_back(lightf(j, gl::LINEAR_ATTENUATION, kind >= 2 ? 0.3f : 0.0f));
      d.changes.push_back(lightf(j, gl::SPOT_CUTOFF, kind == 3 ? 45.0f : 180.0f));
      d.changes.push_back(lightfv(j, gl::SPOT_DIRECTION, -std::cos(a), -std::sin(a), -0.5f, 0));
      d.changes.push_back(lightf(j, gl::SPOT_EXPONENT, kind == 3 ? 8.0f : 0.0f));
    }
    for (const StateChange& s : d.changes) apply(s, ctx);
    if (keys.insert(make_key(ctx.state()).words()).second) c.draws.push_back(std::move(d));
  }
  random_vertices(per_draw * 64, c.positions, c.normals);
  return c;
}

// gears3: the GLUT gears demo's frame, three display lists of a gear's worth of vertices (a
// torus's, each gear its own size), each list with its own material, called under one light.
DrawConfig gears3(std::size_t vertices) {
  DrawConfig c{"gears3", "3 display lists of a gear's worth of vertices each, a material in each, called per frame, 1 light", {}, {}, {}, {}, true};
  c.setup = {enable(gl::LIGHTING), enable(gl::LIGHT0), lightfv(0, gl::POSITION, 5, 5, 10, 0)};
  const std::size_t per_draw = std::clamp<std::size_t>(vertices / 3, 1, 20000);
  const float colours[3][3] = {{0.8f, 0.1f, 0.0f}, {0.0f, 0.8f, 0.2f}, {0.2f, 0.2f, 1.0f}};
  for (std::size_t d = 0; d < 3; ++d) {
    const ParseResult gear = parse_script("glutSolidTorus(" + std::to_string(0.2 + 0.1 * d) + ", 1.0, 24, 64);", "gear");
    Context ctx;
    Capture capture;
    CaptureListener listener(capture);
    ctx.set_vertex_listener(&listener);
    replay(gear.script, ctx);
    c.draws.push_back({{materialfv(gl::AMBIENT_AND_DIFFUSE, colours[d][0], colours[d][1], colours[d][2])}, per_draw * d, per_draw});
    for (std::size_t i = 0; i < per_draw; ++i) {
      const CapturedVertex& v = capture.vertices[i % capture.vertices.size()];
      c.positions.insert(c.positions.end(), {v.position.x, v.position.y, v.position.z});
      c.normals.insert(c.normals.end(), {v.normal.x, v.normal.y, v.normal.z});
    }
  }
  return c;
}

DrawConfig make_config(const std::string& name, std::size_t vertices) {
  if (name == "gears3") return gears3(vertices);
  if (name == "draws24") return draws24(vertices);
  if (name == "keys64") return keys64(vertices);
  return draws100(vertices);
}

const char* kView = "glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -4);\n";

// The C API's calls for a change (what a program ported with ffl/gl_names.h makes).
void apply_c(const StateChange& c) {
  switch (c.call) {
    case Call::Enable: fflEnable(c.target); break;
    case Call::Disable: fflDisable(c.target); break;
    case Call::Lightfv: fflLightfv(c.target, c.pname, c.values); break;
    case Call::Lightf: fflLightf(c.target, c.pname, c.values[0]); break;
    case Call::Materialfv: fflMaterialfv(c.target, c.pname, c.values); break;
    case Call::Materialf: fflMaterialf(c.target, c.pname, c.values[0]); break;
  }
}

// Vertex i of the config lit by light_vertex<long double> under `state`.
LitColors<long double> long_double_at(const LightingState& state, const glm::mat4& mv, const DrawConfig& c,
                                      std::size_t i) {
  VertexInput<long double> in;
  in.position = Vec4<long double>(c.positions[3 * i], c.positions[3 * i + 1], c.positions[3 * i + 2], 1);
  in.normal = Vec3<long double>(c.normals[3 * i], c.normals[3 * i + 1], c.normals[3 * i + 2]);
  in.modelview = Mat4<long double>(mv);
  return light_vertex(state, in);
}

// The first vertices of the first draws, which the error columns are measured on.
constexpr std::size_t kSampleDraws = 8, kSampleVertices = 25;

// Largest error of the front primary colours `front(draw, i)` against long double over the sample.
double sample_error(const std::vector<LightingState>& states, const glm::mat4& mv, const DrawConfig& c,
                    const std::function<const float*(std::size_t draw, std::size_t i)>& front) {
  double worst = 0;
  for (std::size_t d = 0; d < std::min(kSampleDraws, c.draws.size()); ++d)
    for (std::size_t i = c.draws[d].first; i < c.draws[d].first + std::min(kSampleVertices, c.draws[d].count); ++i) {
      const float* got = front(d, i);
      if (!got) return -1;
      const LitColors<long double> ref = long_double_at(states[d], mv, c, i);
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(got[k]) - double(ref.front_primary[k])));
    }
  return worst;
}

// The sample as a call script, for the back ends that read colours back per vertex.
Script sample_script(const DrawConfig& c) {
  std::string text = kView;
  for (const StateChange& s : c.setup) text += to_script(s) + "\n";
  for (std::size_t d = 0; d < std::min(kSampleDraws, c.draws.size()); ++d) {
    for (const StateChange& s : c.draws[d].changes) text += to_script(s) + "\n";
    text += "glBegin(GL_POINTS);\n";
    for (std::size_t i = c.draws[d].first; i < c.draws[d].first + std::min(kSampleVertices, c.draws[d].count); ++i) {
      text += point_calls(&c.normals[3 * i], &c.positions[3 * i]);
    }
    text += "glEnd();\n";
  }
  return parse_script(text, c.name).script;
}

// A back end's rows for the sample, draw after draw, as `front(draw, i)`.
std::function<const float*(std::size_t, std::size_t)> rows_of(const ShadeRun& run, const DrawConfig& c,
                                                               std::vector<float>& storage) {
  storage.clear();
  for (const ShadeRow& r : run.rows)
    for (int k = 0; k < 4; ++k) storage.push_back(float(r.front[k]));
  std::map<std::size_t, std::size_t> first_row;  // vertex index -> row
  std::size_t row = 0;
  for (std::size_t d = 0; d < std::min(kSampleDraws, c.draws.size()); ++d)
    for (std::size_t i = c.draws[d].first; i < c.draws[d].first + std::min(kSampleVertices, c.draws[d].count); ++i)
      first_row[i] = row++;
  const bool complete = !run.error && run.rows.size() == row;
  return [&storage, first_row, complete](std::size_t, std::size_t i) -> const float* {
    return complete ? &storage[4 * first_row.at(i)] : nullptr;
  };
}

}  // namespace

const std::vector<std::string>& draw_config_names() {
  static const std::vector<std::string> names = {"draws100", "draws24", "keys64", "gears3"};
  return names;
}

bool run_draw_config(const std::string& name, std::size_t vertices, int repetitions, int rounds, bool with_osmesa,
                     std::vector<Row>& rows, DrawNotes& notes) {
  const DrawConfig c = make_config(name, vertices);
  const std::size_t count = c.normals.size() / 3;
  // The state each draw is lit with, and the modelview, from ffl's Context.
  Context ctx;
  replay(parse_script(kView, c.name).script, ctx);
  for (const StateChange& s : c.setup) apply(s, ctx);
  std::vector<LightingState> states;
  for (const Draw& d : c.draws) {
    for (const StateChange& s : d.changes) apply(s, ctx);
    states.push_back(ctx.state());
  }
  const glm::mat4 mv = ctx.modelview();
  std::string setup_text = kView;
  for (const StateChange& s : c.setup) setup_text += to_script(s) + "\n";
  const Script setup = parse_script(setup_text, c.name).script;
  const Script sample = sample_script(c);

  std::vector<Timed> timed;
  std::string failure;
  auto osmesa = [&](Submission submission) {
    const DrawsTiming t = osmesa_draws_throughput(setup, c.draws, count, c.positions.data(), c.normals.data(), nullptr,
                                                  submission, repetitions);
    if (!t.error.empty()) failure = "OSMesa: " + t.error;
    return t.error.empty() ? t.best_seconds : 1e30;
  };
  std::vector<float> osmesa_rows, glsl_rows;
  auto osmesa_error = [&] { return sample_error(states, mv, c, rows_of(shade_osmesa(sample), c, osmesa_rows)); };
  if (with_osmesa) {
    // The ratio's base: OSMesa's VBO draws, or for a list configuration OSMesa's own lists.
    timed.push_back({{c.name, "osmesa", "llvmpipe", 1},
                     [&] { return osmesa(c.lists ? Submission::Lists : Submission::Vbo); }, osmesa_error});
    timed.push_back({{c.name, "osmesa-immediate", "llvmpipe", 1}, [&] { return osmesa(Submission::Immediate); }, osmesa_error});
  }

  // ffl's batch lighter, planned again before every draw (its kept plans make that cheap).
  std::vector<float> out(4 * count);
  BatchLighter lighter;
  auto batch_frame = [&] {
    for (std::size_t i = 0; i < c.draws.size(); ++i) {
      const Draw& d = c.draws[i];
      lighter.prepare(states[i], mv, Tier::Exact);
      lighter.run(BatchInput::aos(d.count, &c.positions[3 * d.first], 3, &c.normals[3 * d.first]),
                  BatchOutput{&out[4 * d.first]});
    }
  };
  batch_frame();
  timed.push_back({{c.name, "exact", isa_name(lighter.isa()), 1}, [&] { return best_seconds_of(repetitions, batch_frame); },
                   [&] {
                     batch_frame();
                     return sample_error(states, mv, c, [&](std::size_t, std::size_t i) { return &out[4 * i]; });
                   }});

  // ffl's C API, as a ported program calls it: the changes, glBegin/glNormal/glVertex/glEnd per
  // draw (compiled once into a list per draw for a list configuration, then glCallList), then
  // the captured frame lit on the CPU by fflLightCaptured.
  FflContext* api = fflCreateContext(8);
  std::vector<float> api_out(4 * count);
  auto api_draw = [&](const Draw& d) {
    for (const StateChange& s : d.changes) apply_c(s);
    fflBegin(gl::POINTS);
    for (std::size_t i = d.first; i < d.first + d.count; ++i) {
      fflNormal3fv(&c.normals[3 * i]);
      fflVertex3fv(&c.positions[3 * i]);
    }
    fflEnd();
  };
  GLuint api_lists = 0;
  auto api_frame = [&] {
    fflMakeCurrent(api);
    fflClearCapture();
    for (std::size_t k = 0; k < c.draws.size(); ++k) {
      if (c.lists) fflCallList(api_lists + GLuint(k));
      else api_draw(c.draws[k]);
    }
    fflLightCaptured(api_out.data(), nullptr, nullptr, nullptr, count);
    fflMakeCurrent(nullptr);
  };
  fflMakeCurrent(api);
  fflMatrixMode(gl::MODELVIEW);
  fflLoadIdentity();
  fflTranslatef(0, 0, -4);
  for (const StateChange& s : c.setup) apply_c(s);
  if (c.lists) {
    api_lists = fflGenLists(GLsizei(c.draws.size()));
    for (std::size_t k = 0; k < c.draws.size(); ++k) {
      fflNewList(api_lists + GLuint(k), GL_COMPILE);
      api_draw(c.draws[k]);
      fflEndList();
    }
  }
  fflMakeCurrent(nullptr);
  timed.push_back({{c.name, "capi", "scalar", 1}, [&] { return best_seconds_of(repetitions, api_frame); },
                   [&] {
                     api_frame();
                     return sample_error(states, mv, c, [&](std::size_t, std::size_t i) { return &api_out[4 * i]; });
                   }});

  // The per-vertex GLSL, a program for each key, and one uber program for every key. Each
  // round's first frame (compiles and llvmpipe's code generation) is kept for the notes.
  struct GlslPath {
    const char* tier;
    bool uber;
    std::vector<double> first_frames;
    int programs = 0;
  };
  std::vector<GlslPath> glsl_paths = {{"glsl-vertex", false, {}}, {"glsl-vertex-uber", true, {}}};
  if (with_osmesa)
    for (GlslPath& path : glsl_paths) {
      GlslRenderOptions sample_options;
      sample_options.uber = path.uber;
      timed.push_back({{c.name, path.tier, "llvmpipe", 1},
                       [&, p = &path] {
                         const DrawsTiming t = glsl_draws_throughput(states, mv, c.draws, count, c.positions.data(),
                                                                     c.normals.data(), nullptr, repetitions, p->uber);
                         if (!t.error.empty()) failure = "GLSL: " + t.error;
                         p->first_frames.push_back(t.compile_seconds);
                         p->programs = t.programs;
                         return t.error.empty() ? t.best_seconds : 1e30;
                       },
                       [&, sample_options] {
                         return sample_error(states, mv, c, rows_of(shade_glsl(sample, sample_options), c, glsl_rows));
                       }});
    }

  run_rounds(timed, rounds, double(count));
  if (failure.empty()) {
    const double vbo = with_osmesa ? timed.front().row.mvps : 0;
    for (Timed& t : timed) {
      t.row.osmesa_mvps = vbo;
      t.row.max_abs_error = t.error();
      rows.push_back(t.row);
    }
  }
  fflDestroyContext(api);
  if (!failure.empty()) {
    std::fprintf(stderr, "ffl bench: %s: %s\n", c.name.c_str(), failure.c_str());
    return false;
  }

  char line[256];
  std::set<std::vector<std::uint64_t>> keys;
  for (const LightingState& s : states) keys.insert(make_key(s).words());
  std::snprintf(line, sizeof line, "%s: %zu draws, %zu vertices, %zu distinct keys", c.name.c_str(), c.draws.size(),
                count, keys.size());
  notes.lines.push_back(line);
  for (const GlslPath& path : glsl_paths) {
    if (path.first_frames.empty()) continue;
    std::vector<double> ms;
    for (double seconds : path.first_frames) ms.push_back(1e3 * seconds);
    std::snprintf(line, sizeof line, "%s: %s's first frame took %.1f ms (rounds: %s), compiling %d program%s; the "
                  "timed frames compiled none", c.name.c_str(), path.tier,
                  *std::min_element(ms.begin(), ms.end()), joined(ms, "%.1f", ", ").c_str(), path.programs, path.programs == 1 ? "" : "s");
    notes.lines.push_back(line);
  }
  if (c.name == "draws100") {
    // prepare() alone after each draw's material change, best of the repetitions.
    const double seconds = best_seconds_of(repetitions, [&] {
      for (std::size_t i = 0; i < c.draws.size(); ++i) lighter.prepare(states[i], mv, Tier::Exact);
    });
    notes.prepare_ns = 1e9 * seconds / double(c.draws.size());
  }
  return true;
}

}  // namespace ffl::bench
