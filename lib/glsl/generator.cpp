// GLSL stage: shader text from a ShadingKey. The equation is written once, in face_function()
// and emit_light(); each decision of the key is a Cond that is either known (the code is kept or
// dropped) or, in uber mode, a uniform flag tested at run time. Statement order follows
// lib/cpu/reference.cpp so that float rounding matches it as closely as a GLSL compiler allows.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ffl/glsl.h"
#include "texture_env.h"
#include "texture_generation.h"

namespace ffl {
namespace {

// A decision of the key: known at generation time, or read from a uniform in uber mode.
struct Cond {
  enum Kind { False, True, Dynamic } kind;
  std::string expr;  // Dynamic only: a GLSL bool expression
  static Cond known(bool b) { return {b ? True : False, {}}; }
  static Cond flag(const std::string& uniform) { return {Dynamic, "(" + uniform + " != 0)"}; }
};

class Writer {
 public:
  void line(const std::string& s) { text_ += std::string(2 * indent_, ' ') + s + "\n"; }
  void open(const std::string& s) { line(s.empty() ? "{" : s + " {"); ++indent_; }
  void close(const std::string& tail = "") { --indent_; line("}" + tail); }
  // Emits body() under `c`: nothing when false, inline when true, an if when dynamic.
  template <class F>
  void when(const Cond& c, F body) {
    if (c.kind == Cond::False) return;
    if (c.kind == Cond::True) return body();
    open("if " + c.expr);
    body();
    close();
  }
  // Either branch's code, chosen at generation time or at run time.
  template <class A, class B>
  void choose(const Cond& c, A if_true, B if_false) {
    if (c.kind == Cond::True) return if_true();
    if (c.kind == Cond::False) return if_false();
    open("if " + c.expr);
    if_true();
    close(" else {");
    ++indent_;
    if_false();
    close();
  }
  std::string str() const { return text_; }

 private:
  std::string text_;
  int indent_ = 0;
};

// True when either is: known where both are known (or one is known true), else tested in GLSL.
Cond any(const Cond& a, const Cond& b) {
  if (a.kind == Cond::True || b.kind == Cond::True) return Cond::known(true);
  if (a.kind == Cond::False) return b;
  if (b.kind == Cond::False) return a;
  return {Cond::Dynamic, "(" + a.expr + " || " + b.expr + ")"};
}

// A value that is one expression or another by a Cond (the ternary only when dynamic). The
// branches are functions so that a branch not taken declares no uniforms.
template <class A, class B>
std::string pick(const Cond& c, A a, B b) {
  if (c.kind == Cond::True) return a();
  if (c.kind == Cond::False) return b();
  return "(" + c.expr + " ? " + a() + " : " + b() + ")";
}
auto text(const char* s) {
  return [s] { return std::string(s); };
}

const char* type_name(UniformType t) {
  switch (t) {
    case UniformType::Int: return "int";
    case UniformType::Float: return "float";
    case UniformType::Vec3: return "vec3";
    case UniformType::Vec4: return "vec4";
    case UniformType::Mat3: return "mat3";
    case UniformType::Mat4: return "mat4";
  }
  return "?";
}

const char* kFaceSuffix[2] = {"_front", "_back"};

// The per-vertex material attributes (GlslOptions::vertex_materials), in GlslAttributes' order.
enum MaterialPart { kEmission, kAmbient, kDiffuse, kSpecular };
const char* const kMaterialAttributes[2][4] = {
    {"ffl_material_emission_front", "ffl_material_ambient_front", "ffl_material_diffuse_front", "ffl_material_specular_front"},
    {"ffl_material_emission_back", "ffl_material_ambient_back", "ffl_material_diffuse_back", "ffl_material_specular_back"}};
const char* const kShininessAttribute = "ffl_material_shininess";

std::vector<GlslAttributeName> attribute_table() {
  std::vector<GlslAttributeName> table{{GlslAttributes::kPosition, "ffl_position"},
                                       {GlslAttributes::kNormal, "ffl_normal"},
                                       {GlslAttributes::kColor, "ffl_color"}};
  for (int face = 0; face < 2; ++face)
    for (int part = 0; part < 4; ++part) table.push_back({GlslAttributes::kMaterial + 4 * face + part, kMaterialAttributes[face][part]});
  table.push_back({GlslAttributes::kMaterialShininess, kShininessAttribute});
  table.push_back({GlslAttributes::kTexCoord0, "ffl_texcoord0"});
  return table;
}

int location_of(const std::string& attribute) {
  for (const GlslAttributeName& a : glsl_attribute_names())
    if (attribute == a.name) return a.location;
  return -1;
}

// Everything one generation needs, and the uniforms it has declared so far.
class Generator {
 public:
  Generator(const ShadingKey& key, const GlslOptions& options) : key_(key), opt_(options) {
    light_count_ = opt_.uber ? std::max(1, opt_.max_lights) : static_cast<int>(key_.lights.size());
  }

  GlslProgram run() {
    GlslProgram p;
    const std::string helpers = helper_functions();
    std::string lighting_code;
    stage_ = per_fragment() ? kFragment : kVertex;
    if (lit()) {
      if (shades_faces_together()) {
        lighting_code = face_function(kBothFaces);
      } else {
        lighting_code = face_function(kFront);
        if (two_side().kind != Cond::False) lighting_code += face_function(kBack);
      }
    }
    p.vertex = vertex_shader(helpers, lighting_code);
    p.fragment = fixed_fragment() ? std::string() : fragment_shader(helpers, lighting_code);
    p.uniforms = slots_;
    return p;
  }

