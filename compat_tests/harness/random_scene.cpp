// Test harness: random scenes covering 0-8 lights of every type, colours outside [0,1],
// materials, model options, colour material, and modelviews with non-uniform scale.
#include "harness/random_scene.h"

#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/script.h"

namespace ffl::test {
namespace {

class Writer {
 public:
  explicit Writer(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }

  // %.9g round-trips a float exactly, so ffl and GL receive bit-identical arguments.
  std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
    return buf;
  }
  std::string vec(std::initializer_list<double> v) {
    std::string s = "{";
    for (double x : v) s += (s.size() > 1 ? ", " : "") + num(x);
    return s + "}";
  }
  std::string color(double lo, double hi) {
    return vec({uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)});
  }

  void line(const std::string& s) { text_ += s + "\n"; }
  void random_modelview(double min_scale = 0.3, double max_scale = 2.0) {
    line("glLoadIdentity();");
    line("glTranslatef(" + num(uniform(-1, 1)) + ", " + num(uniform(-1, 1)) + ", " + num(uniform(-4, -1)) + ");");
    line("glRotatef(" + num(uniform(-180, 180)) + ", " + num(uniform(-1, 1)) + ", " + num(uniform(-1, 1)) + ", " +
         num(uniform(-1, 1)) + ");");
    if (chance(0.6))
      line("glScalef(" + num(uniform(min_scale, max_scale)) + ", " + num(uniform(min_scale, max_scale)) + ", " +
           num(uniform(min_scale, max_scale)) + ");");
  }
  const std::string& text() const { return text_; }

 private:
  std::mt19937_64 rng_;
  std::string text_;
};

const char* const kFaces[] = {"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"};
const char* const kColorModes[] = {"GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_AMBIENT_AND_DIFFUSE"};

}  // namespace

