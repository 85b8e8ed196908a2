// CPU stage: BatchLighter. prepare() turns a LightingState into a plan (constants in double,
// one kernel per light chosen from its key bits, one ISA); run() splits the vertices into
// fixed blocks, which threads claim in runs as they go. The only place that picks an ISA.
#include "ffl/batch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define FFL_X86_FLOAT_CONTROL 1  // MXCSR and sfence
#endif

#include "batch_plan.h"
#include "ffl/cpu.h"

namespace ffl {

const char* tier_name(Tier tier) {
  switch (tier) {
    case Tier::Double: return "double";
    case Tier::Exact: return "exact";
    case Tier::Fast: return "fast";
  }
  return "?";
}

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::Baseline: return "baseline";
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
  }
  return "?";
}

bool isa_supported(Isa isa) {
#if defined(__x86_64__) && defined(FFL_HAVE_X86_KERNELS)
  __builtin_cpu_init();
  switch (isa) {
    case Isa::Baseline: return true;
    case Isa::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Isa::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  }
  return false;
#else
  return isa == Isa::Baseline;
#endif
}

Isa best_isa() {
  for (Isa isa : {Isa::Avx512, Isa::Avx2})
    if (isa_supported(isa)) return isa;
  return Isa::Baseline;
}

int light_kernel_index(bool positional, bool spot, bool specular, bool local_viewer, bool two_side,
                       bool color_material) {
  return int(positional) | int(spot) << 1 | int(specular) << 2 | int(local_viewer) << 3 | int(two_side) << 4 |
         int(color_material) << 5;
}

BatchInput BatchInput::aos(std::size_t count, const float* positions, int position_components, const float* normals,
                           const float* colors) {
  BatchInput in;
  in.count = count;
  for (int c = 0; c < std::min(position_components, 4); ++c) in.position[c] = {positions + c, position_components};
  for (int c = 0; c < 3; ++c) in.normal[c] = {normals + c, 3};
  if (colors)
    for (int c = 0; c < 4; ++c) in.color[c] = {colors + c, 4};
  return in;
}

BatchInput BatchInput::soa(std::size_t count, const float* x, const float* y, const float* z, const float* nx,
                           const float* ny, const float* nz, const float* r, const float* g, const float* b,
                           const float* a) {
  BatchInput in;
  in.count = count;
  in.position[0] = {x, 1};
  in.position[1] = {y, 1};
  in.position[2] = {z, 1};
  in.normal[0] = {nx, 1};
  in.normal[1] = {ny, 1};
  in.normal[2] = {nz, 1};
  if (r && g && b && a) {
    in.color[0] = {r, 1};
    in.color[1] = {g, 1};
    in.color[2] = {b, 1};
    in.color[3] = {a, 1};
  }
  return in;
}

