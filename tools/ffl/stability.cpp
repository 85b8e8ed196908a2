// `ffl stability`: the edge-case catalogue (issue #5, first part). Each case is one lit vertex
// written as a call script; every path lights it (the long double reference, the float and
// double reference, the three batch tiers, the generated per-vertex GLSL on llvmpipe, and
// OSMesa's fixed function), and the table gives each one's value and its distance from the long
// double reference in 8-bit levels. `--markdown` prints docs/STABILITY.md.
#include "stability.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "render.h"
#include "shade.h"

namespace ffl {
namespace {

using namespace cli;

struct Case {
  const char* group;
  const char* name;
  std::string setup;  // state calls; the vertex below is appended unless `vertex` is given
  std::string vertex = "glNormal3f(0, 0, 1); glVertex3f(0, 0, 0);";
};

// A directional white light straight on, a grey material with white specular.
const std::string kBase =
    "glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);\n"
    "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});\n"
    "glMaterialfv(GL_FRONT, GL_AMBIENT, {0, 0, 0, 1}); glMaterialfv(GL_FRONT, GL_DIFFUSE, {0.5, 0.5, 0.5, 1});\n"
    "glMaterialfv(GL_FRONT, GL_SPECULAR, {0.5, 0.5, 0.5, 1}); glMaterialf(GL_FRONT, GL_SHININESS, 10);\n";
// Shininess 10 keeps the other cases clear of Mesa's shininess-0 shortcut (MESA_DIFFERENCES.md 1).
const std::string kShininess0 = "glMaterialf(GL_FRONT, GL_SHININESS, 0);\n";
const std::string kPositional = "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 2, 1});\n";
const std::string kSpot = kPositional + "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0, -1});\n";

std::vector<Case> catalogue() {
  std::vector<Case> c;
  auto add = [&](const char* group, const char* name, const std::string& setup, const std::string& vertex = "") {
    Case k{group, name, kBase + setup};
    if (!vertex.empty()) k.vertex = vertex;
    c.push_back(k);
  };
  // Specular exponent
  // n = (0, 0.6, -0.8) faces away from the viewer; VP = +y: n.VP = 0.6 but n.h = -0.14.
  add("specular", "shininess 0, n.VP > 0 but n.h < 0", kShininess0 + "glLightfv(GL_LIGHT0, GL_POSITION, {0, 1, 0, 0});\n",
      "glNormal3f(0, 0.6, -0.8); glVertex3f(0, 0, 0);");
  add("specular", "shininess 0, n.VP = 0 (light grazing)", kShininess0 + "glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 0, 0});\n");
  add("specular", "shininess 0, attenuated light", kShininess0 + kPositional + "glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5);\n",
      "glNormal3f(0, 0, 1); glVertex3f(1, 0, 0);");
  add("specular", "shininess 128, n.h = cos(0.01)", "glMaterialf(GL_FRONT, GL_SHININESS, 128);\n",
      "glNormal3f(0, 0.0099998333, 0.99995); glVertex3f(0, 0, 0);");
  add("specular", "shininess 128, n.h = cos(0.1)", "glMaterialf(GL_FRONT, GL_SHININESS, 128);\n",
      "glNormal3f(0, 0.099833417, 0.99500417); glVertex3f(0, 0, 0);");
  // Spotlights
  add("spot", "spot exponent 0, inside the cone", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);\n", "glNormal3f(0, 0, 1); glVertex3f(0.5, 0, 0);");
  add("spot", "spot exponent 128", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128);\n",
      "glNormal3f(0, 0, 1); glVertex3f(0.1, 0, 0);");
  add("spot", "cutoff 0, on the axis", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0);\n");
  add("spot", "cutoff 90, cosine 1e-5 inside it", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90);\n", "glNormal3f(0, 0, 1); glVertex3f(1000, 0, 1.99);");
  add("spot", "cutoff 180 (no spot)", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);\n");
  add("spot", "spot direction of zero length", kPositional + "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0, 0}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);\n");
  add("spot", "spot direction of length 1000", kPositional + "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0, -1000}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10);\n",
      "glNormal3f(0, 0, 1); glVertex3f(0.3, 0, 0);");
  // Attenuation
  add("attenuation", "k0 = k1 = k2 = 0 (1/0)", kPositional + "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);\n");
  add("attenuation", "k0 = 1e-30 only", kPositional + "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e-30);\n");
  add("attenuation", "k2 = 1e30", kPositional + "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1e30);\n");
  add("attenuation", "light exactly at the vertex (d = 0)", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1}); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1);\n");
  // Homogeneous coordinates
  add("homogeneous", "positional light with w = 1e-30", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1e-30, 1e-30});\n");
  add("homogeneous", "positional light with w = -1", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, -2, -1});\n");
  add("homogeneous", "vertex with w = 2", kPositional, "glNormal3f(0, 0, 1); glVertex4f(1, 0, 0, 2);");
  add("homogeneous", "vertex with w = 0", kPositional, "glNormal3f(0, 0, 1); glVertex4f(1, 0, 0, 0);");
  // Normals
  add("normals", "zero normal", "", "glNormal3f(0, 0, 0); glVertex3f(0, 0, 0);");
  add("normals", "zero normal, GL_NORMALIZE", "glEnable(GL_NORMALIZE);\n", "glNormal3f(0, 0, 0); glVertex3f(0, 0, 0);");
  add("normals", "denormal normal (1e-40), GL_NORMALIZE", "glEnable(GL_NORMALIZE);\n", "glNormal3f(0, 0, 1e-40); glVertex3f(0, 0, 0);");
  add("normals", "normal of length 1e30", "", "glNormal3f(0, 0, 1e30); glVertex3f(0, 0, 0);");
  add("normals", "normal of length 1e30, GL_NORMALIZE", "glEnable(GL_NORMALIZE);\n", "glNormal3f(0, 0, 1e30); glVertex3f(0, 0, 0);");
  add("normals", "normal of length 2", "", "glNormal3f(0, 0, 2); glVertex3f(0, 0, 0);");
  add("normals", "normal of length 2, GL_RESCALE_NORMAL, scale 0.5", "glEnable(GL_RESCALE_NORMAL); glScalef(0.5, 0.5, 0.5);\n",
      "glNormal3f(0, 0, 1); glVertex3f(0, 0, 0);");
  // Degenerate geometry
  add("geometry", "half vector of zero length (VP = -eye)", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, -1, 0});\n",
      "glNormal3f(0, 0, -1); glVertex3f(0, 0, 0);");
  add("geometry", "singular modelview (scale 0)", "glScalef(0, 1, 1);\n");
  add("geometry", "nearly singular normal matrix (scale 1e-7), GL_NORMALIZE", "glEnable(GL_NORMALIZE); glScalef(1e-7, 1, 1);\n",
      "glNormal3f(1, 0, 1); glVertex3f(0, 0, 0);");
  // Values
  add("values", "negative light colour", "glLightfv(GL_LIGHT0, GL_DIFFUSE, {-1, 0.5, 2, 1});\n");
  add("values", "material colours above 1", "glMaterialfv(GL_FRONT, GL_DIFFUSE, {3, 0.2, 1.5, 1});\n");
  add("values", "coordinates 1e30", kPositional, "glNormal3f(0, 0, 1); glVertex3f(1e30, 0, 0);");
  add("values", "coordinates 1e-30", kPositional, "glNormal3f(0, 0, 1); glVertex3f(1e-30, 0, 0);");
  add("values", "NaN in the light position", "glLightfv(GL_LIGHT0, GL_POSITION, {0, NAN, 1, 0});\n");
  add("values", "Inf in the light diffuse", "glLightfv(GL_LIGHT0, GL_DIFFUSE, {INFINITY, 1, 1, 1});\n");
  add("values", "NaN normal", "", "glNormal3f(NAN, 0, 1); glVertex3f(0, 0, 0);");
  add("values", "Inf vertex", kPositional, "glNormal3f(0, 0, 1); glVertex3f(INFINITY, 0, 0);");
  return c;
}

