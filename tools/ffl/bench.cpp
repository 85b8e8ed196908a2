// `ffl bench`: throughput as ratios within one run. Timings are best-of-N wall-clock on a
// shared machine; the speed targets are checked on the ratios, never in unit tests.
#include "bench.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <string>

#include "ffl/batch.h"
#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/script.h"
#include "bench_rows.h"
#include "glm_baseline.h"
#include "render/osmesa_throughput.h"
#include "render/render.h"
#include "render/shade.h"
#include "render/timing.h"

namespace ffl {
namespace {

using bench::joined;
using bench::Row;
using bench::Timed;

struct Config {
  const char* name;
  const char* description;
  std::string script;  // state only: the same calls go to ffl and to OSMesa
  bool colors;         // per-vertex colours (colour material)
  int outputs;         // colour outputs written per vertex (front/back x primary/secondary)
  bool by_default;     // run unless --config names others (all but the -frac ones)
};

// Eight spot lights around the vertices. `fraction` is added to each spot exponent (whole ones
// take repeated squaring in the batch kernels, others the tiers' pow).
std::string spot_lights(double fraction = 0) {
  std::string s;
  for (int i = 0; i < 8; ++i) {
    const double a = i * 0.785398, x = 2.5 * std::cos(a), y = 2.5 * std::sin(a), z = 1.0 + 0.25 * i;
    char buf[640];
    std::snprintf(buf, sizeof buf,
                  "glEnable(GL_LIGHT%d); glLightfv(GL_LIGHT%d, GL_DIFFUSE, {0.5, 0.45, 0.4, 1});"
                  "glLightfv(GL_LIGHT%d, GL_SPECULAR, {0.6, 0.6, 0.6, 1});"
                  "glLightfv(GL_LIGHT%d, GL_POSITION, {%.4f, %.4f, %.4f, 1});"
                  "glLightfv(GL_LIGHT%d, GL_SPOT_DIRECTION, {%.4f, %.4f, %.4f});"
                  "glLightf(GL_LIGHT%d, GL_SPOT_CUTOFF, %d); glLightf(GL_LIGHT%d, GL_SPOT_EXPONENT, %g);"
                  "glLightf(GL_LIGHT%d, GL_LINEAR_ATTENUATION, 0.3); glLightf(GL_LIGHT%d, GL_QUADRATIC_ATTENUATION, 0.1);\n",
                  i, i, i, i, x, y, z, i, -x, -y, -z, i, 40 + 5 * i, i, 4 + 2 * i + fraction, i, i);
    s += buf;
  }
  return s;
}

std::vector<Config> configs() {
  auto view = [](const char* shininess) {
    return std::string("glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -4);\n"
                       "glEnable(GL_LIGHTING);\n"
                       "glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0.8, 0.8, 0.8, 1});\n"
                       "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, ") + shininess + ");\n";
  };
  const std::string full8_extras =
      "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);"
      "glEnable(GL_NORMALIZE); glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);"
      "glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); glEnable(GL_COLOR_MATERIAL);";
  return {
      {"dir1", "one directional light, diffuse and specular (shininess 32), infinite viewer",
       view("32") + "glEnable(GL_LIGHT0); glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 1, 0});", false, 1, true},
      {"pos1", "one positional light, attenuation k0=1, k1=0.5, k2=0.25",
       view("32") + "glEnable(GL_LIGHT0); glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 1, 1});"
                    "glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5); glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25);",
       false, 1, true},
      {"spot8", "eight positional spot lights with attenuation and specular", view("32") + spot_lights(), false, 1, true},
      {"full8", "spot8 + two-sided, local viewer, GL_NORMALIZE, separate specular, colour material",
       view("32") + spot_lights() + full8_extras, true, 4, true},
      // What the fast tier's pow buys where the exponents are not whole.
      {"spot8-frac", "spot8 with shininess 32.5 and spot exponents 4.5 to 18.5 (not whole)",
       view("32.5") + spot_lights(0.5), false, 1, false},
      {"full8-frac", "full8 with shininess 32.5 and spot exponents 4.5 to 18.5 (not whole)",
       view("32.5") + spot_lights(0.5) + full8_extras, true, 4, false},
  };
}

struct Vertices {
  std::vector<float> positions, normals, colors;  // AoS: 3, 3, 4
};

Vertices make_vertices(std::size_t n, bool colors) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(-1, 1), c(0, 1);
  Vertices v;
  v.positions.resize(3 * n);
  v.normals.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec3 nrm;
    do nrm = glm::vec3(u(rng), u(rng), u(rng));
    while (glm::dot(nrm, nrm) < 1e-4f || glm::dot(nrm, nrm) > 1);
    nrm = glm::normalize(nrm);
    for (int k = 0; k < 3; ++k) {
      v.positions[3 * i + k] = u(rng);
      v.normals[3 * i + k] = nrm[k];
    }
  }
  if (colors) {
    v.colors.resize(4 * n);
    for (float& x : v.colors) x = c(rng);
  }
  return v;
}