namespace {

void store3(double out[3], const glm::dvec3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

glm::dvec3 unit(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0 ? v / len : v;
}

// How far the kernels widen the spot cone: the error of their c = -VP.s, so that a vertex the
// spec lights (c >= cos(cutoff)) is never dropped by rounding (docs/STABILITY.md, policy 6).
double cone_tolerance(Tier tier) {
  switch (tier) {
    case Tier::Double: return 0x1p-40;
    case Tier::Exact: return 0x1p-21;
    case Tier::Fast: return 0x1p-16;
  }
  return 0;
}

// light_vector's shared division: with den' = s * (k0 + k1 d + k2 d^2), one reciprocal
// r = 1 / (d * den') gives 1/d = den' * r and the attenuation s * (d * r). That needs d * den'
// and den' normal floats, with normal reciprocals, at every d the kernels meet: d <= 2^42 (a
// light and a vertex each within kSafeMax) and d >= 2^-75 unless d^2 is zero (the smallest
// subnormal's square root). s is the power of two that centres d * den's range in float's, and
// 0 where the range does not fit (a quadratic coefficient above about 2^50 with k0 = 1, or
// k0 = 0 with a small k1), or s or a scaled coefficient would leave float's normal range.
double shared_division_scale(const double k[3]) {
  constexpr double kMinDistance = 0x1p-75, kMaxDistance = 0x1p42;
  auto product = [&](double d) { return d * (k[0] + k[1] * d + k[2] * d * d); };
  const double lo = product(kMinDistance), hi = product(kMaxDistance);
  if (!(lo > 0 && hi < std::numeric_limits<double>::infinity())) return 0;  // also NaN
  const double s = std::ldexp(1.0, int(std::lround(-0.5 * (std::log2(lo) + std::log2(hi)))));
  if (!(s >= 0x1p-126 && s <= 0x1p126 && s * lo >= 0x1p-125 && s * hi <= 0x1p125)) return 0;
  for (int i = 0; i < 3; ++i)
    if (k[i] != 0 && !(s * k[i] >= 0x1p-126)) return 0;
  return s;
}

// Whether BatchPlanData::colour_after_sums may apply: on each face colour material tracks whole
// sums (ambient with diffuse, or neither of them), and each sum it tracks stays below float's
// range at every vertex the kernels light. Bounds per light, each doubled for the spot power
// and rounding: attenuation 1/k0 (1 for a directional light; none where k0 = 0); n.VP, |n|:
// about 1 normalised, else kSafeMax after the range test; the specular power about 1
// normalised, else unbounded (it is held at float's largest).
bool colour_after_sums_fits(const BatchPlanData& p) {
  bool tracked = false;
  for (int f = 0; f < p.faces; ++f) {
    const ColorMaterialKey& cm = p.color_material[f];
    if (cm.ambient != cm.diffuse) return false;
    tracked = tracked || cm.any();
  }
  if (!tracked) return false;
  constexpr double kInf = std::numeric_limits<double>::infinity(), kLimit = 0x1p120;
  const double normal_max = p.normalize ? 2 : 2 * kSafeMax, power_max = p.normalize ? 2 : kInf;
  auto times = [](double bound, double term) { return term == 0 ? 0 : bound * std::abs(term); };
  for (int f = 0; f < p.faces; ++f) {
    double primary[3], secondary[3] = {};
    for (int c = 0; c < 3; ++c) primary[c] = std::abs(p.scene_ambient[c]);
    for (std::size_t j = 0; j < p.lights.size(); ++j) {
      const PlannedLight& l = p.lights[j];
      const double* k = l.k;
      double att = 2;
      if (p.key.lights[j].positional) att = k[0] > 0 && k[1] >= 0 && k[2] >= 0 ? 2 / k[0] : kInf;
      for (int c = 0; c < 3; ++c) {
        primary[c] += times(att, l.ambient[f][c]) + times(att * normal_max, l.diffuse[f][c]);
        secondary[c] += times(att * power_max, l.specular[f][c]);
      }
    }
    const ColorMaterialKey& cm = p.color_material[f];
    for (int c = 0; c < 3; ++c)
      if ((cm.ambient && !(primary[c] <= kLimit)) || (cm.specular && !(secondary[c] <= kLimit))) return false;
  }
  return true;
}

IsaKernels kernels_for(Isa isa, Tier tier, bool lighting) {
  switch (isa) {
#if defined(FFL_HAVE_X86_KERNELS)
    case Isa::Avx2: return kernels_avx2(tier, lighting);
    case Isa::Avx512: return kernels_avx512(tier, lighting);
#endif
    default: return kernels_baseline(tier, lighting);
  }
}

// The values of a light that depend on the light alone (its position, cone and attenuation
// are in eye space already): unchanged while the light is.
void plan_light_geometry(PlannedLight& l, const Light& light, const LightKey& lk, Tier tier) {
  l = PlannedLight{};
  const glm::dvec4 P(light.position);
  if (lk.positional) {
    store3(l.position, glm::dvec3(P) / P.w);
  } else {
    const glm::dvec3 VP = unit(glm::dvec3(P));
    store3(l.position, VP);
    store3(l.half, unit(VP + glm::dvec3(0, 0, 1)));
  }
  l.k[0] = light.constant_attenuation;
  l.k[1] = light.linear_attenuation;
  l.k[2] = light.quadratic_attenuation;
  if (lk.positional && attenuated(l) && tier != Tier::Double) l.division_scale = shared_division_scale(l.k);
  l.zero_k0 = lk.positional && l.k[0] == 0;
  if (lk.spot) {
    store3(l.spot_direction, unit(glm::dvec3(light.spot_direction)));
    l.cos_cutoff = std::cos(double(light.spot_cutoff) * std::numbers::pi / 180.0) - cone_tolerance(tier);
    l.spot_exponent = light.spot_exponent;
    l.spot_whole = whole_exponent(light.spot_exponent);
  }
}

// Bit for bit, so that a zero's sign or a NaN's payload counts as a change.
template <class T>
bool same_bits(const T& a, const T& b) {
  static_assert(std::is_trivially_copyable_v<T>);
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Everything a plan derives from the state and modelview, for the key, tier and ISA it has.
// What depends only on the modelview, or only on one light, is derived again only where that
// changed since the plan was last made from p.state and p.modelview_f. Every other field is set
// every time.
void plan_values(BatchPlanData& p, const LightingState& s, const glm::mat4& modelview) {
  const Tier tier = p.tier;
  const bool known = p.derived && p.state.lights.size() == s.lights.size();
  p.lighting = s.lighting;
  p.faces = p.key.two_side ? 2 : 1;
  if (!known || !same_bits(modelview, p.modelview_f)) {
    const glm::dmat4 mv(modelview);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) p.modelview[c * 4 + r] = mv[c][r];
    p.affine = mv[0][3] == 0 && mv[1][3] == 0 && mv[2][3] == 0 && mv[3][3] == 1;
    // n_eye = transpose(M3^-1) n (section 2.11.3); rescale by the third row of M3^-1.
    const glm::dmat3 inv = normal_inverse(mv);
    const glm::dmat3 normal_matrix = glm::transpose(inv);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) p.normal_matrix[c * 3 + r] = normal_matrix[c][r];
    // normal_scale stays 1 under GL_NORMALIZE: scaling before normalising is moot.
    const double len = glm::length(glm::dvec3(inv[0][2], inv[1][2], inv[2][2]));
    p.normal_scale = p.key.rescale_normal && len > 0 ? 1 / len : 1;
  }
  p.normalize = p.key.normalize;
  p.local_viewer = p.key.local_viewer;
  p.separate_specular = p.key.separate_specular;
  p.color_material[0] = p.key.color_material[0];
  p.color_material[1] = p.key.color_material[1];
  store3(p.scene_ambient, glm::dvec3(glm::dvec4(s.model.ambient)));
  for (int f = 0; f < p.faces; ++f) {
    const Material& m = s.material(f == 1);
    store3(p.emission[f], glm::dvec3(glm::dvec4(m.emission)));
    store3(p.ambient_material[f], glm::dvec3(glm::dvec4(m.ambient)));
    p.alpha[f] = m.diffuse.a;
    p.shininess[f] = m.shininess;
  }

  p.front_shininess_whole = whole_exponent(p.shininess[0]);

  p.lights.resize(p.key.lights.size());
  p.reference_only = false;
  for (std::size_t j = 0; j < p.key.lights.size(); ++j) {
    const LightKey& lk = p.key.lights[j];
    const Light& light = s.lights[lk.index];
    PlannedLight& l = p.lights[j];
    if (!known || !same_bits(light, p.state.lights[lk.index])) plan_light_geometry(l, light, lk, tier);
    // 1/0 at every vertex: the reference's limit (policy 3) for the whole state.
    if (l.zero_k0 && l.k[1] == 0 && l.k[2] == 0) p.reference_only = true;
    for (int f = 0; f < p.faces; ++f) {
      const Material& m = s.material(f == 1);
      const ColorMaterialKey& cm = p.color_material[f];
      const glm::dvec3 a_cl(glm::dvec4(light.ambient)), d_cl(glm::dvec4(light.diffuse)),
          s_cl(glm::dvec4(light.specular));
      store3(l.ambient[f], cm.ambient ? a_cl : a_cl * glm::dvec3(glm::dvec4(m.ambient)));
      store3(l.diffuse[f], cm.diffuse ? d_cl : d_cl * glm::dvec3(glm::dvec4(m.diffuse)));
      store3(l.specular[f], cm.specular ? s_cl : s_cl * glm::dvec3(glm::dvec4(m.specular)));
      l.terms_float[f] = make_terms<float>(l.ambient[f], l.diffuse[f], l.specular[f], cm);
      l.terms_double[f] = make_terms<double>(l.ambient[f], l.diffuse[f], l.specular[f], cm);
    }
    const double extent = std::max({std::abs(l.position[0]), std::abs(l.position[1]), std::abs(l.position[2])});
    if (!(extent <= kSafeMax)) p.reference_only = true;  // also NaN: compares false
  }
  p.colour_after_sums = colour_after_sums_fits(p);
  const bool colour_in_kernels =
      (p.color_material[0].any() || p.color_material[1].any()) && !p.colour_after_sums;
  for (std::size_t j = 0; j < p.lights.size(); ++j) {
    const LightKey& lk = p.key.lights[j];
    p.lights[j].kernel = light_kernel_index(lk.positional, lk.spot, lk.specular, p.local_viewer, p.faces == 2,
                                            colour_in_kernels);
  }
  const IsaKernels kernels = kernels_for(p.isa, tier, p.lighting);
  p.block = kernels.block;
  p.one_light_for = kernels.one_light;
  p.one_light = false;
  if (p.one_light_for && p.lights.size() == 1) {
    const PlannedLight& l = p.lights.front();
    const bool spot = (l.kernel & 2) != 0;
    const ColorMaterialKey& cm = p.color_material[0];
    const bool colour_fits = !cm.any() || (p.colour_after_sums && cm.ambient && cm.diffuse && !cm.specular);
    p.one_light = p.faces == 1 && !spot && !p.local_viewer && !l.zero_k0 && colour_fits;
  }
  p.state = s;  // the same number of lights as before: assigned in place
  p.modelview_f = modelview;
  p.derived = true;
}

}  // namespace