std::string random_scene(std::uint64_t seed, const RandomSceneOptions& options) {
  Writer w(seed);
  w.line("// random scene, seed " + std::to_string(seed));
  w.line("glMatrixMode(GL_MODELVIEW);");
  w.line("glEnable(GL_LIGHTING);");
  w.line("glLightModelfv(GL_LIGHT_MODEL_AMBIENT, " + w.color(-0.2, 0.6) + ");");
  if (w.chance(0.5)) w.line("glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);");
  if (w.chance(0.5)) w.line("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);");
  if (w.chance(0.5)) w.line("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);");

  // Distinct lights, in a random order of indices, so that light 5 alone is as likely as light 0.
  std::vector<int> indices(static_cast<size_t>(options.max_lights));
  for (int i = 0; i < options.max_lights; ++i) indices[i] = i;
  for (int i = options.max_lights - 1; i > 0; --i) std::swap(indices[i], indices[w.integer(0, i)]);
  const int lights = w.integer(0, options.max_lights);
  for (int i = 0; i < lights; ++i) {
    const std::string L = "GL_LIGHT" + std::to_string(indices[i]);
    w.random_modelview();  // lights are placed under their own modelview
    w.line("glEnable(" + L + ");");
    w.line("glLightfv(" + L + ", GL_AMBIENT, " + w.color(-0.3, 0.8) + ");");
    w.line("glLightfv(" + L + ", GL_DIFFUSE, " + w.color(-0.3, 1.5) + ");");
    w.line("glLightfv(" + L + ", GL_SPECULAR, " + w.color(-0.3, 1.5) + ");");
    const bool positional = w.chance(0.6);
    const double pw = positional ? (w.chance(0.8) ? 1.0 : w.uniform(0.5, 2.0)) : 0.0;
    w.line("glLightfv(" + L + ", GL_POSITION, " + w.vec({w.uniform(-3, 3), w.uniform(-3, 3), w.uniform(-3, 3), pw}) + ");");
    if (positional) {
      w.line("glLightf(" + L + ", GL_CONSTANT_ATTENUATION, " + w.num(w.uniform(0.2, 2)) + ");");
      if (w.chance(0.6)) w.line("glLightf(" + L + ", GL_LINEAR_ATTENUATION, " + w.num(w.uniform(0, 1)) + ");");
      if (w.chance(0.6)) w.line("glLightf(" + L + ", GL_QUADRATIC_ATTENUATION, " + w.num(w.uniform(0, 0.5)) + ");");
    }
    if (w.chance(0.5)) {  // a spot, on positional and directional lights alike
      w.line("glLightfv(" + L + ", GL_SPOT_DIRECTION, " +
             w.vec({w.uniform(-2, 2), w.uniform(-2, 2), w.uniform(-2, 2)}) + ");");
      w.line("glLightf(" + L + ", GL_SPOT_CUTOFF, " + w.num(w.uniform(5, 90)) + ");");
      w.line("glLightf(" + L + ", GL_SPOT_EXPONENT, " + w.num(w.chance(0.2) ? 0.0 : w.uniform(0, 128)) + ");");
    }
  }

  for (const char* face : {"GL_FRONT", "GL_BACK"}) {
    w.line(std::string("glMaterialfv(") + face + ", GL_AMBIENT, " + w.color(-0.2, 1.2) + ");");
    // Images tell covered pixels by alpha > 0, so a sphere keeps its diffuse alpha positive.
    const std::string diffuse = options.sphere ? w.vec({w.uniform(-0.2, 1.2), w.uniform(-0.2, 1.2), w.uniform(-0.2, 1.2), w.uniform(0.2, 1)})
                                               : w.color(-0.2, 1.2);
    w.line(std::string("glMaterialfv(") + face + ", GL_DIFFUSE, " + diffuse + ");");
    w.line(std::string("glMaterialfv(") + face + ", GL_SPECULAR, " + w.color(-0.2, 1.2) + ");");
    w.line(std::string("glMaterialfv(") + face + ", GL_EMISSION, " + w.color(-0.2, 0.5) + ");");
    const bool zero = w.chance(0.1) && !options.avoid_mesa_departures;
    w.line(std::string("glMaterialf(") + face + ", GL_SHININESS, " + w.num(zero ? 0.0 : w.uniform(0, 128)) + ");");
  }
  if (w.chance(0.4)) {
    w.line(std::string("glColorMaterial(") + kFaces[w.integer(0, 2)] + ", " + kColorModes[w.integer(0, 4)] + ");");
    w.line("glEnable(GL_COLOR_MATERIAL);");
  }
  if (w.chance(0.4)) w.line("glEnable(GL_NORMALIZE);");
  if (w.chance(0.4)) w.line("glEnable(GL_RESCALE_NORMAL);");

  if (options.sphere) {
    w.line("glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 0.5, 20);");
    w.line("glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -4);");
    w.line("glRotatef(" + w.num(w.uniform(-180, 180)) + ", 0.3, 1, 0.2);");
    w.line("glColor4f(" + w.num(w.uniform(0, 1)) + ", " + w.num(w.uniform(0, 1)) + ", " + w.num(w.uniform(0, 1)) + ", 1);");
    w.line("glutSolidSphere(1.3, 24, 16);");
    return w.text();
  }
  // The vertices' modelview scales by [0.75, 1.33] per axis and normals are 0.6 to 1.4 long, so
  // eye normals stay under 1.9 and (n.h)^128 under FLT_MAX: overflow and the other extremes are
  // the [stability] tests' business.
  w.random_modelview(0.75, 1.33);
  w.line("glBegin(GL_TRIANGLES);");
  for (int v = 0; v < options.vertices; ++v) {
    w.line("  glColor4f(" + w.num(w.uniform(-0.2, 1.3)) + ", " + w.num(w.uniform(-0.2, 1.3)) + ", " +
           w.num(w.uniform(-0.2, 1.3)) + ", " + w.num(w.uniform(0, 1)) + ");");
    const glm::dvec3 dir(w.uniform(-1, 1), w.uniform(-1, 1), w.uniform(-1, 1));
    const glm::dvec3 normal = glm::length(dir) > 1e-3 ? dir / glm::length(dir) * w.uniform(0.6, 1.4) : glm::dvec3(0, 0, 1);
    w.line("  glNormal3f(" + w.num(normal.x) + ", " + w.num(normal.y) + ", " + w.num(normal.z) + ");");
    const double vw = w.chance(0.1) ? w.uniform(0.5, 2) : 1.0;
    w.line("  glVertex4f(" + w.num(w.uniform(-2, 2)) + ", " + w.num(w.uniform(-2, 2)) + ", " + w.num(w.uniform(-2, 2)) +
           ", " + w.num(vw) + ");");
  }
  w.line("glEnd();");
  return w.text();
}

void report_measurement(const std::string& name, double value, const std::string& detail) {
  std::printf("measured: %s = %.3g %s\n", name.c_str(), value, detail.c_str());
#ifdef FFL_REPORT_PATH
  std::ofstream(FFL_REPORT_PATH, std::ios::app) << name << " = " << value << (detail.empty() ? "" : "  (" + detail + ")")
                                                << "\n";
#endif
}

std::optional<Capture> captured(const std::string& script_text) {
  const ParseResult parsed = parse_script(script_text, "random.glc");
  if (parsed.error) return std::nullopt;
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  if (replay(parsed.script, ctx).error) return std::nullopt;
  return capture;
}

}  // namespace ffl::test