double best_seconds(int repetitions, const std::function<void()>& f) {
  f();  // warm caches and page in outputs
  return best_seconds_of(repetitions, f);
}

// What dir1 moves per vertex: its normal in and its RGBA out (BatchLighter's single-light pass
// does not read positions for a directional light with an infinite viewer).
constexpr double kDir1BytesPerVertex = (3 + 4) * sizeof(float);

// Single-core copy bandwidth: bytes read plus bytes written per second by memcpy, best of 5.
double copy_bandwidth_bytes_per_s() {
  const std::size_t bytes = std::size_t(256) << 20;
  std::vector<char> a(bytes, 1), b(bytes, 2);
  const double t = best_seconds(5, [&] { std::memcpy(b.data(), a.data(), bytes); });
  return 2.0 * static_cast<double>(bytes) / t;
}

// Vertex i lit by light_vertex<long double>.
LitColors<long double> long_double_reference(const LightingState& s, const glm::mat4& mv, const Vertices& v,
                                             std::size_t i) {
  VertexInput<long double> in;
  in.position = Vec4<long double>(v.positions[3 * i], v.positions[3 * i + 1], v.positions[3 * i + 2], 1);
  in.normal = Vec3<long double>(v.normals[3 * i], v.normals[3 * i + 1], v.normals[3 * i + 2]);
  if (!v.colors.empty())
    in.color = Vec4<long double>(v.colors[4 * i], v.colors[4 * i + 1], v.colors[4 * i + 2], v.colors[4 * i + 3]);
  in.modelview = Mat4<long double>(mv);
  return light_vertex(s, in);
}

// Largest error of front (and, given, back) primary colours against long double, or with
// `color_sum` of the front colour sum that a fragment gets, primary plus secondary, clamped
// (what a per-fragment program writes).
double error_vs_long_double(const LightingState& s, const glm::mat4& mv, const Vertices& v, std::size_t n,
                            const float* front, const float* back, bool color_sum = false) {
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LitColors<long double> ref = long_double_reference(s, mv, v, i);
    Vec4<long double> expected = ref.front_primary;
    if (color_sum) expected = glm::min(expected + Vec4<long double>(ref.front_secondary, 0), Vec4<long double>(1));
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(double(front[4 * i + c]) - double(expected[c])));
      if (back) worst = std::max(worst, std::abs(double(back[4 * i + c]) - double(ref.back_primary[c])));
    }
  }
  return worst;
}

// The configuration's state followed by the first n vertices as points, for the back ends
// that read colours back per vertex (OSMesa's feedback, the GLSL paths).
Script sample_script(const Config& cfg, const Vertices& v, std::size_t n) {
  std::string text = cfg.script + "\nglBegin(GL_POINTS);\n";
  char buf[256];
  for (std::size_t i = 0; i < n; ++i) {
    if (!v.colors.empty()) {
      std::snprintf(buf, sizeof buf, "glColor4f(%.9g, %.9g, %.9g, %.9g);", v.colors[4 * i], v.colors[4 * i + 1],
                    v.colors[4 * i + 2], v.colors[4 * i + 3]);
      text += buf;
    }
    text += bench::point_calls(&v.normals[3 * i], &v.positions[3 * i]);
  }
  text += "glEnd();\n";
  return parse_script(text, cfg.name).script;
}