BatchLighter::BatchLighter() : plans_(1) {
  plans_.front() = std::make_unique<BatchPlanData>();
  plan_ = plans_.front().get();
}
BatchLighter::~BatchLighter() = default;
BatchLighter::BatchLighter(BatchLighter&&) noexcept = default;
BatchLighter& BatchLighter::operator=(BatchLighter&&) noexcept = default;
Tier BatchLighter::tier() const { return plan_->tier; }
Isa BatchLighter::isa() const { return plan_->isa; }

void BatchLighter::prepare(const LightingState& s, const glm::mat4& modelview, Tier tier, Isa isa) {
  if (!isa_supported(isa)) isa = Isa::Baseline;
  make_key(s, key_);
  // The most recently used plans come last; the one for this key, tier and ISA moves there.
  const auto same = [&](const std::unique_ptr<BatchPlanData>& p) {
    return p->tier == tier && p->isa == isa && p->key == key_;
  };
  auto found = std::find_if(plans_.rbegin(), plans_.rend(), same);
  if (found != plans_.rend()) {
    std::rotate(found.base() - 1, found.base(), plans_.end());
  } else {
    if (plans_.size() >= kCachedPlans) plans_.erase(plans_.begin());
    auto plan = std::make_unique<BatchPlanData>();
    plan->tier = tier;
    plan->isa = isa;
    plan->key = key_;
    plans_.push_back(std::move(plan));
  }
  plan_ = plans_.back().get();
  plan_values(*plan_, s, modelview);
}

