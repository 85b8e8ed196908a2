// WebAssembly interface of the core library (built by `./run web` with emscripten; it links
// nothing but ffl and the standard library). A call script goes in; out come the frame as JSON
// (each primitive's GLSL ES 3.00 program, its uniform values and the vertices it draws, for a
// WebGL2 page to draw) and ffl's float CPU reference as `ffl shade` computes it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/cpu.h"
#include "ffl/glsl.h"
#include "ffl/key.h"
#include "ffl/script.h"
#include "ffl/version.h"

#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#define FFL_WEB_EXPORT extern "C" EMSCRIPTEN_KEEPALIVE
#else
#define FFL_WEB_EXPORT extern "C"
#endif

namespace ffl {
namespace {

// ---- JSON writing: numbers as JavaScript reads them back (9 significant digits for floats,
// which round-trip), NaN and infinities as null.
void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  out += text;
}

void quoted(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", c);
          out += esc;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

template <class Values>
void numbers(std::string& out, const Values& values) {
  out += '[';
  bool first = true;
  for (double v : values) {
    if (!first) out += ',';
    first = false;
    number(out, v);
  }
  out += ']';
}

// ---- uniforms: upload_uniforms is given entry points that record what it would set, so the
// page sets exactly the values (and skips exactly the names) that the native drawers do.
struct RecordedUniform {
  std::string name;
  const char* type;
  std::vector<double> values;
};
struct UniformRecorder {
  std::vector<std::string> names;  // a location is an index here
  std::vector<RecordedUniform> set;
};
UniformRecorder* recorder = nullptr;

int record_location(unsigned, const char* name) {
  recorder->names.emplace_back(name);
  return static_cast<int>(recorder->names.size() - 1);
}
template <int kComponents>
void record(const char* type, int location, int count, const float* v) {
  std::string name = recorder->names[static_cast<size_t>(location)];
  if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0) name.resize(name.size() - 3);
  recorder->set.push_back({name, type, std::vector<double>(v, v + kComponents * count)});
}
void record_ints(int location, int count, const int* v) {
  const std::vector<float> f(v, v + count);
  record<1>("int", location, count, f.data());
}
const GlUniformFunctions kRecordingTable{
    record_location,
    record_ints,
    [](int l, int n, const float* v) { record<1>("float", l, n, v); },
    [](int l, int n, const float* v) { record<3>("vec3", l, n, v); },
    [](int l, int n, const float* v) { record<4>("vec4", l, n, v); },
    [](int l, int n, unsigned char, const float* v) { record<9>("mat3", l, n, v); },
    [](int l, int n, unsigned char, const float* v) { record<16>("mat4", l, n, v); },
};

std::string diagnostics(const std::vector<Diagnostic>& list) {
  std::string out = "[";
  for (size_t i = 0; i < list.size(); ++i) {
    if (i) out += ',';
    quoted(out, list[i].format());
  }
  return out + "]";
}

void raster_json(std::string& out, const RasterState& r) {
  out += "{\"depth_test\":" + std::string(r.depth_test ? "true" : "false");
  out += ",\"depth_func\":" + std::to_string(r.depth_func);
  out += ",\"depth_mask\":" + std::string(r.depth_mask ? "true" : "false");
  out += ",\"clear_depth\":";
  number(out, r.clear_depth);
  out += ",\"cull_face\":" + std::string(r.cull_face ? "true" : "false");
  out += ",\"cull_face_mode\":" + std::to_string(r.cull_face_mode);
  out += ",\"polygon_mode\":[" + std::to_string(r.polygon_mode[0]) + "," + std::to_string(r.polygon_mode[1]) + "]";
  out += ",\"viewport\":";
  numbers(out, r.viewport);
  out += ",\"scissor_test\":" + std::string(r.scissor_test ? "true" : "false");
  out += ",\"scissor\":";
  numbers(out, r.scissor);
  out += ",\"point_size\":";
  number(out, r.point_size);
  out += ",\"line_width\":";
  number(out, r.line_width);
  out += ",\"offset\":[";
  number(out, r.offset_factor);
  out += ',';
  number(out, r.offset_units);
  out += "],\"offset_fill\":" + std::string(r.offset_fill ? "true" : "false") + "}";
}

// ---- the viewer's edits, applied to every captured state: "name=v,v,...;name=v;..." with
// light<i>.{position,ambient,diffuse,specular,spot_cutoff,spot_exponent,attenuation},
// material.{ambient,diffuse,specular,emission,shininess} (both faces), two_side, local_viewer.
// Positions are in eye space, as GL keeps them. Returns an error, or empty.
std::string apply_overrides(const std::string& text, std::vector<LightingState>& states) {
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find(';', at);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(at, end - at);
    at = end + 1;
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) return "an edit without '=': " + item;
    const std::string name = item.substr(0, eq);
    std::vector<float> v;
    for (size_t p = eq + 1; p <= item.size();) {
      size_t comma = item.find(',', p);
      if (comma == std::string::npos) comma = item.size();
      char* stop = nullptr;
      const std::string number_text = item.substr(p, comma - p);
      const float x = std::strtof(number_text.c_str(), &stop);
      if (number_text.empty() || *stop != '\0' || !std::isfinite(x)) return "not a number in " + item;
      v.push_back(x);
      p = comma + 1;
    }
    auto want = [&](size_t n, float lo, float hi) {
      if (v.size() != n) return false;
      for (float x : v)
        if (x < lo || x > hi) return false;
      return true;
    };
    auto rgba = [&] { return glm::vec4(v[0], v[1], v[2], v[3]); };
    const std::string bad = "out of range or of the wrong length: " + item;
    for (LightingState& s : states) {
      if (name.rfind("light", 0) == 0 && name.size() > 6 && name[6] == '.') {
        const int i = name[5] - '0';
        if (i < 0 || i >= static_cast<int>(s.lights.size())) return "no such light: " + item;
        Light& l = s.lights[static_cast<size_t>(i)];
        const std::string field = name.substr(7);
        if (field == "position" && want(4, -1e6f, 1e6f)) l.position = rgba();
        else if (field == "ambient" && want(4, -1e3f, 1e3f)) l.ambient = rgba();
        else if (field == "diffuse" && want(4, -1e3f, 1e3f)) l.diffuse = rgba();
        else if (field == "specular" && want(4, -1e3f, 1e3f)) l.specular = rgba();
        else if (field == "spot_cutoff" && (want(1, 0, 90) || (v.size() == 1 && v[0] == 180))) l.spot_cutoff = v[0];
        else if (field == "spot_exponent" && want(1, 0, 128)) l.spot_exponent = v[0];
        else if (field == "attenuation" && want(3, 0, 1e6f)) {
          l.constant_attenuation = v[0];
          l.linear_attenuation = v[1];
          l.quadratic_attenuation = v[2];
        } else return bad;
      } else if (name.rfind("material.", 0) == 0) {
        const std::string field = name.substr(9);
        for (Material* m : {&s.front, &s.back}) {
          if (field == "ambient" && want(4, -1e3f, 1e3f)) m->ambient = rgba();
          else if (field == "diffuse" && want(4, -1e3f, 1e3f)) m->diffuse = rgba();
          else if (field == "specular" && want(4, -1e3f, 1e3f)) m->specular = rgba();
          else if (field == "emission" && want(4, -1e3f, 1e3f)) m->emission = rgba();
          else if (field == "shininess" && want(1, 0, 128)) m->shininess = v[0];
          else return bad;
        }
      } else if (name == "two_side" && want(1, 0, 1)) {
        s.model.two_side = v[0] != 0;
      } else if (name == "local_viewer" && want(1, 0, 1)) {
        s.model.local_viewer = v[0] != 0;
      } else {
        return "unknown or malformed edit: " + item;
      }
    }
  }
  return {};
}

