// The ffl command-line tool (DESIGN.md section 5). Exit status: 0 success, 1 a comparison
// outside its tolerance, 2 bad usage or input, 3 a GL error with --strict.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "bench.h"
#include "cli.h"
#include "glsl_commands.h"
#include "render_commands.h"
#include "report.h"
#include "stability.h"
#include "webgl_command.h"
#include "ffl/context.h"
#include "ffl/version.h"
#include "render/osmesa_reference.h"
#include "render/shade.h"

namespace {

using namespace ffl::cli;


constexpr const char* kUsage = R"(usage: ffl <command> [options]

commands:
  shade SCRIPT [--precision exact|fast|double] [--reference osmesa] [--match-mesa] [--frames A-B]
        [--strict]
        Light every glVertex of a call script and print CSV, one row per vertex:
        vertex,r,g,b,a,back_r,...,back_sec_b (front/back primary, front/back secondary).
        --precision exact   float evaluation of GL 2.1 section 2.14.1 (default)
        --precision fast    the batch lighter's fast tier (polynomial pow, error
                            within 0.5/255; see ffl bench)
        --precision double  the same equation in double
        --reference osmesa  print what Mesa's fixed-function pipeline computes instead
                            (read back by GL_FEEDBACK; secondary columns are empty)
        --match-mesa        reproduce where OSMesa departs from GL 2.1 (shininess 0
                            specular, vertices with w != 1, byte normal arrays, ...);
                            docs/MESA_DIFFERENCES.md
        --frames A-B        only the vertices of frames A to B (or one, N); frames are split
                            at buffer swaps, 0 first, and every frame's state is replayed
        --strict            exit 3 if any call raised a GL error
  bench [--json] [--vertices N] [--threads N] [--repetitions N] [--rounds N] [--out DIR]
        [--config NAME,...] [--no-osmesa]
        Time the double, exact and fast tiers, a plain GLM loop, OSMesa's fixed function and
        the generated GLSL in llvmpipe (per vertex; per fragment, in fragments) on the same
        vertices (dir1, pos1, spot8, full8), and many small draws with state changes between
        them (draws100, draws24, keys64, gears3: OSMesa from VBOs and in immediate mode, the
        batch exact tier, the C API, the GLSL per key and uber, their first frames apart);
        --config also spot8-frac and full8-frac, whose exponents are not whole. Alternating
        rounds, each row's largest error against long double, the speed targets; writes
        DIR/bench.csv and DIR/bench.svg.
  glsl SCRIPT [--mode per-vertex|per-fragment] [--dialect 120|330|es300] [--uber]
        [--precompile [--out DIR]]
        Print the vertex and fragment shaders generated for the state at the script's
        first glVertex (or at its end). --uber: the one program for every key.
        --precompile: every program the script's draws use instead (all frames, one per
        key), compiled, linked and drawn once in llvmpipe, and timed, so that a port can
        build them before its first frame; --out DIR also writes them (programN.vert,
        programN.frag, programs.txt). ES 3.00 programs are generated, not compiled.
  explain SCRIPT
        Print the shading key for that state: lights, their kind, the terms kept, and the
        size of each generated program.
  render SCRIPT --out FILE.png [--backend glsl|cpu|osmesa] [--mode per-vertex|per-fragment]
        [--context osmesa|egl] [--dialect 120|330] [--uber] [--size WxH] [--frame N]
        Draw the script with ffl's generated GLSL (in OSMesa's compatibility context, or an
        EGL surfaceless core context), with ffl's CPU lighting (GL only rasterises), or with
        OSMesa's fixed function; 256x256 by default. --frame N draws frame N alone (a trace
        split at its buffer swaps, 0 first); by default every frame is drawn.
  compare SCRIPT [--mode ...] [--backend glsl|cpu] [--context ...] [--size WxH] [--frame N] [--out DIR]
        [--json]
        Draw it both ways and compare pixel by pixel (float read-back). Prints max and mean
        |difference|, and the count of pixels more than one 8-bit level apart (exit 1 if any).
        --out DIR writes SCRIPT.reference.png, SCRIPT.ffl.png and SCRIPT.diff.png (white = 4/255).
  report [--out DIR] [--scripts DIR] [--samples DIR] [--glut DIR] [--bench DIR] [--size N]
        Every scene script (samples/scripts) and every sample's PNGs (--samples: the
        directory the sample programs wrote) through OSMesa fixed function, ffl CPU
        per-vertex, ffl GLSL per-vertex and per-fragment, into DIR/report.html (default out)
        with heat maps and numbers, and ffl bench's table and plot from --bench (default DIR).
        --glut DIR: the GLUT corpus's frames (compat_tests/glut/check_glut_corpus.sh BUILD DIR),
        each program's freeglut window beside ffl's three paths.
        Exit 1 if a per-vertex path is more than one 8-bit level from its reference anywhere.
  webgl SCRIPT --out DIR [--width W] [--height H] [--mode per-vertex|per-fragment] [--uber]
        [--frame N] [--viewer] [--sweep] [--module FILE] [--max-vertices N]
        Write DIR/index.html, a page without network needs that draws the script in the
        browser with WebGL2 and ffl's WebAssembly build (./run web makes it; --module names
        another). When drawn, the page puts the frame's PNG in <img id="ffl-frame"> and sets
        its title to "ffl-ready"; a script it cannot draw shows why, titled "ffl-error: ...".
        An apitrace dump's blob files go into the page too; --frame N draws frame N alone.
        --viewer adds controls: drag the light, edit its colours, cone and attenuation, the
        material, two-sided and local viewer, switch modes; shows the shaders and the key.
        --sweep also compiles and links every program of ffl's shader sweep in the browser.
  stability [--markdown]
        The numerical edge-case catalogue: each case lit by every path (long double,
        float and double reference, batch tiers, GLSL per-vertex and per-fragment, OSMesa),
        with each one's distance from long double in 8-bit levels and the case's conditioning
        (levels per input ulp). --markdown prints docs/STABILITY.md, the policy included.
  help  Show this text.
  --version
        Print ffl's version and the Mesa (OSMesa) found at run time.

