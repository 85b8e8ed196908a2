// CPU stage: the batch kernel of GL 2.1 section 2.14.1, written once as structure-of-arrays
// loops over blocks of kBlockSize vertices, light by light. Each per-ISA translation unit
// includes this file inside its own namespace (FFL_KERNEL_NAMESPACE) and compiles it with that
// ISA's flags; the loops vectorise there. No include guard: that is the point.
//
// Per light, the kernel is specialised on (positional, spot, specular, local viewer, two-sided);
// attenuation and colour material are loop-invariant flags the compiler unswitches.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "batch_plan.h"
#include "fast_math.h"

namespace ffl::FFL_KERNEL_NAMESPACE {
namespace {

template <class T, Tier kTier>
struct Math {
  static T pow(T x, T y) {
    if constexpr (kTier == Tier::Double) return x > T(0) ? std::pow(x, y) : (y == T(0) ? T(1) : T(0));
    else return fast_math::pow_nonnegative<kTier == Tier::Exact>(x, y);
  }
  static T rsqrt(T x) {
    if constexpr (kTier == Tier::Double) return T(1) / std::sqrt(x);
    else return fast_math::rsqrt<kTier == Tier::Exact>(x);
  }
};

// The block's working set: eye-space positions and normals, colours, and the running sums.
template <class T>
struct Block {
  alignas(64) T vx[kBlockSize], vy[kBlockSize], vz[kBlockSize];
  alignas(64) T nx[kBlockSize], ny[kBlockSize], nz[kBlockSize];
  alignas(64) T cr[kBlockSize], cg[kBlockSize], cb[kBlockSize], ca[kBlockSize];
  // [face][channel]: primary and specular sums
  alignas(64) T pri[2][3][kBlockSize];
  alignas(64) T spec[2][3][kBlockSize];
};

// The three colour terms of one light for one face: constant, or light colour x vertex colour.
template <class T>
struct Terms {
  T a[3], d[3], s[3];
  bool cm_a, cm_d, cm_s;
};

template <class T>
Terms<T> terms_for(const BatchPlanData& p, const PlannedLight& l, int face) {
  Terms<T> t;
  for (int c = 0; c < 3; ++c) {
    t.a[c] = T(l.ambient[face][c]);
    t.d[c] = T(l.diffuse[face][c]);
    t.s[c] = T(l.specular[face][c]);
  }
  t.cm_a = p.color_material[face].ambient;
  t.cm_d = p.color_material[face].diffuse;
  t.cm_s = p.color_material[face].specular;
  return t;
}

template <class T, Tier kTier, bool kPositional, bool kSpot, bool kSpecular, bool kLocalViewer, bool kTwoSide>
void light_block(const BatchPlanData& p, const PlannedLight& l, Block<T>& b, std::size_t n) {
  using M = Math<T, kTier>;
  const T Px = T(l.position[0]), Py = T(l.position[1]), Pz = T(l.position[2]);
  const T Hx = T(l.half[0]), Hy = T(l.half[1]), Hz = T(l.half[2]);
  const T Sx = T(l.spot_direction[0]), Sy = T(l.spot_direction[1]), Sz = T(l.spot_direction[2]);
  const T cos_cutoff = T(l.cos_cutoff), spot_exponent = T(l.spot_exponent);
  const T k0 = T(l.k[0]), k1 = T(l.k[1]), k2 = T(l.k[2]);
  const bool attenuated = l.attenuated;
  const Terms<T> f = terms_for<T>(p, l, 0);
  const Terms<T> k = terms_for<T>(p, l, kTwoSide ? 1 : 0);
  const T s_front = T(p.shininess[0]), s_back = T(p.shininess[kTwoSide ? 1 : 0]);

  for (std::size_t i = 0; i < n; ++i) {
    T VPx = Px, VPy = Py, VPz = Pz, att = T(1);
    if constexpr (kPositional) {
      VPx = Px - b.vx[i];
      VPy = Py - b.vy[i];
      VPz = Pz - b.vz[i];
      const T d2 = VPx * VPx + VPy * VPy + VPz * VPz;
      const T inv_d = d2 > T(0) ? M::rsqrt(d2) : T(0);
      VPx *= inv_d;
      VPy *= inv_d;
      VPz *= inv_d;
      if (attenuated) att = T(1) / (k0 + k1 * (d2 * inv_d) + k2 * d2);
    }
    if constexpr (kSpot) {
      const T c = -(VPx * Sx + VPy * Sy + VPz * Sz);
      att *= c >= cos_cutoff ? M::pow(c > T(0) ? c : T(0), spot_exponent) : T(0);
    }
    const T n_dot_VP = b.nx[i] * VPx + b.ny[i] * VPy + b.nz[i] * VPz;
    T n_dot_h = T(0);
    if constexpr (kSpecular) {
      T hx = Hx, hy = Hy, hz = Hz;
      if constexpr (kPositional || kLocalViewer) {
        T ex = T(0), ey = T(0), ez = T(1);
        if constexpr (kLocalViewer) {
          const T e2 = b.vx[i] * b.vx[i] + b.vy[i] * b.vy[i] + b.vz[i] * b.vz[i];
          const T inv_e = e2 > T(0) ? M::rsqrt(e2) : T(0);
          ex = -b.vx[i] * inv_e;
          ey = -b.vy[i] * inv_e;
          ez = -b.vz[i] * inv_e;
        }
        hx = VPx + ex;
        hy = VPy + ey;
        hz = VPz + ez;
        const T h2 = hx * hx + hy * hy + hz * hz;
        const T inv_h = h2 > T(0) ? M::rsqrt(h2) : T(0);
        hx *= inv_h;
        hy *= inv_h;
        hz *= inv_h;
      }
      n_dot_h = b.nx[i] * hx + b.ny[i] * hy + b.nz[i] * hz;
    }
    // A light with att * spot = 0 adds nothing, even where its specular term overflowed.
    const bool lit = att != T(0);
    const T color[3] = {b.cr[i], b.cg[i], b.cb[i]};

    auto face = [&](int fi, const Terms<T>& t, T ndvp, T ndh, T shininess) {
      const T diff = ndvp > T(0) ? ndvp : T(0);
      T spec = T(0);
      if constexpr (kSpecular) spec = ndvp > T(0) ? M::pow(ndh > T(0) ? ndh : T(0), shininess) : T(0);
      for (int c = 0; c < 3; ++c) {
        const T a = t.cm_a ? t.a[c] * color[c] : t.a[c];
        const T d = t.cm_d ? t.d[c] * color[c] : t.d[c];
        b.pri[fi][c][i] += lit ? att * (a + diff * d) : T(0);
        if constexpr (kSpecular) {
          const T s = t.cm_s ? t.s[c] * color[c] : t.s[c];
          b.spec[fi][c][i] += lit ? att * spec * s : T(0);
        }
      }
    };
    face(0, f, n_dot_VP, n_dot_h, s_front);
    if constexpr (kTwoSide) face(1, k, -n_dot_VP, -n_dot_h, s_back);
  }
}

template <class T, Tier kTier>
using LightKernel = void (*)(const BatchPlanData&, const PlannedLight&, Block<T>&, std::size_t);

// Table of all 32 specialisations, indexed by light_kernel_index().
template <class T, Tier kTier, int kIndex>
constexpr LightKernel<T, kTier> kernel_at() {
  return &light_block<T, kTier, (kIndex & 1) != 0, (kIndex & 2) != 0, (kIndex & 4) != 0, (kIndex & 8) != 0,
                      (kIndex & 16) != 0>;
}

template <class T, Tier kTier, int... kIndices>
constexpr auto make_kernel_table(std::integer_sequence<int, kIndices...>) {
  return std::array<LightKernel<T, kTier>, sizeof...(kIndices)>{kernel_at<T, kTier, kIndices>()...};
}

template <class T, Tier kTier>
void run_block(const BatchPlanData& p, const BatchInput& in, std::size_t first, std::size_t n, const BatchOutput& out) {
  using M = Math<T, kTier>;
  static constexpr auto kKernels = make_kernel_table<T, kTier>(std::make_integer_sequence<int, 32>());
  static thread_local Block<T> b;

  // Eye-space position (dehomogenised, section 2.14.1) and normal (section 2.11.3).
  T mv[16], nm[9];
  for (int i = 0; i < 16; ++i) mv[i] = T(p.modelview[i]);
  for (int i = 0; i < 9; ++i) nm[i] = T(p.normal_matrix[i]);
  const bool has_w = in.position[3].data != nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t v = first + i;
    const T x = T(in.position[0][v]), y = T(in.position[1][v]), z = T(in.position[2][v]);
    const T w = has_w ? T(in.position[3][v]) : T(1);
    T ex = mv[0] * x + mv[4] * y + mv[8] * z + mv[12] * w;
    T ey = mv[1] * x + mv[5] * y + mv[9] * z + mv[13] * w;
    T ez = mv[2] * x + mv[6] * y + mv[10] * z + mv[14] * w;
    if (!p.affine || has_w) {
      const T ew = mv[3] * x + mv[7] * y + mv[11] * z + mv[15] * w;
      const T inv_w = T(1) / ew;
      ex *= inv_w;
      ey *= inv_w;
      ez *= inv_w;
    }
    b.vx[i] = ex;
    b.vy[i] = ey;
    b.vz[i] = ez;
    const T a = T(in.normal[0][v]), bb = T(in.normal[1][v]), c = T(in.normal[2][v]);
    T nx = nm[0] * a + nm[3] * bb + nm[6] * c;
    T ny = nm[1] * a + nm[4] * bb + nm[7] * c;
    T nz = nm[2] * a + nm[5] * bb + nm[8] * c;
    if (p.normalize) {
      const T len2 = nx * nx + ny * ny + nz * nz;
      const T inv = len2 > T(0) ? M::rsqrt(len2) : T(0);
      nx *= inv;
      ny *= inv;
      nz *= inv;
    } else {
      const T scale = T(p.normal_scale);
      nx *= scale;
      ny *= scale;
      nz *= scale;
    }
    b.nx[i] = nx;
    b.ny[i] = ny;
    b.nz[i] = nz;
  }
  const bool has_color = in.color[0].data != nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t v = first + i;
    b.cr[i] = has_color ? T(in.color[0][v]) : T(in.current_color.r);
    b.cg[i] = has_color ? T(in.color[1][v]) : T(in.current_color.g);
    b.cb[i] = has_color ? T(in.color[2][v]) : T(in.current_color.b);
    b.ca[i] = has_color ? T(in.color[3][v]) : T(in.current_color.a);
  }

