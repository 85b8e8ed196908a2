// CPU stage: the batch kernel of GL 2.1 section 2.14.1, written once as structure-of-arrays
// loops over blocks of kBlockSize vertices, light by light. Each per-ISA translation unit
// includes this file inside its own namespace (FFL_KERNEL_NAMESPACE) and compiles it with that
// ISA's flags; the loops vectorise there. No include guard: that is the point.
//
// Per light, the kernel is specialised on (positional, spot, specular, local viewer, two-sided,
// colour material).
// Attenuation and colour material are arithmetic, not branches: GCC 12 vectorises none of these
// loops with a runtime branch or a bool select in the body (checked with -fopt-info-vec).

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FFL_STREAMING_STORES 1
#endif

#include "batch_plan.h"
#include "fast_math.h"
#include "ffl/cpu.h"

namespace ffl::FFL_KERNEL_NAMESPACE {
namespace {

template <class T, Tier kTier>
struct Math {
  // max(x, 0)^y, with 0^0 = 1.
  static T pow(T x, T y) {
    if constexpr (kTier == Tier::Double) return x > T(0) ? std::pow(x, y) : (y == T(0) ? T(1) : T(0));
    else return fast_math::pow_nonnegative<kTier == Tier::Exact>(x, y);
  }
  // Every tier: the correctly rounded square root and division (two roundings, about 1 ulp,
  // where three Newton steps gave 2). The fast tier's two Newton steps from a bit-level
  // estimate were slower than these on every ISA here (pos1, spot8, full8; removed).
  static T rsqrt(T x) { return T(1) / std::sqrt(x); }
};

// out[i] = x[i]^y for bases x[i] >= 0 (0^0 = 1), over a block. A whole exponent
// (whole_exponent(y) >= 0) goes by repeated squaring: one multiply per step (at most 13, for 127)
// where pow costs about 25 operations. The steps' roundings add up to (y - 1) roundings relative
// to the result at most. The squaring chains run in GCC vector types, four registers at a
// time, and the tail in the same order of operations, so every vertex gets the same bits.
// x is only read; not const because GCC 12 then warns that a stack array the loop before filled
// may be uninitialised.
template <class M, class T>
void raise(T* __restrict x, T* __restrict out, std::size_t n, T y, int whole) {
  if (whole < 0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = M::pow(x[i], y);
    return;
  }
  const unsigned e0 = static_cast<unsigned>(whole);
  // The ISA's own register width: wider GCC vector types go through the stack (AVX2 spot8 ran
  // at a quarter of its speed with 64 bytes).
#if defined(__AVX512F__)
  typedef T Vec __attribute__((vector_size(64)));
#elif defined(__AVX__)
  typedef T Vec __attribute__((vector_size(32)));
#else
  typedef T Vec __attribute__((vector_size(16)));
#endif
  constexpr std::size_t kLanes = sizeof(Vec) / sizeof(T), kChains = 4;
  std::size_t i = 0;
  // The chain loops unrolled by pragma: left to itself, GCC 12 unrolls these loops over the chains
  // for AVX-512 but not for AVX2, whose chains then live on the stack, a load and a store around
  // every multiply (AVX2 spot8 in-cache 48 -> 66 Mvertices/s, full8 34 -> 42, same bits).
  for (; i + kChains * kLanes <= n; i += kChains * kLanes) {
    Vec p[kChains], r[kChains];
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kChains; ++k) {
      std::memcpy(&p[k], x + i + k * kLanes, sizeof(Vec));
      r[k] = Vec{} + T(1);
    }
    for (unsigned e = e0; e != 0; e >>= 1) {
      if (e & 1u)
#pragma GCC unroll 4
        for (std::size_t k = 0; k < kChains; ++k) r[k] *= p[k];
      if (e > 1u)
#pragma GCC unroll 4
        for (std::size_t k = 0; k < kChains; ++k) p[k] *= p[k];
    }
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kChains; ++k) std::memcpy(out + i + k * kLanes, &r[k], sizeof(Vec));
  }
  for (; i < n; ++i) {
    T p = x[i], r = T(1);
    for (unsigned e = e0; e != 0; e >>= 1) {
      if (e & 1u) r *= p;
      if (e > 1u) p *= p;
    }
    out[i] = r;
  }
}

// Scales (x, y, z) to unit length; a zero vector stays zero.
template <class M, class T>
[[gnu::always_inline]] inline void normalize3(T& x, T& y, T& z) {
  const T len2 = x * x + y * y + z * z;
  const T inv = len2 > T(0) ? M::rsqrt(len2) : T(0);
  x *= inv;
  y *= inv;
  z *= inv;
}

// v held at kOverflowLimit (the reference saturates the same products by sign), so that a zero
// colour term it multiplies stays 0 rather than meeting inf (0 * inf would be NaN).
template <class T>
[[gnu::always_inline]] inline T held(T v) {
  return v < T(kOverflowLimit) ? v : T(kOverflowLimit);
}

// n . unit(h) as (n . h) / |h|: the dot product does not wait on the square root and division.
// A zero h gives 0.
template <class M, class T>
[[gnu::always_inline]] inline T dot_unit(T nx, T ny, T nz, T hx, T hy, T hz) {
  const T len2 = hx * hx + hy * hy + hz * hz;
  const T inv = len2 > T(0) ? M::rsqrt(len2) : T(0);
  return (nx * hx + ny * hy + nz * hz) * inv;
}

// An even whole shininess 2m makes the specular power (max(n.h, 0)^2 / h.h)^m: one division
// where n.unit(h) takes a square root and a division, on cores where the divider is what the
// positional lights wait on, and with fewer roundings (the square counts n.h's error twice, but
// the power then has m - 1 steps rather than 2m - 1). A zero h gives 0, as dot_unit does.
// Not for a two-sided state with another back shininess, whose powers go by pow.
template <bool kHalfVectorPerVertex, bool kTwoSide>
bool squares_specular_base(const BatchPlanData& p) {
  if constexpr (!kHalfVectorPerVertex) {
    return false;
  } else {
    const int whole = p.front_shininess_whole;
    return whole >= 2 && whole % 2 == 0 && !(kTwoSide && p.shininess[1] != p.shininess[0]);
  }
}

template <class T>
[[gnu::always_inline]] inline T squared_cosine(T n_dot_h, T h2) {
  return n_dot_h > T(0) && h2 > T(0) ? n_dot_h * n_dot_h / h2 : T(0);
}

// The front shininess's power of a block's specular bases; half of it where they are squared.
template <class M, class T>
void raise_specular(const BatchPlanData& p, T* __restrict base, T* __restrict power, std::size_t n, bool squared) {
  const T shininess = T(p.shininess[0]);
  const int whole = p.front_shininess_whole;
  if (squared) raise<M>(base, power, n, shininess / T(2), whole / 2);
  else raise<M>(base, power, n, shininess, whole);
}

// How light_vector finds a positional light's attenuation: 1/k0 for the light (Constant), a
// division per vertex of its own (Divided), or one per vertex shared with 1/d (Shared, where the
// plan found a division_scale, which it does in the float tiers only: the double kernels do not
// compile that variant).
enum class Attenuation { Constant, Divided, Shared };
template <class T, class F>
[[gnu::always_inline]] inline void with_attenuation(const PlannedLight& l, F&& f) {
  using A = Attenuation;
  if (!attenuated(l)) {
    f(std::integral_constant<A, A::Constant>{});
  } else if constexpr (std::is_same_v<T, float>) {
    if (l.division_scale != 0) f(std::integral_constant<A, A::Shared>{});
    else f(std::integral_constant<A, A::Divided>{});
  } else {
    f(std::integral_constant<A, A::Divided>{});
  }
}

// Calls f with std::bool_constant arguments for runtime flags: a loop's variants chosen once,
// outside it, where a select inside would keep GCC 12 from vectorising it.
template <class F>
[[gnu::always_inline]] inline void with_flag(bool a, F&& f) {
  if (a) f(std::true_type{});
  else f(std::false_type{});
}
template <class F>
[[gnu::always_inline]] inline void with_flags(bool a, bool b, F&& f) {
  if (a) {
    if (b) f(std::true_type{}, std::true_type{});
    else f(std::true_type{}, std::false_type{});
  } else {
    if (b) f(std::false_type{}, std::true_type{});
    else f(std::false_type{}, std::false_type{});
  }
}

