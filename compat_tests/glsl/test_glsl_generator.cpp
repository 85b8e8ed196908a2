// [glsl]: what the generator emits for a key (only the code the scene needs), and that every
// shader it can emit compiles and links in each dialect under glslangValidator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ffl/context.h"
#include "ffl/glsl.h"
#include "ffl/key.h"

using namespace ffl;

namespace {

bool declares(const GlslProgram& p, const std::string& name) {
  for (const UniformSlot& s : p.uniforms)
    if (s.name == name) return true;
  return false;
}

bool mentions(const GlslProgram& p, const std::string& text) {
  return p.vertex.find(text) != std::string::npos || p.fragment.find(text) != std::string::npos;
}

// A positional light with the given attenuation and cutoff, on top of GL's defaults.
ShadingKey one_light_key(float k1, float cutoff, bool specular) {
  Context ctx;
  ctx.Enable(gl::LIGHTING);
  ctx.Enable(gl::LIGHT0 + 2);
  const float pos[] = {1, 2, 3, 1}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
  ctx.Lightfv(gl::LIGHT0 + 2, gl::POSITION, pos);
  ctx.Lightfv(gl::LIGHT0 + 2, gl::DIFFUSE, white);
  ctx.Lightfv(gl::LIGHT0 + 2, gl::SPECULAR, white);
  ctx.Lightf(gl::LIGHT0 + 2, gl::LINEAR_ATTENUATION, k1);
  ctx.Lightf(gl::LIGHT0 + 2, gl::SPOT_CUTOFF, cutoff);
  ctx.Materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, specular ? white : black);
  return make_key(ctx.state());
}

const GlslDialect kDialects[] = {GlslDialect::Glsl120, GlslDialect::Glsl330, GlslDialect::Es300};
const LightingMode kModes[] = {LightingMode::PerVertex, LightingMode::PerFragment};

}  // namespace

TEST_CASE("the generator emits code only for what the key needs", "[glsl]") {
  for (LightingMode mode : kModes) {
    GlslOptions o;
    o.mode = mode;
    const GlslProgram plain = generate_glsl(one_light_key(0, 180, false), o);
    CHECK_FALSE(declares(plain, "ffl_light_attenuation"));  // k = (1, 0, 0)
    CHECK_FALSE(mentions(plain, "spot"));                   // cutoff 180
    CHECK_FALSE(mentions(plain, "n_dot_h"));                // material specular zero
    CHECK_FALSE(mentions(plain, "ffl_v_front_secondary"));  // single colour
    CHECK(declares(plain, "ffl_light_position"));
    CHECK(mentions(plain, "// GL_LIGHT2"));
    CHECK_FALSE(mentions(plain, "GL_LIGHT0"));  // only enabled lights

    const GlslProgram full = generate_glsl(one_light_key(0.5f, 30, true), o);
    CHECK(declares(full, "ffl_light_attenuation"));
    CHECK(declares(full, "ffl_light_spot_cos_cutoff"));
    CHECK(mentions(full, "n_dot_h"));
    CHECK(full.uniforms.size() > plain.uniforms.size());
  }
}

// The shape the bench measured (README, Generated GLSL): branches in the light code cost llvmpipe
// a third of its speed, and two-sided lighting per vertex shares each light's factors.
TEST_CASE("specialised light code has no branches; two-sided per vertex lights both faces in one function", "[glsl]") {
  auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  for (bool two_side : {false, true}) {
    ShadingKey k;
    k.lighting = k.separate_specular = k.local_viewer = true;
    k.two_side = two_side;
    k.color_material[0] = k.color_material[1] = {false, true, true, false};
    for (int i = 0; i < 8; ++i) k.lights.push_back({std::uint8_t(i), i % 2 == 0, i % 4 == 0, i % 2 == 0, true, true, true});
    INFO("two-sided " << two_side);
    const GlslProgram per_vertex = generate_glsl(k);
    CHECK(count(per_vertex.vertex, "if (") == 0);
    CHECK(count(per_vertex.vertex, "// GL_LIGHT") == 8);  // each light's code once
    CHECK(mentions(per_vertex, "ffl_shade_both_faces") == two_side);
    CHECK_FALSE(mentions(per_vertex, "ffl_shade_back("));
    GlslOptions o;
    o.mode = LightingMode::PerFragment;
    const GlslProgram per_fragment = generate_glsl(k, o);
    // Only the face that is seen: one branch on gl_FrontFacing, each face's function apart.
    CHECK(count(per_fragment.fragment, "if (") == (two_side ? 1 : 0));
    CHECK(mentions(per_fragment, "ffl_shade_back(") == two_side);
  }
}

