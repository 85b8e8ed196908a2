// `ffl report`: every bundled scene script and every sample program through the four paths
// (OSMesa fixed function, ffl CPU per-vertex, ffl GLSL per-vertex, ffl GLSL per-fragment), side
// by side in one HTML page with heat maps of the difference to OSMesa and the numbers, and the
// speed/accuracy table and plot of `ffl bench` when its output is there.
#include "report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "render/render.h"

namespace ffl {
namespace {

namespace fs = std::filesystem;
using namespace cli;


// The four paths, in page order; the first is the reference.
struct PathInfo {
  const char* suffix;
  const char* title;
};
constexpr PathInfo kPaths[] = {{"osmesa", "OSMesa fixed function"},
                               {"cpu", "ffl CPU per-vertex"},
                               {"glsl-vertex", "ffl GLSL per-vertex"},
                               {"glsl-fragment", "ffl GLSL per-fragment"}};
constexpr double kHeatScale[] = {0, 4.0 / 255, 4.0 / 255, 0.25};  // white in each heat map

struct SceneResult {
  std::string name, kind, note;  // kind: "script" (float read-back) or "sample" (8-bit PNGs)
  std::string stem() const { return kind + "-" + name; }  // image file names: a sample and a script may share a name
  bool ok[4] = {false, false, false, false};
  ImageDiff diff[4];
  std::string error;
};

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Writes the four images (already in hand) and the heat maps; fills the diffs.
void finish_scene(SceneResult& r, const Image (&images)[4], const fs::path& dir) {
  for (int p = 0; p < 4; ++p) {
    if (!r.ok[p]) continue;
    const std::string e = write_png(images[p], (dir / (r.stem() + "." + kPaths[p].suffix + ".png")).string());
    if (!e.empty() && r.error.empty()) r.error = e;
    if (p == 0 || !r.ok[0]) continue;
    r.diff[p] = diff_images(images[0], images[p]);
    write_png(diff_heatmap(images[0], images[p], kHeatScale[p]), (dir / (r.stem() + "." + kPaths[p].suffix + ".diff.png")).string());
  }
}

SceneResult script_scene(const fs::path& path, const fs::path& dir, int size) {
  SceneResult r;
  r.name = path.stem().string();
  r.kind = "script";
  const ParseResult parsed = load_script(path.string());
  if (parsed.error) {
    r.error = parsed.error->format();
    return r;
  }
  GlslRenderOptions o;
  o.width = o.height = size;
  o.context = GlslContext::EglCore;
  o.dialect = GlslDialect::Glsl330;
  RenderResult out[4];
  out[0] = render_fixed_function(parsed.script, size, size);
  out[1] = render_cpu(parsed.script, size, size);
  out[2] = render_glsl(parsed.script, o);
  o.mode = LightingMode::PerFragment;
  out[3] = render_glsl(parsed.script, o);
  Image images[4];
  for (int p = 0; p < 4; ++p) {
    r.ok[p] = !out[p].error;
    if (out[p].error && r.error.empty()) r.error = out[p].error->format();
    for (const Diagnostic& w : out[p].warnings)
      if (w.severity == Diagnostic::Severity::Note && r.note.find(w.message) == std::string::npos) r.note += w.message + ". ";
    images[p] = std::move(out[p].image);
  }
  finish_scene(r, images, dir);
  if (r.ok[0] && r.ok[1] && r.diff[1].pixels == 0 && r.diff[1].coverage_mismatch == 0)
    r.note += "Nothing visible at this size: a per-vertex test script (its points lie off screen); ffl shade compares it. ";
  return r;
}

// A sample's PNGs: NAME.osmesa.png, or for a GLUT program (`glut`) NAME.window.png, the frame
// read back from its freeglut window, then NAME.cpu.png and the two GLSL paths'.
SceneResult sample_scene(const std::string& name, const fs::path& from, const fs::path& dir, bool glut = false) {
  SceneResult r;
  r.name = name;
  r.kind = glut ? "glut" : "sample";
  if (glut) r.note = "Reference: Mesa's fixed function in a freeglut window on Xvfb, read back from the window. ";
  Image images[4];
  for (int p = 0; p < 4; ++p) {
    const std::string suffix = glut && p == 0 ? "window" : kPaths[p].suffix;
    const std::string e = read_png((from / (name + "." + suffix + ".png")).string(), images[p]);
    r.ok[p] = e.empty();
    if (!e.empty() && r.error.empty()) r.error = e;
  }
  finish_scene(r, images, dir);
  return r;
}

std::string bench_section(const fs::path& bench_dir) {
  std::ifstream csv(bench_dir / "bench.csv");
  if (!csv) return "<p>No <code>ffl bench</code> output in " + html_escape(bench_dir.string()) + " (run <code>./run bench</code>).</p>\n";
  std::ostringstream h;
  h << "<table class='bench'>\n";
  std::string line;
  for (bool header = true; std::getline(csv, line); header = false) {
    h << "<tr>";
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) h << (header ? "<th>" : "<td>") << html_escape(cell) << (header ? "</th>" : "</td>");
    h << "</tr>\n";
  }
  h << "</table>\n";
  if (fs::exists(bench_dir / "bench.svg")) h << "<p><img src='bench.svg' alt='speed against accuracy'></p>\n";
  return h.str();
}

void write_html(const fs::path& path, const std::vector<SceneResult>& scenes, const std::string& bench) {
  std::ofstream h(path.string() + ".tmp");
  h << "<!doctype html>\n<html><head><meta charset='utf-8'><title>ffl report</title>\n<style>\n"
       "body{font-family:sans-serif;margin:24px;color:#222} h2{margin-top:32px} figure{display:inline-block;margin:4px;text-align:center}\n"
       "figure img{width:192px;height:192px;background:#333;image-rendering:pixelated} figcaption{font-size:12px;width:192px}\n"
       "table{border-collapse:collapse;font-size:13px} td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}\n"
       ".bad{color:#b00;font-weight:bold} .note{font-size:12px;color:#555}\n</style></head><body>\n"
       "<h1>ffl against Mesa's fixed-function pipeline</h1>\n"
       "<p>Each scene through four paths. Heat maps show |path &minus; OSMesa| per pixel (largest channel): white is "
       "4/255 for the per-vertex paths and 0.25 for per-fragment lighting, which is a different model by design. "
       "Script scenes are compared in float (read back from float buffers); sample programs from their 8-bit PNGs, so "
       "rounding alone gives them up to 1/255. Pixels covered by one image only are counted apart.</p>\n";
  // The viewer that ./run demo writes beside the report (`ffl webgl --viewer`), where it exists.
  if (fs::exists(path.parent_path() / "viewer" / "index.html"))
    h << "<p><a href='viewer/index.html'>Open the interactive viewer</a>: a scene lit by ffl in the browser (WebGL2 and "
         "ffl's WebAssembly build), its light dragged and its colours edited, with the generated shaders beside it.</p>\n";
  h << "<h2>Summary</h2>\n<table><tr><th>scene</th><th>kind</th>";
  for (int p = 1; p < 4; ++p) h << "<th>" << kPaths[p].title << ": max |d|</th><th>over 1/255</th>";
  h << "</tr>\n";
  for (const SceneResult& s : scenes) {
    h << "<tr><td style='text-align:left'><a href='#" << s.stem() << "'>" << s.name << "</a></td><td>" << s.kind << "</td>";
    for (int p = 1; p < 4; ++p) {
      const bool bad = p < 3 && s.diff[p].pixels_over_1_level > 0;
      h << "<td>" << (s.ok[p] ? number(s.diff[p].max_abs) : "failed") << "</td><td" << (bad ? " class='bad'" : "") << ">"
        << (s.ok[p] ? std::to_string(s.diff[p].pixels_over_1_level) + " / " + std::to_string(s.diff[p].pixels) : "") << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  for (const SceneResult& s : scenes) {
    h << "<h2 id='" << s.stem() << "'>" << s.name << " <small>(" << s.kind << ")</small></h2>\n";
    if (!s.error.empty()) h << "<p class='bad'>" << html_escape(s.error) << "</p>\n";
    if (!s.note.empty()) h << "<p class='note'>" << html_escape(s.note) << "</p>\n";
    h << "<div>";
    for (int p = 0; p < 4; ++p)
      if (s.ok[p])
        h << "<figure><img src='images/" << s.stem() << "." << kPaths[p].suffix << ".png' alt='" << kPaths[p].title
          << "'><figcaption>" << kPaths[p].title << "</figcaption></figure>";
    h << "</div>\n<div>";
    for (int p = 1; p < 4; ++p)
      if (s.ok[p] && s.ok[0])
        h << "<figure><img src='images/" << s.stem() << "." << kPaths[p].suffix << ".diff.png' alt='difference'><figcaption>"
          << kPaths[p].title << " &minus; OSMesa<br>max " << number(s.diff[p].max_abs) << ", mean " << number(s.diff[p].mean_abs)
          << ", " << s.diff[p].pixels_over_1_level << " px &gt; 1/255, " << s.diff[p].coverage_mismatch
          << " px one-sided</figcaption></figure>";
    h << "</div>\n";
  }
  h << "<h2>Speed and accuracy (<code>ffl bench</code>)</h2>\n" << bench;
  // The page checks its own images: the title says how many decoded (the Chromium test reads it).
  h << "<script>window.addEventListener('load',function(){var im=document.images,ok=0;"
       "for(var i=0;i<im.length;++i)if(im[i].complete&&im[i].naturalWidth>0)++ok;"
       "document.title='ffl report: '+ok+' of '+im.length+' images decoded';});</script>\n</body></html>\n";
  h.close();
  fs::rename(path.string() + ".tmp", path);
}

}  // namespace

int run_report(const std::vector<std::string_view>& args) {
  fs::path out = "out", scripts = "samples/scripts", samples, glut, bench;
  int size = 256;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&]() { return i + 1 < args.size() ? std::string(args[++i]) : std::string(); };
    if (a == "--out") out = value();
    else if (a == "--scripts") scripts = value();
    else if (a == "--samples") samples = value();
    else if (a == "--glut") glut = value();
    else if (a == "--bench") bench = value();
    else if (a == "--size") size = std::atoi(value().c_str());
    else {
      std::cerr << "ffl: unknown report option " << a << "\n(run 'ffl help' for usage)\n";
      return kExitUsage;
    }
  }
  if (size < 16 || size > 2048) {
    std::cerr << "ffl: --size must lie in [16, 2048]\n";
    return kExitUsage;
  }
  if (bench.empty()) bench = out;
  std::error_code ec;
  fs::create_directories(out / "images", ec);
  if (ec) {
    std::cerr << "ffl: cannot create " << (out / "images").string() << ": " << ec.message() << "\n";
    return kExitUsage;
  }
  std::vector<fs::path> script_files;
  if (fs::is_directory(scripts))
    for (const auto& e : fs::directory_iterator(scripts))
      if (e.path().extension() == ".glc") script_files.push_back(e.path());
  std::sort(script_files.begin(), script_files.end());
  // The programs whose reference image is in `dir`, by its suffix.
  auto names_in = [](const fs::path& dir, const std::string& tail) {
    std::vector<std::string> names;
    if (!dir.empty() && fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string f = e.path().filename().string();
        if (f.size() > tail.size() && f.ends_with(tail)) names.push_back(f.substr(0, f.size() - tail.size()));
      }
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> sample_names = names_in(samples, ".osmesa.png"), glut_names = names_in(glut, ".window.png");

  std::vector<SceneResult> scenes;
  const size_t total = sample_names.size() + glut_names.size() + script_files.size();
  size_t done = 0;
  auto progress = [&](const std::string& name) {
    std::cerr << "  [" << ++done << "/" << total << "] " << name << "\n";
  };
  for (const std::string& name : sample_names) {
    progress("sample " + name);
    scenes.push_back(sample_scene(name, samples, out / "images"));
  }
  for (const std::string& name : glut_names) {
    progress("GLUT program " + name);
    scenes.push_back(sample_scene(name, glut, out / "images", true));
  }
  for (const fs::path& f : script_files) {
    progress("script " + f.filename().string());
    scenes.push_back(script_scene(f, out / "images", size));
  }
  write_html(out / "report.html", scenes, bench_section(bench));

  std::printf("%-24s %-7s %12s %12s %12s %10s\n", "scene", "kind", "cpu max|d|", "glsl-v max|d|", "glsl-f max|d|", "over 1/255");
  bool all_ok = true, within = true;
  for (const SceneResult& s : scenes) {
    within = within && s.diff[1].pixels_over_1_level == 0 && s.diff[2].pixels_over_1_level == 0;
    std::printf("%-24s %-7s %12s %12s %12s %10zu%s\n", s.name.c_str(), s.kind.c_str(), number(s.diff[1].max_abs).c_str(),
                number(s.diff[2].max_abs).c_str(), number(s.diff[3].max_abs).c_str(),
                s.diff[1].pixels_over_1_level + s.diff[2].pixels_over_1_level, s.error.empty() ? "" : "  (error)");
    all_ok = all_ok && s.error.empty();
  }
  std::printf("(over 1/255: pixels of the two per-vertex paths more than one 8-bit level from the reference: OSMesa, or a GLUT program's window)\n");
  std::printf("report: %s\n", (out / "report.html").string().c_str());
  if (!all_ok) return kExitUsage;
  return within ? kExitOk : kExitOutside;
}

}  // namespace ffl
