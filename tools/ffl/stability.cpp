// `ffl stability`: the edge-case catalogue. Each case is one lit vertex written as a call
// script; every path lights it (the long double reference, the float and double reference, the
// three batch tiers, the generated per-vertex and per-fragment GLSL on llvmpipe, and OSMesa's
// fixed function), and the table gives each one's distance from the long double reference in
// 8-bit levels, with the case's conditioning: how far a one-ulp change of any input moves the
// long double value. `--markdown` prints docs/STABILITY.md, policy included.
#include "stability.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "render/render.h"
#include "render/shade.h"

namespace ffl {
namespace {

using namespace cli;

struct Case {
  const char* group;
  const char* name;
  std::string setup;  // state calls; the vertex below is appended unless `vertex` is given
  std::string vertex = "glNormal3f(0, 0, 1); glVertex3f(0, 0, 0);";
  bool edge = false;  // at a decision edge, where either side's value is allowed (policy 6)
};

std::string fmt(const char* format, double a, double b = 0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

// Spot cosines at float's cos(30 degrees) and one float ulp either side. c = -VP.s is exact in
// float here: VP = (0, 0, 1) (a vertex at (0, 0, -1), the light at the origin) and s =
// (sx, 0, -sz) with sx^2 + sz^2 == 1 in float, so that normalising s leaves it alone and c = sz.
std::string spot_at_cosine(float sz) {
  float sx = std::sqrt(1.0f - sz * sz);
  for (int tries = 0; tries < 64 && sx * sx + sz * sz != 1.0f; ++tries)
    sx = std::nextafter(sx, sx * sx + sz * sz > 1.0f ? 0.0f : 1.0f);
  return "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);\n" +
         fmt("glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {%.9g, 0, %.9g});\n", sx, -sz);
}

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
  auto add = [&](const char* group, const char* name, const std::string& setup, const std::string& vertex = "",
                 bool edge = false) {
    Case k{group, name, kBase + setup};
    if (!vertex.empty()) k.vertex = vertex;
    k.edge = edge;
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
  add("specular", "shininess 128, normal of length 2 (n.h = 2, the power overflows)", "glMaterialf(GL_FRONT, GL_SHININESS, 128);\n",
      "glNormal3f(0, 0, 2); glVertex3f(0, 0, 0);");
  // Spotlights
  add("spot", "spot exponent 0, inside the cone", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);\n", "glNormal3f(0, 0, 1); glVertex3f(0.5, 0, 0);");
  add("spot", "spot exponent 128", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128);\n",
      "glNormal3f(0, 0, 1); glVertex3f(0.1, 0, 0);");
  add("spot", "cutoff 0, on the axis", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0);\n");
  add("spot", "cutoff 90, cosine 1e-5 inside it", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90);\n", "glNormal3f(0, 0, 1); glVertex3f(1000, 0, 1.99);");
  add("spot", "cutoff 90, c = -2e-8 (inside float's cone), exponent 0.5",
      kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.5);\n",
      "glNormal3f(0, 0, 1); glVertex3f(1000, 0, 2.00002);");
  add("spot", "cutoff 180 (no spot)", kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);\n");
  const float cos30 = std::cos(30.0f * std::numbers::pi_v<float> / 180.0f);
  const std::string at_cos = "glNormal3f(0, 0, 1); glVertex3f(0, 0, -1);";
  add("spot", "cutoff 30, c one float ulp below float cos(30)", spot_at_cosine(std::nextafter(cos30, 0.0f)), at_cos, true);
  add("spot", "cutoff 30, c exactly float cos(30)", spot_at_cosine(cos30), at_cos, true);
  add("spot", "cutoff 30, c one float ulp above float cos(30)", spot_at_cosine(std::nextafter(cos30, 1.0f)), at_cos, true);
  add("spot", "spot direction of zero length", kPositional + "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0, 0}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);\n");
  add("spot", "spot direction of length 1000", kPositional + "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 0, -1000}); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10);\n",
      "glNormal3f(0, 0, 1); glVertex3f(0.3, 0, 0);");
  // Attenuation
  add("attenuation", "k0 = k1 = k2 = 0 (1/0)", kPositional + "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);\n");
  add("attenuation", "k0 = 1e-30 only", kPositional + "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e-30);\n");
  add("attenuation", "k2 = 1e30", kPositional + "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1e30);\n");
  add("attenuation", "light exactly at the vertex (d = 0)", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1}); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1);\n");
  add("attenuation", "light at the vertex with k0 = 0 (1/0), ambient only",
      "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 0, 1}); glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0); glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1);\n"
      "glLightfv(GL_LIGHT0, GL_AMBIENT, {0.2, 0.2, 0.2, 1}); glMaterialfv(GL_FRONT, GL_AMBIENT, {0.5, 0, 0.5, 1});\n");
  // Homogeneous coordinates
  add("homogeneous", "positional light with w = 1e-30", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1e-30, 1e-30});\n");
  add("homogeneous", "positional light with w = -1", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, -2, -1});\n");
  add("homogeneous", "positional light at 1e30 (xyz 1, w = 1e-30)", "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1, 1e-30});\n");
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
  add("geometry", "modelview scale 1e-30 (singular in float only), GL_NORMALIZE", "glEnable(GL_NORMALIZE); glScalef(1e-30, 1e-30, 1e-30);\n");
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
  // Combinations where the cases interact
  add("combined", "1/0 attenuation on a cone's surface (c one ulp above float cos(30))",
      spot_at_cosine(std::nextafter(cos30, 1.0f)) + "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);\n", at_cos, true);
  add("combined", "vertex w = 0 with a local viewer and a spot cone",
      kSpot + "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60); glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);\n",
      "glNormal3f(0, 0, 1); glVertex4f(0, 0, -1, 0);");
  add("combined", "singular modelview with GL_RESCALE_NORMAL", "glEnable(GL_RESCALE_NORMAL); glScalef(0, 2, 2);\n");
  add("combined", "normal of length 1e30, shininess 128, no GL_NORMALIZE (both terms overflow)",
      "glMaterialf(GL_FRONT, GL_SHININESS, 128); glMaterialfv(GL_FRONT, GL_SPECULAR, {0.5, 0, 0.5, 1});\n",
      "glNormal3f(0, 0, 1e30); glVertex3f(0, 0, 0);");
  add("combined", "two-sided, shininess 0 on the back, the light grazing (n.VP = 0)",
      kShininess0 + "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 0, 0});\n");
  add("combined", "coordinates 1e20 with k2 = 1e-38 (d^2 overflows float, k2 d^2 = 100)",
      "glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 2e20, 1}); glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1e-38);\n",
      "glNormal3f(0, 0, 1); glVertex3f(1e20, 0, 0);");
  return c;
}