namespace {

template <class T>
void relight(const BatchPlanData& p, const BatchInput& in, std::size_t v, const BatchOutput& out) {
  VertexInput<T> vin;
  for (int c = 0; c < 3; ++c) {
    vin.position[c] = T(in.position[c][v]);
    vin.normal[c] = T(in.normal[c][v]);
  }
  vin.position.w = in.position[3].data ? T(in.position[3][v]) : T(1);
  for (int c = 0; c < 4; ++c) vin.color[c] = T(in.color[0].data ? in.color[c][v] : in.current_color[c]);
  vin.modelview = Mat4<T>(p.modelview_f);
  const LitColors<T> lit = light_vertex(p.state, vin);
  const Vec4<T> colors[4] = {lit.front_primary, lit.back_primary, Vec4<T>(lit.front_secondary, T(0)),
                             Vec4<T>(lit.back_secondary, T(0))};
  float* const floats[4] = {out.front_primary, out.back_primary, out.front_secondary, out.back_secondary};
  std::uint8_t* const bytes[4] = {out.front_primary_rgba8, out.back_primary_rgba8, out.front_secondary_rgba8,
                                  out.back_secondary_rgba8};
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 4; ++c) {
      const float x = float(colors[k][c]);
      if (floats[k]) floats[k][v * 4 + c] = x;
      if (bytes[k]) bytes[k][v * 4 + c] = unorm8(x);
    }
}