  // Scene colour e_cm + a_cm * a_cs per face, from constants or the vertex colour.
  for (int f = 0; f < p.faces; ++f) {
    const ColorMaterialKey& cm = p.color_material[f];
    for (int c = 0; c < 3; ++c) {
      const T e = T(p.emission[f][c]), am = T(p.ambient_material[f][c]), acs = T(p.scene_ambient[c]);
      const T* col = c == 0 ? b.cr : c == 1 ? b.cg : b.cb;
      T* pri = b.pri[f][c];
      T* spec = b.spec[f][c];
      for (std::size_t i = 0; i < n; ++i) {
        pri[i] = (cm.emission ? col[i] : e) + (cm.ambient ? col[i] : am) * acs;
        spec[i] = T(0);
      }
    }
  }

  for (const PlannedLight& l : p.lights) kKernels[static_cast<std::size_t>(l.kernel)](p, l, b, n);

  // Clamp and store: RGBA floats and/or RGBA8, primary and secondary, per face.
  for (int f = 0; f < 2; ++f) {
    const int src = p.faces == 2 ? f : 0;  // one-sided: back = front
    float* pri_out = f == 0 ? out.front_primary : out.back_primary;
    float* sec_out = f == 0 ? out.front_secondary : out.back_secondary;
    std::uint8_t* pri8 = f == 0 ? out.front_primary_rgba8 : out.back_primary_rgba8;
    std::uint8_t* sec8 = f == 0 ? out.front_secondary_rgba8 : out.back_secondary_rgba8;
    if (!pri_out && !sec_out && !pri8 && !sec8) continue;
    const bool alpha_from_color = p.color_material[src].diffuse;
    const T alpha = T(p.alpha[src]);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t v = (first + i) * 4;
      T pr[4], sr[3];
      for (int c = 0; c < 3; ++c) {
        T pc = b.pri[src][c][i], sc = b.spec[src][c][i];
        if (!p.separate_specular) {
          pc += sc;
          sc = T(0);
        }
        pr[c] = std::min(std::max(pc, T(0)), T(1));
        sr[c] = std::min(std::max(sc, T(0)), T(1));
      }
      pr[3] = std::min(std::max(alpha_from_color ? b.ca[i] : alpha, T(0)), T(1));
      if (pri_out)
        for (int c = 0; c < 4; ++c) pri_out[v + c] = float(pr[c]);
      if (sec_out) {
        for (int c = 0; c < 3; ++c) sec_out[v + c] = float(sr[c]);
        sec_out[v + 3] = 0.0f;
      }
      if (pri8)
        for (int c = 0; c < 4; ++c) pri8[v + c] = static_cast<std::uint8_t>(float(pr[c]) * 255.0f + 0.5f);
      if (sec8) {
        for (int c = 0; c < 3; ++c) sec8[v + c] = static_cast<std::uint8_t>(float(sr[c]) * 255.0f + 0.5f);
        sec8[v + 3] = 0;
      }
    }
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
        for (int k = 0; k < 4; ++k) o[v * 4 + k] = static_cast<std::uint8_t>(c[k] * 255.0f + 0.5f);
    for (std::uint8_t* o : {out.front_secondary_rgba8, out.back_secondary_rgba8})
      if (o) std::fill(o + v * 4, o + v * 4 + 4, std::uint8_t(0));
  }
}

}  // namespace

BlockFunction block_function(Tier tier, bool lighting) {
  if (!lighting) return &pass_through_block;
  switch (tier) {
    case Tier::Double: return &run_block<double, Tier::Double>;
    case Tier::Exact: return &run_block<float, Tier::Exact>;
    case Tier::Fast: return &run_block<float, Tier::Fast>;
  }
  return nullptr;
}

}  // namespace ffl::FFL_KERNEL_NAMESPACE
