// `ffl glsl` and `ffl explain`. Both replay the script into a Context and stop looking at the
// first glVertex: that vertex's state and modelview are what the shaders are generated for.
#include "glsl_commands.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include "ffl/context.h"
#include "ffl/glsl.h"
#include "ffl/key.h"
#include "ffl/script.h"
#include "cli.h"
#include "render/render.h"

namespace ffl {
namespace {

using namespace cli;


class FirstDraw final : public VertexListener {
 public:
  void on_vertex(const Context& ctx, const glm::vec4&) override {
    if (!state) state = ctx.state();
  }
  std::optional<LightingState> state;
};

// The state at the first draw, or at the end; nullopt (with the error printed) on bad input.
std::optional<LightingState> scene_state(const std::string& path) {
  const std::optional<Script> script = load_or_report(path);
  if (!script) return std::nullopt;
  Context ctx;
  FirstDraw first;
  ctx.set_vertex_listener(&first);
  const ReplayResult replayed = replay(*script, ctx);
  for (const Diagnostic& w : replayed.warnings) std::cerr << w.format() << "\n";
  if (replayed.error) {
    std::cerr << replayed.error->format() << "\n";
    return std::nullopt;
  }
  return first.state ? *first.state : ctx.state();
}

size_t count_lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

struct Parsed {
  std::string script;
  GlslOptions options;
  bool precompile = false;
  std::string out_dir;  // --precompile --out DIR
  bool ok = true;
};

Parsed parse_glsl_args(const std::vector<std::string_view>& args, bool allow_shader_flags, int& status) {
  Parsed p;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    const std::string_view v = i + 1 < args.size() ? args[i + 1] : std::string_view{};
    if (allow_shader_flags && a == "--mode") {
      ++i;
      if (v == "per-vertex") p.options.mode = LightingMode::PerVertex;
      else if (v == "per-fragment") p.options.mode = LightingMode::PerFragment;
      else { status = usage_error("--mode takes per-vertex or per-fragment"); p.ok = false; return p; }
    } else if (allow_shader_flags && a == "--dialect") {
      ++i;
      if (v == "120") p.options.dialect = GlslDialect::Glsl120;
      else if (v == "330") p.options.dialect = GlslDialect::Glsl330;
      else if (v == "es300") p.options.dialect = GlslDialect::Es300;
      else { status = usage_error("--dialect takes 120, 330 or es300"); p.ok = false; return p; }
    } else if (allow_shader_flags && a == "--uber") {
      p.options.uber = true;
    } else if (allow_shader_flags && a == "--precompile") {
      p.precompile = true;
    } else if (allow_shader_flags && a == "--out") {
      ++i;
      if (v.empty()) { status = usage_error("--out takes a directory"); p.ok = false; return p; }
      p.out_dir = v;
    } else if (!a.empty() && a[0] == '-') {
      status = usage_error("unknown option " + std::string(a));
      p.ok = false;
      return p;
    } else if (p.script.empty()) {
      p.script = a;
    } else {
      status = usage_error("one SCRIPT only");
      p.ok = false;
      return p;
    }
  }
  if (p.script.empty()) {
    status = usage_error("a SCRIPT is needed");
    p.ok = false;
  } else if (!p.out_dir.empty() && !p.precompile) {
    status = usage_error("--out goes with --precompile");
    p.ok = false;
  }
  return p;
}

const char* dialect_title(GlslDialect d) {
  return d == GlslDialect::Glsl120 ? "GLSL 1.20" : d == GlslDialect::Glsl330 ? "GLSL 3.30" : "GLSL ES 3.00";
}

// Writes DIR/programN.vert and .frag for each program, and DIR/programs.txt: one line per
// program, its number, the vertices it lights and its key. Returns an error, or empty.
std::string write_programs(const std::string& dir, const std::vector<PrecompiledProgram>& programs) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create " + dir + ": " + ec.message();
  std::ofstream index(dir + "/programs.txt");
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const std::string stem = dir + "/program" + std::to_string(i + 1);
    std::ofstream(stem + ".vert") << programs[i].generated.vertex;
    std::ofstream(stem + ".frag") << programs[i].generated.fragment;
    index << "program" << i + 1 << " vertices=" << programs[i].vertices << " key=" << to_string(programs[i].key) << "\n";
  }
  index.close();
  return index ? std::string() : "cannot write " + dir + "/programs.txt";
}