// A positional light seen from eye-space vertex v: the unit VP and the attenuation, as
// kAttenuation says (the callers pick it outside their loops, as a branch inside would keep them
// from vectorising). 1/0 (all-zero coefficients, or k0 = 0 at the light) never reaches here:
// prepare() and the relight mask send those vertices to the reference. Held at kOverflowLimit
// all the same, for a k2 * d2 that underflows to 0, so that no zero colour term meets inf.
// `scale` is the light's division_scale (Shared only).
template <class M, Attenuation kAttenuation, class T>
[[gnu::always_inline]] inline void light_vector(T Px, T Py, T Pz, T vx, T vy, T vz, T k0, T k1, T k2, T scale,
                                                T& VPx, T& VPy, T& VPz, T& att) {
  VPx = Px - vx;
  VPy = Py - vy;
  VPz = Pz - vz;
  const T d2 = VPx * VPx + VPy * VPy + VPz * VPz;
  T inv_d;
  if constexpr (kAttenuation == Attenuation::Shared) {
    // One division for two, where the divider is what a positional light waits on (in-cache
    // spot8 8% faster). den is scaled by a power of two, so it has the bits of the unscaled
    // one; 1/d and att each take two roundings more than their own division would.
    const T d = std::sqrt(d2), den = (scale * k0) + (scale * k1) * d + (scale * k2) * d2;
    const T r = T(1) / (d * den);
    inv_d = d2 > T(0) ? den * r : T(0);
    att = d2 > T(0) ? scale * (d * r) : T(1) / k0;
  } else {
    inv_d = d2 > T(0) ? M::rsqrt(d2) : T(0);
    // d from d2, not from inv_d: the division does not wait on the other one.
    if constexpr (kAttenuation == Attenuation::Divided) att = T(1) / (k0 + k1 * std::sqrt(d2) + k2 * d2);
    else att = T(1) / k0;  // the same value where k1 = k2 = 0, and no division per vertex
  }
  VPx *= inv_d;
  VPy *= inv_d;
  VPz *= inv_d;
  att = held(att);
}


// The block's working set: eye-space positions and normals, colours, and the running sums.
template <class T>
struct Block {
  alignas(64) T vx[kBlockSize], vy[kBlockSize], vz[kBlockSize];
  alignas(64) T nx[kBlockSize], ny[kBlockSize], nz[kBlockSize];
  alignas(64) T ex[kBlockSize], ey[kBlockSize], ez[kBlockSize];  // local viewer: unit vector to the eye
  alignas(64) T cr[kBlockSize], cg[kBlockSize], cb[kBlockSize], ca[kBlockSize];
  // [face][channel]: primary and specular sums
  alignas(64) T pri[2][3][kBlockSize];
  alignas(64) T spec[2][3][kBlockSize];
  // One light's factors, passed between light_block's loops, and its powers (raise).
  alignas(64) T VPx[kBlockSize], VPy[kBlockSize], VPz[kBlockSize], att[kBlockSize], n_dot_VP[kBlockSize];
  alignas(64) T spot_base[kBlockSize], spot_power[kBlockSize];
  alignas(64) T specular_base[kBlockSize], specular_power[kBlockSize];
};