struct PathDef {
  const char* name;
  int kind;  // 0 ffl scalar/batch, 1 GLSL, 2 OSMesa
  Precision precision;
};
const PathDef kPathDefs[] = {{"long double", 0, Precision::LongDouble}, {"float ref", 0, Precision::Exact},
                             {"double ref", 0, Precision::Double},      {"batch double", 0, Precision::BatchDouble},
                             {"batch exact", 0, Precision::BatchExact}, {"batch fast", 0, Precision::Fast},
                             {"GLSL per-vertex", 1, Precision::Exact},  {"OSMesa", 2, Precision::Exact}};

struct Value {
  bool ok = false;
  glm::dvec3 rgb{0};
};

Value light(const Script& script, const PathDef& p) {
  ShadeRun run;
  if (p.kind == 0) run = shade_ffl(script, p.precision);
  else if (p.kind == 1) run = shade_glsl(script, GlslRenderOptions{});
  else run = shade_osmesa(script);
  Value v;
  if (run.error || run.rows.size() != 1) return v;
  v.ok = true;
  v.rgb = glm::dvec3(run.rows[0].front);  // primary, front face
  if (run.rows[0].has_secondary) v.rgb += run.rows[0].front_secondary;  // what the colour sum shows
  return v;
}

std::string show(const Value& v) {
  if (!v.ok) return "(failed)";
  std::string s;
  for (int k = 0; k < 3; ++k) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v.rgb[k]);
    s += (k ? " " : "") + (std::isnan(v.rgb[k]) ? std::string("NaN") : std::string(b));  // one spelling, whatever the sign bit
  }
  return s;
}

