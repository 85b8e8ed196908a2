// CPU stage (internal): branch-free log2, exp2 and pow that compilers vectorise, in two
// accuracies. Exact: log2 to ~1e-9 and exp2 to ~6e-9 relative (below float's rounding).
// Fast: log2 to ~2e-6 and exp2 to ~4e-5 relative.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace ffl::fast_math {

// log2(x) for finite x > 0: x = m * 2^e with m in [sqrt(1/2), sqrt(2)), then
// log2(m) = (2/ln 2) * atanh(t), t = (m - 1)/(m + 1), |t| <= 0.1716, as an odd series in t.
template <bool Exact>
inline float log2_positive(float x) {
  const std::int32_t bits = std::bit_cast<std::int32_t>(x);
  std::int32_t e = ((bits >> 23) & 0xff) - 127;
  float m = std::bit_cast<float>((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
  const bool high = m > 1.41421356f;
  m = high ? m * 0.5f : m;
  e += high ? 1 : 0;
  const float t = (m - 1.0f) / (m + 1.0f);
  const float t2 = t * t;
  float p;
  if constexpr (Exact)
    p = 2.88539008f + t2 * (0.961796694f + t2 * (0.577078016f + t2 * (0.412198583f + t2 * 0.320598898f)));
  else
    p = 2.88539008f + t2 * (0.961796694f + t2 * 0.577078016f);
  return static_cast<float>(e) + t * p;
}

// exp2(z), z clamped to [-126, 127]: 2^round(z) from the exponent bits times 2^f, |f| <= 1/2,
// by its Taylor series in f ln 2.
template <bool Exact>
inline float exp2_clamped(float z) {
  z = z < -126.0f ? -126.0f : (z > 127.0f ? 127.0f : z);
  const float r = (z + 12582912.0f) - 12582912.0f;  // round to nearest (|z| < 2^22)
  const float f = z - r;
  float p;
  if constexpr (Exact)
    p = 1.0f + f * (0.693147181f + f * (0.240226507f + f * (0.0555041087f + f * (0.00961812911f +
        f * (0.00133335581f + f * (0.000154035304f + f * 0.0000152527338f))))));
  else
    p = 1.0f + f * (0.693147181f + f * (0.240226507f + f * (0.0555041087f + f * 0.00961812911f)));
  const std::int32_t scale_bits = (static_cast<std::int32_t>(r) + 127) << 23;
  return p * std::bit_cast<float>(scale_bits);
}

// x^y for x >= 0 as the lighting equation uses it: 0^0 = 1, 0^y = 0 for y > 0.
template <bool Exact>
inline float pow_nonnegative(float x, float y) {
  const float safe = x > 0.0f ? x : 1.0f;
  const float r = exp2_clamped<Exact>(y * log2_positive<Exact>(safe));
  return x > 0.0f ? r : (y == 0.0f ? 1.0f : 0.0f);
}

// 1/sqrt(x) for x > 0: exact uses the division; fast refines the classic bit-level estimate
// with two Newton steps (relative error ~5e-6).
template <bool Exact>
inline float rsqrt(float x) {
  if constexpr (Exact) {
    return 1.0f / std::sqrt(x);
  } else {
    float y = std::bit_cast<float>(0x5f3759df - (std::bit_cast<std::int32_t>(x) >> 1));
    y = y * (1.5f - 0.5f * x * y * y);
    return y * (1.5f - 0.5f * x * y * y);
  }
}

}  // namespace ffl::fast_math