#if defined(__AVX512F__)
// The fast tier's loop for a positional light (light_block's first two loops in one: VP and the
// attenuation, n.VP and the powers' bases) in AVX-512 vectors, with the hardware's estimates of
// 1/sqrt and 1/x (VRSQRT14PS and VRCP14PS, 2^-14 relative), each refined by one Newton step
// (then within about 3e-7 relative), where light_vector and dot_unit take two square roots and
// three divisions: on a core whose divider is the bottleneck (this project's Xeon) these are a
// few multiply-adds, and one loop no longer waits on their chains (in-cache spot8 4% faster than
// two loops, the same bits).
// GCC's vectoriser emits them only under -ffast-math's finite-math rules, hence the explicit
// vectors. With AVX2's and SSE's 12-bit estimates the same loops were no faster than the
// divisions (spot8 1.04x and 0.95x), so those builds keep light_vector. The loop runs over
// whole vectors: the block's arrays hold kBlockSize elements, a multiple of 16, and the lanes
// past n are scratch.
#define FFL_ESTIMATED_RECIPROCALS 1
using FloatVec = __m512;
inline FloatVec rsqrt_estimate(FloatVec x) { return _mm512_maskz_rsqrt14_ps(__mmask16(0xffff), x); }
inline FloatVec rcp_estimate(FloatVec x) { return _mm512_maskz_rcp14_ps(__mmask16(0xffff), x); }
inline FloatVec load_vec(const float* a) {
  FloatVec v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline void store_vec(float* a, FloatVec v) { std::memcpy(a, &v, sizeof v); }
// 1/x from the estimate and one Newton step.
inline FloatVec refined_rcp(FloatVec x) {
  const FloatVec y = rcp_estimate(x);
  return y * (FloatVec{} + 2.0f - x * y);
}
// 1/sqrt(x) from the estimate and one Newton step; 0 where x is 0 (the estimate's inf).
inline FloatVec refined_rsqrt(FloatVec x) {
  const FloatVec zero{};
  FloatVec y = rsqrt_estimate(x);
  y = y * ((zero + 1.5f) - ((zero + 0.5f) * x) * (y * y));
  return x > zero ? y : zero;
}

// The lit face's specular base, max(n.unit(h), 0) or its square (squares_specular_base), from the estimates.
template <bool kSquared, bool kTwoSide>
[[gnu::always_inline]] inline FloatVec specular_base_estimated(FloatVec n_dot_VP, FloatVec n_dot_h, FloatVec h2) {
  const FloatVec zero{};
  if constexpr (kTwoSide) n_dot_h = n_dot_VP < zero ? -n_dot_h : n_dot_h;
  if constexpr (kSquared) {
    const FloatVec q = n_dot_h * n_dot_h * refined_rcp(h2);
    return n_dot_h > zero && h2 > zero ? q : zero;
  } else {
    const FloatVec base = n_dot_h * refined_rsqrt(h2);
    return base > zero ? base : zero;
  }
}

template <bool kSpot, bool kSpecular, bool kLocalViewer, bool kTwoSide, bool kSquared, bool kAttenuated>
void positional_factors_estimated(const Block<float>& b, float Px, float Py, float Pz, float k0, float k1, float k2,
                                  float Sx, float Sy, float Sz, float cos_cutoff, float* __restrict att_of,
                                  float* __restrict spot_base, float* __restrict n_dot_VP_of,
                                  float* __restrict specular_base, std::size_t n) {
  constexpr std::size_t kLanes = sizeof(FloatVec) / sizeof(float);
  static_assert(kBlockSize % kLanes == 0);
  const FloatVec zero{};
  for (std::size_t i = 0; i < n; i += kLanes) {
    FloatVec x = Px - load_vec(b.vx + i), y = Py - load_vec(b.vy + i), z = Pz - load_vec(b.vz + i);
    const FloatVec d2 = x * x + y * y + z * z;
    const FloatVec inv_d = refined_rsqrt(d2);
    x *= inv_d;
    y *= inv_d;
    z *= inv_d;
    FloatVec att;
    if constexpr (kAttenuated) {
      const FloatVec den = k0 + k1 * (d2 * inv_d) + k2 * d2;
      att = refined_rcp(den);
      // As light_vector's held(1/den): 1/0 (the estimate's inf times NaN) is held at
      // kOverflowLimit, and an infinite den, where the Newton step would make NaN of 0, gives 0.
      att = att < float(kOverflowLimit) ? att : zero + float(kOverflowLimit);
      att = den <= std::numeric_limits<float>::max() ? att : zero;
    } else {
      att = zero + held(1.0f / k0);  // as light_vector's, where k1 = k2 = 0
    }
    if constexpr (kSpot) {
      const FloatVec c = -(x * Sx + y * Sy + z * Sz);
      att = c >= cos_cutoff ? att : zero;
      store_vec(spot_base + i, c > zero ? c : zero);
    }
    store_vec(att_of + i, att);
    const FloatVec nx = load_vec(b.nx + i), ny = load_vec(b.ny + i), nz = load_vec(b.nz + i);
    const FloatVec n_dot_VP = nx * x + ny * y + nz * z;
    store_vec(n_dot_VP_of + i, n_dot_VP);
    if constexpr (kSpecular) {
      FloatVec hx = x, hy = y, hz = z + 1.0f;
      if constexpr (kLocalViewer) hx = x + load_vec(b.ex + i), hy = y + load_vec(b.ey + i), hz = z + load_vec(b.ez + i);
      store_vec(specular_base + i, specular_base_estimated<kSquared, kTwoSide>(n_dot_VP, nx * hx + ny * hy + nz * hz,
                                                                             hx * hx + hy * hy + hz * hz));
    }
  }
}

// light_block's n.VP and specular-base loop for the fast tier's directional lights with a local
// viewer (n.h needs |h|), from the estimates as above.
template <bool kTwoSide, bool kSquared>
void directional_specular_factors_estimated(const Block<float>& b, float Px, float Py, float Pz,
                                            float* __restrict n_dot_VP_of, float* __restrict specular_base,
                                            std::size_t n) {
  constexpr std::size_t kLanes = sizeof(FloatVec) / sizeof(float);
  for (std::size_t i = 0; i < n; i += kLanes) {
    const FloatVec x = load_vec(b.nx + i), y = load_vec(b.ny + i), z = load_vec(b.nz + i);
    const FloatVec n_dot_VP = x * Px + y * Py + z * Pz;
    const FloatVec hx = Px + load_vec(b.ex + i), hy = Py + load_vec(b.ey + i), hz = Pz + load_vec(b.ez + i);
    store_vec(specular_base + i, specular_base_estimated<kSquared, kTwoSide>(n_dot_VP, x * hx + y * hy + z * hz,
                                                                           hx * hx + hy * hy + hz * hz));
    store_vec(n_dot_VP_of + i, n_dot_VP);
  }
}
#endif

template <class T>
bool same_terms(const Terms<T>& x, const Terms<T>& y) {
  for (int c = 0; c < 3; ++c)
    if (x.a[c] != y.a[c] || x.d[c] != y.d[c] || x.s[c] != y.s[c]) return false;
  return x.ka == y.ka && x.kd == y.kd && x.ks == y.ks;
}

// One light's contribution to one face of vertex i. Channels are written out: a loop over them
// here would become the inner loop. The sums come as restrict pointers so the compiler can
// prove they do not alias.
// Without colour material every factor is exactly 1, so kColorMaterial = false leaves them out:
// the same bits with fewer operations.
template <class T, bool kSpecular, bool kColorMaterial>
[[gnu::always_inline]] inline void accumulate(T* __restrict out_r, T* __restrict out_g, T* __restrict out_b,
                                              T* __restrict out_sr, T* __restrict out_sg, T* __restrict out_sb,
                                              std::size_t i, const Terms<T>& t, T cr, T cg, T cb, T att,
                                              T diff, T spec) {
  // Colour products first: a zero product stays 0 even where att or spec is held at
  // kOverflowLimit, and k is held there too, so no step multiplies inf by 0.
  auto ambient = [&](int c, T color) { return kColorMaterial ? t.a_by_colour[c] * color + t.a_alone[c] : t.a[c]; };
  auto diffuse = [&](int c, T color) { return kColorMaterial ? t.d_by_colour[c] * color + t.d_alone[c] : t.d[c]; };
  auto specular = [&](int c, T color) { return kColorMaterial ? t.s_by_colour[c] * color + t.s_alone[c] : t.s[c]; };
  out_r[i] += att * (ambient(0, cr) + diff * diffuse(0, cr));
  out_g[i] += att * (ambient(1, cg) + diff * diffuse(1, cg));
  out_b[i] += att * (ambient(2, cb) + diff * diffuse(2, cb));
  if constexpr (kSpecular) {
    const T k = held(att * spec);
    out_sr[i] += k * specular(0, cr);
    out_sg[i] += k * specular(1, cg);
    out_sb[i] += k * specular(2, cb);
  }
}

// Loops of their own, each vectorised: a positional light's VP and attenuation (the spot cone
// applied, its power not yet); n.VP and the bases of the spot and specular powers; the powers
// (raise); the sums. In one loop a whole exponent could not take repeated squaring.
template <class T, Tier kTier, bool kPositional, bool kSpot, bool kSpecular, bool kLocalViewer, bool kTwoSide,
          bool kColorMaterial>
void light_block(const BatchPlanData& p, const PlannedLight& l, Block<T>& b, std::size_t n) {
  using M = Math<T, kTier>;
  const T Px = T(l.position[0]), Py = T(l.position[1]), Pz = T(l.position[2]);
  const T Hx = T(l.half[0]), Hy = T(l.half[1]), Hz = T(l.half[2]);
  const T Sx = T(l.spot_direction[0]), Sy = T(l.spot_direction[1]), Sz = T(l.spot_direction[2]);
  const T cos_cutoff = T(l.cos_cutoff), spot_exponent = T(l.spot_exponent);
  const T k0 = T(l.k[0]), k1 = T(l.k[1]), k2 = T(l.k[2]), division_scale = T(l.division_scale);
  // Copies: read through the plan, GCC 12 vectorises none of the loops below (spot8 9x slower).
  const Terms<T> front = l.terms<T>(0);
  const Terms<T> back = l.terms<T>(kTwoSide ? 1 : 0);
  const T* __restrict cr = b.cr;
  const T* __restrict cg = b.cg;
  const T* __restrict cb = b.cb;
  const T s_front = T(p.shininess[0]), s_back = T(p.shininess[kTwoSide ? 1 : 0]);
  // The spot cosine, and whether the vertex is inside the cone (cutoff 90 admits c < 0: the
  // power's base is max(c, 0)).
  auto spot_cosine = [&](T x, T y, T z) { return -(x * Sx + y * Sy + z * Sz); };
  // A directional light's VP, so its spot factor, is the same at every vertex: computed here,
  // where inside the loop GCC 12 would not vectorise it.
  T directional_spot = T(1);
  if constexpr (kSpot && !kPositional) {
    const T c = spot_cosine(Px, Py, Pz);
    directional_spot = c >= cos_cutoff ? M::pow(c, spot_exponent) : T(0);
  }
  const T* __restrict vx = b.vx;
  const T* __restrict vy = b.vy;
  const T* __restrict vz = b.vz;
  const T* __restrict nx = b.nx;
  const T* __restrict ny = b.ny;
  const T* __restrict nz = b.nz;
  const T* __restrict ex = b.ex;
  const T* __restrict ey = b.ey;
  const T* __restrict ez = b.ez;
  T* __restrict att_of = b.att;
  T* __restrict n_dot_VP_of = b.n_dot_VP;
  T* __restrict spot_base = b.spot_base;
  T* __restrict specular_base = b.specular_base;
  T* __restrict VPx_of = b.VPx;
  T* __restrict VPy_of = b.VPy;
  T* __restrict VPz_of = b.VPz;
  const bool squared_base = squares_specular_base<kSpecular && (kPositional || kLocalViewer), kTwoSide>(p);

  // A positional light's VP and attenuation in a loop of their own: each loop's chain of
  // dependent square roots and divisions is then short enough for the CPU to overlap several
  // iterations (in one loop, spot8 and full8 were 12-20% slower, in alternated runs).
#if defined(FFL_ESTIMATED_RECIPROCALS)
  if constexpr (kPositional && kTier == Tier::Fast) {
    with_flags(squared_base, attenuated(l), [&](auto squared, auto distance) {
      positional_factors_estimated<kSpot, kSpecular, kLocalViewer, kTwoSide, decltype(squared)::value,
                                   decltype(distance)::value>(b, Px, Py, Pz, k0, k1, k2, Sx, Sy, Sz, cos_cutoff,
                                                              att_of, spot_base, n_dot_VP_of, specular_base, n);
    });
  } else
#endif
  if constexpr (kPositional) {
    auto positional = [&](auto attenuation) __attribute__((always_inline)) {
      for (std::size_t i = 0; i < n; ++i) {
        T VPx, VPy, VPz, att;
        light_vector<M, attenuation()>(Px, Py, Pz, vx[i], vy[i], vz[i], k0, k1, k2, division_scale, VPx, VPy, VPz,
                                       att);
        if constexpr (kSpot) {
          const T c = spot_cosine(VPx, VPy, VPz);
          att = c >= cos_cutoff ? att : T(0);
          spot_base[i] = c > T(0) ? c : T(0);
        }
        VPx_of[i] = VPx;
        VPy_of[i] = VPy;
        VPz_of[i] = VPz;
        att_of[i] = att;
      }
    };
    with_attenuation<T>(l, positional);
  }
#if defined(FFL_ESTIMATED_RECIPROCALS)
  if constexpr (kTier == Tier::Fast && kPositional) {
    // positional_factors_estimated has done n.VP and the specular base
  } else if constexpr (kTier == Tier::Fast && kSpecular && kLocalViewer) {
    auto estimate = [&](auto squared) {
      directional_specular_factors_estimated<kTwoSide, decltype(squared)::value>(b, Px, Py, Pz, n_dot_VP_of,
                                                                                 specular_base, n);
    };
    with_flag(squared_base, estimate);
  } else
#endif
  {
    auto dots = [&](auto squared) __attribute__((always_inline)) {
      for (std::size_t i = 0; i < n; ++i) {
        const T VPx = kPositional ? VPx_of[i] : Px, VPy = kPositional ? VPy_of[i] : Py,
                VPz = kPositional ? VPz_of[i] : Pz;
        const T n_dot_VP = nx[i] * VPx + ny[i] * VPy + nz[i] * VPz;
        if constexpr (kSpecular) {
          // A vertex is lit from the front (n.VP > 0), from the back (n.VP < 0, two-sided) or
          // not at all, so one specular power serves both faces: the lit face's.
          auto lit_face = [&](T v) { return kTwoSide && n_dot_VP < T(0) ? -v : v; };
          if constexpr (kPositional || kLocalViewer) {
            const T hx = VPx + (kLocalViewer ? ex[i] : T(0)), hy = VPy + (kLocalViewer ? ey[i] : T(0)),
                    hz = VPz + (kLocalViewer ? ez[i] : T(1));
            if constexpr (decltype(squared)::value) {
              const T n_dot_h = lit_face(nx[i] * hx + ny[i] * hy + nz[i] * hz);
              specular_base[i] = squared_cosine(n_dot_h, hx * hx + hy * hy + hz * hz);
            } else {
              const T base = lit_face(dot_unit<M>(nx[i], ny[i], nz[i], hx, hy, hz));
              specular_base[i] = base > T(0) ? base : T(0);
            }
          } else {
            const T base = lit_face(nx[i] * Hx + ny[i] * Hy + nz[i] * Hz);
            specular_base[i] = base > T(0) ? base : T(0);
          }
        }
        n_dot_VP_of[i] = n_dot_VP;
      }
    };
    with_flag(squared_base, dots);
  }

  if constexpr (kSpot && kPositional) raise<M>(spot_base, b.spot_power, n, spot_exponent, l.spot_whole);
  if constexpr (kSpecular) {
    if (kTwoSide && s_back != s_front) {  // each vertex the shininess of its lit face
      for (std::size_t i = 0; i < n; ++i)
        b.specular_power[i] = M::pow(specular_base[i], n_dot_VP_of[i] < T(0) ? s_back : s_front);
    } else {
      raise_specular<M>(p, specular_base, b.specular_power, n, squared_base);
    }
  }

  const T* __restrict spot_power = b.spot_power;
  const T* __restrict specular_power = b.specular_power;
  T* __restrict fr = b.pri[0][0];
  T* __restrict fg = b.pri[0][1];
  T* __restrict fb = b.pri[0][2];
  T* __restrict fsr = b.spec[0][0];
  T* __restrict fsg = b.spec[0][1];
  T* __restrict fsb = b.spec[0][2];
  T* __restrict kr = b.pri[1][0];
  T* __restrict kg = b.pri[1][1];
  T* __restrict kb = b.pri[1][2];
  T* __restrict ksr = b.spec[1][0];
  T* __restrict ksg = b.spec[1][1];
  T* __restrict ksb = b.spec[1][2];
  auto combine = [&](const Terms<T>& back_terms) __attribute__((always_inline)) {
    for (std::size_t i = 0; i < n; ++i) {
      // A directional light's attenuation is its (constant) spot factor.
      const T att = kPositional ? (kSpot ? att_of[i] * spot_power[i] : att_of[i]) : directional_spot;
      const T n_dot_VP = n_dot_VP_of[i];
      // held: a light with att * spot = 0 then adds exactly 0. It only bites where a non-unit
      // normal makes n.h > 1.
      T power = T(0);
      if constexpr (kSpecular) power = held(specular_power[i]);
      {
        const T diff = n_dot_VP > T(0) ? n_dot_VP : T(0);
        const T spec = kSpecular && n_dot_VP > T(0) ? power : T(0);
        accumulate<T, kSpecular, kColorMaterial>(fr, fg, fb, fsr, fsg, fsb, i, front, cr[i], cg[i], cb[i], att, diff, spec);
      }
      if constexpr (kTwoSide) {
        const T diff = n_dot_VP < T(0) ? -n_dot_VP : T(0);
        const T spec = kSpecular && n_dot_VP < T(0) ? power : T(0);
        accumulate<T, kSpecular, kColorMaterial>(kr, kg, kb, ksr, ksg, ksb, i, back_terms, cr[i], cg[i], cb[i], att,
                                                 diff, spec);
      }
    }
  };
  // Two-sided with the same terms on both faces (GL_FRONT_AND_BACK materials): passed the front's
  // own terms, the compiler computes the faces' shared colour factors once (full8 8% faster).
  if (kTwoSide && same_terms(front, back)) combine(front);
  else combine(back);
}

template <class T, Tier kTier>
using LightKernel = void (*)(const BatchPlanData&, const PlannedLight&, Block<T>&, std::size_t);

// Table of all 64 specialisations, indexed by light_kernel_index().
template <class T, Tier kTier, int kIndex>
constexpr LightKernel<T, kTier> kernel_at() {
  return &light_block<T, kTier, (kIndex & 1) != 0, (kIndex & 2) != 0, (kIndex & 4) != 0, (kIndex & 8) != 0,
                      (kIndex & 16) != 0, (kIndex & 32) != 0>;
}

template <class T, Tier kTier, int... kIndices>
constexpr auto make_kernel_table(std::integer_sequence<int, kIndices...>) {
  return std::array<LightKernel<T, kTier>, sizeof...(kIndices)>{kernel_at<T, kTier, kIndices>()...};
}

// Copies `count` components of vertices [first, first + n) into SoA arrays. Interleaved data
// (component c at base + c, stride = count) and separate arrays (stride 1) take loops with a
// constant stride, which vectorise; anything else takes the general strided copy.
template <class T, int kStride>
void deinterleave(const float* __restrict base, int count, std::size_t n, const std::array<T*, 4>& dst) {
  for (int c = 0; c < count; ++c) {
    T* __restrict d = dst[c];
    const float* __restrict src = base + c;
    for (std::size_t i = 0; i < n; ++i) d[i] = T(src[kStride * i]);
  }
}

template <class T>
void gather_components(const Strided* src, int count, std::size_t first, std::size_t n, const std::array<T*, 4>& dst) {
  bool interleaved = true;
  for (int c = 0; c < count; ++c)
    interleaved = interleaved && src[c].data == src[0].data + c && src[c].stride == count;
  const float* base = src[0].data + static_cast<std::ptrdiff_t>(first) * src[0].stride;
  if (interleaved && count == 3) return deinterleave<T, 3>(base, 3, n, dst);
  if (interleaved && count == 4) return deinterleave<T, 4>(base, 4, n, dst);
  for (int c = 0; c < count; ++c) {
    const float* __restrict from = src[c].data + static_cast<std::ptrdiff_t>(first) * src[c].stride;
    T* __restrict d = dst[c];
    if (src[c].stride == 1) {
      for (std::size_t i = 0; i < n; ++i) d[i] = T(from[i]);
    } else {
      const std::ptrdiff_t stride = src[c].stride;
      for (std::size_t i = 0; i < n; ++i) d[i] = T(from[static_cast<std::ptrdiff_t>(i) * stride]);
    }
  }
}

// The next block's input lines, prefetched a slice at a time between this block's lights. A
// block reads its inputs in one burst at its start, which the hardware prefetcher does not run
// far enough ahead of: at 1M vertices spot8's gathers took 3.8x their in-cache time (perf
// samples). Prefetched, spot8 at 1M went from 59 to 68 Mvertices/s exact and 74 to 87 fast,
// full8 from 37 to 41, in alternated runs on a Xeon. The single-light pass (one_light_block),
// which streams its inputs in one loop, has none: there the same prefetches made dir1 and pos1
// slower (best of six runs 461 against 646, 237 against 341), the hardware's prefetch serving it.
struct InputLines {
  static constexpr std::uintptr_t kLine = 64;
  // Whole-line byte ranges; the components of one interleaved attribute share one.
  std::uintptr_t begin[11] = {}, end[11] = {};
  int ranges = 0;
  std::size_t lines = 0;
};

inline InputLines input_lines(const BatchInput& in, std::size_t first, std::size_t n) {
  InputLines r;
  if (n == 0) return r;
  auto add = [&](const Strided& s) {
    if (!s.data) return;
    // Integer addresses: rounded out to whole lines they may reach past an array's ends,
    // which a prefetch may touch and a pointer may not point to.
    const auto at = [&](std::size_t i) {
      return reinterpret_cast<std::uintptr_t>(s.data) +
             static_cast<std::uintptr_t>(static_cast<std::ptrdiff_t>(i) * s.stride * std::ptrdiff_t(sizeof(float)));
    };
    const std::uintptr_t lo = std::min(at(first), at(first + n - 1)) & ~(InputLines::kLine - 1);
    const std::uintptr_t hi = (std::max(at(first), at(first + n - 1)) | (InputLines::kLine - 1)) + 1;
    // Sparse data (more than a line per vertex): most of the span is never read.
    if (hi - lo > n * InputLines::kLine) return;
    for (int k = 0; k < r.ranges; ++k) {
      if (lo <= r.end[k] && hi >= r.begin[k]) {  // overlapping: one range
        r.lines -= (r.end[k] - r.begin[k]) / InputLines::kLine;
        r.begin[k] = std::min(r.begin[k], lo);
        r.end[k] = std::max(r.end[k], hi);
        r.lines += (r.end[k] - r.begin[k]) / InputLines::kLine;
        return;
      }
    }
    r.begin[r.ranges] = lo;
    r.end[r.ranges] = hi;
    ++r.ranges;
    r.lines += (hi - lo) / InputLines::kLine;
  };
  for (const Strided& s : in.position) add(s);
  for (const Strided& s : in.normal) add(s);
  for (const Strided& s : in.color) add(s);
  return r;
}

// An asm statement, not __builtin_prefetch: GCC 12 at -O2 deletes a loop of those builtins in a
// function of an anonymous namespace, as it would a loop with no effect (this file's assembly
// had no prefetch instruction left, and neither did a ten-line test of the same shape).
inline void prefetch_line(std::uintptr_t address) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetcht0 %0" : : "m"(*reinterpret_cast<const char*>(address)));
#else
  __builtin_prefetch(reinterpret_cast<const void*>(address));
#endif
}

