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

namespace {

const char* const kLightParams[] = {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION"};
const char* const kMaterialParams[] = {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"};
const char* const kAttribMasks[] = {"GL_LIGHTING_BIT", "GL_CURRENT_BIT", "GL_ENABLE_BIT", "GL_TRANSFORM_BIT",
                                    "GL_LIGHTING_BIT | GL_CURRENT_BIT", "GL_ALL_ATTRIB_BITS"};

class Sequence {
 public:
  explicit Sequence(std::uint64_t seed) : w_(seed) {}

  std::string colour() { return "glColor4f(" + w_.num(w_.uniform(0, 1)) + ", " + w_.num(w_.uniform(0, 1)) + ", " +
                                w_.num(w_.uniform(0, 1)) + ", " + w_.num(w_.uniform(0.2, 1)) + ");"; }

  // One call (or a short group) that changes state; `in_list` leaves out what lists must not hold
  // here (see random_call_sequence).
  void state_call(bool in_list) {
    const std::string L = "GL_LIGHT" + std::to_string(w_.integer(0, 3));
    switch (w_.integer(0, in_list ? 8 : 11)) {
      case 0: case 1: {
        const char* p = kLightParams[w_.integer(0, 4)];
        const std::string v = std::string(p) == "GL_POSITION"
                                  ? w_.vec({w_.uniform(-3, 3), w_.uniform(-3, 3), w_.uniform(-3, 3), w_.chance(0.5) ? 1.0 : 0.0})
                                  : std::string(p) == "GL_SPOT_DIRECTION" ? w_.vec({w_.uniform(-1, 1), w_.uniform(-1, 1), -1})
                                                                          : w_.color(0, 1);
        w_.line("glLightfv(" + L + ", " + p + ", " + v + ");");
        if (std::string(p) == "GL_SPOT_DIRECTION") w_.line("glLightf(" + L + ", GL_SPOT_CUTOFF, " + w_.num(w_.uniform(20, 90)) + ");");
        break;
      }
      case 2: w_.line(std::string(w_.chance(0.7) ? "glEnable(" : "glDisable(") + L + ");"); break;
      case 3: {
        const char* face = kFaces[w_.integer(0, 2)];
        w_.line(std::string("glMaterialfv(") + face + ", " + kMaterialParams[w_.integer(0, 4)] + ", " + w_.color(0, 1) + ");");
        if (w_.chance(0.3)) w_.line(std::string("glMaterialf(") + face + ", GL_SHININESS, " + w_.num(w_.uniform(1, 100)) + ");");
        break;
      }
      case 4: w_.line(colour()); break;
      case 5: case 6: {  // the modelview, which the next glLight and the vertices see
        const int kind = w_.integer(0, 2);
        if (kind == 0) w_.line("glTranslatef(" + w_.num(w_.uniform(-0.5, 0.5)) + ", " + w_.num(w_.uniform(-0.5, 0.5)) + ", " + w_.num(w_.uniform(-0.5, 0.5)) + ");");
        if (kind == 1) w_.line("glRotatef(" + w_.num(w_.uniform(-90, 90)) + ", " + w_.num(w_.uniform(-1, 1)) + ", " + w_.num(w_.uniform(-1, 1)) + ", 1);");
        if (kind == 2) w_.line("glScalef(" + w_.num(w_.uniform(0.8, 1.25)) + ", " + w_.num(w_.uniform(0.8, 1.25)) + ", " + w_.num(w_.uniform(0.8, 1.25)) + ");");
        break;
      }
      case 7: w_.line(w_.chance(0.5) ? "glEnable(GL_NORMALIZE);" : "glDisable(GL_NORMALIZE);"); break;
      case 8: w_.line(std::string("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, ") + (w_.chance(0.5) ? "1" : "0") + ");"); break;
      case 9: case 10:  // colour material: the mode is chosen while off, then a colour changes it
        w_.line("glDisable(GL_COLOR_MATERIAL);");
        if (w_.chance(0.7)) {
          w_.line(std::string("glColorMaterial(") + kFaces[w_.integer(0, 2)] + ", " + kColorModes[w_.integer(0, 4)] + ");");
          w_.line("glEnable(GL_COLOR_MATERIAL);");
          w_.line(colour());
        }
        break;
      case 11:
        if (pushes_ < 4 && w_.chance(0.6)) {
          w_.line(std::string("glPushAttrib(") + kAttribMasks[w_.integer(0, 5)] + ");");
          ++pushes_;
        } else if (pushes_ > 0) {
          w_.line("glPopAttrib();");
          w_.line(colour());  // a pop can turn colour material back on: case 6 again
          --pushes_;
        }
        break;
    }
  }

  void triangle() {
    w_.line("glBegin(GL_TRIANGLES);");
    for (int v = 0; v < 3; ++v) {
      if (w_.chance(0.4)) w_.line("  " + colour());
      if (w_.chance(0.2))  // glMaterial between glBegin and glEnd, as GL allows
        w_.line(std::string("  glMaterialfv(") + kFaces[w_.integer(0, 2)] + ", " + kMaterialParams[w_.integer(0, 4)] + ", " +
                w_.color(0, 1) + ");");
      const glm::dvec3 n = glm::dvec3(w_.uniform(-1, 1), w_.uniform(-1, 1), 1);
      w_.line("  glNormal3f(" + w_.num(n.x) + ", " + w_.num(n.y) + ", " + w_.num(n.z) + ");");
      w_.line("  glVertex3f(" + w_.num(w_.uniform(-1, 1)) + ", " + w_.num(w_.uniform(-1, 1)) + ", " + w_.num(w_.uniform(-1, 1)) + ");");
    }
    w_.line("glEnd();");
  }

  std::string run(int steps) {
    w_.line("glMatrixMode(GL_MODELVIEW); glTranslatef(0, 0, -3);");
    w_.line("glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);");
    w_.line("glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);");
    int lists = 0;
    for (int step = 0; step < steps; ++step) {
      const int kind = w_.integer(0, 9);
      if (kind < 5) {
        state_call(false);
      } else if (kind < 7) {
        triangle();
      } else if (kind == 7 && lists < 4) {  // a list of state calls and a triangle, compiled now
        ++lists;
        w_.line("glNewList(" + std::to_string(lists) + (w_.chance(0.5) ? ", GL_COMPILE);" : ", GL_COMPILE_AND_EXECUTE);"));
        for (int i = w_.integer(1, 4); i > 0; --i) state_call(true);
        triangle();
        w_.line("glEndList();");
      } else if (kind == 8 && lists > 0) {
        w_.line("glCallList(" + std::to_string(w_.integer(1, lists)) + ");");
      } else if (kind == 9) {
        w_.line(w_.chance(0.5) && depth_ < 3 ? (++depth_, "glPushMatrix();") : depth_ > 0 ? (--depth_, "glPopMatrix();") : "glPushMatrix(); glPopMatrix();");
      }
    }
    triangle();
    return w_.text();
  }

 private:
  Writer w_;
  int pushes_ = 0, depth_ = 0;
};

}  // namespace

std::string random_call_sequence(std::uint64_t seed, int steps) { return Sequence(seed).run(steps); }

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