enum class PathKind { Cpu, GlslPerVertex, GlslPerFragment, Osmesa };

struct PathDef {
  const char* name;
  PathKind kind;
  Precision precision;
};
const PathDef kPathDefs[] = {{"long double", PathKind::Cpu, Precision::LongDouble},
                             {"float ref", PathKind::Cpu, Precision::Exact},
                             {"double ref", PathKind::Cpu, Precision::Double},
                             {"batch double", PathKind::Cpu, Precision::BatchDouble},
                             {"batch exact", PathKind::Cpu, Precision::BatchExact},
                             {"batch fast", PathKind::Cpu, Precision::Fast},
                             {"GLSL per-vertex", PathKind::GlslPerVertex, Precision::Exact},
                             {"GLSL per-fragment", PathKind::GlslPerFragment, Precision::Exact},
                             {"OSMesa", PathKind::Osmesa, Precision::Exact}};

struct Value {
  bool ok = false;
  glm::dvec3 rgb{0};
  const char* missing = "(failed)";  // what the cell says when !ok
};

// What a lit vertex shows: the front primary colour plus, where the path has one, the
// secondary (the colour sum).
Value value_of(const ShadeRow& row) {
  Value v;
  v.ok = true;
  v.rgb = glm::dvec3(row.front);
  if (row.has_secondary) v.rgb += row.front_secondary;
  return v;
}

Value light(const Script& script, const PathDef& p) {
  ShadeRun run;
  switch (p.kind) {
    case PathKind::Cpu: run = shade_ffl(script, p.precision); break;
    case PathKind::GlslPerVertex: run = shade_glsl(script, GlslRenderOptions{}); break;
    case PathKind::GlslPerFragment: run = shade_glsl_per_fragment(script, GlslRenderOptions{}); break;
    case PathKind::Osmesa: run = shade_osmesa(script); break;
  }
  Value v;
  if (p.kind == PathKind::Osmesa && run.error && run.error->format().find("feedback returned 0") != std::string::npos)
    v.missing = "(clipped)";  // the clipped vertex came back from feedback as nothing
  if (run.error || run.rows.size() != 1) return v;
  if (p.kind == PathKind::GlslPerFragment && std::isnan(run.rows[0].front.a)) {
    v.missing = "(clipped)";  // the point drew no fragment
    return v;
  }
  return value_of(run.rows[0]);
}