inline void prefetch_slice(const InputLines& r, std::size_t slice, std::size_t slices) {
  const std::size_t from = r.lines * slice / slices, to = r.lines * (slice + 1) / slices;
  std::size_t skipped = 0;
  for (int a = 0; a < r.ranges; ++a) {
    const std::size_t lines = (r.end[a] - r.begin[a]) / InputLines::kLine;
    for (std::size_t k = std::max(from, skipped); k < std::min(to, skipped + lines); ++k)
      prefetch_line(r.begin[a] + (k - skipped) * InputLines::kLine);
    skipped += lines;
  }
}

// This thread's block, behind a call the optimiser cannot see through: addressed directly, a
// thread_local in this -fPIC library is a __tls_get_addr call, which GCC 12 repeated inside the
// output loops, spilling every vector around it.
template <class T>
[[gnu::noinline]] Block<T>& thread_block() {
  static thread_local Block<T> b;
  return b;
}

// Interleaves four SoA channels into RGBA (or RGBA8).
template <class T>
void store_rgba(float* __restrict dst, const T* __restrict c0, const T* __restrict c1, const T* __restrict c2,
                const T* __restrict c3, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    dst[4 * i] = float(c0[i]);
    dst[4 * i + 1] = float(c1[i]);
    dst[4 * i + 2] = float(c2[i]);
    dst[4 * i + 3] = float(c3[i]);
  }
}

