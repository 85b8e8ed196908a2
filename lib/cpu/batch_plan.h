// CPU stage (internal): what BatchLighter::prepare decides, in double, for the kernels to read.
// Everything here is derived from the state once; nothing is re-derived per vertex.
#pragma once

#include <cstddef>
#include <vector>

#include "ffl/batch.h"
#include "ffl/key.h"

namespace ffl {

struct PlannedLight {
  int kernel = 0;            // index into the per-ISA light-kernel table (see batch_kernel-inl.h)
  double position[3] = {};   // positional: P/w in eye space; directional: unit VP
  double half[3] = {};       // directional with an infinite viewer: unit(VP + (0,0,1))
  double spot_direction[3] = {};  // unit
  double cos_cutoff = -2, spot_exponent = 0;
  double k[3] = {1, 0, 0};
  // Per face: light x material products, or the light's colour alone where colour material
  // tracks that parameter (the kernel multiplies by the vertex colour).
  double ambient[2][3] = {}, diffuse[2][3] = {}, specular[2][3] = {};
};

struct BatchPlanData;
using BlockFunction = void (*)(const BatchPlanData&, const BatchInput&, std::size_t first, std::size_t count,
                               const BatchOutput&);

struct BatchPlanData {
  Tier tier = Tier::Exact;
  Isa isa = Isa::Baseline;
  ShadingKey key;
  bool lighting = false;
  int faces = 1;
  double modelview[16] = {};       // column-major
  bool affine = true;              // bottom row (0,0,0,1): eye w equals object w
  double normal_matrix[9] = {};    // column-major: n_eye = N * n
  double normal_scale = 1;         // GL_RESCALE_NORMAL's factor (1 when off)
  bool normalize = false;
  bool local_viewer = false;
  bool separate_specular = false;
  ColorMaterialKey color_material[2];
  double emission[2][3] = {};      // e_cm (the light's colour where tracked: unused)
  double ambient_material[2][3] = {};
  double scene_ambient[3] = {};    // a_cs
  double alpha[2] = {1, 1};        // d_cm's alpha
  double shininess[2] = {};
  std::vector<PlannedLight> lights;
  BlockFunction block = nullptr;
};

// Number of vertices a block function handles at most in one call.
inline constexpr std::size_t kBlockSize = 256;

// The per-ISA entry points; each returns the block function for a tier (or the pass-through
// when lighting is off).
BlockFunction block_function_baseline(Tier tier, bool lighting);
BlockFunction block_function_avx2(Tier tier, bool lighting);
BlockFunction block_function_avx512(Tier tier, bool lighting);

// The light-kernel index for a light's key bits (what the kernel specialises on).
int light_kernel_index(bool positional, bool spot, bool specular, bool local_viewer, bool two_side);

}  // namespace ffl