std::string show(const Value& v) {
  if (!v.ok) return v.missing;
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

// The case's conditioning: the largest move of the long double value, in 8-bit levels, when
// any one nonzero number in the script moves by one float ulp either way (the inputs are
// floats, so an ulp is the smallest change an input can make). A float path that rounds each
// input once cannot be expected to do better than this; at a decision edge it is large.
double levels_per_input_ulp(const std::string& text, const Value& ref) {
  double worst = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool starts = std::isdigit(static_cast<unsigned char>(text[i])) ||
                        (text[i] == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])));
    if (!starts || (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_' || text[i - 1] == '.')))
      continue;
    char* end = nullptr;
    const float x = std::strtof(text.c_str() + i, &end);
    const size_t len = static_cast<size_t>(end - (text.c_str() + i));
    if (x != 0.0f && std::isfinite(x)) {
      for (float to : {0.0f, 2.0f * x}) {
        const std::string moved = text.substr(0, i) + fmt("%.9g", std::nextafter(x, to)) + text.substr(i + len);
        const ParseResult parsed = parse_script(moved, "perturbed");
        if (parsed.error) continue;
        // A moved input outside GL's range (shininess 128 + 1 ulp) is an error, not a neighbour.
        const ShadeRun run = shade_ffl(parsed.script, Precision::LongDouble);
        if (run.error || !run.warnings.empty() || run.rows.size() != 1) continue;
        const double l = levels(value_of(run.rows[0]), ref);
        if (!std::isnan(l)) worst = std::max(worst, l);
      }
    }
    i += len ? len - 1 : 0;
  }
  return worst;
}

bool input_has_nan_or_inf(const Case& c) {
  const std::string text = c.setup + c.vertex;
  return text.find("NAN") != std::string::npos || text.find("INFINITY") != std::string::npos;
}

const char* kPolicy = R"(# Numerical edge cases

Generated by `ffl stability --markdown` (a test fails when this file and the program disagree).
The policy below is what ffl returns at the numerical extremes; the `[stability]` tests pin each
rule, and a property test lights 100,000 random states drawn near these boundaries with every
CPU path against the long double reference.

## Policy

1. **Finite in, finite out.** For finite inputs (state, vertex, normal, colour, matrices; colour
   components up to 1e3 in magnitude) whose eye-space positions are finite in the working
   precision, every CPU path (the reference in float, double and long double, and the batch
   tiers) returns colours in [0, 1], never NaN or Inf.
2. **No range loss in CPU paths.** A vector whose squared length over- or underflows is scaled by
   its largest component before it is normalised or measured, so GL_NORMALIZE of a 1e-40 or a
   1e30 normal and coordinates of 1e30 work in float. The batch kernels compute in plain float
   inside [2^-40, 2^40]; a vertex whose eye-space position or normal leaves that range (or is
   not finite, or has w = 0) is relit by the scalar reference in the tier's precision, and a
   state whose light positions leave it is lit by the reference throughout. On ordinary data
   this costs one vectorised range check per block (see `ffl bench`).
3. **Overflow saturates at 2^40.** att_i = 1/0 (all coefficients zero, or a light at the vertex
   with k0 = 0) and (n.h)^s above 1 (non-unit normals) are held at 2^40, a finite stand-in for
   infinity: a zero colour term stays 0 (not 0 x inf = NaN) and a positive one saturates to 1.
   A zero attenuation coefficient adds exactly 0, also where d or d^2 overflows.
4. **Where GL 2.1 leaves the value open, a stated choice.** A zero-length vector (normal, spot
   direction, VP with the light at the vertex, half vector) stays zero, so the terms that use
   it vanish. A singular modelview 3x3 (or one whose inverse is not finite in the working
   precision) leaves normals untransformed, as OSMesa is observed to do. Inside a cone of
   cutoff 90, where float's cos(90 degrees) = -4e-8 lets c dip below 0, the spot factor is
   max(c, 0)^e.
5. **Where GL 2.1 defines it, the spec.** A vertex with w = 0 is a point at infinity: section
   2.14.1's rules for P1P2 give VP = -V (or unit(P - V) for a directional light), an infinite
   distance (att_i = 0 unless k1 = k2 = 0) and VPe = -V. A vertex with w != 1 is divided by w.
   The cone includes its surface (c >= cos(cutoff)); 0^0 = 1 for shininess 0. Where OSMesa
   departs (docs/MESA_DIFFERENCES.md), ffl follows the spec and `--match-mesa` follows Mesa.
6. **Decision edges.** The cone's surface and the sign of n.VP (f_i) are discontinuities: within
   the rounding of c or n.VP, a path may land on either side. The batch tiers widen the cone by
   their c's rounding (2^-40 double, 2^-21 exact, 2^-16 fast) so that no vertex the spec lights
   is dropped. Cases marked *edge* allow either side; the property test accepts a value that
   equals the long double value with the decision taken either way.
