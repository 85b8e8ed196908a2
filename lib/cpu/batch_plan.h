// CPU stage (internal): what BatchLighter::prepare decides, in double, for the kernels to read.
// Everything here is derived from the state once; nothing is re-derived per vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "ffl/batch.h"
#include "ffl/state.h"
#include "ffl/key.h"

namespace ffl {

// One light's three colour terms for one face in the kernels' precision T, each a constant
// times a per-vertex factor k * colour + (1 - k): k = 1 where colour material tracks that
// parameter (the factor is exactly the colour), k = 0 where it does not (exactly 1, for finite
// colours). Scalars only, and no select: either would stop the vertex loop from vectorising.
// Planned once (make_terms), where building them per block cost full8 2-3% of its time.
template <class T>
struct Terms {
  T a[3] = {}, d[3] = {}, s[3] = {};
  T ka = 0, kd = 0, ks = 0;
  // Colour material's terms as one multiply-add per vertex, term = by_colour * colour + alone:
  // by_colour = term * k and alone = term * (1 - k) are exact (k is 0 or 1), so the sum has the
  // bits of term * (k * colour + (1 - k)) but for the sign of a zero, in one operation for two.
  T a_by_colour[3] = {}, a_alone[3] = {}, d_by_colour[3] = {}, d_alone[3] = {}, s_by_colour[3] = {},
    s_alone[3] = {};
};

template <class T>
Terms<T> make_terms(const double (&ambient)[3], const double (&diffuse)[3], const double (&specular)[3],
                    const ColorMaterialKey& cm) {
  Terms<T> t;
  t.ka = cm.ambient ? T(1) : T(0);
  t.kd = cm.diffuse ? T(1) : T(0);
  t.ks = cm.specular ? T(1) : T(0);
  for (int c = 0; c < 3; ++c) {
    t.a[c] = T(ambient[c]);
    t.d[c] = T(diffuse[c]);
    t.s[c] = T(specular[c]);
    t.a_by_colour[c] = t.a[c] * t.ka;
    t.a_alone[c] = t.a[c] * (T(1) - t.ka);
    t.d_by_colour[c] = t.d[c] * t.kd;
    t.d_alone[c] = t.d[c] * (T(1) - t.kd);
    t.s_by_colour[c] = t.s[c] * t.ks;
    t.s_alone[c] = t.s[c] * (T(1) - t.ks);
  }
  return t;
}

struct PlannedLight {
  int kernel = 0;            // index into the per-ISA light-kernel table (see batch_kernel-inl.h)
  double position[3] = {};   // positional: P/w in eye space; directional: unit VP
  double half[3] = {};       // directional with an infinite viewer: unit(VP + (0,0,1))
  double spot_direction[3] = {};  // unit
  double cos_cutoff = -2, spot_exponent = 0;
  int spot_whole = 0;        // spot_exponent if it is a whole number in [0, 128], else -1 (whole_exponent)
  double k[3] = {1, 0, 0};
  bool zero_k0 = false;      // positional with k0 = 0: att = 1/0 where the vertex is at the light
  // Float tiers, positional and attenuated(): a power of two s for which s * d * (k0 + k1 d +
  // k2 d^2) is a normal float at every distance d the kernels meet, so that one division gives
  // both 1/d and the attenuation (shared_division_scale); 0 where no s does, and elsewhere.
  double division_scale = 0;
  // Per face: light x material products, or the light's colour alone where colour material
  // tracks that parameter (the kernel multiplies by the vertex colour, or run_block and the
  // single-light pass do after the sum: colour_after_sums).
  double ambient[2][3] = {}, diffuse[2][3] = {}, specular[2][3] = {};
  // The same per face as the float and double kernels read them.
  Terms<float> terms_float[2];
  Terms<double> terms_double[2];
  template <class T>
  const Terms<T>& terms(int face) const {
    if constexpr (std::is_same_v<T, float>) return terms_float[face];
    else return terms_double[face];
  }
};

// Whether a positional light's attenuation depends on the distance. GL's default (1, 0, 0) does
// not, and neither does any k0 alone: att = 1/k0 everywhere, one division per light rather than
// one per vertex ("no work for zero terms").
inline bool attenuated(const PlannedLight& l) { return l.k[1] != 0 || l.k[2] != 0; }

struct BatchPlanData;
using BlockFunction = void (*)(const BatchPlanData&, const BatchInput&, std::size_t first, std::size_t count,
                               const BatchOutput&);
// The single-light pass for these buffers, or null where their layout needs the block kernels.
using OneLightChooser = BlockFunction (*)(const BatchPlanData&, const BatchInput&, const BatchOutput&);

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
  // Colour material where, on each face, the tracked parameters make up whole sums (ambient and
  // diffuse together, or specular): the light kernels then take those sums without the vertex
  // colour (the light's colour alone) and run_block multiplies each by the colour once, after
  // the lights, in place of once per light (full8's sums: 29 operations a light, now 20).
  // Only where every such sum provably stays finite (colour_after_sums_fits), so that a zero
  // colour still gives 0 rather than 0 * inf.
  bool colour_after_sums = false;
  double emission[2][3] = {};      // e_cm (the light's colour where tracked: unused)
  double ambient_material[2][3] = {};
  double scene_ambient[3] = {};    // a_cs
  double alpha[2] = {1, 1};        // d_cm's alpha
  double shininess[2] = {};
  int front_shininess_whole = 0;  // as spot_whole (a two-sided state with another back shininess: pow)
  std::vector<PlannedLight> lights;
  BlockFunction block = nullptr;
  // One light, directional or positional without a spot, one face, no colour material (or
  // ambient and diffuse tracked, colour_after_sums), no k0 = 0, and a tier with a single-light
  // pass (one_light_for, null for double): the pass can light it (one_light_block), and run()
  // asks one_light_for once per call whether the buffers' layout allows it.
  bool one_light = false;
  OneLightChooser one_light_for = nullptr;
  // Vertices whose eye-space position or normal leaves [kSafeMin, kSafeMax] (the sum of its
  // absolute components; or is not finite, or has w = 0) are relit by the scalar reference in
  // the tier's precision: there the kernels' squared lengths would overflow or underflow.
  // reference_only sends every vertex there, for states the kernels cannot light at all (a
  // light beyond that range, all-zero attenuation).
  LightingState state{0};  // no lights until planned, so that a fresh plan allocates nothing
  glm::mat4 modelview_f{1.0f};
  bool derived = false;     // state and modelview_f are what the values were derived from
  bool reference_only = false;
};

