// GLSL stage: vertex and fragment shaders generated from a ShadingKey, and the uniform values
// computed from a LightingState. The core library emits text and numbers only; uploading goes
// through a table of GL entry points that the caller supplies, so nothing here links GL.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/key.h"
#include "ffl/state.h"

namespace ffl {

enum class GlslDialect { Glsl120, Glsl330, Es300 };
enum class LightingMode { PerVertex, PerFragment };

const char* dialect_name(GlslDialect dialect);  // "120", "330", "es300"
const char* mode_name(LightingMode mode);       // "per-vertex", "per-fragment"

// Per-fragment debug passes: the fragment shader writes one of its lighting inputs instead of
// the colour, so that tests can evaluate the CPU reference on exactly what it lit.
enum class DebugOutput {
  None,
  EyePosition,  // (V, 1)
  EyeNormal,    // (renormalised n, 1 front-facing or 0.5 back-facing)
  Color,        // the interpolated vertex colour
};

// Texture coordinate generation for one coordinate of one unit (glTexGen, GL 2.1 section
// 2.11.4): what GL's fixed vertex stage puts in its place before the texture matrix.
enum class TexGen : std::uint8_t { Off, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };
using UnitTexGen = std::array<TexGen, 4>;  // s, t, r, q
// GL_FOG_MODE (Off: GL_FOG disabled) and GL_ALPHA_TEST_FUNC (Always: the test disabled), in GL's
// order (GL_NEVER + n).
enum class FogMode : std::uint8_t { Off, Linear, Exp, Exp2 };
// Texture unit 0's environment where ffl's fragment shader textures (GlslOptions::texture0), and
// the base internal format of its texture, which GL 2.1's table 3.22 takes the result by.
enum class TextureEnv : std::uint8_t { Modulate, Replace, Decal, Add };
enum class TextureBase : std::uint8_t { Rgba, Rgb, Alpha, Luminance, LuminanceAlpha, Intensity };
enum class AlphaFunc : std::uint8_t { Never, Less, Equal, Lequal, Greater, Notequal, Gequal, Always };

struct GlslOptions {
  GlslDialect dialect = GlslDialect::Glsl330;
  LightingMode mode = LightingMode::PerVertex;
  DebugOutput debug = DebugOutput::None;  // per-fragment only
  // One program for every key: each decision of the key becomes a uniform flag and lights are
  // looped over up to max_lights. Slower per vertex, never recompiled.
  bool uber = false;
  int max_lights = kDefaultMaxLights;  // uber mode only
  // Each face's material is a vertex attribute (GlslAttributes::kMaterial) instead of uniforms:
  // for glMaterial between glBegin and glEnd, which gives one primitive's vertices different
  // materials. Per fragment the materials are then interpolated, as the colour is that colour
  // material tracks (and under GL_FLAT taken from the provoking vertex).
  bool vertex_materials = false;
  // GLSL 1.20 per vertex, for a compatibility context that keeps GL's fixed fragment stage: the
  // program is a vertex shader alone (its fragment source is empty) that writes GL's built-in
  // outputs, the front and back colours and secondary colours, texture coordinates 0..3
  // through the texture matrices, the fog coordinate and the clip vertex, so that texturing,
  // fog, colour sum and user clip planes work unchanged.
  bool fixed_fragment = false;
  // With fixed_fragment: the built-in outputs the fixed fragment stage will read. One it does
  // not read is left unwritten, as GL allows, because a rasteriser pays for every output of
  // every vertex (the eye position too is then only formed where fog or a clip plane needs it).
  // By default all are written.
  struct FixedFragmentReads {
    bool back_colors = true;           // GL_VERTEX_PROGRAM_TWO_SIDE is on
    bool secondary_colors = true;      // GL_COLOR_SUM is on
    std::uint8_t texture_units = 0xF;  // bit u: unit u textures, and reads gl_TexCoord[u] (0..3)
    bool fog = true;                   // GL_FOG: gl_FogFragCoord
    bool clip_vertex = true;           // a user clip plane: gl_ClipVertex
    // Each unit's coordinate generation, which a vertex shader replaces, so the program does it
    // from GLSL 1.20's built-in planes (gl_ObjectPlaneS, gl_EyePlaneS, ...). Also read per
    // fragment in GLSL 1.20 for unit 0's coordinate where texture0 is set.
    std::array<UnitTexGen, 4> texture_generation{};
    friend bool operator==(const FixedFragmentReads&, const FixedFragmentReads&) = default;
  } fixed_fragment_reads{};
  // GLSL 1.20 per fragment, for a compatibility context whose fixed fragment stage ffl's fragment
  // shader replaces: the steps of that stage after the colour sum that the program then takes
  // on, fog (GL 2.1 section 3.10, the coordinate the eye distance |z_e|, the parameters GLSL's
  // gl_Fog) and the alpha test (section 4.1.4, the reference a constant of the program).
  struct FixedFragmentStage {
    FogMode fog = FogMode::Off;
    AlphaFunc alpha_func = AlphaFunc::Always;
    float alpha_ref = 0.0f;  // clamped to [0, 1], as GL stores it
    friend bool operator==(const FixedFragmentStage&, const FixedFragmentStage&) = default;
  } fixed_fragment_stage{};
  // Texture unit 0 in GL_MODULATE, the first of GL's texture environments: the program reads
  // vec4 ffl_texcoord0 (GlslAttributes::kTexCoord0), takes it through ffl_texture_matrix0, and
  // multiplies the primary colour by sampler2D ffl_texture0 (unit 0 unless set otherwise) at the
  // projected coordinate, before the colour sum. With fixed_fragment only gl_TexCoord[0] comes
  // from ffl_texcoord0 (through gl_TextureMatrix[0]); GL's fixed fragment stage textures.
  bool texture0 = false;
  // With texture0 and ffl's own fragment stage: GL_TEXTURE_ENV_MODE in place of GL_MODULATE, by
  // table 3.22 for the texture's base format.
  TextureEnv texture0_env = TextureEnv::Modulate;
  TextureBase texture0_base = TextureBase::Rgba;
};

// Attribute locations every generated program uses (bind them before linking in GLSL 1.20).
struct GlslAttributes {
  static constexpr int kPosition = 0;  // vec4 ffl_position, object space
  static constexpr int kNormal = 1;    // vec3 ffl_normal, object space
  static constexpr int kColor = 2;     // vec4 ffl_color, the current colour (colour material)
  // GlslOptions::vertex_materials: vec4s ffl_material_{emission,ambient,diffuse,specular}_front
  // at kMaterial..kMaterial + 3, the same _back at kMaterial + 4.., and vec2
  // ffl_material_shininess (front, back) at kMaterialShininess.
  static constexpr int kMaterial = 3;
  static constexpr int kMaterialShininess = 11;
  static constexpr int kMaterialFloats = 2 * 4 * 4 + 2;  // per vertex, as append_vertex_materials packs them
  static constexpr int kTexCoord0 = 12;  // vec4 ffl_texcoord0 (GlslOptions::texture0)
};
struct GlslAttributeName {
  int location;
  const char* name;
};
// Every attribute a generated program may declare, by location: for glBindAttribLocation before
// linking GLSL 1.20, which has no layout qualifiers.
const std::vector<GlslAttributeName>& glsl_attribute_names();
// One vertex's materials for GlslOptions::vertex_materials programs: each face's emission,
// ambient, diffuse and specular (front first), then both shininesses; kMaterialFloats floats.
void append_vertex_materials(const LightingState& state, std::vector<float>& out);
// Points the material attributes into the bound array buffer, packed as above from offset 0;
// `vertex_attrib_pointer` is GL's glVertexAttribPointer.
void set_material_attributes(void (*vertex_attrib_pointer)(unsigned, int, unsigned, unsigned char, int, const void*));

// One uniform (or uniform array) a program declares, and where its value comes from in
// GlslUniforms. The generator declares exactly these; upload_uniforms walks them.
enum class UniformType { Int, Float, Vec3, Vec4, Mat3, Mat4 };
enum class UniformField {
  Modelview, ModelviewProjection, NormalMatrix, RescaleLength, LightModelAmbient,
  // per face: arrays indexed 0 front, 1 back
  SceneColor, Emission, Ambient, Diffuse, Specular, Shininess, Alpha,
  TracksEmission, TracksAmbient, TracksDiffuse, TracksSpecular,
  // per light: arrays indexed by the key's light order (uber: the enabled lights, in GL's order)
  LightPosition, LightDirection, LightHalfVector, LightSpotDirection, LightSpotExponent, LightSpotCosCutoff,
  LightAttenuation, LightAmbient, LightDiffuse, LightSpecular,
  LightAmbientProduct, LightDiffuseProduct, LightSpecularProduct,  // per light and face
  LightEnabled, LightPositional, LightSpot, LightAttenuated,
  // uber-mode switches
  Lighting, TwoSide, LocalViewer, SeparateSpecular, Normalize, Rescale,
  TextureMatrix0,  // GlslOptions::texture0
};
struct UniformSlot {
  std::string name;
  UniformType type;
  UniformField field;
  int count = 0;  // array length; 0 for a plain uniform
  int face = 0;   // light-and-face fields: which face
};

struct GlslProgram {
  std::string vertex, fragment;
  std::vector<UniformSlot> uniforms;
};

GlslProgram generate_glsl(const ShadingKey& key, const GlslOptions& options = {});

// A program that draws colours lit already (ffl's CPU path on a GPU): attributes, at the
// locations of their order in kLitPassThroughAttributes, the object position, the front and
// back colours and secondary colours, and texture unit 0's coordinates; uniform
// ffl_modelview_projection. `flat`: GLSL 3.30 and ES take the colours from the provoking vertex
// (GLSL 1.20 has no `flat`: its caller sets glShadeModel). `fixed_fragment` (GLSL 1.20): a
// vertex stage alone, for GL's fixed fragment stage, as GlslOptions::fixed_fragment writes it
// (with ffl_modelview for the eye position). `texture0`: GL_MODULATE with unit 0, as
// GlslOptions::texture0 (ffl_texture_matrix0, ffl_texture0).
struct LitPassThroughOptions {
  GlslDialect dialect = GlslDialect::Glsl330;
  bool flat = false;
  bool fixed_fragment = false;
  bool texture0 = false;
  TextureEnv texture0_env = TextureEnv::Modulate;  // with texture0, as GlslOptions's
  TextureBase texture0_base = TextureBase::Rgba;
  // With fixed_fragment: each unit's coordinate generation, done in the vertex shader; sphere,
  // reflection and normal maps read the eye normal from attribute 6 (vec3 ffl_eye_normal).
  std::array<UnitTexGen, 4> texture_generation{};
};
extern const char* const kLitPassThroughAttributes[7];
GlslProgram lit_pass_through(const LitPassThroughOptions& options);

// Values the programs read, computed from the state the way Mesa's fixed-function programs
// precompute them: products of light and material colours where colour material does not
// replace the material term (one float multiply either way, so the result is the same), unit
// light directions and infinite-viewer half vectors for directional lights.
struct GlslLightUniforms {
  glm::vec4 position{0};       // eye space; positional lights' divided by w (w = 1), w = 0 for directional
  glm::vec3 direction{0};      // unit(position.xyz) for directional lights
  glm::vec3 half_vector{0};    // unit(direction + (0,0,1)), directional + infinite viewer
  glm::vec3 spot_direction{0}; // unit
  float spot_exponent = 0, spot_cos_cutoff = -1;
  glm::vec3 attenuation{1, 0, 0};  // k0, k1, k2
  glm::vec3 ambient{0}, diffuse{0}, specular{0};  // light colours (colour material multiplies them)
  glm::vec3 ambient_product[2]{}, diffuse_product[2]{}, specular_product[2]{};  // per face
  // Uber mode flags (1 or 0).
  int enabled = 0, positional = 0, spot = 0, attenuated = 0;
  friend bool operator==(const GlslLightUniforms&, const GlslLightUniforms&) = default;
};

struct GlslFaceUniforms {
  glm::vec3 scene_color{0};  // e_cm + a_cm * a_cs where colour material replaces neither
  glm::vec4 emission{0}, ambient{0}, diffuse{0}, specular{0};
  float shininess = 0;
  float alpha = 1;           // d_cm.a
  int tracks_emission = 0, tracks_ambient = 0, tracks_diffuse = 0, tracks_specular = 0;  // colour material
  friend bool operator==(const GlslFaceUniforms&, const GlslFaceUniforms&) = default;
};

struct GlslUniforms {
  glm::mat4 modelview{1};
  glm::mat4 modelview_projection{1};  // projection * modelview in float, as Mesa's fixed function forms it
  glm::mat3 normal_matrix{1};  // inverse transpose of the modelview's upper 3x3
  float rescale_length = 1;    // GL_RESCALE_NORMAL divides by this: 1/f of section 2.11.3
  glm::vec4 light_model_ambient{0};
  GlslFaceUniforms face[2];
  std::vector<GlslLightUniforms> lights;  // the key's lights in order (uber: the enabled ones)
  // Uber mode flags.
  int lighting = 0, two_side = 0, local_viewer = 0, separate_specular = 0, normalize = 0, rescale = 0;
  glm::mat4 texture_matrix0{1};  // GlslOptions::texture0: texture unit 0's matrix (not lighting state)
  friend bool operator==(const GlslUniforms&, const GlslUniforms&) = default;
};

// `key` is make_key(state), the key the program was generated from: the uniforms follow its
// light order and switches.
GlslUniforms make_uniforms(const LightingState& state, const ShadingKey& key, const glm::mat4& modelview,
                           const glm::mat4& projection, const GlslOptions& options = {});

// The few GL entry points upload_uniforms needs, with GL's signatures (GLuint/GLint as unsigned
// and int). Fill it from the caller's loader (eglGetProcAddress, SDL, a static GL).
struct GlUniformFunctions {
  int (*GetUniformLocation)(unsigned program, const char* name) = nullptr;
  void (*Uniform1iv)(int location, int count, const int* v) = nullptr;
  void (*Uniform1fv)(int location, int count, const float* v) = nullptr;
  void (*Uniform3fv)(int location, int count, const float* v) = nullptr;
  void (*Uniform4fv)(int location, int count, const float* v) = nullptr;
  void (*UniformMatrix3fv)(int location, int count, unsigned char transpose, const float* v) = nullptr;
  void (*UniformMatrix4fv)(int location, int count, unsigned char transpose, const float* v) = nullptr;
};

// What one program object holds, for uploads that send only what changed: its uniforms'
// locations, found at the first upload, and the values each was last given.
struct UploadedUniforms {
  std::vector<int> locations;  // one per GlslProgram::uniforms slot; -1: removed by the linker
  std::vector<std::vector<float>> floats;
  std::vector<std::vector<int>> ints;
};

// Sets every uniform that `generated` declares in `program` (GL's program object linked from
// generated's sources). Uniforms the linker removed are skipped. The program must be current.
// With `held` (kept by the caller for this program object, empty at first), the locations are
// looked up once and a uniform is sent only when its value differs from the last one sent.
void upload_uniforms(const GlUniformFunctions& gl, unsigned program, const GlslProgram& generated,
                     const GlslUniforms& uniforms, UploadedUniforms* held = nullptr);

// The keys that ffl's shader validation sweeps compile (glslangValidator in the tests, ANGLE in
// the browser): lighting off; with lighting on, every global decision (two_side, local_viewer,
// separate_specular, normalize, rescale when not normalize: 24) with every valid single light
// (positional, spot, attenuated only when positional, ambient, diffuse, specular: 48); colour
// material in each of GL's five modes per face (20); eight lights; GL_FLAT with lighting off and
// on. 1,176 keys; the last kSweepVertexMaterialKeys are compiled with vertex materials too.
std::vector<ShadingKey> glsl_sweep_keys();
inline constexpr std::size_t kSweepVertexMaterialKeys = 20 + 1 + 2;
// The sweep's programs in one dialect and mode: each key's, the uber programs for 1 and 8 lights,
// the last keys again with vertex materials, and the 8-light uber program with them.
std::vector<GlslProgram> glsl_sweep_programs(GlslDialect dialect, LightingMode mode);

// A small cache of generated programs by (key, options), for callers that compile lazily.
class GlslCache {
 public:
  const GlslProgram& get(const ShadingKey& key, const GlslOptions& options);
  std::size_t size() const { return entries_.size(); }

 private:
  std::map<std::vector<std::uint64_t>, GlslProgram> entries_;  // key words + options word
};

}  // namespace ffl