// Copies `count` floats from src to dst, the lines that dst covers whole by non-temporal
// (streaming) stores, so that they are neither read for ownership first nor kept in the caches;
// the partial lines at either end by plain stores.
inline void stream_copy(float* __restrict dst, const float* __restrict src, std::size_t count) {
  std::size_t i = 0;
#if defined(FFL_STREAMING_STORES)
#if defined(__AVX512F__)
  constexpr std::size_t kFloats = 16;
#elif defined(__AVX__)
  constexpr std::size_t kFloats = 8;
#else
  constexpr std::size_t kFloats = 4;
#endif
  constexpr std::size_t kLineFloats = 64 / sizeof(float);
  const std::size_t misaligned = (reinterpret_cast<std::uintptr_t>(dst) / sizeof(float)) % kLineFloats;
  i = std::min(count, misaligned ? kLineFloats - misaligned : 0);
  if (reinterpret_cast<std::uintptr_t>(dst) % sizeof(float) == 0) {
    std::memcpy(dst, src, i * sizeof(float));
    for (; i + kFloats <= count; i += kFloats) {
#if defined(__AVX512F__)
      _mm512_stream_ps(dst + i, _mm512_loadu_ps(src + i));
#elif defined(__AVX__)
      _mm256_stream_ps(dst + i, _mm256_loadu_ps(src + i));
#else
      _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
#endif
    }
  } else {
    i = 0;  // not even float-aligned: plain stores throughout
  }
#endif
  std::memcpy(dst + i, src + i, (count - i) * sizeof(float));
}

// Orders streaming stores before the stores that follow.
inline void store_fence() {
#if defined(FFL_STREAMING_STORES)
  _mm_sfence();
#endif
}

// store_rgba, streamed (stream_copy) where `stream` is set. The channels are only read; not
// const because GCC 12 then warns that the single-light pass's stack arrays, which the loops
// before filled, may be uninitialised.
template <class T>
void store_rgba(float* __restrict dst, T* __restrict c0, T* __restrict c1, T* __restrict c2, T* __restrict c3,
                std::size_t n, bool stream) {
  if (!stream) return store_rgba(dst, c0, c1, c2, c3, n);
#if defined(__AVX512F__)
  // Outputs on a line (every block but the first, where run() lines them up): sixteen vertices'
  // channels transposed in registers and streamed, where the general path interleaves into
  // staged and reads it back (full8 at 1M spent 19% of its time storing its four outputs).
  if constexpr (std::is_same_v<T, float>) {
    if (reinterpret_cast<std::uintptr_t>(dst) % 64 == 0) {
      std::size_t i = 0;
      // maskz forms throughout: the plain ones start from _mm512_undefined_*, which GCC 12 warns of.
      const __mmask16 all(0xffff);
      const __mmask8 all_pairs(0xff);
      auto pairs = [](__m512 v) { return _mm512_castps_pd(v); };
      for (; i + 16 <= n; i += 16) {
        const __m512 r = load_vec(c0 + i), g = load_vec(c1 + i), b = load_vec(c2 + i), a = load_vec(c3 + i);
        // Within each 128-bit lane: (r g) and (b a) pairs, then whole vertices: lane j of u_k
        // holds vertex 4j + k.
        const __m512d rg_lo = pairs(_mm512_maskz_unpacklo_ps(all, r, g)), rg_hi = pairs(_mm512_maskz_unpackhi_ps(all, r, g));
        const __m512d ba_lo = pairs(_mm512_maskz_unpacklo_ps(all, b, a)), ba_hi = pairs(_mm512_maskz_unpackhi_ps(all, b, a));
        const __m512 u0 = _mm512_castpd_ps(_mm512_maskz_unpacklo_pd(all_pairs, rg_lo, ba_lo));
        const __m512 u1 = _mm512_castpd_ps(_mm512_maskz_unpackhi_pd(all_pairs, rg_lo, ba_lo));
        const __m512 u2 = _mm512_castpd_ps(_mm512_maskz_unpacklo_pd(all_pairs, rg_hi, ba_hi));
        const __m512 u3 = _mm512_castpd_ps(_mm512_maskz_unpackhi_pd(all_pairs, rg_hi, ba_hi));
        // Then the 4x4 transpose of those lanes: vertices 0-3, 4-7, 8-11, 12-15.
        auto lanes = [&](__m512 x, __m512 y, auto order) { return _mm512_maskz_shuffle_f32x4(all, x, y, order()); };
        using Low = std::integral_constant<int, 0x44>;
        using High = std::integral_constant<int, 0xee>;
        using Even = std::integral_constant<int, 0x88>;
        using Odd = std::integral_constant<int, 0xdd>;
        const __m512 v01 = lanes(u0, u1, Low{}), v23 = lanes(u2, u3, Low{});
        const __m512 v89 = lanes(u0, u1, High{}), v1011 = lanes(u2, u3, High{});
        float* out = dst + 4 * i;
        _mm512_stream_ps(out, lanes(v01, v23, Even{}));
        _mm512_stream_ps(out + 16, lanes(v01, v23, Odd{}));
        _mm512_stream_ps(out + 32, lanes(v89, v1011, Even{}));
        _mm512_stream_ps(out + 48, lanes(v89, v1011, Odd{}));
      }
      if (i < n) store_rgba(dst + 4 * i, c0 + i, c1 + i, c2 + i, c3 + i, n - i);
      return;
    }
  }
#endif
  alignas(64) float staged[4 * kBlockSize];
  store_rgba(staged, c0, c1, c2, c3, n);
  stream_copy(dst, staged, 4 * n);
}

template <class T>
void store_rgba8(std::uint8_t* __restrict dst, const T* __restrict c0, const T* __restrict c1, const T* __restrict c2,
                 const T* __restrict c3, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    dst[4 * i] = unorm8(float(c0[i]));
    dst[4 * i + 1] = unorm8(float(c1[i]));
    dst[4 * i + 2] = unorm8(float(c2[i]));
    dst[4 * i + 3] = unorm8(float(c3[i]));
  }
}

// Whether the kernels cannot light a vertex with this eye-space vector in T: the sum of its
// absolute components above kSafeMax or below kSafeMin, or not finite (a NaN or inf carries
// through the sum). Zero is fine where the vector it came from (`source_nonzero`) was zero too;
// otherwise the transform's subnormal results were flushed to zero (run() lights that way), and
// the reference, which keeps them, lights the vertex.
template <class T>
inline bool out_of_safe_range(T a, T b, T c, bool source_nonzero) {
  const T s = std::abs(a) + std::abs(b) + std::abs(c);
  const bool huge_or_nan = !(s <= T(kSafeMax));
  // no short circuit: it would stop vectorisation
  return huge_or_nan | ((s < T(kSafeMin)) & ((s != T(0)) | source_nonzero));
}

template <class T>
inline bool nonzero(T a, T b, T c) {
  return (a != T(0)) | (b != T(0)) | (c != T(0));
}

// v clamped to [0, 1]; a NaN stays NaN (a NaN colour input comes out NaN, docs/STABILITY.md).
template <class T>
inline T clamp01(T v) {
  return v < T(0) ? T(0) : (v > T(1) ? T(1) : v);
}