// `ffl glsl SCRIPT --precompile`: every program the script's draws use, built ahead of a frame.
int run_precompile(const Parsed& p) {
  const std::optional<Script> script = load_or_report(p.script);
  if (!script) return kExitUsage;
  GlslRenderOptions o;
  o.mode = p.options.mode;
  o.dialect = p.options.dialect;
  o.uber = p.options.uber;
  const PrecompileResult r = precompile_glsl(*script, o);
  for (const Diagnostic& w : r.warnings) std::cerr << w.format() << "\n";
  if (r.error) {
    std::cerr << r.error->format() << "\n";
    return kExitUsage;
  }
  if (r.programs.empty()) {
    std::printf("the script draws nothing: there are no programs to build\n");
    return kExitOk;
  }
  std::size_t vertices = 0;
  double compile = 0, first_draw = 0;
  for (const PrecompiledProgram& program : r.programs) {
    vertices += program.vertices;
    compile += program.compile_seconds;
    first_draw += program.first_draw_seconds;
  }
  std::printf("%zu program%s (%s, %s%s) light the script's %zu vertices\n", r.programs.size(),
              r.programs.size() == 1 ? "" : "s", mode_name(o.mode), dialect_title(o.dialect), o.uber ? ", uber" : "",
              vertices);
  if (r.compiled) {
    std::printf("built in %s\n%9s %9s %16s %14s  key\n", r.renderer.c_str(), "program", "vertices", "compile+link ms",
                "first draw ms");
  } else {
    std::printf("generated only: there is no %s context here to compile them in\n%9s %9s  key\n", dialect_title(o.dialect),
                "program", "vertices");
  }
  for (std::size_t i = 0; i < r.programs.size(); ++i) {
    const PrecompiledProgram& program = r.programs[i];
    if (r.compiled)
      std::printf("%9zu %9zu %16.1f %14.1f  %s\n", i + 1, program.vertices, 1e3 * program.compile_seconds,
                  1e3 * program.first_draw_seconds, to_string(program.key).c_str());
    else
      std::printf("%9zu %9zu  %s\n", i + 1, program.vertices, to_string(program.key).c_str());
  }
  if (r.compiled)
    std::printf("total: %.1f ms to compile and link, %.1f ms in first draws (llvmpipe's code generation)\n", 1e3 * compile,
                1e3 * first_draw);
  if (!p.out_dir.empty()) {
    const std::string error = write_programs(p.out_dir, r.programs);
    if (!error.empty()) {
      std::cerr << "ffl glsl: " << error << "\n";
      return kExitUsage;
    }
    std::printf("wrote %s/program1..%zu.{vert,frag} and %s/programs.txt\n", p.out_dir.c_str(), r.programs.size(),
                p.out_dir.c_str());
  }
  return kExitOk;
}

}  // namespace

int run_glsl(const std::vector<std::string_view>& args) {
  int status = kExitOk;
  Parsed p = parse_glsl_args(args, true, status);
  if (!p.ok) return status;
  if (p.precompile) return run_precompile(p);
  const std::optional<LightingState> state = scene_state(p.script);
  if (!state) return kExitUsage;
  p.options.max_lights = static_cast<int>(state->lights.size());
  const ShadingKey key = make_key(*state);
  const GlslProgram program = generate_glsl(key, p.options);
  std::cout << "// key: " << to_string(key) << "\n// ---- vertex shader\n"
            << program.vertex << "// ---- fragment shader\n" << program.fragment;
  return kExitOk;
}

int run_explain(const std::vector<std::string_view>& args) {
  int status = kExitOk;
  Parsed p = parse_glsl_args(args, false, status);
  if (!p.ok) return status;
  const std::optional<LightingState> state = scene_state(p.script);
  if (!state) return kExitUsage;
  const ShadingKey key = make_key(*state);
  std::cout << "key: " << to_string(key) << "\n";
  std::cout << "lighting " << (key.lighting ? "on" : "off") << ", " << key.lights.size() << " of "
            << state->lights.size() << " lights enabled\n";
  for (const LightKey& l : key.lights) {
    std::cout << "  GL_LIGHT" << int(l.index) << ": " << (l.positional ? "positional" : "directional")
              << (l.spot ? ", spot cone" : "") << (l.attenuated ? ", distance attenuation" : "")
              << "; terms:" << (l.ambient ? " ambient" : "") << (l.diffuse ? " diffuse" : "")
              << (l.specular ? " specular" : "") << "\n";
  }
  std::cout << "generated programs, GLSL 3.30 (lines vertex+fragment, uniforms):\n";
  for (LightingMode mode : {LightingMode::PerVertex, LightingMode::PerFragment}) {
    for (bool uber : {false, true}) {
      GlslOptions o;
      o.mode = mode;
      o.uber = uber;
      o.max_lights = static_cast<int>(state->lights.size());
      const GlslProgram g = generate_glsl(key, o);
      size_t elements = 0;
      for (const UniformSlot& u : g.uniforms) elements += static_cast<size_t>(std::max(u.count, 1));
      std::cout << "  " << mode_name(mode) << (uber ? " uber" : "") << ": " << count_lines(g.vertex) << "+"
                << count_lines(g.fragment) << " lines, " << g.uniforms.size() << " uniforms (" << elements
                << " with array elements)\n";
    }
  }
  return kExitOk;
}

}  // namespace ffl