// A back end's largest error against long double on the sample (see error_vs_long_double;
// back colours where two-sided and not `color_sum`). -1 when the run failed.
double run_error(const ShadeRun& run, const LightingState& s, const glm::mat4& mv, const Vertices& v, std::size_t n,
                 bool color_sum = false) {
  if (run.error || run.rows.size() != n) return -1;
  std::vector<float> front(4 * n), back(4 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 4; ++c) {
      front[4 * i + c] = static_cast<float>(run.rows[i].front[c]);
      back[4 * i + c] = static_cast<float>(run.rows[i].back[c]);
    }
  return error_vs_long_double(s, mv, v, n, front.data(), s.model.two_side && !color_sum ? back.data() : nullptr,
                              color_sum);
}

// Speed (log) against largest error (log), one panel per configuration (two to a row, in the
// rows' order), one marker per one-thread row: circles for ffl's CPU tiers, squares for
// OSMesa's fixed function, triangles for the generated GLSL in llvmpipe (per fragment:
// fragments per second), diamonds for GLM.
// A grey bar through each marker spans its rounds' figures, the spread the machine gave it.
void write_svg(const std::string& path, const std::vector<Row>& rows) {
  std::vector<std::string> panels;
  for (const Row& r : rows)
    if (std::find(panels.begin(), panels.end(), r.config) == panels.end()) panels.push_back(r.config);
  const double PW = 400, PH = 300, L = 60, T = 40, B = 40, Rm = 20;  // one panel, with margins
  const double W = 2 * PW, H = double((panels.size() + 1) / 2) * PH + 30;
  std::ofstream out(path + ".tmp");
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << L << "' y='20' font-size='14'>ffl bench: speed against largest error vs long double (1 thread; "
         "glsl-fragment in Mfragments/s)</text>\n";
  for (std::size_t ci = 0; ci < panels.size(); ++ci) {
    const double ox = double(ci % 2) * PW, oy = 30 + double(ci / 2) * PH;
    auto x_of = [&](double e) { return ox + L + (std::log10(std::clamp(e, 1e-9, 1e-2)) + 9) / 7 * (PW - L - Rm); };
    auto y_of = [&](double m) { return oy + PH - B - std::log10(std::clamp(m, 1.0, 1e4)) / 4 * (PH - T - B); };
    out << "<text x='" << ox + L << "' y='" << oy + T - 10 << "' font-size='13' font-weight='bold'>" << panels[ci]
        << "</text>\n";
    for (int d = -9; d <= -2; ++d)
      out << "<line x1='" << x_of(std::pow(10, d)) << "' y1='" << oy + T << "' x2='" << x_of(std::pow(10, d)) << "' y2='"
          << oy + PH - B << "' stroke='#eee'/><text x='" << x_of(std::pow(10, d)) - 12 << "' y='" << oy + PH - B + 14
          << "'>1e" << d << "</text>\n";
    for (int e = 0; e <= 4; ++e)
      out << "<line x1='" << ox + L << "' y1='" << y_of(std::pow(10, e)) << "' x2='" << ox + PW - Rm << "' y2='"
          << y_of(std::pow(10, e)) << "' stroke='#eee'/><text x='" << ox + L - 38 << "' y='" << y_of(std::pow(10, e)) + 4
          << "'>" << std::pow(10, e) << "</text>\n";
    out << "<text x='" << ox + L + 60 << "' y='" << oy + PH - 8 << "'>largest |error| (float colours)</text>\n"
        << "<text x='" << ox + 14 << "' y='" << oy + PH / 2 << "' transform='rotate(-90 " << ox + 14 << " " << oy + PH / 2
        << ")'>Mvertices/s</text>\n";
    for (const Row& r : rows) {
      if (r.config != panels[ci] || r.threads != 1 || r.max_abs_error < 0) continue;
      const double x = x_of(r.max_abs_error), y = y_of(r.mvps);
      if (r.round_mvps.size() > 1) {
        const auto [lo, hi] = std::minmax_element(r.round_mvps.begin(), r.round_mvps.end());
        out << "<line x1='" << x << "' y1='" << y_of(*lo) << "' x2='" << x << "' y2='" << y_of(*hi)
            << "' stroke='#999' stroke-width='2'/>";
      }
      if (r.tier.rfind("osmesa", 0) == 0)  // from VBOs, and in immediate mode
        out << "<rect x='" << x - 5 << "' y='" << y - 5 << "' width='10' height='10' fill='#d95f02'/>";
      else if (r.tier.rfind("glsl", 0) == 0)
        out << "<polygon points='" << x << "," << y - 6 << " " << x - 6 << "," << y + 5 << " " << x + 6 << "," << y + 5
            << "' fill='#7570b3'/>";
      else if (r.tier == "glm")
        out << "<polygon points='" << x << "," << y - 6 << " " << x + 6 << "," << y << " " << x << "," << y + 6 << " "
            << x - 6 << "," << y << "' fill='#666'/>";
      else
        out << "<circle cx='" << x << "' cy='" << y << "' r='5' fill='#1b9e77'/>";
      // OSMesa and the GLSL rows tend to sit together: their labels go above, left and below.
      const bool left = r.tier == "glsl-vertex";
      const double dy = r.tier == "osmesa" ? -6 : (r.tier == "glsl-fragment" ? 14 : 4);
      out << "<text x='" << (left ? x - 8 : x + 8) << "' y='" << y + dy << "'" << (left ? " text-anchor='end'" : "")
          << ">" << r.tier << "</text>\n";
    }
  }
  out << "</svg>\n";
  out.close();
  std::filesystem::rename(path + ".tmp", path);
}