// A block's sums clamped in place: the primary colour r = clamp01(r + merge * s), the secondary
// s = clamp01(keep * s). For float on x86 in whole vectors of the ISA's max and min: each gives
// its second operand where one is NaN, so min(1, max(0, v)) has clamp01's bits, NaN and -0
// included, in two instructions where GCC 12 makes seven of clamp01's selects (it does not turn
// them into max and min without -ffinite-math-only), twelve times a vertex for two-sided
// separate specular (full8 spent 5% of its in-cache time there). The sums hold kBlockSize
// elements, a whole number of vectors; the lanes past n are scratch.
template <class T>
void clamp_sums(T* __restrict r, T* __restrict g, T* __restrict bl, T* __restrict sr, T* __restrict sg,
                T* __restrict sb, T merge, T keep, std::size_t n) {
#if defined(__x86_64__) || defined(__i386__)
  if constexpr (std::is_same_v<T, float>) {
#if defined(__AVX512F__)
    using Vec = __m512;
    // maskz forms: the plain ones start from _mm512_undefined_ps, which GCC 12 warns of.
    auto clamp = [](Vec v) {
      const __mmask16 all(0xffff);
      return _mm512_maskz_min_ps(all, Vec{} + 1.0f, _mm512_maskz_max_ps(all, Vec{}, v));
    };
#elif defined(__AVX__)
    using Vec = __m256;
    auto clamp = [](Vec v) { return _mm256_min_ps(Vec{} + 1.0f, _mm256_max_ps(Vec{}, v)); };
#else
    using Vec = __m128;
    auto clamp = [](Vec v) { return _mm_min_ps(Vec{} + 1.0f, _mm_max_ps(Vec{}, v)); };
#endif
    constexpr std::size_t kLanes = sizeof(Vec) / sizeof(float);
    static_assert(kBlockSize % kLanes == 0);
    auto load = [](const float* a) {
      Vec v;
      std::memcpy(&v, a, sizeof v);
      return v;
    };
    auto store = [](float* a, Vec v) { std::memcpy(a, &v, sizeof v); };
    for (std::size_t i = 0; i < n; i += kLanes) {
      const Vec s0 = load(sr + i), s1 = load(sg + i), s2 = load(sb + i);
      store(r + i, clamp(load(r + i) + merge * s0));
      store(g + i, clamp(load(g + i) + merge * s1));
      store(bl + i, clamp(load(bl + i) + merge * s2));
      store(sr + i, clamp(keep * s0));
      store(sg + i, clamp(keep * s1));
      store(sb + i, clamp(keep * s2));
    }
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = clamp01(r[i] + merge * sr[i]);
    g[i] = clamp01(g[i] + merge * sg[i]);
    bl[i] = clamp01(bl[i] + merge * sb[i]);
    sr[i] = clamp01(keep * sr[i]);
    sg[i] = clamp01(keep * sg[i]);
    sb[i] = clamp01(keep * sb[i]);
  }
}

// v clamped to [0, 1] in integer steps, three operations where GCC 12 makes seven of the float
// selects of clamp01: a negative float's sign bit clears it, and non-negative floats order as their bits.
// A NaN becomes 0 or 1, so only for values that cannot be NaN unless a relit input was.
template <class T>
inline T clamp01_finite(T v) {
  using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  const Bits bits = std::bit_cast<Bits>(v);
  const Bits non_negative = bits & ~(bits >> (8 * sizeof(T) - 1));
  return std::bit_cast<T>(std::min(non_negative, std::bit_cast<Bits>(T(1))));
}

// Whether vertex data can be read by the single-light pass: every component of `src` either
// interleaved at one base with `count` floats per vertex (AoS), or its own array (SoA).
enum class Layout { Other, Soa, Aos };

inline Layout layout_of(const Strided* src, int count) {
  bool soa = true, aos = true;
  for (int c = 0; c < count; ++c) {
    soa = soa && src[c].data != nullptr && src[c].stride == 1;
    aos = aos && src[c].data == src[0].data + c && src[c].stride == count;
  }
  return aos ? Layout::Aos : (soa ? Layout::Soa : Layout::Other);
}

// kCount float components per vertex (3 or 4), read in place: base[kCount i + c] (interleaved,
// which GCC loads as one group) or c's own array.
template <int kCount, bool kAos>
struct Stream {
  const float* __restrict x;
  const float* __restrict y;
  const float* __restrict z;
  const float* __restrict w;  // 4 components only
  Stream(const Strided* src, std::size_t first)
      : x(at(src[0], first)),
        y(kAos ? x : at(src[1], first)),
        z(kAos ? x : at(src[2], first)),
        w(kAos || kCount < 4 ? x : at(src[3], first)) {}
  static const float* at(const Strided& s, std::size_t first) {
    return s.data ? s.data + static_cast<std::ptrdiff_t>(first) * s.stride : nullptr;
  }
  float operator()(int c, std::size_t i) const {
    if constexpr (kAos) return x[kCount * i + static_cast<std::size_t>(c)];
    else return c == 0 ? x[i] : (c == 1 ? y[i] : (c == 2 ? z[i] : w[i]));
  }
};

// The single-light pass: for a plan with one light that is directional (half vector
// precomputed) or positional without a spot, one face, and no colour material or colour
// material of ambient and diffuse taken after the sums (colour_after_sums), read where the data
// lies (3-component positions, AoS or SoA, colours in the same layout) and written to the float
// primary outputs only. One loop from the attributes to the clamped colours and one
// interleaving store, where run_block stages every attribute in the block first: the passes
// cost dir1 and pos1 more than their lighting. A directional light never reads the positions.
// The arithmetic is light_block's and run_block's, in the same order.
template <class T, Tier kTier, bool kPositional, bool kSpecular, bool kNormalize, bool kAos, bool kColorMaterial>
void one_light_block(const BatchPlanData& p, const BatchInput& in, std::size_t first, std::size_t n,
                     const BatchOutput& out) {
  using M = Math<T, kTier>;
  const PlannedLight& l = p.lights.front();
  T mv[16], nm[9];
  for (int i = 0; i < 16; ++i) mv[i] = T(p.modelview[i]);
  for (int i = 0; i < 9; ++i) nm[i] = T(p.normal_matrix[i]);
  const T normal_scale = T(p.normal_scale);
  const T Px = T(l.position[0]), Py = T(l.position[1]), Pz = T(l.position[2]);
  const T Hx = T(l.half[0]), Hy = T(l.half[1]), Hz = T(l.half[2]);
  const T k0 = T(l.k[0]), k1 = T(l.k[1]), k2 = T(l.k[2]);
  const T merge = p.separate_specular ? T(0) : T(1);
  // The light's planned colour terms, copied (as in light_block): with colour material the
  // light's own ambient and diffuse, which the colour multiplies with a_cs after the sum.
  const Terms<T> terms = l.terms<T>(0);
  const T* A = terms.a;
  const T* D = terms.d;
  const T* S = terms.s;
  T E[3], Acs[3];
  for (int c = 0; c < 3; ++c) {
    Acs[c] = T(p.scene_ambient[c]);
    E[c] = kColorMaterial ? T(p.emission[0][c]) : T(p.emission[0][c]) + T(p.ambient_material[0][c]) * Acs[c];
  }
  const T alpha = clamp01(T(p.alpha[0]));
  const Stream<3, kAos> normal(in.normal, first);
  const Stream<3, kAos> position(in.position, first);  // read only for a positional light
  const Stream<4, kAos> color(in.color, first);        // read only with colour material
  // A NaN colour comes out NaN (docs/STABILITY.md), which clamp01_finite would not keep.
  auto clamp = [](T v) { return kColorMaterial ? clamp01(v) : clamp01_finite(v); };
  float* __restrict dst = (out.front_primary ? out.front_primary : out.back_primary) + first * 4;
  // Colours go out through SoA arrays: written interleaved from this loop, GCC 12 stores them
  // element by element.
  // With specular, a holds the specular term's factor until the alpha goes in, and the powers
  // (raise) come between two loops.
  alignas(64) T r[kBlockSize], g[kBlockSize], bl[kBlockSize], a[kBlockSize];
  alignas(64) T specular_base[kSpecular ? kBlockSize : 1], specular_power[kSpecular ? kBlockSize : 1];

  auto eye_normal = [&](std::size_t i, T& x, T& y, T& z) {
    const T a = T(normal(0, i)), b = T(normal(1, i)), c = T(normal(2, i));
    x = (nm[0] * a + nm[3] * b + nm[6] * c) * normal_scale;
    y = (nm[1] * a + nm[4] * b + nm[7] * c) * normal_scale;
    z = (nm[2] * a + nm[5] * b + nm[8] * c) * normal_scale;
  };
  auto eye_position = [&](std::size_t i, T& x, T& y, T& z) {
    const T a = T(position(0, i)), b = T(position(1, i)), c = T(position(2, i));
    x = mv[0] * a + mv[4] * b + mv[8] * c + mv[12];
    y = mv[1] * a + mv[5] * b + mv[9] * c + mv[13];
    z = mv[2] * a + mv[6] * b + mv[10] * c + mv[14];
  };
  // run_block's range test, on the eye-space normal before normalisation and the position.
  auto needs_reference = [&](std::size_t i) {
    T x, y, z;
    eye_normal(i, x, y, z);
    bool bad = out_of_safe_range(x, y, z, nonzero(normal(0, i), normal(1, i), normal(2, i)));
    if constexpr (kPositional) {
      eye_position(i, x, y, z);
      bad = bad | out_of_safe_range(x, y, z, nonzero(position(0, i), position(1, i), position(2, i)));
    }
    return bad;
  };

  int relight_count = 0;
  const bool squared_base = squares_specular_base<kSpecular && kPositional, false>(p);
  // Not the shared division (Attenuation::Shared): in this one loop its longer chain, the
  // division waiting on d * den, made pos1 20% slower (in-cache, alternated runs).
  auto light = [&](auto squared, auto distance) __attribute__((always_inline)) {
    constexpr Attenuation kAttenuation = distance ? Attenuation::Divided : Attenuation::Constant;
    for (std::size_t i = 0; i < n; ++i) {
      T nx, ny, nz;
      eye_normal(i, nx, ny, nz);
      bool bad = out_of_safe_range(nx, ny, nz, nonzero(normal(0, i), normal(1, i), normal(2, i)));
      if constexpr (kNormalize) normalize3<M>(nx, ny, nz);
      T VPx = Px, VPy = Py, VPz = Pz, att = T(1);
      T n_dot_h = nx * Hx + ny * Hy + nz * Hz;
      if constexpr (kPositional) {
        T vx, vy, vz;
        eye_position(i, vx, vy, vz);
        bad = bad | out_of_safe_range(vx, vy, vz, nonzero(position(0, i), position(1, i), position(2, i)));
        light_vector<M, kAttenuation>(Px, Py, Pz, vx, vy, vz, k0, k1, k2, T(0), VPx, VPy, VPz, att);
        if constexpr (kSpecular && decltype(squared)::value) {
          n_dot_h = nx * VPx + ny * VPy + nz * (VPz + T(1));
        } else if constexpr (kSpecular) {
          n_dot_h = dot_unit<M>(nx, ny, nz, VPx, VPy, VPz + T(1));
        }
      }
      relight_count += bad ? 1 : 0;
      const T n_dot_VP = nx * VPx + ny * VPy + nz * VPz;
      const T diff = n_dot_VP > T(0) ? n_dot_VP : T(0);
      auto unlit_channel = [&](int c) {
        if constexpr (kColorMaterial) return E[c] + T(color(c, i)) * (Acs[c] + att * (A[c] + diff * D[c]));
        else return E[c] + att * (A[c] + diff * D[c]);
      };
      if constexpr (kSpecular) {  // clamped in the second loop, once the specular term is in
        r[i] = unlit_channel(0);
        g[i] = unlit_channel(1);
        bl[i] = unlit_channel(2);
        a[i] = n_dot_VP > T(0) ? att : T(0);  // the specular term's factor
        if constexpr (decltype(squared)::value)
          specular_base[i] = squared_cosine(n_dot_h, VPx * VPx + VPy * VPy + (VPz + T(1)) * (VPz + T(1)));
        else
          specular_base[i] = n_dot_h > T(0) ? n_dot_h : T(0);
      } else {
        r[i] = clamp(unlit_channel(0));
        g[i] = clamp(unlit_channel(1));
        bl[i] = clamp(unlit_channel(2));
      }
    }
  };
  with_flags(squared_base, kPositional && attenuated(l), light);
  if constexpr (kSpecular) {
    raise_specular<M>(p, specular_base, specular_power, n, squared_base);
    for (std::size_t i = 0; i < n; ++i) {
      const T k = held(a[i] * held(specular_power[i]));
      r[i] = clamp(r[i] + merge * (k * S[0]));
      g[i] = clamp(g[i] + merge * (k * S[1]));
      bl[i] = clamp(bl[i] + merge * (k * S[2]));
    }
  }
  if constexpr (kColorMaterial) {
    for (std::size_t i = 0; i < n; ++i) a[i] = clamp01(T(color(3, i)));
  } else {
    std::fill_n(a, n, alpha);
  }
  const bool stream = streams_outputs(in);
  store_rgba(dst, r, g, bl, a, n, stream);
  if (out.front_primary && out.back_primary)  // one face: back = front
    store_rgba(out.back_primary + first * 4, r, g, bl, a, n, stream);
  if (stream && relight_count > 0) store_fence();  // the streamed lines out before the reference's stores
  if (relight_count > 0)
    for (std::size_t i = 0; i < n; ++i)
      if (needs_reference(i)) light_with_reference(p, in, first + i, out);
}