 private:
  bool per_fragment() const { return opt_.mode == LightingMode::PerFragment; }
  bool fixed_fragment() const { return opt_.fixed_fragment && legacy() && !per_fragment(); }
  bool texture0() const { return opt_.texture0; }
  // Two-sided per vertex, with the key known: one function lights both faces, and each light's
  // VP, attenuation, spot factor, half vector and specular power are computed once, not once per
  // face. Per fragment only the face seen is lit; the uber program tests two-sidedness at run
  // time, so it keeps a function per face.
  bool shades_faces_together() const { return !per_fragment() && !opt_.uber && key_.lighting && key_.two_side; }
  bool lit() const { return opt_.uber || key_.lighting; }
  // Whether a unit whose coordinates the program writes generates one with a mode that `reads`
  // (generation_reads_eye, generation_reads_normal): every unit the fixed fragment stage reads,
  // or unit 0 where the program textures it in GLSL 1.20.
  bool generation_reads(bool (*reads)(const UnitTexGen&)) const {
    const GlslOptions::FixedFragmentReads& r = opt_.fixed_fragment_reads;
    if (fixed_fragment()) {
      for (int unit = 0; unit < 4; ++unit)
        if ((r.texture_units & (1u << unit)) && reads(r.texture_generation[unit])) return true;
      return false;
    }
    return legacy() && texture0() && reads(r.texture_generation[0]);
  }
  Cond lighting() { return opt_.uber ? Cond::flag(global("ffl_lighting", UniformField::Lighting)) : Cond::known(key_.lighting); }
  Cond two_side() { return opt_.uber ? Cond::flag(global("ffl_two_side", UniformField::TwoSide)) : Cond::known(key_.two_side); }
  Cond separate_specular() {
    return opt_.uber ? Cond::flag(global("ffl_separate_specular", UniformField::SeparateSpecular))
                     : Cond::known(key_.separate_specular);
  }
  // Whether colour material can change a face's colour: then the vertex colour is needed.
  bool needs_color() const {
    if (opt_.uber || !key_.lighting) return true;
    return key_.color_material[0].any() || (key_.two_side && key_.color_material[1].any());
  }
  bool needs_secondary() const { return opt_.uber || (key_.lighting && key_.separate_specular); }

  // ---- the material: uniforms, or vertex attributes (read per fragment through varyings)
  bool vertex_materials() const { return opt_.vertex_materials && lit(); }
  // The faces whose material a program with vertex materials reads: the back's only where the
  // back face can be lit with its own.
  std::vector<int> material_faces() const {
    if (opt_.uber || key_.two_side) return {0, 1};
    return {0};
  }
  static std::string varying_of(const std::string& attribute) { return "ffl_v_" + attribute.substr(4); }  // ffl_x -> ffl_v_x
  // The vertex stage reads the attribute itself; the fragment stage reads its varying.
  std::string attribute_in_stage(const std::string& attribute) const {
    return stage_ == kFragment ? varying_of(attribute) : attribute;
  }
  // Every material attribute the program reads.
  std::vector<std::pair<const char*, const char*>> material_inputs() const {  // (type, name)
    std::vector<std::pair<const char*, const char*>> inputs;
    for (int face : material_faces())
      for (const char* a : kMaterialAttributes[face]) inputs.push_back({"vec4", a});
    inputs.push_back({"vec2", kShininessAttribute});
    return inputs;
  }
  std::string material(int face, MaterialPart part) { return attribute_in_stage(kMaterialAttributes[face][part]); }
  std::string shininess(int face) {
    if (!vertex_materials()) return face_uniform("shininess", UniformField::Shininess, UniformType::Float, face);
    return attribute_in_stage(kShininessAttribute) + (face == 0 ? ".x" : ".y");
  }
  // A face's material colour times a light's colour: precomputed as a uniform, unless the
  // material comes per vertex.
  std::string product(int face, MaterialPart part, const std::string& i) {
    static const char* const lights[] = {"", "ambient", "diffuse", "specular"};
    static const char* const products[] = {"", "ambient_product", "diffuse_product", "specular_product"};
    static const UniformField light_fields[] = {UniformField::LightAmbient, UniformField::LightAmbient, UniformField::LightDiffuse,
                                                UniformField::LightSpecular};
    static const UniformField product_fields[] = {UniformField::LightAmbientProduct, UniformField::LightAmbientProduct,
                                                  UniformField::LightDiffuseProduct, UniformField::LightSpecularProduct};
    if (vertex_materials())
      return material(face, part) + ".rgb * " + light_uniform(lights[part], light_fields[part], UniformType::Vec3, i);
    return light_uniform(products[part], product_fields[part], UniformType::Vec3, i, face);
  }
  // The material's inputs and, per fragment, the varyings that carry them.
  std::string material_attributes() const {
    std::string s;
    for (auto [type, name] : material_inputs()) s += attribute(location_of(name), type, name);
    return s;
  }
  std::string material_varyings(bool fragment) const {
    std::string s;
    for (auto [type, name] : material_inputs()) s += varying(fragment, type, varying_of(name).c_str(), true);
    return s;
  }

