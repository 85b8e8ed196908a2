// GLSL stage: the programs that validation sweeps compile (glslangValidator in the tests, ANGLE
// in the browser), so that every compiler checks the same set.
#include "ffl/glsl.h"

namespace ffl {

std::vector<ShadingKey> glsl_sweep_keys() {
  std::vector<ShadingKey> keys;
  keys.push_back(ShadingKey{});  // lighting off
  for (int g = 0; g < 32; ++g) {
    ShadingKey k;
    k.lighting = true;
    k.two_side = g & 1;
    k.local_viewer = g & 2;
    k.separate_specular = g & 4;
    k.normalize = g & 8;
    k.rescale_normal = g & 16;
    if (k.normalize && k.rescale_normal) continue;  // make_key never sets both
    for (int l = 0; l < 64; ++l) {
      const LightKey light{3, bool(l & 1), bool(l & 2), bool(l & 4), bool(l & 8), bool(l & 16), bool(l & 32)};
      if (light.attenuated && !light.positional) continue;
      k.lights = {light};
      keys.push_back(k);
    }
  }
  const ColorMaterialKey modes[] = {{true, false, false, false}, {false, true, false, false}, {false, false, true, false},
                                    {false, false, false, true}, {false, true, true, false}};
  for (const ColorMaterialKey& m : modes) {
    for (int faces = 1; faces <= 3; faces += 2) {
      for (bool two_side : {false, true}) {
        ShadingKey k;
        k.lighting = true;
        k.two_side = two_side;
        if (faces & 1) k.color_material[0] = m;
        if ((faces & 2) && two_side) k.color_material[1] = m;
        k.lights.push_back({0, true, false, false, true, true, true});
        keys.push_back(k);
      }
    }
  }
  ShadingKey eight;
  eight.lighting = eight.two_side = eight.separate_specular = true;
  for (int i = 0; i < 8; ++i) eight.lights.push_back({std::uint8_t(i), true, true, true, true, true, true});
  keys.push_back(eight);
  // GL_FLAT: lighting off, and the eight-light key with both colours.
  ShadingKey flat_off;
  flat_off.flat = true;
  keys.push_back(flat_off);
  eight.flat = true;
  keys.push_back(eight);
  return keys;
}

std::vector<GlslProgram> glsl_sweep_programs(GlslDialect dialect, LightingMode mode) {
  const std::vector<ShadingKey> keys = glsl_sweep_keys();
  std::vector<GlslProgram> programs;
  for (const ShadingKey& k : keys) programs.push_back(generate_glsl(k, {.dialect = dialect, .mode = mode, .uber = false, .max_lights = 8}));
  for (int lights : {1, 8}) programs.push_back(generate_glsl(ShadingKey{}, {.dialect = dialect, .mode = mode, .uber = true, .max_lights = lights}));
  for (size_t k = keys.size() - kSweepVertexMaterialKeys; k < keys.size(); ++k)
    programs.push_back(generate_glsl(keys[k], {.dialect = dialect, .mode = mode, .max_lights = 8, .vertex_materials = true}));
  programs.push_back(generate_glsl(ShadingKey{}, {.dialect = dialect, .mode = mode, .uber = true, .max_lights = 8, .vertex_materials = true}));
  return programs;
}

}  // namespace ffl