TEST_CASE("lighting off passes the colour through; uber mode declares every switch", "[glsl]") {
  const GlslProgram off = generate_glsl(make_key(LightingState{}));
  CHECK(off.vertex.find("clamp(color, 0.0, 1.0)") != std::string::npos);
  CHECK_FALSE(mentions(off, "ffl_shade_front"));
  GlslOptions uber;
  uber.uber = true;
  uber.max_lights = 8;
  const GlslProgram u = generate_glsl(make_key(LightingState{}), uber);
  for (const char* flag : {"ffl_lighting", "ffl_two_side", "ffl_local_viewer", "ffl_separate_specular", "ffl_normalize",
                           "ffl_rescale", "ffl_light_enabled", "ffl_light_spot", "ffl_light_attenuated"})
    CHECK(declares(u, flag));
  CHECK(u.vertex.find("for (int i = 0; i < 8; ++i)") != std::string::npos);
}

TEST_CASE("vertex materials replace every material uniform by attributes, interpolated per fragment", "[glsl]") {
  for (LightingMode mode : kModes) {
    for (bool two_side : {false, true}) {
      ShadingKey key = one_light_key(0.5f, 30, true);
      key.two_side = two_side;
      GlslOptions o;
      o.mode = mode;
      o.vertex_materials = true;
      const GlslProgram p = generate_glsl(key, o);
      for (const char* uniform : {"ffl_scene_color_front", "ffl_emission_front", "ffl_ambient_front", "ffl_alpha_front",
                                  "ffl_shininess_front", "ffl_light_ambient_product_front", "ffl_light_diffuse_product_front",
                                  "ffl_light_specular_product_front", "ffl_shininess_back"})
        CHECK_FALSE(declares(p, uniform));
      CHECK(declares(p, "ffl_light_diffuse"));
      CHECK(p.vertex.find("ffl_material_diffuse_front;") != std::string::npos);
      CHECK((p.vertex.find("ffl_material_diffuse_back;") != std::string::npos) == two_side);
      CHECK((p.fragment.find("in vec4 ffl_v_material_specular_front;") != std::string::npos) == (mode == LightingMode::PerFragment));
    }
  }
  // The attributes' names and locations, for glBindAttribLocation, are distinct.
  const std::vector<GlslAttributeName>& names = glsl_attribute_names();
  CHECK(names.size() == 13);  // position, normal, colour, 9 material attributes, texture coordinates 0
  for (size_t i = 0; i < names.size(); ++i)
    for (size_t j = i + 1; j < names.size(); ++j) {
      CHECK(names[i].location != names[j].location);
      CHECK(std::string(names[i].name) != names[j].name);
    }
}

TEST_CASE("the program cache returns one program per key and options", "[glsl]") {
  GlslCache cache;
  const ShadingKey a = one_light_key(0, 180, false), b = one_light_key(0.5f, 30, true);
  const GlslProgram& first = cache.get(a, {});
  CHECK(&cache.get(a, {}) == &first);
  cache.get(b, {});
  GlslOptions es;
  es.dialect = GlslDialect::Es300;
  cache.get(a, es);
  CHECK(cache.size() == 3);
}