  // ---- uniform declarations: each is declared once, on first use
  enum Stage { kVertex = 1, kFragment = 2 };
  std::string declare(const std::string& name, UniformType type, UniformField field, int count, int face = 0) {
    for (size_t k = 0; k < slots_.size(); ++k)
      if (slots_[k].name == name) {
        stages_[k] |= stage_;
        return name;
      }
    slots_.push_back({name, type, field, count, face});
    stages_.push_back(stage_);
    return name;
  }
  std::string global(const std::string& name, UniformField field, UniformType type = UniformType::Int) {
    return declare(name, type, field, 0);
  }
  std::string face_uniform(const char* base, UniformField field, UniformType type, int face) {
    return declare(std::string("ffl_") + base + kFaceSuffix[face], type, field, 0, face);
  }
  std::string light_uniform(const char* base, UniformField field, UniformType type, const std::string& index,
                            int face = -1) {
    std::string name = std::string("ffl_light_") + base + (face >= 0 ? kFaceSuffix[face] : "");
    declare(name, type, field, light_count_, std::max(face, 0));
    return name + "[" + index + "]";
  }

  // ---- the equation (GL 2.1 section 2.14.1) for one face; `face` 1 is lit with -n
  Cond tracks(int face, int which) {
    static const char* names[] = {"tracks_emission", "tracks_ambient", "tracks_diffuse", "tracks_specular"};
    static const UniformField fields[] = {UniformField::TracksEmission, UniformField::TracksAmbient,
                                          UniformField::TracksDiffuse, UniformField::TracksSpecular};
    if (opt_.uber) return Cond::flag(face_uniform(names[which], fields[which], UniformType::Int, face));
    const ColorMaterialKey& cm = key_.color_material[face];
    const bool b[] = {cm.emission, cm.ambient, cm.diffuse, cm.specular};
    return Cond::known(b[which]);
  }

  // The faces one shading function lights: one (ffl_shade_back is called with -n) or both
  // (ffl_shade_both_faces, called with the front's n; the back's n.VP and n.h are the front's
  // negated, which is exact, so each face gets the bits its own function would give).
  enum Faces { kFront = 1, kBack = 2, kBothFaces = 3 };
  static std::vector<int> faces_of(int faces) {
    std::vector<int> list;
    if (faces & kFront) list.push_back(0);
    if (faces & kBack) list.push_back(1);
    return list;
  }
  // A face's running sums: c_pri and c_spec, suffixed when one function lights both faces.
  static std::string sum(const char* base, int face, int faces) {
    return std::string(base) + (faces == kBothFaces ? kFaceSuffix[face] : "");
  }

  std::string face_function(int faces) {
    Writer w;
    if (faces == kBothFaces)
      w.open("vec4 ffl_shade_both_faces(vec3 V, vec3 n, vec4 color, out vec3 secondary, out vec4 back, out vec3 back_secondary)");
    else
      w.open(std::string("vec4 ffl_shade") + kFaceSuffix[faces_of(faces)[0]] + "(vec3 V, vec3 n, vec4 color, out vec3 secondary)");
    for (int face : faces_of(faces)) {
      const std::string c_pri = sum("c_pri", face, faces);
      const Cond e_cm = tracks(face, 0), a_cm = tracks(face, 1);
      // e_cm + a_cm * a_cs: precomputed unless colour material replaces either, or the
      // material comes per vertex.
      const Cond either = vertex_materials() ? Cond::known(true) : any(e_cm, a_cm);
      w.line("vec3 " + c_pri + ";");
      w.choose(
          either,
          [&] {
            auto colour = [&](MaterialPart part, const char* name, UniformField field) {
              return [=, this] { return (vertex_materials() ? material(face, part) : face_uniform(name, field, UniformType::Vec4, face)) + ".rgb"; };
            };
            const std::string e = pick(e_cm, text("color.rgb"), colour(kEmission, "emission", UniformField::Emission));
            const std::string a = pick(a_cm, text("color.rgb"), colour(kAmbient, "ambient", UniformField::Ambient));
            w.line(c_pri + " = " + e + " + " + a + " * " + global("ffl_light_model_ambient", UniformField::LightModelAmbient, UniformType::Vec4) + ".rgb;");
          },
          [&] { w.line(c_pri + " = " + face_uniform("scene_color", UniformField::SceneColor, UniformType::Vec3, face) + ";"); });
      w.line("vec3 " + sum("c_spec", face, faces) + " = vec3(0.0);");
    }
    const bool any_specular = opt_.uber || key_.any_specular();
    const Cond local_viewer = opt_.uber ? Cond::flag(global("ffl_local_viewer", UniformField::LocalViewer))
                                        : Cond::known(key_.local_viewer);
    if (any_specular && local_viewer.kind != Cond::False) w.line("vec3 eye_dir = " + pick(local_viewer, text("ffl_unit(-V)"), text("vec3(0.0, 0.0, 1.0)")) + ";");

    if (opt_.uber) {
      w.open("for (int i = 0; i < " + std::to_string(light_count_) + "; ++i)");
      w.when(Cond{Cond::Dynamic, "(" + light_uniform("enabled", UniformField::LightEnabled, UniformType::Int, "i") + " == 0)"},
             [&] { w.line("break;"); });  // the enabled lights come first (make_uniforms)
      LightKey all{0, true, true, true, true, true, true};
      emit_light(w, faces, "i", all, local_viewer);
      w.close();
    } else {
      for (size_t k = 0; k < key_.lights.size(); ++k) {
        w.line("// GL_LIGHT" + std::to_string(key_.lights[k].index));
        w.open("");
        emit_light(w, faces, std::to_string(k), key_.lights[k], local_viewer);
        w.close();
      }
    }
    auto alpha = [&](int face) {
      return pick(tracks(face, 2), text("color.a"), [&] {
        return vertex_materials() ? material(face, kDiffuse) + ".a" : face_uniform("alpha", UniformField::Alpha, UniformType::Float, face);
      });
    };
    const bool both = faces == kBothFaces;
    const int first = faces_of(faces)[0];
    w.choose(
        separate_specular(),
        [&] {
          w.line("secondary = " + sum("c_spec", first, faces) + ";");
          if (both) w.line("back_secondary = c_spec_back;");
          if (both) w.line("back = vec4(c_pri_back, " + alpha(1) + ");");
          w.line("return vec4(" + sum("c_pri", first, faces) + ", " + alpha(first) + ");");
        },
        [&] {
          w.line("secondary = vec3(0.0);");
          if (both) w.line("back_secondary = vec3(0.0);");
          if (both) w.line("back = vec4(c_pri_back + c_spec_back, " + alpha(1) + ");");
          w.line("return vec4(" + sum("c_pri", first, faces) + " + " + sum("c_spec", first, faces) + ", " + alpha(first) + ");");
        });
    w.close();
    return w.str();
  }