// The single-light pass for a plan with one_light and these buffers, or null where their layout
// needs run_block (a OneLightChooser).
template <class T, Tier kTier>
BlockFunction one_light_function(const BatchPlanData& p, const BatchInput& in, const BatchOutput& out) {
  if (in.position[3].data != nullptr) return nullptr;
  if (out.front_secondary || out.back_secondary || out.front_primary_rgba8 || out.back_primary_rgba8 ||
      out.front_secondary_rgba8 || out.back_secondary_rgba8 || !(out.front_primary || out.back_primary))
    return nullptr;
  const PlannedLight& l = p.lights.front();
  const bool positional = (l.kernel & 1) != 0, specular = (l.kernel & 4) != 0;
  const Layout normals = layout_of(in.normal, 3);
  const Layout positions = positional ? layout_of(in.position, 3) : normals;
  if (normals == Layout::Other || positions != normals) return nullptr;
  // Colour material needs the colours per vertex, laid out as the normals are.
  const bool colour = p.color_material[0].any();
  if (colour && (in.color[0].data == nullptr || layout_of(in.color, 4) != normals)) return nullptr;
  const int index = int(positional) | int(specular) << 1 | int(p.normalize) << 2 | int(normals == Layout::Aos) << 3 |
                    int(colour) << 4;
  static constexpr auto kTable = []<int... kI>(std::integer_sequence<int, kI...>) {
    return std::array<BlockFunction, sizeof...(kI)>{&one_light_block<T, kTier, (kI & 1) != 0, (kI & 2) != 0,
                                                                      (kI & 4) != 0, (kI & 8) != 0, (kI & 16) != 0>...};
  }(std::make_integer_sequence<int, 32>());
  return kTable[static_cast<std::size_t>(index)];
}