// The sweep (glsl_sweep_programs: 1,176 keys, the uber programs, vertex materials), generated in
// 3 dialects x 2 modes and compiled; 64 of them per dialect and mode (evenly spaced) are also
// linked as pairs. Capped at 1,200 keys so that the test stays under a minute.
TEST_CASE("every generated shader compiles and links under glslangValidator", "[glsl]") {
  REQUIRE(std::system("command -v glslangValidator >/dev/null 2>&1") == 0);  // package glslang-tools
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  REQUIRE(keys.size() == 1 + 24 * 48 + 20 + 1 + 2);
  REQUIRE(keys.size() <= 1200);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ffl_glsl_" + std::to_string(::getpid()));
  int compiled = 0;
  for (GlslDialect dialect : kDialects) {
    for (LightingMode mode : kModes) {
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
      const std::vector<GlslProgram> programs = glsl_sweep_programs(dialect, mode);
      std::string files, pairs;
      const size_t link_stride = programs.size() / 64;
      for (size_t n = 0; n < programs.size(); ++n) {
        const std::string name = std::to_string(n);
        std::ofstream(dir / (name + ".vert")) << programs[n].vertex;
        std::ofstream(dir / (name + ".frag")) << programs[n].fragment;
        files += " " + name + ".vert " + name + ".frag";
        if (n % link_stride == 0 || n + 2 >= programs.size()) pairs += " " + name;
      }
      // One process compiles every file (it names each file that fails); pairs are linked one by one.
      const std::string cmd = "cd '" + dir.string() + "' && { glslangValidator" + files +
                              " > compile.txt 2>&1 || { echo '== compile'; grep -B1 -A4 ERROR compile.txt | head -n 40; } > failures.txt; "
                              "for n in" + pairs + "; do glslangValidator -l $n.vert $n.frag > link.txt 2>&1 || "
                              "{ echo \"== link $n\"; head -n 8 link.txt; } >> failures.txt; done; touch failures.txt; }";
      REQUIRE(std::system(cmd.c_str()) == 0);
      std::ifstream in(dir / "failures.txt");
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      INFO(dialect_name(dialect) << " " << mode_name(mode) << ":\n" << text);
      CHECK(text.empty());
      compiled += static_cast<int>(programs.size());
    }
  }
  std::filesystem::remove_all(dir);
  CHECK(compiled == 6 * (static_cast<int>(keys.size() + kSweepVertexMaterialKeys) + 3));
}