// Two states light a vertex alike when they differ at most in their materials (what glMaterial
// between glBegin and glEnd changes); then one program with vertex materials lights both.
bool same_but_materials(LightingState a, const LightingState& b) {
  a.front = b.front;
  a.back = b.back;
  return a == b;
}

std::string frame_json(const std::string& text, const std::string& file, int frame, bool per_fragment, bool uber,
                       const std::string& overrides, bool with_reference) {
  std::string out = "{\"version\":";
  quoted(out, FFL_VERSION_STRING);
  const ParseResult parsed = parse_script(text, file);
  if (parsed.error) {
    out += ",\"error\":";
    quoted(out, parsed.error->format());
    return out + "}";
  }
  Script script = parsed.script;
  if (frame >= 0) {
    if (frame >= frame_count(script)) {
      out += ",\"error\":";
      quoted(out, file + " has " + std::to_string(frame_count(script)) + " frames; frame " + std::to_string(frame) + " does not exist");
      return out + "}";
    }
    script.frames = FrameRange{frame, frame};
  }
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  const ReplayResult replayed = replay(script, ctx);
  if (replayed.error) {
    out += ",\"error\":";
    quoted(out, replayed.error->format());
    return out + "}";
  }
  if (const std::string e = apply_overrides(overrides, capture.states); !e.empty()) {
    out += ",\"error\":";
    quoted(out, "viewer: " + e);
    return out + "}";
  }
  std::vector<Diagnostic> warnings = parsed.notes;
  warnings.insert(warnings.end(), replayed.warnings.begin(), replayed.warnings.end());
  out += ",\"warnings\":" + diagnostics(warnings);
  out += ",\"background\":";
  if (capture.background) numbers(out, std::vector<double>{capture.background->r, capture.background->g,
                                                           capture.background->b, capture.background->a});
  else out += "null";

  GlslCache cache;
  std::map<const GlslProgram*, int> program_index;
  std::string programs = "[", primitives = "[";
  bool any_vertex_materials = false;
  for (size_t p = 0; p < capture.primitives.size(); ++p) {
    const CapturedPrimitive& prim = capture.primitives[p];
    if (p) primitives += ',';
    primitives += "{\"mode\":" + std::to_string(prim.mode) + ",\"first\":" + std::to_string(prim.first) +
                  ",\"count\":" + std::to_string(prim.count);
    primitives += ",\"depth_clears\":[";
    for (size_t k = 0; k < prim.depth_clears.size(); ++k) {
      if (k) primitives += ',';
      raster_json(primitives, prim.depth_clears[k]);
    }
    primitives += "],\"raster\":";
    raster_json(primitives, prim.raster);
    if (prim.count == 0) {
      primitives += "}";
      continue;
    }
    const CapturedVertex& first = capture.vertices[prim.first];
    const LightingState& state = capture.states[first.state];
    GlslOptions options;
    options.dialect = GlslDialect::Es300;
    options.mode = per_fragment ? LightingMode::PerFragment : LightingMode::PerVertex;
    options.uber = uber;
    options.max_lights = static_cast<int>(state.lights.size());
    for (std::uint32_t i = prim.first + 1; i < prim.first + prim.count; ++i)
      if (capture.vertices[i].state != first.state) options.vertex_materials = true;
    if (options.vertex_materials) {
      for (std::uint32_t i = prim.first + 1; i < prim.first + prim.count; ++i)
        if (!same_but_materials(capture.states[capture.vertices[i].state], state)) {
          out += ",\"error\":\"a primitive's vertices differ in more than their materials\"";
          return out + "}";
        }
      any_vertex_materials = true;
    }
    const ShadingKey key = make_key(state);
    const GlslProgram& generated = cache.get(key, options);
    auto [it, added] = program_index.emplace(&generated, static_cast<int>(program_index.size()));
    if (added) {
      if (it->second) programs += ',';
      programs += "{\"vertex\":";
      quoted(programs, generated.vertex);
      programs += ",\"fragment\":";
      quoted(programs, generated.fragment);
      programs += ",\"key\":";
      quoted(programs, to_string(key));
      programs += "}";
    }
    UniformRecorder uniforms;
    recorder = &uniforms;
    upload_uniforms(kRecordingTable, 0, generated, make_uniforms(state, key, first.modelview, prim.projection, options));
    recorder = nullptr;
    primitives += ",\"program\":" + std::to_string(it->second);
    primitives += ",\"vertex_materials\":" + std::string(options.vertex_materials ? "true" : "false");
    primitives += ",\"front_face\":" + std::to_string(state.front_face);
    primitives += ",\"flat\":" + std::string(state.shade_model == gl::FLAT ? "true" : "false");
    primitives += ",\"triangles\":";
    numbers(primitives, triangles_for(prim.mode, prim.first, prim.count, state.shade_model == gl::FLAT,
                                      needs_clipping(capture, prim)));
    primitives += ",\"uniforms\":[";
    for (size_t u = 0; u < uniforms.set.size(); ++u) {
      if (u) primitives += ',';
      primitives += "{\"name\":";
      quoted(primitives, uniforms.set[u].name);
      primitives += ",\"type\":\"" + std::string(uniforms.set[u].type) + "\",\"values\":";
      numbers(primitives, uniforms.set[u].values);
      primitives += "}";
    }
    primitives += "]}";
  }
  out += ",\"programs\":" + programs + "],\"primitives\":" + primitives + "]";
  if (!capture.states.empty()) {  // the first lit state, which the viewer's controls start from
    const LightingState& s = capture.states[capture.vertices.empty() ? 0 : capture.vertices[0].state];
    out += ",\"state\":{\"lights\":[";
    for (size_t i = 0; i < s.lights.size(); ++i) {
      const Light& l = s.lights[i];
      if (i) out += ',';
      out += "{\"enabled\":" + std::string(l.enabled ? "true" : "false") + ",\"position\":";
      numbers(out, std::vector<double>{l.position.x, l.position.y, l.position.z, l.position.w});
      for (auto [key, c] : {std::pair{"ambient", l.ambient}, {"diffuse", l.diffuse}, {"specular", l.specular}}) {
        out += ",\"" + std::string(key) + "\":";
        numbers(out, std::vector<double>{c.r, c.g, c.b, c.a});
      }
      out += ",\"spot_cutoff\":";
      number(out, l.spot_cutoff);
      out += ",\"spot_exponent\":";
      number(out, l.spot_exponent);
      out += ",\"attenuation\":";
      numbers(out, std::vector<double>{l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation});
      out += "}";
    }
    out += "],\"material\":{";
    for (auto [key, c] : {std::pair{"ambient", s.front.ambient}, {"diffuse", s.front.diffuse}, {"specular", s.front.specular},
                          {"emission", s.front.emission}}) {
      out += "\"" + std::string(key) + "\":";
      numbers(out, std::vector<double>{c.r, c.g, c.b, c.a});
      out += ',';
    }
    out += "\"shininess\":";
    number(out, s.front.shininess);
    out += "},\"two_side\":" + std::string(s.model.two_side ? "true" : "false") +
           ",\"local_viewer\":" + std::string(s.model.local_viewer ? "true" : "false") + "}";
  }

  // Vertex attributes, 11 floats a vertex (position, normal, colour); the materials, 34 a
  // vertex in GlslAttributes' order, only where a primitive reads them.
  std::vector<double> attributes, materials;
  attributes.reserve(capture.vertices.size() * 11);
  for (const CapturedVertex& v : capture.vertices) {
    attributes.insert(attributes.end(), {v.position.x, v.position.y, v.position.z, v.position.w, v.normal.x, v.normal.y, v.normal.z,
                                         v.color.r, v.color.g, v.color.b, v.color.a});
    if (!any_vertex_materials) continue;
    const LightingState& s = capture.states[v.state];
    for (const Material* m : {&s.front, &s.back})
      for (const glm::vec4& c : {m->emission, m->ambient, m->diffuse, m->specular}) materials.insert(materials.end(), {c.r, c.g, c.b, c.a});
    materials.insert(materials.end(), {s.front.shininess, s.back.shininess});
  }
  out += ",\"vertices\":";
  numbers(out, attributes);
  // The CPU reference's front and back primary colours, 8 floats a vertex: what the page's
  // per-vertex programs must give (the viewer shows the difference).
  out += ",\"reference\":";
  std::vector<double> reference;
  if (with_reference) {
    reference.reserve(capture.vertices.size() * 8);
    for (const CapturedVertex& v : capture.vertices) {
      const LitColors<float> c = light_vertex(capture.states[v.state], VertexInput<float>{v.position, v.normal, v.color, v.modelview});
      const glm::vec4 f = glm::clamp(c.front_primary, 0.0f, 1.0f), b = glm::clamp(c.back_primary, 0.0f, 1.0f);
      reference.insert(reference.end(), {f.r, f.g, f.b, f.a, b.r, b.g, b.b, b.a});
    }
  }
  numbers(out, reference);
  out += ",\"materials\":";
  numbers(out, materials);
  out += ",\"attributes\":[";
  const std::vector<GlslAttributeName>& names = glsl_attribute_names();
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += ',';
    out += "{\"location\":" + std::to_string(names[i].location) + ",\"name\":";
    quoted(out, names[i].name);
    out += "}";
  }
  return out + "]}";
}