// An 8-bit colour channel from a clamped float, rounded to nearest; NaN (from a NaN input) is 0.
inline std::uint8_t unorm8(float x) { return static_cast<std::uint8_t>(x > 0.0f ? x * 255.0f + 0.5f : 0.0f); }

inline constexpr double kSafeMin = 0x1p-40, kSafeMax = 0x1p40;

// A whole exponent in [0, 128] (GL's range; scenes mostly use whole ones), which the kernels
// raise to by repeated squaring, or -1: the polynomial pow.
inline int whole_exponent(double e) { return e >= 0 && e <= 128 && e == static_cast<int>(e) ? static_cast<int>(e) : -1; }

// Relights vertex `v` with light_vertex<float> (double for Tier::Double) and overwrites its
// outputs: the batch tiers' answer outside the kernels' safe range.
void light_with_reference(const BatchPlanData& p, const BatchInput& in, std::size_t v, const BatchOutput& out);

// Number of vertices a block function handles at most in one call.
inline constexpr std::size_t kBlockSize = 256;
// Whether a batch's float colours go out by streaming stores (the kernels' stream_copy): where
// they are far larger than a core's L2, which they would only flush, and where each store would
// otherwise wait on reading its line. 2^18 vertices write 4 MB per output. (dir1 at 1M vertices
// on a Xeon: 150-220 Mvertices/s with plain stores, 240-510 streamed, in alternated runs.) A
// streamed store becomes visible to other threads after the sfence at the end of each worker's run.
inline bool streams_outputs(const BatchInput& in) { return in.count >= (std::size_t(1) << 18); }

// The per-ISA entry points: for a tier, the block function (the pass-through when lighting is
// off) and the single-light pass's chooser (null for the double tier).
struct IsaKernels {
  BlockFunction block = nullptr;
  OneLightChooser one_light = nullptr;
};
IsaKernels kernels_baseline(Tier tier, bool lighting);
IsaKernels kernels_avx2(Tier tier, bool lighting);
IsaKernels kernels_avx512(Tier tier, bool lighting);

// The light-kernel index for a light's key bits (what the kernel specialises on).
int light_kernel_index(bool positional, bool spot, bool specular, bool local_viewer, bool two_side,
                       bool color_material);

}  // namespace ffl
