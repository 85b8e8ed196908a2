// `ffl glsl` and `ffl explain`. Both replay the script into a Context and stop looking at the
// first glVertex: that vertex's state and modelview are what the shaders are generated for.
#include "glsl_commands.h"

#include <algorithm>
#include <iostream>
#include <optional>
#include <string>

#include "ffl/context.h"
#include "ffl/glsl.h"
#include "ffl/key.h"
#include "ffl/script.h"
#include "cli.h"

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
  }
  return p;
}

}  // namespace

int run_glsl(const std::vector<std::string_view>& args) {
  int status = kExitOk;
  Parsed p = parse_glsl_args(args, true, status);
  if (!p.ok) return status;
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