Exit status: 0 ok, 1 comparison outside tolerance, 2 bad usage or input, 3 GL error (--strict).
)";

// The part of kUsage about one command: its line at two spaces' indent and the lines indented
// further below it, then the exit statuses; empty for a name that is not a command.
std::string command_usage(std::string_view command) {
  const std::string_view usage = kUsage;
  std::string out = "usage: ffl ";
  std::size_t at = std::string_view::npos;
  for (std::size_t line = usage.find('\n'); line != std::string_view::npos; line = usage.find('\n', line + 1)) {
    const std::string_view rest = usage.substr(line + 1);
    if (rest.starts_with("  ") && rest.substr(2).starts_with(command) &&
        (rest.size() == 2 + command.size() || rest[2 + command.size()] == ' ' || rest[2 + command.size()] == '\n')) {
      at = line + 3;
      break;
    }
  }
  if (at == std::string_view::npos) return {};  // not a command
  std::size_t end = usage.find('\n', at);
  while (end != std::string_view::npos && usage.substr(end + 1).starts_with("    ")) end = usage.find('\n', end + 1);
  out += usage.substr(at, end - at);
  out += "\n\n";
  out += usage.substr(usage.rfind("Exit status"));
  return out;
}

bool asks_for_help(const std::vector<std::string_view>& args) {
  return std::any_of(args.begin(), args.end(), [](std::string_view a) { return a == "-h" || a == "--help"; });
}

void print_number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  out += buf;
}