// Distance from the reference in 8-bit levels (largest channel); NaN where either is NaN and
// the other not.
double levels(const Value& a, const Value& ref) {
  double m = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::isnan(a.rgb[k]) || std::isnan(ref.rgb[k])) {
      if (std::isnan(a.rgb[k]) != std::isnan(ref.rgb[k])) return NAN;
      continue;
    }
    m = std::max(m, std::abs(a.rgb[k] - ref.rgb[k]) * 255);
  }
  return m;
}

std::string show_levels(double l) {
  if (std::isnan(l)) return "NaN vs not";
  char b[32];
  std::snprintf(b, sizeof b, l == 0 ? "0" : l < 0.01 ? "<0.01" : "%.2f", l);
  return b;
}

}  // namespace

int run_stability(const std::vector<std::string_view>& args) {
  bool markdown = false;
  for (std::string_view a : args) {
    if (a == "--markdown") markdown = true;
    else return usage_error("stability takes --markdown only");
  }
  const std::vector<Case> cases = catalogue();
  if (markdown) {
    std::printf("# Numerical edge cases\n\n"
                "Generated by `ffl stability --markdown` (a test fails when this file and the program disagree).\n"
                "This is the catalogue only: the written policy and the property test of issue #5 are still to come.\n\n"
                "One lit vertex per case; the front colour, primary + secondary, after GL's clamp. Each cell is a\n"
                "path's distance from the long double reference in 8-bit levels (1 level = 1/255); the reference\n"
                "column gives its value. `NaN vs not`: one side is NaN and the other is not. The GLSL and OSMesa\n"
                "columns ran on llvmpipe (Mesa 22.3.6). A verdict \"agrees\" means within one level everywhere.\n\n");
    std::printf("| group | case | long double | ");
    for (size_t p = 1; p < std::size(kPathDefs); ++p) std::printf("%s | ", kPathDefs[p].name);
    std::printf("verdict |\n|---|---|---|");
    for (size_t p = 1; p < std::size(kPathDefs); ++p) std::printf("---|");
    std::printf("---|\n");
  }
  for (const Case& c : cases) {
    const std::string text = c.setup + "glBegin(GL_POINTS); " + c.vertex + " glEnd();\n";
    const ParseResult parsed = parse_script(text, c.name);
    if (parsed.error) {
      std::cerr << parsed.error->format() << "\n";
      return kExitUsage;
    }
    Value values[std::size(kPathDefs)];
    for (size_t p = 0; p < std::size(kPathDefs); ++p) values[p] = light(parsed.script, kPathDefs[p]);
    bool ffl_agrees = true, mesa_agrees = true;
    std::string row = std::string("| ") + c.group + " | " + c.name + " | " + show(values[0]) + " | ";
    for (size_t p = 1; p < std::size(kPathDefs); ++p) {
      const double l = levels(values[p], values[0]);
      row += (values[p].ok ? show_levels(l) : "(failed)") + " | ";
      const bool agree = values[p].ok && !std::isnan(l) && l <= 1.0;
      (kPathDefs[p].kind == 2 ? mesa_agrees : ffl_agrees) &= agree;
    }
    row += std::string(ffl_agrees ? "ffl agrees" : "**ffl differs**") + (mesa_agrees ? ", OSMesa agrees" : ", **OSMesa differs**") + " |";
    if (markdown) {
      std::printf("%s\n", row.c_str());
    } else {
      std::printf("%-12s %-58s ref %s\n", c.group, c.name, show(values[0]).c_str());
      for (size_t p = 1; p < std::size(kPathDefs); ++p)
        std::printf("    %-16s %-28s %s levels\n", kPathDefs[p].name, show(values[p]).c_str(), show_levels(levels(values[p], values[0])).c_str());
    }
  }
  return kExitOk;
}

}  // namespace ffl