  void emit_light(Writer& w, int faces, const std::string& i, const LightKey& lk, const Cond& local_viewer) {
    const bool both = faces == kBothFaces;
    auto flag = [&](const char* name, UniformField field, bool bit) {
      return opt_.uber ? Cond::flag(light_uniform(name, field, UniformType::Int, i)) : Cond::known(bit);
    };
    const Cond positional = flag("positional", UniformField::LightPositional, lk.positional);
    const Cond attenuated = flag("attenuated", UniformField::LightAttenuated, lk.attenuated);
    const Cond spot = flag("spot", UniformField::LightSpot, lk.spot);

    // att_i and spot_i exist only where the key says they can differ from 1.
    std::string scale;
    w.line("vec3 VP;");
    if (attenuated.kind != Cond::False) {
      w.line("float att = 1.0;");
      scale = "att";
    }
    w.choose(
        positional,
        [&] {
          const std::string P = light_uniform("position", UniformField::LightPosition, UniformType::Vec4, i);
          w.line("vec3 to_light = " + P + ".xyz - V;");  // P.xyz is divided by w (make_uniforms)
          w.line("VP = ffl_unit(to_light);");
          w.when(attenuated, [&] {
            const std::string k = light_uniform("attenuation", UniformField::LightAttenuation, UniformType::Vec3, i);
            w.line("float d = length(to_light);");
            w.line("att = 1.0 / (" + k + ".x + " + k + ".y * d + " + k + ".z * d * d);");
          });
        },
        [&] { w.line("VP = " + light_uniform("direction", UniformField::LightDirection, UniformType::Vec3, i) + ";"); });
    if (spot.kind != Cond::False) {
      w.line("float spot = 1.0;");
      scale += scale.empty() ? "spot" : " * spot";
    }
    w.when(spot, [&] {
      w.line("float c = dot(-VP, " + light_uniform("spot_direction", UniformField::LightSpotDirection, UniformType::Vec3, i) + ");");
      // The power before the selection (see the sums below).
      w.line("float spot_power = ffl_pow(c, " + light_uniform("spot_exponent", UniformField::LightSpotExponent, UniformType::Float, i) + ");");
      // GL 2.1 lights the cone's surface too: c >= cos(cutoff).
      w.line("spot = c >= " + light_uniform("spot_cos_cutoff", UniformField::LightSpotCosCutoff, UniformType::Float, i) +
             " ? spot_power : 0.0;");
    });
    auto scaled = [&](const std::string& term) { return scale.empty() ? term : scale + " * (" + term + ")"; };
    // Selects, not branches: a SIMD shader core (llvmpipe's, or a GPU's where lanes diverge)
    // runs both sides of a branch under masks. Mesa compiles every ?: as a branch too, and only
    // flattens one whose sides are a few instructions, so each term is computed first and the
    // selection only picks a sum (with branches, spot8's vertex shader ran at 0.5-0.64x Mesa's
    // fixed function, like this at 0.95-1.0x). sum = lit ? sum + term : sum keeps the sum's
    // bits where the light adds nothing, so a light outside its cone adds nothing even where
    // its terms would overflow.
    if (!scale.empty()) w.line("bool lit = " + scale + " != 0.0;");
    auto add_where = [&](const std::string& sum_name, const std::string& condition, const std::string& term) {
      const std::string c = scale.empty() ? condition : condition.empty() ? "lit" : "lit && " + condition;
      if (c.empty()) return w.line(sum_name + " += " + scaled(term) + ";");
      const std::string t = sum_name.substr(2) + "_term";  // c_pri_front -> pri_front_term
      w.line("vec3 " + t + " = " + scaled(term) + ";");
      w.line(sum_name + " = " + c + " ? " + sum_name + " + " + t + " : " + sum_name + ";");
    };
    w.line("float n_dot_VP = dot(n, VP);");
    for (int face : faces_of(faces)) {
      const Cond a_cm = tracks(face, 1), d_cm = tracks(face, 2);
      std::string term;
      if (opt_.uber || lk.ambient)
        term = pick(a_cm, [&] { return "color.rgb * " + light_uniform("ambient", UniformField::LightAmbient, UniformType::Vec3, i); },
                    [&] { return product(face, kAmbient, i); });
      if (opt_.uber || lk.diffuse) {
        const std::string d =
            pick(d_cm, [&] { return "color.rgb * " + light_uniform("diffuse", UniformField::LightDiffuse, UniformType::Vec3, i); },
                 [&] { return product(face, kDiffuse, i); });
        const std::string n_dot_VP = both && face == 1 ? "-n_dot_VP" : "n_dot_VP";
        term += (term.empty() ? "" : " + ") + std::string("max(" + n_dot_VP + ", 0.0) * ") + d;
      }
      if (!term.empty()) add_where(sum("c_pri", face, faces), "", term);
    }
    if (opt_.uber || lk.specular) {
      auto specular_product = [&](int face) {
        return pick(tracks(face, 3), [&] { return "color.rgb * " + light_uniform("specular", UniformField::LightSpecular, UniformType::Vec3, i); },
                    [&] { return product(face, kSpecular, i); });
      };
      // Directional light, infinite viewer: the half vector is constant and precomputed.
      const Cond constant_half = opt_.uber ? Cond{Cond::Dynamic, "(" + light_uniform("positional", UniformField::LightPositional, UniformType::Int, i) +
                                                                    " == 0 && !" + local_viewer.expr + ")"}
                                           : Cond::known(!lk.positional && !key_.local_viewer);
      const std::string eye_dir = local_viewer.kind == Cond::False ? "vec3(0.0, 0.0, 1.0)" : "eye_dir";
      w.line("vec3 h = " + pick(constant_half, [&] { return light_uniform("half_vector", UniformField::LightHalfVector, UniformType::Vec3, i); },
                                [&] { return "ffl_unit(VP + " + eye_dir + ")"; }) + ";");
      // A face has specular where the light is on its side (n.VP > 0 for the face's own n); a
      // NaN n.VP lights neither face.
      if (both) {
        // One power, the lit face's, where the face functions raised once each.
        w.line("bool front_lit = n_dot_VP > 0.0;");
        w.line("float n_dot_h = max(front_lit ? dot(n, h) : -dot(n, h), 0.0);");
        w.line("float power = ffl_pow(n_dot_h, front_lit ? " + shininess(0) + " : " + shininess(1) + ");");
        add_where("c_spec_front", "front_lit", "power * " + specular_product(0));
        add_where("c_spec_back", "n_dot_VP < 0.0", "power * " + specular_product(1));
      } else {
        const int face = faces_of(faces)[0];
        w.line("float n_dot_h = max(dot(n, h), 0.0);");
        w.line("float power = ffl_pow(n_dot_h, " + shininess(face) + ");");
        add_where("c_spec", "n_dot_VP > 0.0", "power * " + specular_product(face));
      }
    }
  }