// This thread's handling of subnormal results for the object's lifetime (x86's MXCSR.FTZ),
// and the previous mode restored after. The kernels light with them flushed to zero: Intel cores
// take a microcode assist for every subnormal result, and the powers' small bases make many
// (0.1 to the 32nd is one); on a Xeon with AVX-512, spot8 ran 2.4x and dir1 3x faster flushed,
// where AMD's Zen cores had not slowed down. A flushed value is below 2^-126 (2^-1022 in
// double), far under every tier's contract. Subnormal inputs are read as they are (no DAZ),
// and the scalar reference keeps gradual underflow: it is what lights the vertices at the
// numerical extremes (docs/STABILITY.md).
class SubnormalResults {
 public:
  enum Mode { kFlushed, kGradual };
#if defined(FFL_X86_FLOAT_CONTROL)
  explicit SubnormalResults(Mode mode) : saved_(_mm_getcsr()) {
    _mm_setcsr(mode == kFlushed ? saved_ | kFlushToZero : saved_ & ~kFlushToZero);
  }
  ~SubnormalResults() { _mm_setcsr(saved_); }

 private:
  static constexpr unsigned kFlushToZero = 0x8000;
  unsigned saved_;
#else
  explicit SubnormalResults(Mode) {}  // elsewhere: the platform's default mode throughout
#endif
  SubnormalResults(const SubnormalResults&) = delete;
  SubnormalResults& operator=(const SubnormalResults&) = delete;
};

}  // namespace

void light_with_reference(const BatchPlanData& p, const BatchInput& in, std::size_t v, const BatchOutput& out) {
  const SubnormalResults gradual(SubnormalResults::kGradual);
  if (p.tier == Tier::Double) relight<double>(p, in, v, out);
  else relight<float>(p, in, v, out);
}

