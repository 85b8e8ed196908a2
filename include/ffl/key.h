// Key stage: the decisions derived from a LightingState that generated code or a batch kernel
// branches on. Values (colours, positions, exponents) are not in the key; they are uniforms or
// kernel constants. Two states with equal keys run the same code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ffl/state.h"

namespace ffl {

// Bits of one enabled light, what they map to in Mesa's ffvertex_prog state_key.unit[i], and
// the code the GLSL generator (lib/glsl/generator.cpp) leaves out when the bit is false. The
// batch kernels (lib/cpu/batch_plan.h) skip the same work.
//
// | bit          | meaning                                         | Mesa state_key           | GLSL when false                          |
// |--------------|-------------------------------------------------|--------------------------|------------------------------------------|
// | positional   | w != 0: VP from the vertex, distance available  | !light_eyepos3_is_zero   | VP and, with an infinite viewer, h are   |
// |              |                                                 |                          | uniforms (unit direction, half vector)   |
// | spot         | cutoff != 180: spot factor computed             | !light_spotcutoff_is_180 | no spot code, no spot uniforms           |
// | attenuated   | positional and (k0,k1,k2) != (1,0,0)            | light_attenuated         | no distance or attenuation code          |
// | ambient      | a_cl * a_cm can be non-zero on a lit face       | (none)                   | no ambient term                          |
// | diffuse      | d_cl * d_cm can be non-zero on a lit face       | (none)                   | no diffuse term                          |
// | specular     | s_cl * s_cm can be non-zero on a lit face       | (none)                   | no half vector, pow or specular uniforms |
//
// ShadingKey's own bits: lighting (off: the colour passes through, no normal attribute),
// two_side (off: no back-face function, back = front), local_viewer (off: eye direction is
// (0,0,1)), separate_specular (off: no secondary varyings), normalize / rescale_normal (off: no
// code), and color_material per face (off: no colour attribute; the light x material products
// are uniforms, where on the tracked term multiplies the vertex colour in the shader).
// flat (glShadeModel(GL_FLAT), kept with lighting off too): the colour varyings, and per
// fragment the normal and colour, take the provoking vertex's value (GLSL `flat`).
// A light that is not enabled emits nothing at all.
//
struct LightKey {
  std::uint8_t index = 0;  // GL_LIGHT0 + index
  bool positional = false;
  bool spot = false;
  bool attenuated = false;
  bool ambient = false;
  bool diffuse = false;
  bool specular = false;

  bool operator==(const LightKey&) const = default;
};

// Which material parameters follow the current colour, per face (Mesa: light_color_material_mask).
struct ColorMaterialKey {
  bool emission = false, ambient = false, diffuse = false, specular = false;
  bool any() const { return emission || ambient || diffuse || specular; }
  bool operator==(const ColorMaterialKey&) const = default;
};

struct ShadingKey {
  bool lighting = false;           // Mesa: light_global_enabled
  bool two_side = false;           // light_twoside
  bool local_viewer = false;       // light_local_viewer
  bool separate_specular = false;  // separate_specular
  bool normalize = false;          // normalize
  bool rescale_normal = false;     // rescale_normals (only when normalize is off)
  bool flat = false;               // Mesa: the rasteriser's flatshade, not a vertex-program bit
  ColorMaterialKey color_material[2];  // front, back
  std::vector<LightKey> lights;        // enabled lights only, in index order

  bool any_specular() const;
  bool operator==(const ShadingKey&) const = default;
  // The key packed into words, for hashing and caches (never raw struct bytes).
  std::vector<std::uint64_t> words() const;
};

ShadingKey make_key(const LightingState& state);
// The same into `key`, reusing its storage (BatchLighter::prepare makes one per state change).
void make_key(const LightingState& state, ShadingKey& key);
std::string to_string(const ShadingKey& key);

struct ShadingKeyHash {
  size_t operator()(const ShadingKey& key) const;
};

}  // namespace ffl