  // ---- shader assembly
  std::string version_header() const {
    switch (opt_.dialect) {
      case GlslDialect::Glsl120: return "#version 120\n";
      case GlslDialect::Glsl330: return "#version 330 core\n";
      case GlslDialect::Es300: return "#version 300 es\nprecision highp float;\nprecision highp int;\n";
    }
    return {};
  }
  bool legacy() const { return opt_.dialect == GlslDialect::Glsl120; }
  std::string attribute(int location, const char* type, const char* name) const {
    if (legacy()) return std::string("attribute ") + type + " " + name + ";\n";
    return "layout(location = " + std::to_string(location) + ") in " + type + " " + name + ";\n";
  }
  // `shaded`: a colour that GL_FLAT takes from the provoking vertex. GLSL 1.20 has no `flat`;
  // its drawer says so (lib/render/render.cpp).
  std::string varying(bool fragment, const char* type, const char* name, bool shaded = false) const {
    if (legacy()) return std::string("varying ") + type + " " + name + ";\n";
    return std::string(shaded && key_.flat ? "flat " : "") + (fragment ? "in " : "out ") + type + " " + name + ";\n";
  }

  std::string helper_functions() const {
    return "// Unit vector; a zero vector stays zero (GLSL's normalize would give NaN).\n"
           "vec3 ffl_unit(vec3 v) { float len = length(v); return len > 0.0 ? v / len : v; }\n"
           "// GL's power: x^0 = 1 for every x (GLSL leaves pow(0, 0) undefined). pow() is taken first,\n"
           "// so that the selections are not branches; its value where x <= 0 is never used.\n"
           "float ffl_pow(float x, float y) { float p = pow(x, y); return y == 0.0 ? 1.0 : (x > 0.0 ? p : 0.0); }\n";
  }

  std::string declarations(Stage stage) const {
    std::string s;
    for (size_t k = 0; k < slots_.size(); ++k) {
      if (!(stages_[k] & stage)) continue;
      const UniformSlot& u = slots_[k];
      s += std::string("uniform ") + type_name(u.type) + " " + u.name + (u.count ? "[" + std::to_string(u.count) + "]" : "") + ";\n";
    }
    return s;
  }

  // Eye-space normal as GL lights it (section 2.11.3).
  void emit_eye_normal(Writer& w) {
    w.line("vec3 n = " + global("ffl_normal_matrix", UniformField::NormalMatrix, UniformType::Mat3) + " * ffl_normal;");
    const Cond normalize = opt_.uber ? Cond::flag(global("ffl_normalize", UniformField::Normalize)) : Cond::known(key_.normalize);
    const Cond rescale = opt_.uber ? Cond::flag(global("ffl_rescale", UniformField::Rescale)) : Cond::known(key_.rescale_normal);
    w.choose(normalize, [&] { w.line("n = ffl_unit(n);"); },
             [&] { w.when(rescale, [&] { w.line("n /= " + global("ffl_rescale_length", UniformField::RescaleLength, UniformType::Float) + ";"); }); });
  }

