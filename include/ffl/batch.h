// CPU stage: batch lighting of N vertices that share one LightingState and modelview. The
// state is planned once (prepare), which picks per-light kernels from the ShadingKey and the
// instruction set; run() then streams vertices through them, in blocks, optionally on threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/key.h"
#include "ffl/state.h"

namespace ffl {

// Precision tiers and their accuracy contracts, as absolute error per channel of the clamped
// colours against light_vertex<long double>, for unit-length eye normals (GL_NORMALIZE, or unit
// normals under a rotation-only modelview) and shininess/spot exponent up to 128. Two clauses
// hold for every tier (docs/STABILITY.md): within the tier's rounding of the spot cone's surface
// or of n.VP = 0, the value may be either side's; and an exponent e < 1 on a base x near 0 adds
// e x^(e-1) times the tier's rounding of x, since pow is that ill-conditioned there. Pinned by
// the [batch] and [stability] tests and measured by `ffl bench`.
enum class Tier {
  // Reference-grade: double arithmetic throughout, std::pow/std::sqrt. Max error 1e-7, which is
  // the rounding of the float outputs (half an ulp, <= 3e-8 below 1).
  Double,
  // float arithmetic, correctly rounded sqrt and division (in the block kernels, a positional
  // light's 1/d and attenuation share one, two roundings more each); whole exponents (in
  // [0, 128]) by repeated squaring (at most e - 1 roundings relative), others by a polynomial
  // pow accurate to ~2 ulp in log2 and exp2. Where h is per vertex (positional light or local
  // viewer), an even whole shininess 2m raises (n.h)^2 / h.h to m: one division instead of a
  // square root and a division, and fewer roundings (at 128: 1.2e-5 against 1.9e-5 measured).
  // The error is dominated by float rounding of n.h (or of the spot cosine), which pow
  // multiplies by the exponent: up to 4 ulps of 1 (2.4e-7) after the normal's transform, the
  // normalisations and the dot product (the AVX builds fuse multiply-adds, the baseline x86-64
  // build cannot, and carries more: 3.2 ulps measured):
  //   max error <= 2e-6 + 2.4e-7 * max(shininess, spot exponent).  (3.3e-5 at 128)
  Exact,
  // The exact tier with a low-degree polynomial pow for exponents that are not whole numbers
  // (whole ones are squared as in exact), a cone test widened by 2^-16, and on AVX-512 the
  // hardware's 14-bit reciprocal and reciprocal-square-root estimates, each refined by one
  // Newton step, for a positional light's VP and attenuation and for n.unit(h) (or, for the
  // squared base, 1/h.h). Max error 0.5/255 (1.96e-3).
  Fast,
};

const char* tier_name(Tier tier);

// Instruction sets the kernels are compiled for; run() uses the best the CPU has unless told.
enum class Isa { Baseline, Avx2, Avx512 };
const char* isa_name(Isa isa);
bool isa_supported(Isa isa);
Isa best_isa();

// One vertex attribute component: element i is data[i * stride]. SoA arrays have stride 1;
// interleaved (AoS) data points each component at its offset with the vertex size as stride.
struct Strided {
  const float* data = nullptr;
  std::ptrdiff_t stride = 1;
  float operator[](std::size_t i) const { return data[static_cast<std::ptrdiff_t>(i) * stride]; }
};

struct BatchInput {
  std::size_t count = 0;
  Strided position[4];  // x, y, z, w (w may be null: 1)
  Strided normal[3];
  Strided color[4];     // optional (null: the current colour below); used by GL_COLOR_MATERIAL
  glm::vec4 current_color{1.0f};

  // Interleaved positions (3 or 4 floats each), normals (3 floats), optional RGBA colours.
  static BatchInput aos(std::size_t count, const float* positions, int position_components, const float* normals,
                        const float* colors = nullptr);
  // Separate arrays per component.
  static BatchInput soa(std::size_t count, const float* x, const float* y, const float* z, const float* nx,
                        const float* ny, const float* nz, const float* r = nullptr, const float* g = nullptr,
                        const float* b = nullptr, const float* a = nullptr);
};

// Any pointer may be null to skip that output. Float outputs are RGBA (4 floats per vertex;
// secondary alpha is written as 0, as GL stores it); 8-bit outputs are RGBA8 rounded to nearest.
struct BatchOutput {
  float* front_primary = nullptr;
  float* back_primary = nullptr;
  float* front_secondary = nullptr;
  float* back_secondary = nullptr;
  std::uint8_t* front_primary_rgba8 = nullptr;
  std::uint8_t* back_primary_rgba8 = nullptr;
  std::uint8_t* front_secondary_rgba8 = nullptr;
  std::uint8_t* back_secondary_rgba8 = nullptr;
};

struct BatchPlanData;  // lib/cpu/batch_plan.h

class BatchLighter {
 public:
  BatchLighter();
  ~BatchLighter();
  BatchLighter(BatchLighter&&) noexcept;
  BatchLighter& operator=(BatchLighter&&) noexcept;

  // Plans the state once: the kernels, the constants, the instruction set. Call again after any
  // state change; run() never re-examines the state. The lighter keeps the plans of the last
  // kCachedPlans keys: a change that keeps the key (a material's colour, a light's position),
  // or returns to a key seen before, re-derives that plan's values in place and allocates
  // nothing.
  void prepare(const LightingState& state, const glm::mat4& modelview, Tier tier, Isa isa = best_isa());
  static constexpr std::size_t kCachedPlans = 64;

  // Lights input.count vertices. Blocks are split between `threads` workers at fixed block
  // boundaries, so the results do not depend on the thread count. On x86 the kernels run with
  // subnormal results flushed to zero (MXCSR.FTZ, the caller's mode restored on return): Intel
  // cores slow down for every subnormal result, and the effect is below 2^-126 per operation.
  // The vertices relit by the scalar reference keep gradual underflow.
  void run(const BatchInput& input, const BatchOutput& output, int threads = 1) const;

  Tier tier() const;
  Isa isa() const;
  // The kernels chosen, for logs and bench output ("dir1: light0 directional+half-vector").
  std::string describe() const;

 private:
  std::vector<std::unique_ptr<BatchPlanData>> plans_;  // by key, tier and ISA; most recently used last
  BatchPlanData* plan_ = nullptr;                      // the current one: plans_.back()
  ShadingKey key_;                                     // prepare()'s, kept for its storage
};

}  // namespace ffl