// The configurations --config names (comma-separated, or `all`; empty: the default ones), in
// its order: single-state ones into `selected`, draw-by-draw ones (bench_draws.cpp) into
// `draws`. False, with a message, for a name it does not know.
bool select_configs(const std::string& list, std::vector<Config>& selected, std::vector<std::string>& draws) {
  const std::vector<Config> all = configs();
  const std::vector<std::string>& draw_names = bench::draw_config_names();
  if (list.empty() || list == "all") {
    for (const Config& c : all)
      if (c.by_default || !list.empty()) selected.push_back(c);
    draws = draw_names;
    return true;
  }
  for (std::size_t begin = 0; begin <= list.size();) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    begin = end + 1;
    const auto c = std::find_if(all.begin(), all.end(), [&](const Config& x) { return name == x.name; });
    if (c != all.end()) {
      selected.push_back(*c);
      continue;
    }
    if (std::find(draw_names.begin(), draw_names.end(), name) != draw_names.end()) {
      draws.push_back(name);
      continue;
    }
    std::cerr << "ffl bench: unknown configuration '" << name << "' (";
    for (const Config& known : all) std::cerr << known.name << ", ";
    for (const std::string& known : draw_names) std::cerr << known << ", ";
    std::cerr << "all)\n";
    return false;
  }
  return true;
}

}  // namespace