  // Lights V and n for both faces into the named outputs (lighting off: the colour passes).
  void emit_shading(Writer& w, const std::string& front, const std::string& back, const std::string& front_sec,
                    const std::string& back_sec, bool back_wanted) {
    const bool secondary = needs_secondary();
    w.choose(
        lighting(),
        [&] {
          w.line("vec3 sec;");
          if (shades_faces_together() && back_wanted) {
            w.line("vec4 back_color;");
            w.line("vec3 back_sec;");
            w.line(front + " = clamp(ffl_shade_both_faces(V, n, color, sec, back_color, back_sec), 0.0, 1.0);");
            if (secondary) w.line(front_sec + " = clamp(sec, 0.0, 1.0);");
            w.line(back + " = clamp(back_color, 0.0, 1.0);");
            if (secondary) w.line(back_sec + " = clamp(back_sec, 0.0, 1.0);");
            return;
          }
          w.line(front + " = clamp(ffl_shade_front(V, n, color, sec), 0.0, 1.0);");
          if (secondary) w.line(front_sec + " = clamp(sec, 0.0, 1.0);");
          if (!back_wanted) return;
          w.choose(
              two_side(),
              [&] {
                w.line(back + " = clamp(ffl_shade_back(V, -n, color, sec), 0.0, 1.0);");
                if (secondary) w.line(back_sec + " = clamp(sec, 0.0, 1.0);");
              },
              [&] {
                w.line(back + " = " + front + ";");
                if (secondary) w.line(back_sec + " = " + front_sec + ";");
              });
        },
        [&] {
          w.line(front + " = clamp(color, 0.0, 1.0);");
          if (back_wanted) w.line(back + " = " + front + ";");
          if (secondary) {
            w.line(front_sec + " = vec3(0.0);");
            if (back_wanted) w.line(back_sec + " = vec3(0.0);");
          }
        });
  }

  std::string vertex_shader(const std::string& helpers, const std::string& lighting_code) {
    stage_ = kVertex;
    Writer body;
    body.open("void main()");
    // The eye position is needed by positional lights, a local viewer and per-fragment lighting.
    const GlslOptions::FixedFragmentReads& reads = opt_.fixed_fragment_reads;
    bool needs_eye = opt_.uber || per_fragment() || key_.local_viewer || (fixed_fragment() && (reads.fog || reads.clip_vertex));
    for (const LightKey& l : key_.lights) needs_eye |= l.positional;
    needs_eye |= generation_reads(generation_reads_eye);
    if (needs_eye) body.line("vec4 eye = " + global("ffl_modelview", UniformField::Modelview, UniformType::Mat4) + " * ffl_position;");
    // The clip position from the combined matrix, as Mesa's fixed function forms it, so that
    // both rasterise the same pixels.
    body.line("gl_Position = " + global("ffl_modelview_projection", UniformField::ModelviewProjection, UniformType::Mat4) +
              " * ffl_position;");
    std::string outputs;
    const bool sec = needs_secondary();
    if (per_fragment()) {
      body.line("ffl_v_eye = eye.xyz / eye.w;");
      if (lit()) {
        // The fragment stage renormalises; here n only gets the modelview and GL's rescale.
        emit_eye_normal(body);
        body.line("ffl_v_normal = n;");
      } else {
        if (generation_reads(generation_reads_normal)) emit_eye_normal(body);
        body.line("ffl_v_normal = vec3(0.0, 0.0, 1.0);");
      }
      if (needs_color()) body.line("ffl_v_color = ffl_color;");
      if (vertex_materials())
        for (auto [type, name] : material_inputs()) body.line(varying_of(name) + " = " + name + ";");
      outputs = varying(false, "vec3", "ffl_v_eye") + varying(false, "vec3", "ffl_v_normal", true) +
                (needs_color() ? varying(false, "vec4", "ffl_v_color", true) : "") + (vertex_materials() ? material_varyings(false) : "");
    } else {
      const bool color = needs_color();
      body.line(needs_eye ? "vec3 V = eye.xyz / eye.w;" : "vec3 V = vec3(0.0);  // not read: directional lights, infinite viewer");
      body.line(std::string("vec4 color = ") + (color ? "ffl_color" : "vec4(1.0)") + ";");
      if (lit() || generation_reads(generation_reads_normal)) emit_eye_normal(body);
      emit_shading(body, "ffl_v_front", "ffl_v_back", "ffl_v_front_secondary", "ffl_v_back_secondary", true);
      outputs = varying(false, "vec4", "ffl_v_front", true) + varying(false, "vec4", "ffl_v_back", true) +
                (sec ? varying(false, "vec3", "ffl_v_front_secondary", true) + varying(false, "vec3", "ffl_v_back_secondary", true) : "");
      if (fixed_fragment()) emit_fixed_fragment_outputs(body, sec, texture0(), reads);
    }
    if (texture0() && !fixed_fragment()) {
      const UnitTexGen& generation = legacy() ? reads.texture_generation[0] : UnitTexGen{};
      std::vector<std::string> statements;
      const std::string coordinate = generated_coordinate(0, generation, "ffl_texcoord0", "ffl_position", "eye", "n", statements);
      for (const std::string& s : statements) body.line(s);
      body.line("ffl_v_texcoord0 = " + global("ffl_texture_matrix0", UniformField::TextureMatrix0, UniformType::Mat4) + " * " +
                coordinate + ";");
      outputs += varying(false, "vec4", "ffl_v_texcoord0");
    }
    body.close();
    std::string inputs = attribute(GlslAttributes::kPosition, "vec4", "ffl_position");
    if (lit() || generation_reads(generation_reads_normal)) inputs += attribute(GlslAttributes::kNormal, "vec3", "ffl_normal");
    if (needs_color()) inputs += attribute(GlslAttributes::kColor, "vec4", "ffl_color");
    if (vertex_materials()) inputs += material_attributes();
    if (texture0()) inputs += attribute(GlslAttributes::kTexCoord0, "vec4", "ffl_texcoord0");
    const bool lights_here = !per_fragment() && lit();
    return version_header() + "// ffl " + std::string(mode_name(opt_.mode)) + (opt_.uber ? ", uber" : "") + " vertex shader\n" +
           inputs + outputs + declarations(kVertex) + helpers_if(lit(), helpers) + (lights_here ? lighting_code : "") + body.str();
  }