// One row per glVertex, as `ffl shade` prints it (the exact tier: the float reference).
std::string shade_csv(const std::string& text) {
  const ParseResult parsed = parse_script(text, "script.glc");
  if (parsed.error) return "error: " + parsed.error->format() + "\n";
  struct Lighter final : VertexListener {
    std::string csv = "vertex,r,g,b,a,back_r,back_g,back_b,back_a,sec_r,sec_g,sec_b,back_sec_r,back_sec_g,back_sec_b\n";
    size_t n = 0;
    void on_vertex(const Context& ctx, const glm::vec4& p) override {
      const LitColors<float> c = light_vertex(ctx.state(), VertexInput<float>{p, ctx.current_normal(), ctx.current_color(), ctx.modelview()});
      char row[512];
      std::snprintf(row, sizeof row, "%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", n++,
                    c.front_primary.r, c.front_primary.g, c.front_primary.b, c.front_primary.a, c.back_primary.r,
                    c.back_primary.g, c.back_primary.b, c.back_primary.a, c.front_secondary.r, c.front_secondary.g,
                    c.front_secondary.b, c.back_secondary.r, c.back_secondary.g, c.back_secondary.b);
      csv += row;
    }
  } lighter;
  Context ctx;
  ctx.set_vertex_listener(&lighter);
  const ReplayResult replayed = replay(parsed.script, ctx);
  if (replayed.error) return "error: " + replayed.error->format() + "\n";
  return lighter.csv;
}

