// `ffl render` and `ffl compare`. Exit status as DESIGN.md section 5: 1 when compare finds a
// pixel more than one 8-bit level away, 2 for bad usage or input.
#include "render_commands.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli.h"
#include "render/render.h"

namespace ffl {
namespace {

using namespace cli;


struct Args {
  std::string script, out, backend = "glsl";
  GlslRenderOptions glsl;
  std::optional<FrameRange> frame;
  bool json = false, dialect_given = false;
  std::string error;
};

Args parse(const std::vector<std::string_view>& args, bool compare) {
  Args a;
  for (size_t i = 0; i < args.size() && a.error.empty(); ++i) {
    const std::string_view f = args[i];
    auto value = [&]() -> std::string_view {
      if (i + 1 >= args.size()) { a.error = std::string(f) + " needs a value"; return {}; }
      return args[++i];
    };
    if (f == "--backend") {
      a.backend = value();
      const bool ok = a.backend == "glsl" || a.backend == "cpu" || (!compare && a.backend == "osmesa");
      if (!ok && a.error.empty()) a.error = compare ? "--backend takes glsl or cpu" : "--backend takes glsl, cpu or osmesa";
    } else if (f == "--mode") {
      const std::string_view v = value();
      if (v == "per-vertex") a.glsl.mode = LightingMode::PerVertex;
      else if (v == "per-fragment") a.glsl.mode = LightingMode::PerFragment;
      else if (a.error.empty()) a.error = "--mode takes per-vertex or per-fragment";
    } else if (f == "--context") {
      const std::string_view v = value();
      if (v == "osmesa") a.glsl.context = GlslContext::Osmesa;
      else if (v == "egl") a.glsl.context = GlslContext::EglCore;
      else if (a.error.empty()) a.error = "--context takes osmesa or egl";
    } else if (f == "--dialect") {
      const std::string_view v = value();
      a.dialect_given = true;
      if (v == "120") a.glsl.dialect = GlslDialect::Glsl120;
      else if (v == "330") a.glsl.dialect = GlslDialect::Glsl330;
      else if (a.error.empty()) a.error = "--dialect takes 120 or 330 for rendering";
    } else if (f == "--uber") {
      a.glsl.uber = true;
    } else if (f == "--size") {
      const std::string v(value());
      int w = 0, h = 0;
      if (std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 4096 || h > 4096) {
        if (a.error.empty()) a.error = "--size takes WxH, each in [1, 4096]";
      }
      a.glsl.width = w;
      a.glsl.height = h;
    } else if (f == "--frame") {
      const std::string_view v = value();
      a.frame = parse_frame_range(v);
      if ((!a.frame || a.frame->first != a.frame->last) && a.error.empty()) a.error = "--frame takes one frame number N (0 is the first)";
    } else if (f == "--out") {
      a.out = value();
    } else if (compare && f == "--json") {
      a.json = true;
    } else if (!f.empty() && f[0] == '-') {
      a.error = "unknown option " + std::string(f);
    } else if (a.script.empty()) {
      a.script = f;
    } else {
      a.error = "one SCRIPT only";
    }
  }
  if (a.error.empty() && a.script.empty()) a.error = "a SCRIPT is needed";
  if (!a.dialect_given) a.glsl.dialect = a.glsl.context == GlslContext::EglCore ? GlslDialect::Glsl330 : GlslDialect::Glsl120;
  return a;
}

// Prints a render's diagnostics. False on an error.
bool report(const RenderResult& r) {
  for (const Diagnostic& w : r.warnings) std::cerr << w.format() << "\n";
  if (r.error) std::cerr << r.error->format() << "\n";
  return !r.error;
}

}  // namespace

int run_render(const std::vector<std::string_view>& args) {
  const Args a = parse(args, false);
  if (!a.error.empty()) return usage_error(a.error);
  if (a.out.empty()) return usage_error("render needs --out FILE.png");
  std::optional<Script> script = load_or_report(a.script);
  if (!script || !select_frames(*script, a.frame)) return kExitUsage;
  const RenderResult r = a.backend == "osmesa" ? render_fixed_function(*script, a.glsl.width, a.glsl.height)
                         : a.backend == "cpu"  ? render_cpu(*script, a.glsl.width, a.glsl.height)
                                               : render_glsl(*script, a.glsl);
  if (!report(r)) return kExitUsage;
  const std::string e = write_png(r.image, a.out);
  if (!e.empty()) {
    std::cerr << "ffl: " << e << "\n";
    return kExitUsage;
  }
  std::cerr << "wrote " << a.out << " (" << r.renderer << ")\n";
  return kExitOk;
}

int run_compare(const std::vector<std::string_view>& args) {
  const Args a = parse(args, true);
  if (!a.error.empty()) return usage_error(a.error);
  std::optional<Script> script = load_or_report(a.script);
  if (!script || !select_frames(*script, a.frame)) return kExitUsage;
  const RenderResult reference = render_fixed_function(*script, a.glsl.width, a.glsl.height);
  if (!report(reference)) return kExitUsage;
  const RenderResult ours = a.backend == "cpu" ? render_cpu(*script, a.glsl.width, a.glsl.height) : render_glsl(*script, a.glsl);
  if (!report(ours)) return kExitUsage;
  const ImageDiff d = diff_images(reference.image, ours.image);
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    const std::string stem = std::filesystem::path(a.script).stem().string();
    for (const auto& [name, image] : {std::pair{"reference", &reference.image}, std::pair{"ffl", &ours.image}}) {
      const std::string e = write_png(*image, a.out + "/" + stem + "." + name + ".png");
      if (!e.empty()) { std::cerr << "ffl: " << e << "\n"; return kExitUsage; }
    }
    const std::string e = write_png(diff_heatmap(reference.image, ours.image, 4.0 / 255), a.out + "/" + stem + ".diff.png");
    if (!e.empty()) { std::cerr << "ffl: " << e << "\n"; return kExitUsage; }
  }
  if (a.json) {
    std::printf("{\"script\": \"%s\", \"mode\": \"%s\", \"backend\": \"%s\", \"max_abs\": %.9g, \"mean_abs\": %.9g, "
                "\"pixels\": %zu, \"pixels_over_1_level\": %zu, \"coverage_mismatch\": %zu, \"programs\": %d}\n",
                a.script.c_str(), mode_name(a.glsl.mode), a.backend.c_str(), d.max_abs, d.mean_abs, d.pixels, d.pixels_over_1_level,
                d.coverage_mismatch, ours.programs);
  } else {
    const std::string path = a.backend == "cpu" ? std::string("per-vertex CPU") : std::string(mode_name(a.glsl.mode)) + " GLSL " + dialect_name(a.glsl.dialect);
    std::printf("%s, %s (%s) vs OSMesa fixed function (%s)\n", a.script.c_str(), path.c_str(), ours.renderer.c_str(),
                reference.renderer.c_str());
    std::printf("  pixels compared %zu, max |d| %.3g at (%d, %d), mean |d| %.3g, over 1/255: %zu, covered by one only: %zu\n",
                d.pixels, d.max_abs, d.worst_x, d.worst_y, d.mean_abs, d.pixels_over_1_level, d.coverage_mismatch);
    if (!a.out.empty()) std::printf("  images in %s/\n", a.out.c_str());
  }
  return d.pixels_over_1_level > 0 ? kExitOutside : kExitOk;
}

}  // namespace ffl