7. **NaN and Inf inputs.** No value is promised. The CPU paths propagate NaN to the float
   outputs (8-bit outputs get 0); GLSL and OSMesa return numbers.
8. **GLSL** computes in the GPU's float with GLSL's own normalize(): outside about [1e-19, 1e19]
   it loses normals and distances as OSMesa does (rule 2 is not applied in shaders, where it
   would cost every vertex or fragment), and the table shows where.

## Catalogue

One lit vertex per case; the front colour, primary + secondary, after GL's clamp. Each cell is a
path's distance from the long double reference in 8-bit levels (1 level = 1/255); the reference
column gives its value. `NaN vs not`: one side is NaN and the other is not; `(clipped)`: the
vertex (w = 0, or Inf) was clipped, so OSMesa's feedback or the per-fragment point returned
nothing. *levels/ulp* is the case's conditioning: the largest change of the long double value,
in levels, when any one nonzero input moves by one float ulp. The GLSL and OSMesa columns ran
on llvmpipe (Mesa 22.3.6).
A verdict "agrees" means within one level of long double everywhere in that group of paths
(CPU: float/double reference and the batch tiers; GLSL: per-vertex and per-fragment).

)";

std::string verdict(const Case& c, const Value* values) {
  bool cpu = true, glsl = true, mesa = true;
  for (size_t p = 1; p < std::size(kPathDefs); ++p) {
    const double l = levels(values[p], values[0]);
    const bool agree = values[p].ok && !std::isnan(l) && l <= 1.0;
    switch (kPathDefs[p].kind) {
      case PathKind::Cpu: cpu &= agree; break;
      case PathKind::GlslPerVertex:
      case PathKind::GlslPerFragment: glsl &= agree; break;
      case PathKind::Osmesa: mesa &= agree; break;
    }
  }
  auto said = [](bool agree, const char* who) { return std::string(agree ? "" : "**") + who + (agree ? " agrees" : " differs") + (agree ? "" : "**"); };
  std::string v = said(cpu, "CPU") + ", " + said(glsl, "GLSL") + ", " + said(mesa, "OSMesa");
  if (c.edge) v = "*edge* (either side allowed): " + v;
  if (input_has_nan_or_inf(c)) v = "*NaN/Inf input* (no value promised): " + v;
  return v;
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
    std::printf("%s", kPolicy);
    std::printf("| group | case | long double | levels/ulp | ");
    for (size_t p = 1; p < std::size(kPathDefs); ++p) std::printf("%s | ", kPathDefs[p].name);
    std::printf("verdict |\n|---|---|---|---|");
    for (size_t p = 1; p < std::size(kPathDefs); ++p) std::printf("---|");
    std::printf("---|\n");
  }
  size_t done = 0;
  for (const Case& c : cases) {
    const std::string text = c.setup + "glBegin(GL_POINTS); " + c.vertex + " glEnd();\n";
    const ParseResult parsed = parse_script(text, c.name);
    if (parsed.error) {
      std::cerr << parsed.error->format() << "\n";
      return kExitUsage;
    }
    Value values[std::size(kPathDefs)];
    for (size_t p = 0; p < std::size(kPathDefs); ++p) values[p] = light(parsed.script, kPathDefs[p]);
    const double conditioning = levels_per_input_ulp(text, values[0]);
    const std::string cond = std::isnan(values[0].rgb[0]) ? "-" : show_levels(conditioning);
    if (markdown) {
      std::string row = std::string("| ") + c.group + " | " + c.name + " | " + show(values[0]) + " | " + cond + " | ";
      for (size_t p = 1; p < std::size(kPathDefs); ++p)
        row += (values[p].ok ? show_levels(levels(values[p], values[0])) : values[p].missing) + std::string(" | ");
      std::printf("%s%s |\n", row.c_str(), verdict(c, values).c_str());
      std::fprintf(stderr, "\rstability: %zu/%zu cases", ++done, cases.size());
    } else {
      std::printf("%-12s %-58s ref %s  (%s levels per input ulp)\n", c.group, c.name, show(values[0]).c_str(), cond.c_str());
      for (size_t p = 1; p < std::size(kPathDefs); ++p)
        std::printf("    %-18s %-28s %s\n", kPathDefs[p].name, show(values[p]).c_str(),
                    values[p].ok ? (show_levels(levels(values[p], values[0])) + " levels").c_str() : "");
      std::printf("    verdict: %s\n", verdict(c, values).c_str());
    }
  }
  if (markdown) std::fprintf(stderr, "\n");
  return kExitOk;
}

}  // namespace ffl