  // GL's built-in vertex outputs, read by the fixed fragment stage (GlslOptions::fixed_fragment).
  // GL adds the secondary colour only under GL_COLOR_SUM while a vertex shader runs (section
  // 3.9): the caller enables it. Fog's coordinate is the eye distance GL approximates by |z_e|.
  static void emit_fixed_fragment_outputs(Writer& body, bool secondary, bool texcoord0, const GlslOptions::FixedFragmentReads& reads) {
    body.line("gl_FrontColor = ffl_v_front;");
    if (reads.back_colors) body.line("gl_BackColor = ffl_v_back;");
    if (reads.secondary_colors) {
      body.line(std::string("gl_FrontSecondaryColor = ") + (secondary ? "vec4(ffl_v_front_secondary, 0.0)" : "vec4(0.0)") + ";");
      if (reads.back_colors)
        body.line(std::string("gl_BackSecondaryColor = ") + (secondary ? "vec4(ffl_v_back_secondary, 0.0)" : "vec4(0.0)") + ";");
    }
    for (int unit = 0; unit < 4; ++unit) {
      if (!(reads.texture_units & (1u << unit))) continue;
      const std::string u = std::to_string(unit);
      std::vector<std::string> statements;
      const std::string coordinate = generated_coordinate(unit, reads.texture_generation[unit],
                                                          unit == 0 && texcoord0 ? "ffl_texcoord0" : "gl_MultiTexCoord" + u,
                                                          "ffl_position", "eye", "n", statements);
      for (const std::string& s : statements) body.line(s);
      body.line("gl_TexCoord[" + u + "] = gl_TextureMatrix[" + u + "] * " + coordinate + ";");
    }
    if (reads.fog) body.line("gl_FogFragCoord = abs(eye.z);");
    if (reads.clip_vertex) body.line("gl_ClipVertex = eye;");
  }

  // GlslOptions::FixedFragmentStage: fog blends the colour towards gl_Fog.color by the factor
  // f of the fog mode, clamped (alpha unchanged), then the alpha test discards the fragment.
  void emit_fixed_fragment_stage(Writer& body, const std::string& out) const {
    const GlslOptions::FixedFragmentStage& stage = opt_.fixed_fragment_stage;
    if (stage.fog != FogMode::Off) {
      body.line("float ffl_fog_c = abs(ffl_v_eye.z);");
      switch (stage.fog) {
        case FogMode::Linear: body.line("float ffl_fog = (gl_Fog.end - ffl_fog_c) * gl_Fog.scale;"); break;
        case FogMode::Exp: body.line("float ffl_fog = exp(-gl_Fog.density * ffl_fog_c);"); break;
        case FogMode::Exp2: body.line("float ffl_fog = exp(-(gl_Fog.density * ffl_fog_c) * (gl_Fog.density * ffl_fog_c));"); break;
        case FogMode::Off: break;
      }
      body.line(out + ".rgb = mix(gl_Fog.color.rgb, " + out + ".rgb, clamp(ffl_fog, 0.0, 1.0));");
    }
    static const char* const kPasses[] = {"false", "<", "==", "<=", ">", "!=", ">=", "true"};
    if (stage.alpha_func == AlphaFunc::Always) return;
    const char* passes = kPasses[static_cast<int>(stage.alpha_func)];
    if (stage.alpha_func == AlphaFunc::Never) {
      body.line("discard;");
      return;
    }
    char ref[32];
    std::snprintf(ref, sizeof ref, "%.9g", static_cast<double>(stage.alpha_ref));
    std::string literal = ref;
    if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
    body.line("if (!(" + out + ".a " + passes + " " + literal + ")) discard;");
  }

  std::string helpers_if(bool used, const std::string& helpers) const { return used ? helpers : ""; }