std::string result;  // what the last call returned; valid until the next

}  // namespace
}  // namespace ffl

// The frame of `script` as JSON (see frame_json); `file` names it in messages (and its blob files
// lie beside it, in the module's file system); `frame` picks one frame (buffer swaps split them),
// or -1 for all; `per_fragment` and `uber` choose the programs; `overrides` are the viewer's
// edits (apply_overrides); with `with_reference`, the CPU reference's colours of every vertex.
FFL_WEB_EXPORT const char* ffl_web_frame(const char* script, const char* file, int frame, int per_fragment, int uber,
                                         const char* overrides, int with_reference) {
  ffl::result = ffl::frame_json(script ? script : "", file ? file : "script", frame, per_fragment != 0, uber != 0,
                                overrides ? overrides : "", with_reference != 0);
  return ffl::result.c_str();
}

// `ffl shade SCRIPT` (exact) as CSV, or "error: ..." and a newline.
FFL_WEB_EXPORT const char* ffl_web_shade(const char* script) {
  ffl::result = ffl::shade_csv(script ? script : "");
  return ffl::result.c_str();
}

// Every program of the validation sweep (glsl_sweep_programs) in GLSL ES 3.00, per vertex or per
// fragment, as JSON: [{"vertex": ..., "fragment": ...}, ...].
FFL_WEB_EXPORT const char* ffl_web_sweep(int per_fragment) {
  ffl::result = "[";
  bool first = true;
  for (const ffl::GlslProgram& p :
       ffl::glsl_sweep_programs(ffl::GlslDialect::Es300, per_fragment ? ffl::LightingMode::PerFragment : ffl::LightingMode::PerVertex)) {
    if (!first) ffl::result += ',';
    first = false;
    ffl::result += "{\"vertex\":";
    ffl::quoted(ffl::result, p.vertex);
    ffl::result += ",\"fragment\":";
    ffl::quoted(ffl::result, p.fragment);
    ffl::result += "}";
  }
  ffl::result += "]";
  return ffl::result.c_str();
}

FFL_WEB_EXPORT const char* ffl_web_version() { return FFL_VERSION_STRING; }
