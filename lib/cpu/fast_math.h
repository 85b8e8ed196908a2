// CPU stage (internal): branch-free log2, exp2 and pow that compilers vectorise, in two
// accuracies. Exact: each step at or below float's own rounding. Fast: log2 to 3.8e-6, exp2 to
// 4e-5 relative.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace ffl::fast_math {

// log2(x) for normal x > 0: x = m * 2^e with m in [sqrt(1/2), sqrt(2)), then
// log2(m) = u * P(u), u = m - 1, with P a Chebyshev fit of log2(1 + u) / u on that range
// (tools: a plain Chebyshev interpolation, coefficients rounded to float). No division, so it
// vectorises into multiply-adds. Exact (degree 8): |error| <= 2e-8 + |u| * 4e-8. Fast (degree 5):
// |error| <= 3.8e-6, relative to u: 7.6e-6. The exact polynomials here and in exp2 are
// evaluated in Estrin's scheme (pairs, then powers of u) but for their last step: about half
// Horner's chain of dependent multiply-adds, which made the single-light pass (one such chain
// per vertex) 12% faster, while pow's own error (x in [0.9, 1], exponents 8 to 128) went from
// 6.5e-8 to 8.1e-8 only; the fast tier's short polynomials gain nothing from it.
template <bool Exact>
inline float log2_positive(float x) {
  // Integer steps only: offset by sqrt(1/2)'s bits, the exponent field is e and the rest is m's
  // mantissa. (A select on m > sqrt(2) instead made GCC 12 evaluate the polynomial twice.)
  // Unsigned, so that x <= 0 (sign bit set) wraps instead of overflowing.
  constexpr std::uint32_t kSqrtHalfBits = 0x3f3504f3;
  const std::uint32_t t = std::bit_cast<std::uint32_t>(x) - kSqrtHalfBits;
  const std::int32_t e = static_cast<std::int32_t>(t) >> 23;  // arithmetic: floor(log2(x / sqrt(1/2)))
  const float m = std::bit_cast<float>((t & 0x007fffffu) + kSqrtHalfBits);
  const float u = m - 1.0f;
  float p;
  if constexpr (Exact) {
    // Estrin's scheme for all but the leading term, which Horner's keeps to one rounding.
    const float u2 = u * u, u4 = u2 * u2;
    const float p12 = -0.721347332f + u * 0.480910599f, p34 = -0.360704839f + u * 0.287918329f;
    const float p56 = -0.238920346f + u * 0.215669855f, p78 = -0.207421035f + u * 0.126148462f;
    p = 1.44269502f + u * ((p12 + u2 * p34) + u4 * (p56 + u2 * p78));
  } else {
    p = 1.44270182f + u * (-0.721208453f + u * (0.479793876f + u * (-0.366413265f + u * (0.318407118f +
        u * -0.206858128f))));
  }
  return static_cast<float>(e) + u * p;
}

// exp2(z), z clamped to [-126, 127]: 2^round(z) from the exponent bits times 2^f, |f| <= 1/2,
// by its Taylor series in f ln 2.
template <bool Exact>
inline float exp2_clamped(float z) {
  z = z < -126.0f ? -126.0f : (z > 127.0f ? 127.0f : z);
  // 1.5 * 2^23 + z rounds z to the nearest integer, which lands in the low mantissa bits.
  const float shifted = z + 12582912.0f;
  const float r = shifted - 12582912.0f;
  const float f = z - r;
  float p;
  if constexpr (Exact) {
    // Estrin's scheme for all but the last step, which Horner's keeps to one rounding near 1.
    const float f2 = f * f, f4 = f2 * f2;
    const float q12 = 0.693147181f + f * 0.240226507f, q34 = 0.0555041087f + f * 0.00961812911f;
    const float q56 = 0.00133335581f + f * 0.000154035304f;
    p = 1.0f + f * ((q12 + f2 * q34) + f4 * (q56 + f2 * 0.0000152527338f));
  } else {
    p = 1.0f + f * (0.693147181f + f * (0.240226507f + f * (0.0555041087f + f * 0.00961812911f)));
  }
  // 2^r from those bits, shifted into the exponent field (the constant's own bits shift out),
  // rather than a float-to-int conversion.
  const std::uint32_t scale_bits = (std::bit_cast<std::uint32_t>(shifted) << 23) + (127u << 23);
  return p * std::bit_cast<float>(scale_bits);
}

// max(x, 0)^y as the lighting equation uses it: 0^0 = 1, 0^y = 0 for y > 0. For x <= 0
// log2_positive's integer steps still give a finite number, and the select replaces the result.
template <bool Exact>
inline float pow_nonnegative(float x, float y) {
  const float r = exp2_clamped<Exact>(y * log2_positive<Exact>(x));
  return x > 0.0f ? r : (y == 0.0f ? 1.0f : 0.0f);
}

}  // namespace ffl::fast_math