  std::string fragment_shader(const std::string& helpers, const std::string& lighting_code) {
    stage_ = kFragment;
    Writer body;
    body.open("void main()");
    const std::string out = legacy() ? "gl_FragColor" : "ffl_frag_color";
    const bool sec = needs_secondary();
    if (per_fragment()) {
      body.line("vec3 V = ffl_v_eye;");
      body.line("vec3 n = ffl_unit(ffl_v_normal);");
      body.line(std::string("vec4 color = ") + (needs_color() ? "ffl_v_color" : "vec4(1.0)") + ";");
      body.line("vec4 primary;");
      body.line("vec3 secondary = vec3(0.0);");
      // Two-sided: only the face that is seen is lit (gl_FrontFacing follows glFrontFace).
      body.choose(
          two_side(),
          [&] {
            body.open("if (gl_FrontFacing)");
            emit_shading(body, "primary", "", "secondary", "", false);
            body.close(" else {");
            body.line("  vec3 sec;");
            body.line("  primary = clamp(ffl_shade_back(V, -n, color, sec), 0.0, 1.0);");
            if (sec) body.line("  secondary = clamp(sec, 0.0, 1.0);");
            body.line("}");
          },
          [&] { emit_shading(body, "primary", "", "secondary", "", false); });
    } else {
      body.line("vec4 primary = gl_FrontFacing ? ffl_v_front : ffl_v_back;");
      body.line(std::string("vec3 secondary = ") + (sec ? "gl_FrontFacing ? ffl_v_front_secondary : ffl_v_back_secondary" : "vec3(0.0)") + ";");
    }
    // Unit 0's environment (section 3.8.13, GL_MODULATE unless set otherwise) on the primary
    // colour, before the colour sum.
    if (texture0()) {
      body.line(std::string("vec4 ffl_texel0 = ") + (legacy() ? "texture2DProj" : "textureProj") + "(ffl_texture0, ffl_v_texcoord0);");
      for (const std::string& line : texture_env_statements(opt_.texture0_env, opt_.texture0_base, "primary", "ffl_texel0"))
        body.line(line);
    }
    // GL's colour sum (section 3.9): primary + secondary, then clamped.
    switch (per_fragment() ? opt_.debug : DebugOutput::None) {
      case DebugOutput::None:
        body.line(out + " = clamp(vec4(primary.rgb + secondary, primary.a), 0.0, 1.0);");
        if (legacy() && per_fragment()) emit_fixed_fragment_stage(body, out);
        break;
      case DebugOutput::EyePosition: body.line(out + " = vec4(V, 1.0);"); break;
      case DebugOutput::EyeNormal: body.line(out + " = vec4(n, gl_FrontFacing ? 1.0 : 0.5);"); break;
      case DebugOutput::Color: body.line(out + " = color;"); break;
    }
    body.close();
    std::string inputs;
    if (per_fragment()) {
      inputs = varying(true, "vec3", "ffl_v_eye") + varying(true, "vec3", "ffl_v_normal", true) +
               (needs_color() ? varying(true, "vec4", "ffl_v_color", true) : "") + (vertex_materials() ? material_varyings(true) : "");
    } else {
      inputs = varying(true, "vec4", "ffl_v_front", true) + varying(true, "vec4", "ffl_v_back", true) +
               (sec ? varying(true, "vec3", "ffl_v_front_secondary", true) + varying(true, "vec3", "ffl_v_back_secondary", true) : "");
    }
    if (texture0()) inputs += varying(true, "vec4", "ffl_v_texcoord0") + "uniform sampler2D ffl_texture0;\n";
    if (!legacy()) inputs += "layout(location = 0) out vec4 ffl_frag_color;\n";
    const bool lights_here = per_fragment();
    return version_header() + "// ffl " + std::string(mode_name(opt_.mode)) + (opt_.uber ? ", uber" : "") + " fragment shader\n" +
           inputs + declarations(kFragment) + helpers_if(lights_here, helpers) +
           (lights_here && lit() ? lighting_code : "") + body.str();
  }

  const ShadingKey& key_;
  GlslOptions opt_;
  int light_count_;
  std::vector<UniformSlot> slots_;
  std::vector<int> stages_;  // per slot: the stages that read it
  int stage_ = kVertex;      // the stage being written
};

}  // namespace

const char* dialect_name(GlslDialect dialect) {
  switch (dialect) {
    case GlslDialect::Glsl120: return "120";
    case GlslDialect::Glsl330: return "330";
    case GlslDialect::Es300: return "es300";
  }
  return "?";
}

const std::vector<GlslAttributeName>& glsl_attribute_names() {
  static const std::vector<GlslAttributeName> table = attribute_table();
  return table;
}

const char* mode_name(LightingMode mode) { return mode == LightingMode::PerVertex ? "per-vertex" : "per-fragment"; }

GlslProgram generate_glsl(const ShadingKey& key, const GlslOptions& options) { return Generator(key, options).run(); }

const GlslProgram& GlslCache::get(const ShadingKey& key, const GlslOptions& options) {
  std::vector<std::uint64_t> id = key.words();
  id.push_back(std::uint64_t(options.dialect) | std::uint64_t(options.mode) << 4 | std::uint64_t(options.uber) << 8 |
               std::uint64_t(options.uber ? options.max_lights : 0) << 16 | std::uint64_t(options.debug) << 32 |
               std::uint64_t(options.vertex_materials) << 40 | std::uint64_t(options.fixed_fragment) << 41 |
               std::uint64_t(options.texture0) << 42 | std::uint64_t(options.texture0_env) << 44 |
               std::uint64_t(options.texture0_base) << 48);
  const GlslOptions::FixedFragmentReads& r = options.fixed_fragment_reads;
  if (options.fixed_fragment)
    id.push_back(std::uint64_t(r.back_colors) | std::uint64_t(r.secondary_colors) << 1 | std::uint64_t(r.fog) << 2 |
                 std::uint64_t(r.clip_vertex) << 3 | std::uint64_t(r.texture_units) << 8);
  const GlslOptions::FixedFragmentStage& stage = options.fixed_fragment_stage;
  std::uint32_t ref_bits;
  std::memcpy(&ref_bits, &stage.alpha_ref, sizeof ref_bits);
  id.push_back(std::uint64_t(stage.fog) | std::uint64_t(stage.alpha_func) << 4 | std::uint64_t(ref_bits) << 32);
  std::uint64_t generation = 0;  // 3 bits a coordinate, 12 a unit
  for (int unit = 0; unit < 4; ++unit)
    for (int c = 0; c < 4; ++c) generation |= std::uint64_t(r.texture_generation[unit][c]) << (12 * unit + 3 * c);
  id.push_back(generation);
  auto it = entries_.find(id);
  if (it == entries_.end()) it = entries_.emplace(std::move(id), generate_glsl(key, options)).first;
  return it->second;
}

}  // namespace ffl