int run_bench(const std::vector<std::string_view>& args) {
  std::size_t vertices = 1'000'000;
  int threads = 2, repetitions = 5, rounds = 3;
  bool json = false, with_osmesa = true;
  std::string out_dir = "out", config_list;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto next = [&]() -> std::string { return i + 1 < args.size() ? std::string(args[++i]) : std::string(); };
    if (args[i] == "--json") json = true;
    else if (args[i] == "--no-osmesa") with_osmesa = false;
    else if (args[i] == "--vertices") vertices = std::strtoull(next().c_str(), nullptr, 10);
    else if (args[i] == "--threads") threads = std::atoi(next().c_str());
    else if (args[i] == "--repetitions") repetitions = std::atoi(next().c_str());
    else if (args[i] == "--rounds") rounds = std::atoi(next().c_str());
    else if (args[i] == "--out") out_dir = next();
    else if (args[i] == "--config") config_list = next();
    else if (args[i] == "-h" || args[i] == "--help") {
      std::cout << "usage: ffl bench [--json] [--vertices N] [--threads N] [--repetitions N] [--rounds N] [--out DIR]\n"
                   "                 [--config NAME,...] [--no-osmesa]\n"
                   "  Times every tier (double, exact, fast), a plain GLM loop, OSMesa's fixed-function\n"
                   "  vertex stage and ffl's generated GLSL in the same llvmpipe (per vertex, and per\n"
                   "  fragment over a quad of as many fragments) on the same vertices for dir1, pos1,\n"
                   "  spot8 and full8; prints each one's largest error against long double; writes\n"
                   "  DIR/bench.csv and DIR/bench.svg (one panel per configuration).\n"
                   "  Each configuration's measurements run in alternating rounds, each best of the\n"
                   "  repetitions, and keep their best, so that a busy spell on a shared machine slows\n"
                   "  OSMesa and ffl alike rather than one of them; every other round runs in\n"
                   "  reverse order, so that no row keeps the place it has after another.\n"
                   "  The table keeps each row's best round; the speed targets are judged on\n"
                   "  those, and each target's line gives in brackets its ratio within each round\n"
                   "  (--json: round_mvertices_per_s, in round order).\n"
                   "  --config runs the named configurations only, in the order given: dir1, pos1,\n"
                   "  spot8, full8, and the draw-by-draw ones (all seven by default): draws100 (draws\n"
                   "  of 100 vertices with the diffuse colour and shininess changed between them, 2\n"
                   "  lights; --vertices / 100 draws), draws24 (24 teapots of 1,000 vertices, each\n"
                   "  another material) and keys64 (64 draws, each another key). These time OSMesa\n"
                   "  from VBOs (the ratio's base) and in immediate mode (osmesa-immediate), the batch\n"
                   "  exact tier with prepare() before every draw, the C API (capi: captured, then\n"
                   "  lit), and the per-vertex GLSL with its program switches and uniform uploads,\n"
                   "  a program per key (glsl-vertex) and one uber program for all (glsl-vertex-uber);\n"
                   "  each GLSL path's first frame, compiles included, is printed apart, timed with\n"
                   "  Mesa's shader cache off unless MESA_SHADER_CACHE_DISABLE or _DIR is set.\n"
                   "  Also spot8-frac and full8-frac, with exponents that are not whole (shininess\n"
                   "  32.5, spot exponents 4.5 to 18.5), which show what the fast tier's pow buys over\n"
                   "  exact's; `all` runs the nine.\n"
                   "  --no-osmesa leaves out OSMesa and the GLSL rows (no GL context at all).\n"
                   "  Defaults: 1,000,000 vertices, threads 1 and 2, 3 rounds of best of 5, DIR = out.\n";
      return 0;
    } else {
      std::cerr << "ffl bench: unknown option " << args[i] << "\n";
      return 2;
    }
  }
  if (vertices < 1024 || threads < 1 || repetitions < 1 || rounds < 1) {
    std::cerr << "ffl bench: need --vertices >= 1024, --threads >= 1, --repetitions >= 1, --rounds >= 1\n";
    return 2;
  }
  std::vector<Config> selected;
  std::vector<std::string> draw_configs;
  if (!select_configs(config_list, selected, draw_configs)) return 2;
  // The GLSL first frames are timed as a program's first run on a machine: without Mesa's on-disk
  // shader cache, which would otherwise hand back machine code from an earlier run (64 keys:
  // about 5 s cold, 50 ms cached). Left as it is where the caller set it.
  const bool shader_cache_left = std::getenv("MESA_SHADER_CACHE_DISABLE") || std::getenv("MESA_SHADER_CACHE_DIR");
  if (!shader_cache_left) setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  constexpr std::size_t kErrorSample = 20000, kSample = 400;
  std::vector<Row> rows;
  const bool with_dir1 = std::any_of(selected.begin(), selected.end(), [](const Config& c) { return c.name == std::string("dir1"); });
  const double bandwidth = with_dir1 ? copy_bandwidth_bytes_per_s() : 0;  // what dir1's share is of
  double dir1_bytes_per_s = 0;

  for (const Config& cfg : selected) {
    if (!json) std::cerr << "bench: " << cfg.name << " (" << cfg.description << ")\n";
    const ParseResult parsed = parse_script(cfg.script, cfg.name);
    Context ctx;
    replay(parsed.script, ctx);
    const LightingState& state = ctx.state();
    const glm::mat4 mv = ctx.modelview();
    const Vertices v = make_vertices(vertices, cfg.colors);
    const float* colors = cfg.colors ? v.colors.data() : nullptr;
    const std::size_t sample = std::min(kErrorSample, vertices);

    // Every measurement of this configuration, timed in `rounds` alternating rounds and kept at
    // its best, so that OSMesa and ffl share the machine's quiet and busy spells alike.
    std::vector<Timed> timed;
    std::vector<float> fp(4 * vertices), bp(4 * vertices), fs(4 * vertices), bs(4 * vertices);
    const float* back = state.model.two_side ? bp.data() : nullptr;
    std::string osmesa_failure, glsl_failure;
    const Script sample_points = sample_script(cfg, v, kSample);
    if (with_osmesa)
      timed.push_back({{cfg.name, "osmesa", "llvmpipe", 1}, [&] {
                         const ThroughputResult t = osmesa_vertex_throughput(parsed.script, vertices, v.positions.data(),
                                                                             v.normals.data(), colors, repetitions);
                         if (!t.error.empty()) osmesa_failure = t.error;
                         return t.error.empty() ? t.best_seconds : 1e30;
                       },
                       [&] { return run_error(shade_osmesa(sample_points), state, mv, v, kSample); }});
    // The generated GLSL in the same llvmpipe: per vertex over the same vertices, per fragment
    // over a quad of as many fragments (its rows count fragments).
    for (LightingMode mode : {LightingMode::PerVertex, LightingMode::PerFragment}) {
      if (!with_osmesa) break;
      const bool per_vertex = mode == LightingMode::PerVertex;
      const int side = static_cast<int>(std::lround(std::sqrt(double(vertices))));
      timed.push_back({{cfg.name, per_vertex ? "glsl-vertex" : "glsl-fragment", "llvmpipe", 1, 0, 0, -1,
                        per_vertex ? "vertices" : "fragments"},
                       [&, mode, side] {
                         const GlslThroughput t = glsl_throughput(mode, state, mv, vertices, v.positions.data(),
                                                                  v.normals.data(), colors, repetitions, side);
                         if (!t.error.empty()) glsl_failure = t.error;
                         return t.error.empty() ? t.best_seconds * double(vertices) / double(t.items) : 1e30;
                       },
                       [&, per_vertex] {
                         return per_vertex ? run_error(shade_glsl(sample_points, {}), state, mv, v, kSample)
                                           : run_error(shade_glsl_per_fragment(sample_points, {}), state, mv, v, kSample, true);
                       }});
    }
    auto glm_loop = [&] {
      glm_light_vertices(state, mv, vertices, v.positions.data(), v.normals.data(), colors, fp.data(), bp.data());
    };
    timed.push_back({{cfg.name, "glm", "scalar", 1}, [&] { return best_seconds(repetitions, glm_loop); },
                     [&] {
                       glm_loop();
                       return error_vs_long_double(state, mv, v, sample, fp.data(), back);
                     }});
    const BatchInput in = BatchInput::aos(vertices, v.positions.data(), 3, v.normals.data(), colors);
    BatchOutput out{fp.data()};
    if (cfg.outputs == 4) out = {fp.data(), bp.data(), fs.data(), bs.data()};
    std::vector<std::unique_ptr<BatchLighter>> lighters;
    for (Tier tier : {Tier::Double, Tier::Exact, Tier::Fast}) {
      lighters.push_back(std::make_unique<BatchLighter>());
      BatchLighter& lighter = *lighters.back();
      lighter.prepare(state, mv, tier);
      for (int th : threads == 1 ? std::vector<int>{1} : std::vector<int>{1, threads})
        timed.push_back({{cfg.name, tier_name(tier), isa_name(lighter.isa()), th},
                         [&, th] { return best_seconds(repetitions, [&] { lighter.run(in, out, th); }); },
                         [&] {
                           lighter.run(in, out, 1);
                           return error_vs_long_double(state, mv, v, sample, fp.data(), back);
                         }});
    }
    bench::run_rounds(timed, rounds, double(vertices));
    if (!osmesa_failure.empty()) std::cerr << "bench: OSMesa: " << osmesa_failure << "\n";
    if (!glsl_failure.empty()) std::cerr << "bench: GLSL: " << glsl_failure << "\n";
    const double osmesa_mvps = with_osmesa && osmesa_failure.empty() ? timed.front().row.mvps : 0;
    for (Timed& t : timed) {
      t.row.osmesa_mvps = osmesa_mvps;
      // One error per tier: the thread count does not change the results (a [batch] test).
      const bool same_tier = !rows.empty() && rows.back().config == t.row.config && rows.back().tier == t.row.tier;
      t.row.max_abs_error = same_tier ? rows.back().max_abs_error : t.error();
      rows.push_back(t.row);
      if (t.row.config == "dir1" && t.row.tier == "exact" && t.row.threads == 1)
        dir1_bytes_per_s = t.row.mvps * 1e6 * kDir1BytesPerVertex;
    }
  }

  bench::DrawNotes notes;
  for (const std::string& name : draw_configs) {
    if (!json) std::cerr << "bench: " << name << "\n";
    if (!bench::run_draw_config(name, vertices, repetitions, rounds, with_osmesa, rows, notes)) return 1;
  }

  std::filesystem::create_directories(out_dir);
  {
    std::ofstream csv(out_dir + "/bench.csv.tmp");
    csv << "config,tier,isa,threads,mvertices_per_s,osmesa_mvertices_per_s,max_abs_error,unit\n";
    for (const Row& r : rows)
      csv << r.config << ',' << r.tier << ',' << r.isa << ',' << r.threads << ',' << r.mvps << ',' << r.osmesa_mvps << ','
          << r.max_abs_error << ',' << r.unit << '\n';
    csv.close();
    std::filesystem::rename(out_dir + "/bench.csv.tmp", out_dir + "/bench.csv");
  }
  write_svg(out_dir + "/bench.svg", rows);

  auto find = [&](const std::string& cfg, const std::string& tier, int th) -> const Row* {
    for (const Row& r : rows)
      if (r.config == cfg && r.tier == tier && r.threads == th) return &r;
    return nullptr;
  };
  if (json) {
    std::cout << "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf("  {\"config\": \"%s\", \"tier\": \"%s\", \"isa\": \"%s\", \"threads\": %d, \"mvertices_per_s\": %.4g, "
                  "\"osmesa_mvertices_per_s\": %.4g, \"max_abs_error\": %.3g, \"unit\": \"%s\", "
                  "\"round_mvertices_per_s\": [%s]}%s\n",
                  r.config.c_str(), r.tier.c_str(), r.isa.c_str(), r.threads, r.mvps, r.osmesa_mvps, r.max_abs_error,
                  r.unit.c_str(), joined(r.round_mvps, "%.4g", ", ").c_str(), i + 1 < rows.size() ? "," : "");
    }
    std::cout << "]\n";
    return 0;
  }
  int config_width = 6;  // as wide as the longest name
  for (const Row& r : rows) config_width = std::max(config_width, static_cast<int>(r.config.size()));
  std::printf("\n%-*s %-16s %-9s %7s %12s %10s %12s\n", config_width, "config", "tier", "isa", "threads", "Mvertices/s",
              "x OSMesa", "max |error|");
  for (const Row& r : rows) {
    char ratio[16] = "";  // a fragment rate is not a vertex rate: no ratio
    if (r.osmesa_mvps > 0 && r.unit == "vertices") std::snprintf(ratio, sizeof ratio, "%.2f", r.mvps / r.osmesa_mvps);
    std::printf("%-*s %-16s %-9s %7d %12.1f %10s %12.3g%s\n", config_width, r.config.c_str(), r.tier.c_str(),
                r.isa.c_str(), r.threads, r.mvps, ratio, r.max_abs_error, r.unit == "vertices" ? "" : "  (Mfragments/s)");
  }
  std::printf("\n%zu vertices per configuration, best of %d alternating rounds of best of %d; errors against long "
              "double on %zu vertices (OSMesa and GLSL: %zu, read back by feedback, transform feedback and one-pixel "
              "draws; glsl-fragment: the colour sum; the draw-by-draw configurations: the first 25 vertices of their "
              "first 8 draws).\n", vertices, rounds, repetitions, std::min(kErrorSample, vertices), kSample);
  for (const std::string& line : notes.lines) std::printf("%s\n", line.c_str());
  if (!draw_configs.empty() && with_osmesa)
    std::printf("first frames: %s\n", shader_cache_left ? "Mesa's shader cache as MESA_SHADER_CACHE_DISABLE or "
                                                          "MESA_SHADER_CACHE_DIR set it"
                                                        : "Mesa's shader cache off (MESA_SHADER_CACHE_DISABLE), as on a "
                                                          "program's first run");
  if (dir1_bytes_per_s > 0)
    std::printf("copy bandwidth, one core: %.1f GB/s; dir1 exact moves %.0f B/vertex (reads a 12-byte normal, writes "
                "a 16-byte colour; a directional light's single-light pass reads no position): %.1f GB/s = %.0f%% of it\n",
                bandwidth / 1e9, kDir1BytesPerVertex, dir1_bytes_per_s / 1e9, 100 * dir1_bytes_per_s / bandwidth);

  // Each verdict is on the best of the rounds; the ratio within each round (both sides timed in
  // it) follows, so that a reader sees how far the machine's spells move it.
  std::printf("\nspeed targets (in brackets, the ratio within each round):\n");
  auto verdict = [](bool ok) { return ok ? "met   " : "MISSED"; };
  auto per_round = [](const Row& x, const Row& y) {
    std::vector<double> ratios;
    for (std::size_t k = 0; k < x.round_mvps.size() && k < y.round_mvps.size(); ++k)
      ratios.push_back(x.round_mvps[k] / y.round_mvps[k]);
    return joined(ratios, "%.2f", " ");
  };
  for (const char* cfg : {"dir1", "pos1", "spot8"}) {
    const Row *e = find(cfg, "exact", 1), *o = find(cfg, "osmesa", 1);
    if (e && o && e->osmesa_mvps > 0)
      std::printf("  exact >= 4x OSMesa on %-5s: %5.2fx  %s  [%s]\n", cfg, e->mvps / e->osmesa_mvps,
                  verdict(e->mvps >= 4 * e->osmesa_mvps), per_round(*e, *o).c_str());
  }
  // full8 at 1M vertices is bound by draining its four streamed outputs (docs/PERFORMANCE.md).
  if (const Row *e = find("full8", "exact", 1), *o = find("full8", "osmesa", 1); e && o && e->osmesa_mvps > 0)
    std::printf("  (not a target) exact / OSMesa on full8: %5.2fx  [%s]\n", e->mvps / e->osmesa_mvps,
                per_round(*e, *o).c_str());
  if (const Row *f = find("spot8", "fast", 1), *e = find("spot8", "exact", 1); f && e)
    std::printf("  fast >= 1.5x exact on spot8:  %5.2fx  %s  [%s]\n", f->mvps / e->mvps, verdict(f->mvps >= 1.5 * e->mvps),
                per_round(*f, *e).c_str());
  if (const Row *f = find("spot8-frac", "fast", 1), *e = find("spot8-frac", "exact", 1); f && e)
    std::printf("  (not a target) fast / exact on spot8-frac: %5.2fx  [%s]\n", f->mvps / e->mvps, per_round(*f, *e).c_str());
  if (threads > 1)
    for (const char* cfg : {"spot8", "full8"})
      if (const Row *one = find(cfg, "exact", 1), *many = find(cfg, "exact", threads); one && many)
        std::printf("  %d threads >= 1.7x one (%s): %5.2fx  %s  [%s]\n", threads, cfg, many->mvps / one->mvps,
                    verdict(many->mvps >= 1.7 * one->mvps), per_round(*many, *one).c_str());
  if (const Row* d = find("dir1", "exact", 1)) {
    // The bandwidth is measured once, before the rounds: each round's share is of that figure.
    std::vector<double> shares;
    for (double m : d->round_mvps) shares.push_back(100 * m * 1e6 * kDir1BytesPerVertex / bandwidth);
    std::printf("  dir1 >= 50%% of copy bandwidth: %5.0f%%  %s  [%s]\n", 100 * dir1_bytes_per_s / bandwidth,
                verdict(dir1_bytes_per_s >= 0.5 * bandwidth), joined(shares, "%.0f%%", " ").c_str());
  }
  if (const Row *e = find("draws100", "exact", 1), *o = find("draws100", "osmesa", 1); e && o && e->osmesa_mvps > 0)
    std::printf("  draws100: exact >= 8x OSMesa VBO draws: %5.2fx  %s  [%s]\n", e->mvps / e->osmesa_mvps,
                verdict(e->mvps >= 8 * e->osmesa_mvps), per_round(*e, *o).c_str());
  if (notes.prepare_ns >= 0)
    std::printf("  prepare() after a material change <= 200 ns: %4.0f ns  %s\n", notes.prepare_ns,
                verdict(notes.prepare_ns <= 200));
  std::printf("\nwrote %s/bench.csv and %s/bench.svg\n", out_dir.c_str(), out_dir.c_str());
  return 0;
}

}  // namespace ffl