template <class T, Tier kTier>
void run_block(const BatchPlanData& p, const BatchInput& in, std::size_t first, std::size_t n, const BatchOutput& out) {
  using M = Math<T, kTier>;
  static constexpr auto kKernels = make_kernel_table<T, kTier>(std::make_integer_sequence<int, 64>());
  Block<T>& b = thread_block<T>();

  // 1. Copy the block's attributes into SoA arrays (strided reads, whatever the layout), then
  // 2. transform them in place: eye-space position, dehomogenised (section 2.14.1), and normal
  // (section 2.11.3). Keeping the strides out of the arithmetic lets step 2 vectorise.
  const bool has_w = in.position[3].data != nullptr;
  gather_components<T>(in.position, has_w ? 4 : 3, first, n, {b.vx, b.vy, b.vz, b.ca});  // ca: free until colours
  gather_components<T>(in.normal, 3, first, n, {b.nx, b.ny, b.nz, nullptr});

  T mv[16], nm[9];
  for (int i = 0; i < 16; ++i) mv[i] = T(p.modelview[i]);
  for (int i = 0; i < 9; ++i) nm[i] = T(p.normal_matrix[i]);
  const bool divide = !p.affine || has_w;
  const bool normalize = p.normalize;
  const T normal_scale = T(p.normal_scale);
  T* __restrict bvx = b.vx;
  T* __restrict bvy = b.vy;
  T* __restrict bvz = b.vz;
  if (!has_w) std::fill_n(b.ca, n, T(1));
  const T* __restrict bw = b.ca;
  // One loop per case, with no select on `divide` and no conditional load of w inside: GCC 12
  // vectorises neither (-fopt-info-vec), and this loop runs for every vertex.
  // The range test below needs to know which object-space vectors were zero: 1 or 0 in ex
  // (positions) and ey (normals), free until the local viewer's vectors.
  T* __restrict position_nonzero = b.ex;
  T* __restrict normal_nonzero = b.ey;
  auto transform = [&](auto divide_by_w) {
    for (std::size_t i = 0; i < n; ++i) {
      const T x = bvx[i], y = bvy[i], z = bvz[i], w = bw[i];
      position_nonzero[i] = nonzero(x, y, z) ? T(1) : T(0);
      const T ex = mv[0] * x + mv[4] * y + mv[8] * z + mv[12] * w;
      const T ey = mv[1] * x + mv[5] * y + mv[9] * z + mv[13] * w;
      const T ez = mv[2] * x + mv[6] * y + mv[10] * z + mv[14] * w;
      if constexpr (decltype(divide_by_w)::value) {
        const T inv_w = T(1) / (mv[3] * x + mv[7] * y + mv[11] * z + mv[15] * w);
        bvx[i] = ex * inv_w;
        bvy[i] = ey * inv_w;
        bvz[i] = ez * inv_w;
      } else {
        bvx[i] = ex;
        bvy[i] = ey;
        bvz[i] = ez;
      }
    }
  };
  with_flag(divide, transform);
  T* __restrict bnx = b.nx;
  T* __restrict bny = b.ny;
  T* __restrict bnz = b.nz;
  // Vertices the kernels cannot light in T: an eye-space position or normal whose absolute
  // components sum to more than kSafeMax or to less than kSafeMin (to zero only where the
  // object-space vector was zero), or that is not finite (a NaN or inf carries through the sum),
  // or a vertex at w = 0 (its xyz/w is not). The scalar reference relights them after the block
  // is stored; ordinary data pays one vectorised pass and no calls.
  alignas(64) std::uint8_t relight[kBlockSize];
  int relight_count = 0;
  {
    // Two loops rather than a select on `normalize` inside one, which would not vectorise.
    for (std::size_t i = 0; i < n; ++i) {
      const T a = bnx[i], c1 = bny[i], c2 = bnz[i];
      normal_nonzero[i] = nonzero(a, c1, c2) ? T(1) : T(0);
      bnx[i] = (nm[0] * a + nm[3] * c1 + nm[6] * c2) * normal_scale;
      bny[i] = (nm[1] * a + nm[4] * c1 + nm[7] * c2) * normal_scale;
      bnz[i] = (nm[2] * a + nm[5] * c1 + nm[8] * c2) * normal_scale;
    }
    // A loop of its own: folded into the one above, GCC 12 vectorises neither (-fopt-info-vec).
    for (std::size_t i = 0; i < n; ++i) {
      // Bitwise, not ||: both sides are evaluated and the loop stays free of branches.
      const bool bad = (int(out_of_safe_range(bvx[i], bvy[i], bvz[i], position_nonzero[i] != T(0))) |
                        int(out_of_safe_range(bnx[i], bny[i], bnz[i], normal_nonzero[i] != T(0)))) != 0;
      relight[i] = bad ? 1 : 0;
      relight_count += bad ? 1 : 0;
    }
    // A light with k0 = 0 exactly at a vertex: att = 1/0 there.
    for (const PlannedLight& l : p.lights) {
      if (!l.zero_k0) continue;
      const T Px = T(l.position[0]), Py = T(l.position[1]), Pz = T(l.position[2]);
      for (std::size_t i = 0; i < n; ++i) {
        const bool at_light = bvx[i] == Px && bvy[i] == Py && bvz[i] == Pz;
        relight_count += at_light && !relight[i] ? 1 : 0;
        relight[i] = at_light ? 1 : relight[i];
      }
    }
  }
  if (p.local_viewer) {  // once per vertex here rather than once per light in light_block
    T* __restrict bex = b.ex;
    T* __restrict bey = b.ey;
    T* __restrict bez = b.ez;
    for (std::size_t i = 0; i < n; ++i) {
      T x = -bvx[i], y = -bvy[i], z = -bvz[i];
      normalize3<M>(x, y, z);
      bex[i] = x;
      bey[i] = y;
      bez[i] = z;
    }
  }
  if (normalize) {
    for (std::size_t i = 0; i < n; ++i) {
      T x = bnx[i], y = bny[i], z = bnz[i];
      normalize3<M>(x, y, z);
      bnx[i] = x;
      bny[i] = y;
      bnz[i] = z;
    }
  }
  const bool has_color = in.color[0].data != nullptr;
  if (has_color) {
    gather_components<T>(in.color, 4, first, n, {b.cr, b.cg, b.cb, b.ca});
  } else {
    std::fill_n(b.cr, n, T(in.current_color.r));
    std::fill_n(b.cg, n, T(in.current_color.g));
    std::fill_n(b.cb, n, T(in.current_color.b));
    std::fill_n(b.ca, n, T(in.current_color.a));
  }

  // Scene colour e_cm + a_cm * a_cs per face, from constants or the vertex colour; a primary
  // sum taken without the colour (colour_after_sums) starts from a_cs, and e_cm joins it later.
  for (int f = 0; f < p.faces; ++f) {
    const ColorMaterialKey& cm = p.color_material[f];
    for (int c = 0; c < 3; ++c) {
      const T e = T(p.emission[f][c]), am = T(p.ambient_material[f][c]), acs = T(p.scene_ambient[c]);
      const T* col = c == 0 ? b.cr : c == 1 ? b.cg : b.cb;
      T* pri = b.pri[f][c];
      if (p.colour_after_sums && cm.ambient)
        std::fill_n(pri, n, acs);
      else
        for (std::size_t i = 0; i < n; ++i) pri[i] = (cm.emission ? col[i] : e) + (cm.ambient ? col[i] : am) * acs;
      std::fill_n(b.spec[f][c], n, T(0));
    }
  }

  const std::size_t next = first + n;
  const InputLines next_lines = input_lines(in, next, next < in.count ? std::min(n, in.count - next) : 0);
  for (std::size_t j = 0; j < p.lights.size(); ++j) {
    prefetch_slice(next_lines, j, p.lights.size());
    const PlannedLight& l = p.lights[j];
    kKernels[static_cast<std::size_t>(l.kernel)](p, l, b, n);
  }

  // The sums the colour tracks, times the colour: a_cm = d_cm = colour, e_cm constant, or s_cm =
  // colour. Finite sums (colour_after_sums_fits), so a zero colour gives 0.
  if (p.colour_after_sums) {
    for (int f = 0; f < p.faces; ++f) {
      const ColorMaterialKey& cm = p.color_material[f];
      for (int c = 0; c < 3; ++c) {
        const T* __restrict col = c == 0 ? b.cr : c == 1 ? b.cg : b.cb;
        T* __restrict pri = b.pri[f][c];
        T* __restrict spec = b.spec[f][c];
        const T e = T(p.emission[f][c]);
        if (cm.ambient)
          for (std::size_t i = 0; i < n; ++i) pri[i] = e + col[i] * pri[i];
        if (cm.specular)
          for (std::size_t i = 0; i < n; ++i) spec[i] = col[i] * spec[i];
      }
    }
  }

  // Clamp in place (SoA, vectorised), then interleave into each requested output with one plain
  // loop apiece. Without separate specular the specular sum joins the primary colour.
  for (int f = 0; f < p.faces; ++f) {
    const T merge = p.separate_specular ? T(0) : T(1);
    const T keep = T(1) - merge;
    T* __restrict r = b.pri[f][0];
    T* __restrict g = b.pri[f][1];
    T* __restrict bl = b.pri[f][2];
    T* __restrict sr = b.spec[f][0];
    T* __restrict sg = b.spec[f][1];
    T* __restrict sb = b.spec[f][2];
    clamp_sums(r, g, bl, sr, sg, sb, merge, keep, n);
  }
  const bool stream = streams_outputs(in);
  T* __restrict alpha = b.vx;  // free now: the per-face alpha, d_cm's or the vertex colour's
  T* __restrict zero = b.vy;   // the secondary colours' alpha
  if (out.front_secondary || out.back_secondary || out.front_secondary_rgba8 || out.back_secondary_rgba8)
    std::fill_n(zero, n, T(0));
  for (int f = 0; f < 2; ++f) {
    const int src = p.faces == 2 ? f : 0;  // one-sided: back = front
    float* pri_out = f == 0 ? out.front_primary : out.back_primary;
    float* sec_out = f == 0 ? out.front_secondary : out.back_secondary;
    std::uint8_t* pri8 = f == 0 ? out.front_primary_rgba8 : out.back_primary_rgba8;
    std::uint8_t* sec8 = f == 0 ? out.front_secondary_rgba8 : out.back_secondary_rgba8;
    if (!pri_out && !pri8 && !sec_out && !sec8) continue;
    const T a_const = T(p.alpha[src]);
    const T* __restrict ca = b.ca;
    if (p.color_material[src].diffuse)
      for (std::size_t i = 0; i < n; ++i) alpha[i] = clamp01(ca[i]);
    else
      std::fill_n(alpha, n, clamp01(a_const));
    if (pri_out) store_rgba(pri_out + first * 4, b.pri[src][0], b.pri[src][1], b.pri[src][2], alpha, n, stream);
    if (sec_out) store_rgba(sec_out + first * 4, b.spec[src][0], b.spec[src][1], b.spec[src][2], zero, n, stream);
    if (pri8) store_rgba8(pri8 + first * 4, b.pri[src][0], b.pri[src][1], b.pri[src][2], alpha, n);
    if (sec8) store_rgba8(sec8 + first * 4, b.spec[src][0], b.spec[src][1], b.spec[src][2], zero, n);
  }
  if (relight_count > 0) {
    if (stream) store_fence();
    for (std::size_t i = 0; i < n; ++i)
      if (relight[i]) light_with_reference(p, in, first + i, out);
  }
}

// Lighting off: the current colour passes through, clamped (section 2.14).
void pass_through_block(const BatchPlanData&, const BatchInput& in, std::size_t first, std::size_t n,
                        const BatchOutput& out) {
  const bool has_color = in.color[0].data != nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t v = first + i;
    float c[4];
    for (int k = 0; k < 4; ++k)
      c[k] = std::min(std::max(has_color ? in.color[k][v] : in.current_color[k], 0.0f), 1.0f);
    for (float* o : {out.front_primary, out.back_primary})
      if (o) std::copy(c, c + 4, o + v * 4);
    for (float* o : {out.front_secondary, out.back_secondary})
      if (o) std::fill(o + v * 4, o + v * 4 + 4, 0.0f);
    for (std::uint8_t* o : {out.front_primary_rgba8, out.back_primary_rgba8})
      if (o)
        for (int k = 0; k < 4; ++k) o[v * 4 + k] = unorm8(c[k]);
    for (std::uint8_t* o : {out.front_secondary_rgba8, out.back_secondary_rgba8})
      if (o) std::fill(o + v * 4, o + v * 4 + 4, std::uint8_t(0));
  }
}

}  // namespace

IsaKernels kernels(Tier tier, bool lighting) {
  if (!lighting) return {&pass_through_block, nullptr};
  switch (tier) {
    // No single-light pass for double: GCC 12 does not vectorise its float-to-double
    // interleaved loads, and the block kernels do better.
    case Tier::Double: return {&run_block<double, Tier::Double>, nullptr};
    case Tier::Exact: return {&run_block<float, Tier::Exact>, &one_light_function<float, Tier::Exact>};
    case Tier::Fast: return {&run_block<float, Tier::Fast>, &one_light_function<float, Tier::Fast>};
  }
  return {};
}

}  // namespace ffl::FFL_KERNEL_NAMESPACE