int run_shade(const std::vector<std::string_view>& args) {
  std::string script_path;
  ffl::Precision precision = ffl::Precision::Exact;
  bool osmesa = false, strict = false;
  ffl::ReferenceOptions options;
  std::optional<ffl::FrameRange> frames;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&](std::string_view flag) -> std::string_view {
      if (i + 1 >= args.size()) return {};
      (void)flag;
      return args[++i];
    };
    if (a == "--precision") {
      const std::string_view v = value(a);
      if (v == "exact") precision = ffl::Precision::Exact;
      else if (v == "double") precision = ffl::Precision::Double;
      else if (v == "fast") precision = ffl::Precision::Fast;
      else return usage_error("--precision takes exact, fast or double");
    } else if (a == "--reference") {
      if (value(a) != "osmesa") return usage_error("--reference takes osmesa");
      osmesa = true;
    } else if (a == "--match-mesa") {
      options.match_mesa = true;
    } else if (a == "--frames") {
      frames = ffl::parse_frame_range(value(a));
      if (!frames) return usage_error("--frames takes A-B or N (frame numbers from 0)");
    } else if (a == "--strict") {
      strict = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option " + std::string(a));
    } else if (script_path.empty()) {
      script_path = a;
    } else {
      return usage_error("shade takes one SCRIPT");
    }
  }
  if (script_path.empty()) return usage_error("shade needs a SCRIPT");
  if (options.match_mesa && precision == ffl::Precision::Fast)
    return usage_error("--match-mesa applies to --precision exact and double only");

  std::optional<ffl::Script> script = load_or_report(script_path);
  if (!script || !select_frames(*script, frames)) return kExitUsage;
  // A dry replay into a bare Context finds argument errors before any row is printed; the real
  // pass then streams rows out as vertices are lit, so memory stays flat.
  {
    ffl::Context dry;
    const ffl::ReplayResult checked = ffl::replay(*script, dry);
    if (checked.error) {
      std::cerr << checked.error->format() << "\n";
      return kExitUsage;
    }
  }
  std::string out = "vertex,r,g,b,a,back_r,back_g,back_b,back_a,sec_r,sec_g,sec_b,back_sec_r,back_sec_g,back_sec_b\n";
  std::size_t index = 0;
  auto flush = [&] {
    std::fwrite(out.data(), 1, out.size(), stdout);
    out.clear();
  };
  const ffl::RowSink print_row = [&](const ffl::ShadeRow& r) {
    out += std::to_string(index++);
    for (int c = 0; c < 4; ++c) { out += ','; print_number(out, r.front[c]); }
    for (int c = 0; c < 4; ++c) { out += ','; print_number(out, r.back[c]); }
    for (int c = 0; c < 3; ++c) { out += ','; if (r.has_secondary) print_number(out, r.front_secondary[c]); }
    for (int c = 0; c < 3; ++c) { out += ','; if (r.has_secondary) print_number(out, r.back_secondary[c]); }
    out += '\n';
    if (out.size() > (1u << 20)) flush();
  };
  const ffl::ShadeRun run =
      osmesa ? ffl::shade_osmesa(*script, print_row) : ffl::shade_ffl(*script, precision, options, print_row);
  flush();
  for (const ffl::Diagnostic& w : run.warnings) std::cerr << w.format() << "\n";
  if (run.error) {
    std::cerr << run.error->format() << "\n";
    return kExitUsage;
  }
  return strict && !run.warnings.empty() ? kExitGlError : kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string_view command = args[0];
  args.erase(args.begin());
  if (command == "help" || command == "-h" || command == "--help") {
    std::cout << kUsage;
    return kExitOk;
  }
  if (command == "--version" || command == "version") {
    std::cout << "ffl " << FFL_VERSION_STRING << "\n"
              << "OSMesa: " << ffl::osmesa_version() << "\n";
    return kExitOk;
  }
  // `ffl bench --help` has more to say than its lines here; it answers itself.
  if (const std::string usage = command_usage(command); command != "bench" && asks_for_help(args) && !usage.empty()) {
    std::cout << usage;
    return kExitOk;
  }
  if (command == "shade") return run_shade(args);
  if (command == "bench") return ffl::run_bench(args);
  if (command == "glsl") return ffl::run_glsl(args);
  if (command == "explain") return ffl::run_explain(args);
  if (command == "render") return ffl::run_render(args);
  if (command == "compare") return ffl::run_compare(args);
  if (command == "report") return ffl::run_report(args);
  if (command == "webgl") return ffl::run_webgl(args);
  if (command == "stability") return ffl::run_stability(args);
  return usage_error("unknown command '" + std::string(command) + "'");
}