namespace {

// The vertices of a short first block, so that every later block starts the float outputs on a
// cache line: a streamed block then writes each output's 4 KB as whole lines, where a partial
// line at either end takes plain stores that each wait to read the line in first (full8 at 1M
// vertices, outputs 16 bytes past a line: 52 against 58 Mvertices/s lined up, in alternated runs
// on one Zen 4 core). RGBA is 16 bytes a vertex, so only outputs on 16-byte boundaries can line
// up; where the outputs sit differently within their lines, the first float output decides.
// 0 where the batch does not stream or nothing needs moving. Where blocks start changes no
// result: each vertex is lit the same wherever it sits in a block.
std::size_t lead_vertices(const BatchInput& in, const BatchOutput& out) {
  constexpr std::uintptr_t kLine = 64, kVertexBytes = 4 * sizeof(float);
  const float* first = nullptr;
  for (const float* o : {out.front_primary, out.back_primary, out.front_secondary, out.back_secondary})
    if (!first) first = o;
  if (!first || !streams_outputs(in)) return 0;
  const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(first);
  if (address % kVertexBytes != 0) return 0;
  return static_cast<std::size_t>((kLine - address % kLine) % kLine / kVertexBytes);
}

}  // namespace

void BatchLighter::run(const BatchInput& input, const BatchOutput& output, int threads) const {
  const BatchPlanData& p = *plan_;
  // Block b covers [b * kBlockSize - shift, (b + 1) * kBlockSize - shift), cut to the batch.
  const std::size_t lead = lead_vertices(input, output), shift = lead ? kBlockSize - lead : 0;
  const std::size_t blocks = (input.count + shift + kBlockSize - 1) / kBlockSize;
  BlockFunction block = p.block;  // chosen once per call, from the plan and the buffers' layout
  if (p.one_light)
    if (const BlockFunction one_light = p.one_light_for(p, input, output)) block = one_light;
  auto work = [&](std::size_t first_block, std::size_t end_block) {
    const SubnormalResults flushed(SubnormalResults::kFlushed);  // per thread: each has its own mode
    for (std::size_t blk = first_block; blk < end_block; ++blk) {
      const std::size_t first = blk == 0 ? 0 : blk * kBlockSize - shift;
      const std::size_t n = std::min((blk + 1) * kBlockSize - shift, input.count) - first;
      if (p.reference_only && p.lighting) {
        for (std::size_t v = first; v < first + n; ++v) light_with_reference(p, input, v, output);
      } else {
        block(p, input, first, n, output);
      }
    }
#if defined(FFL_X86_FLOAT_CONTROL)
    _mm_sfence();  // the kernels' streaming stores (streams_outputs) visible before the join
#endif
  };
  const std::size_t workers = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(blocks, 1));
  if (workers == 1) return work(0, blocks);
  // Threads claim runs of blocks as they go, rather than a fixed share each: on a shared
  // machine a core that is busy elsewhere then does less instead of holding up the rest. Each
  // block is lit the same whoever lights it, so the results stay independent of the threads.
  constexpr std::size_t kBlocksPerClaim = 16;
  std::atomic<std::size_t> next_block{0};
  auto claim_and_work = [&] {
    for (;;) {
      const std::size_t first_block = next_block.fetch_add(kBlocksPerClaim, std::memory_order_relaxed);
      if (first_block >= blocks) return;
      work(first_block, std::min(first_block + kBlocksPerClaim, blocks));
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(claim_and_work);
  claim_and_work();  // this thread is one of the workers
  for (std::thread& th : pool) th.join();
}

std::string BatchLighter::describe() const {
  const BatchPlanData& p = *plan_;
  std::string s = std::string(tier_name(p.tier)) + "/" + isa_name(p.isa) + ": " + to_string(p.key);
  if (p.reference_only && p.lighting) return s + " [scalar reference: outside the kernels' range]";
  for (std::size_t i = 0; i < p.lights.size(); ++i) {
    const PlannedLight& l = p.lights[i];
    const bool positional = l.kernel & 1, local = l.kernel & 8;
    if (!positional && !local && (l.kernel & 4)) s += " [directional, half vector precomputed]";
    if (l.division_scale != 0)
      s += " [light" + std::to_string(p.key.lights[i].index) + ": 1/d and attenuation from one division]";
  }
  if (p.colour_after_sums) s += " [colour material applied after the light sums]";
  if (p.one_light) s += " [single-light pass for 3-component positions and float primary outputs]";
  return s;
}

}  // namespace ffl