TEST_CASE("fixed-fragment programs are a GLSL 1.20 vertex stage writing GL's built-in outputs, and compile", "[glsl]") {
  REQUIRE(std::system("command -v glslangValidator >/dev/null 2>&1") == 0);
  GlslOptions o;
  o.dialect = GlslDialect::Glsl120;
  o.fixed_fragment = true;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ffl_glsl_fixed_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  std::string files;
  for (size_t n = 0; n < keys.size(); n += 7) {
    o.vertex_materials = n % 2 == 1;
    const GlslProgram p = generate_glsl(keys[n], o);
    CHECK(p.fragment.empty());
    for (const char* out : {"gl_FrontColor", "gl_BackColor", "gl_FrontSecondaryColor", "gl_TexCoord[0]", "gl_FogFragCoord", "gl_ClipVertex"})
      CHECK(p.vertex.find(out) != std::string::npos);
    std::ofstream(dir / (std::to_string(n) + ".vert")) << p.vertex;
    files += " " + std::to_string(n) + ".vert";
  }
  // Per fragment the option does nothing: the fragment stage is ffl's.
  GlslOptions f = o;
  f.mode = LightingMode::PerFragment;
  CHECK_FALSE(generate_glsl(keys[1], f).fragment.empty());
  const std::string cmd = "cd '" + dir.string() + "' && glslangValidator" + files + " > compile.txt 2>&1 || { grep -B1 -A4 ERROR compile.txt | head -n 40; exit 1; }";
  CHECK(std::system(cmd.c_str()) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("texture0 programs modulate the primary colour by unit 0's texel, and compile", "[glsl]") {
  REQUIRE(std::system("command -v glslangValidator >/dev/null 2>&1") == 0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ffl_glsl_texture0_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  std::string files;
  int count = 0;
  for (GlslDialect dialect : {GlslDialect::Glsl120, GlslDialect::Glsl330, GlslDialect::Es300}) {
    for (LightingMode mode : {LightingMode::PerVertex, LightingMode::PerFragment}) {
      GlslOptions o;
      o.dialect = dialect;
      o.mode = mode;
      o.texture0 = true;
      for (size_t n = 3; n < keys.size(); n += 97) {
        const GlslProgram p = generate_glsl(keys[n], o);
        CHECK(p.vertex.find("ffl_texcoord0") != std::string::npos);
        CHECK(p.fragment.find("ffl_texture0") != std::string::npos);
        // The texel multiplies the primary colour before the colour sum adds the secondary.
        const size_t modulate = p.fragment.find("primary *= ");
        CHECK(modulate != std::string::npos);
        CHECK(modulate < p.fragment.find("primary.rgb + secondary"));
        CHECK(std::any_of(p.uniforms.begin(), p.uniforms.end(), [](const UniformSlot& u) { return u.field == UniformField::TextureMatrix0; }));
        const std::string name = std::to_string(count++);
        std::ofstream(dir / (name + ".vert")) << p.vertex;
        std::ofstream(dir / (name + ".frag")) << p.fragment;
        files += " " + name + ".vert " + name + ".frag";
      }
    }
  }
  // A fixed-fragment program takes only unit 0's coordinates from the attribute.
  GlslOptions fixed;
  fixed.dialect = GlslDialect::Glsl120;
  fixed.fixed_fragment = true;
  fixed.texture0 = true;
  const GlslProgram p = generate_glsl(keys[1], fixed);
  CHECK(p.fragment.empty());
  CHECK(p.vertex.find("gl_TexCoord[0] = gl_TextureMatrix[0] * ffl_texcoord0;") != std::string::npos);
  CHECK(p.vertex.find("gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;") != std::string::npos);
  std::ofstream(dir / "fixed.vert") << p.vertex;
  files += " fixed.vert";
  const std::string cmd = "cd '" + dir.string() + "' && glslangValidator" + files + " > compile.txt 2>&1 || { grep -B1 -A4 ERROR compile.txt | head -n 40; exit 1; }";
  CHECK(std::system(cmd.c_str()) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("texture generation: each mode in each unit, lit and unlit, compiles and reads what it needs", "[glsl]") {
  REQUIRE(std::system("command -v glslangValidator >/dev/null 2>&1") == 0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ffl_glsl_texgen_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  ShadingKey unlit = keys[1];
  unlit.lighting = false;
  const TexGen kModes[] = {TexGen::ObjectLinear, TexGen::EyeLinear, TexGen::SphereMap, TexGen::ReflectionMap, TexGen::NormalMap};
  std::string files;
  int count = 0;
  auto keep = [&](const std::string& source, const char* suffix) {
    const std::string name = std::to_string(count++) + suffix;
    std::ofstream(dir / name) << source;
    files += " " + name;
  };
  for (TexGen mode : kModes) {
    // Each unit generates some of its coordinates with `mode`, another set in each; the sphere
    // map only s and t, as GL allows.
    std::array<UnitTexGen, 4> generation{};
    const int generated = mode == TexGen::SphereMap ? 2 : 4;
    for (int u = 0; u < 4; ++u)
      for (int c = u % generated; c < generated; ++c) generation[u][c] = mode;
    const bool normal = mode == TexGen::SphereMap || mode == TexGen::ReflectionMap || mode == TexGen::NormalMap;
    for (const ShadingKey& key : {keys[3], unlit}) {
      GlslOptions o;
      o.dialect = GlslDialect::Glsl120;
      o.fixed_fragment = true;
      o.texture0 = true;
      o.fixed_fragment_reads.texture_generation = generation;
      const GlslProgram p = generate_glsl(key, o);
      INFO(p.vertex);
      CHECK(p.vertex.find("gl_TexCoord[0] = gl_TextureMatrix[0] * ffl_tc0;") != std::string::npos);
      CHECK(p.vertex.find("gl_TexCoord[3] = gl_TextureMatrix[3] * ffl_tc3;") != std::string::npos);
      CHECK((p.vertex.find("attribute vec3 ffl_normal") != std::string::npos) == (key.lighting || normal));
      if (mode == TexGen::ObjectLinear) CHECK(p.vertex.find("dot(gl_ObjectPlaneS[0], ffl_position)") != std::string::npos);
      if (mode == TexGen::EyeLinear) CHECK(p.vertex.find("dot(gl_EyePlaneQ[3], eye)") != std::string::npos);
      keep(p.vertex, ".vert");
      // Per fragment in GLSL 1.20, unit 0's coordinate feeds ffl's own texturing.
      GlslOptions f = o;
      f.fixed_fragment = false;
      f.mode = LightingMode::PerFragment;
      const GlslProgram pf = generate_glsl(key, f);
      CHECK(pf.vertex.find("ffl_v_texcoord0 = ffl_texture_matrix0 * ffl_tc0;") != std::string::npos);
      keep(pf.vertex, ".vert");
      keep(pf.fragment, ".frag");
    }
    LitPassThroughOptions pt{GlslDialect::Glsl120, false, true, false};
    pt.texture_generation = generation;
    const GlslProgram p = lit_pass_through(pt);
    CHECK(p.vertex.find("gl_TexCoord[2] = gl_TextureMatrix[2] * ffl_tc2;") != std::string::npos);
    CHECK((p.vertex.find("ffl_eye_normal)") != std::string::npos || p.vertex.find("ffl_eye_normal.") != std::string::npos) == normal);
    keep(p.vertex, ".vert");
  }
  // Without generation nothing of it is written, and the core dialects never read GLSL 1.20's planes.
  GlslOptions plain;
  plain.dialect = GlslDialect::Glsl120;
  plain.fixed_fragment = true;
  CHECK(generate_glsl(keys[3], plain).vertex.find("gl_ObjectPlane") == std::string::npos);
  GlslOptions core;
  core.texture0 = true;
  core.fixed_fragment_reads.texture_generation[0] = {TexGen::SphereMap, TexGen::SphereMap, TexGen::Off, TexGen::Off};
  CHECK(generate_glsl(keys[3], core).vertex.find("ffl_tc0") == std::string::npos);
  const std::string cmd = "cd '" + dir.string() + "' && glslangValidator" + files + " > compile.txt 2>&1 || { grep -B1 -A4 ERROR compile.txt | head -n 40; exit 1; }";
  CHECK(std::system(cmd.c_str()) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the fixed fragment stage's fog and alpha test, per fragment in GLSL 1.20, compile and come after the colour sum", "[glsl]") {
  REQUIRE(std::system("command -v glslangValidator >/dev/null 2>&1") == 0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ffl_glsl_fog_alpha_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  std::string files;
  int count = 0;
  const char* const kFactor[] = {"", "(gl_Fog.end - ffl_fog_c) * gl_Fog.scale", "exp(-gl_Fog.density * ffl_fog_c)",
                                 "exp(-(gl_Fog.density * ffl_fog_c) * (gl_Fog.density * ffl_fog_c))"};
  const char* const kTest[] = {"discard;", "gl_FragColor.a < 0.25", "gl_FragColor.a == 0.25", "gl_FragColor.a <= 0.25",
                               "gl_FragColor.a > 0.25", "gl_FragColor.a != 0.25", "gl_FragColor.a >= 0.25", ""};
  for (int fog = 0; fog < 4; ++fog) {
    for (int func = 0; func < 8; ++func) {
      GlslOptions o;
      o.dialect = GlslDialect::Glsl120;
      o.mode = LightingMode::PerFragment;
      o.fixed_fragment_stage = {static_cast<FogMode>(fog), static_cast<AlphaFunc>(func), 0.25f};
      const GlslProgram p = generate_glsl(keys[(fog * 8 + func) * 13 % keys.size()], o);
      INFO(p.fragment);
      const std::size_t sum = p.fragment.find("gl_FragColor = clamp(vec4(primary.rgb + secondary");
      REQUIRE(sum != std::string::npos);
      const std::size_t factor = fog ? p.fragment.find(kFactor[fog]) : std::string::npos;
      CHECK((factor != std::string::npos) == (fog != 0));
      if (fog) CHECK(factor > sum);
      const std::size_t test = *kTest[func] ? p.fragment.find(kTest[func]) : std::string::npos;
      CHECK((test != std::string::npos) == (func != 7));
      if (fog && func != 7) CHECK(test > factor);
      CHECK((p.fragment.find("discard") != std::string::npos) == (func != 7));
      const std::string name = std::to_string(count++);
      std::ofstream(dir / (name + ".vert")) << p.vertex;
      std::ofstream(dir / (name + ".frag")) << p.fragment;
      files += " " + name + ".vert " + name + ".frag";
    }
  }
  // The stage is ffl's only per fragment in GLSL 1.20: per vertex GL's fixed stage does it, and
  // the core dialects have no gl_Fog.
  GlslOptions vertex;
  vertex.dialect = GlslDialect::Glsl120;
  vertex.fixed_fragment_stage = {FogMode::Exp, AlphaFunc::Greater, 0.5f};
  CHECK(generate_glsl(keys[2], vertex).fragment.find("gl_Fog") == std::string::npos);
  GlslOptions core = vertex;
  core.dialect = GlslDialect::Glsl330;
  core.mode = LightingMode::PerFragment;
  CHECK(generate_glsl(keys[2], core).fragment.find("discard") == std::string::npos);
  const std::string cmd = "cd '" + dir.string() + "' && glslangValidator" + files + " > compile.txt 2>&1 || { grep -B1 -A4 ERROR compile.txt | head -n 40; exit 1; }";
  CHECK(std::system(cmd.c_str()) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("texture environments: each mode over each base format follows table 3.22, and compiles", "[glsl]") {
  REQUIRE(std::system("command -v glslangValidator >/dev/null 2>&1") == 0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ffl_glsl_env_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  std::string files;
  int count = 0;
  // What each (mode, base) must leave of the fragment's colour and alpha, by table 3.22.
  struct Expect {
    TextureEnv env;
    TextureBase base;
    const char* statement;
  };
  const Expect kExpect[] = {
      {TextureEnv::Modulate, TextureBase::Rgb, "primary *= ffl_texel0;"},
      {TextureEnv::Modulate, TextureBase::Alpha, "primary.a *= ffl_texel0.a;"},
      {TextureEnv::Replace, TextureBase::Rgba, "primary = ffl_texel0;"},
      {TextureEnv::Replace, TextureBase::Rgb, "primary.rgb = ffl_texel0.rgb;"},
      {TextureEnv::Replace, TextureBase::Luminance, "primary.rgb = ffl_texel0.rgb;"},
      {TextureEnv::Replace, TextureBase::Alpha, "primary.a = ffl_texel0.a;"},
      {TextureEnv::Replace, TextureBase::Intensity, "primary = ffl_texel0;"},
      {TextureEnv::Decal, TextureBase::Rgba, "primary.rgb = mix(primary.rgb, ffl_texel0.rgb, ffl_texel0.a);"},
      {TextureEnv::Add, TextureBase::Rgb, "primary.rgb = min(primary.rgb + ffl_texel0.rgb, 1.0);"},
      {TextureEnv::Add, TextureBase::Intensity, "primary = min(primary + ffl_texel0, 1.0);"},
  };
  for (const Expect& e : kExpect) {
    for (GlslDialect dialect : {GlslDialect::Glsl120, GlslDialect::Glsl330, GlslDialect::Es300}) {
      GlslOptions o;
      o.dialect = dialect;
      o.mode = count % 2 ? LightingMode::PerFragment : LightingMode::PerVertex;
      o.texture0 = true;
      o.texture0_env = e.env;
      o.texture0_base = e.base;
      const GlslProgram p = generate_glsl(keys[(count * 31) % keys.size()], o);
      INFO(p.fragment);
      const std::size_t at = p.fragment.find(e.statement);
      CHECK(at != std::string::npos);
      CHECK(at < p.fragment.find("primary.rgb + secondary"));  // before the colour sum
      const std::string name = std::to_string(count++);
      std::ofstream(dir / (name + ".vert")) << p.vertex;
      std::ofstream(dir / (name + ".frag")) << p.fragment;
      files += " " + name + ".vert " + name + ".frag";
    }
  }
  // Decal is undefined but for RGB and RGBA: the colour stays the lit one.
  GlslOptions decal;
  decal.texture0 = true;
  decal.texture0_env = TextureEnv::Decal;
  decal.texture0_base = TextureBase::Luminance;
  CHECK(generate_glsl(keys[4], decal).fragment.find("primary.rgb = mix") == std::string::npos);
  // The CPU path's pass-through takes the same statements.
  LitPassThroughOptions pt{GlslDialect::Glsl330, false, false, true, TextureEnv::Replace, TextureBase::Rgb};
  const GlslProgram p = lit_pass_through(pt);
  CHECK(p.fragment.find("p.rgb = t.rgb;") != std::string::npos);
  std::ofstream(dir / "pass.vert") << p.vertex;
  std::ofstream(dir / "pass.frag") << p.fragment;
  files += " pass.vert pass.frag";
  const std::string cmd = "cd '" + dir.string() + "' && glslangValidator" + files + " > compile.txt 2>&1 || { grep -B1 -A4 ERROR compile.txt | head -n 40; exit 1; }";
  CHECK(std::system(cmd.c_str()) == 0);
  std::filesystem::remove_all(dir);
}
