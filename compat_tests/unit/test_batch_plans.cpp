// [batch][plans]: BatchLighter keeps a plan per key. Whatever the order of the state changes,
// a kept plan must light every vertex to the bits a fresh lighter gives; and a change that keeps
// the key, or returns to a key kept, must allocate nothing (counted by the operator new below).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <vector>

#include "ffl/batch.h"
#include "harness/random_scene.h"

namespace {
// Allocations made on this thread. The whole test binary's operator new counts into it; nothing
// else changes (malloc and free underneath, as the default does). Every form but the aligned
// ones is replaced, so that no block is allocated by one allocator and freed by another (which
// AddressSanitizer, whose own operator new would otherwise serve the forms left out, reports).
thread_local std::size_t g_allocations = 0;

void* counted_malloc(std::size_t size) noexcept {
  ++g_allocations;
  return std::malloc(size ? size : 1);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace ffl;

namespace {

struct Drawn {
  LightingState state;
  glm::mat4 modelview;
  std::vector<float> positions, normals, colors;  // AoS: 4, 3, 4 floats per vertex
};

Drawn random_drawn(std::uint64_t seed) {
  test::RandomSceneOptions options;
  options.vertices = 30;
  const std::optional<Capture> capture = test::captured(test::random_scene(seed, options));
  REQUIRE(capture);
  Drawn d{capture->states.front(), capture->vertices.front().modelview, {}, {}, {}};
  for (const CapturedVertex& v : capture->vertices) {
    d.positions.insert(d.positions.end(), {v.position.x, v.position.y, v.position.z, v.position.w});
    d.normals.insert(d.normals.end(), {v.normal.x, v.normal.y, v.normal.z});
    d.colors.insert(d.colors.end(), {v.color.r, v.color.g, v.color.b, v.color.a});
  }
  return d;
}

// All four float outputs of one run, as bytes.
std::vector<float> light(const BatchLighter& lighter, const Drawn& d) {
  const std::size_t n = d.normals.size() / 3;
  std::vector<float> out(16 * n);
  const BatchOutput view{out.data(), out.data() + 4 * n, out.data() + 8 * n, out.data() + 12 * n};
  lighter.run(BatchInput::aos(n, d.positions.data(), 4, d.normals.data(), d.colors.data()), view);
  return out;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// One change of the kind old programs make between draws, most of them keeping the key.
void change(LightingState& s, glm::mat4& modelview, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Material& m = u(rng) < 0.5f ? s.front : s.back;
  switch (rng() % 7) {
    case 0: m.diffuse = {u(rng), u(rng), u(rng), u(rng)}; break;
    case 1: m.shininess = std::round(128 * u(rng) * 4) / 4; break;
    case 2: m.specular = {u(rng), u(rng), u(rng), 1}; break;
    case 3: {
      Light& l = s.lights[rng() % s.lights.size()];
      l.position.x = l.position.x == 0 ? -0.0f : 2 * u(rng) - 1;  // a zero's sign counts as a change
      l.diffuse = {u(rng), u(rng), u(rng), 1};
      break;
    }
    case 4: {
      Light& l = s.lights[rng() % s.lights.size()];
      l.linear_attenuation = u(rng) < 0.5f ? 0.0f : u(rng);
      l.spot_exponent = 16 * u(rng);
      break;
    }
    case 5: modelview[3] += glm::vec4(0.1f * u(rng), 0, 0, 0); break;
    default: s.lights[rng() % s.lights.size()].enabled ^= true; break;  // a new key, or one seen
  }
}

}  // namespace

TEST_CASE("kept plans light to the bits of fresh ones, whatever the order of state changes", "[batch][plans]") {
  std::vector<Drawn> scenes;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) scenes.push_back(random_drawn(seed));
  for (Isa isa : {Isa::Baseline, Isa::Avx2, Isa::Avx512}) {
    if (!isa_supported(isa)) continue;
    for (Tier tier : {Tier::Exact, Tier::Fast, Tier::Double}) {
      CAPTURE(isa_name(isa), tier_name(tier));
      std::mt19937_64 rng(static_cast<std::uint64_t>(isa) * 3 + static_cast<std::uint64_t>(tier));
      BatchLighter kept;
      std::vector<Drawn> now = scenes;  // each scene's state drifts as changes accumulate
      int mismatches = 0;
      for (int step = 0; step < 300; ++step) {
        Drawn& d = now[rng() % now.size()];
        change(d.state, d.modelview, rng);
        kept.prepare(d.state, d.modelview, tier, isa);
        BatchLighter fresh;
        fresh.prepare(d.state, d.modelview, tier, isa);
        if (!same_bits(light(kept, d), light(fresh, d))) ++mismatches;
        if (kept.describe() != fresh.describe()) ++mismatches;
      }
      CHECK(mismatches == 0);
    }
  }
}

TEST_CASE("a state change that keeps its key, or returns to a kept one, allocates nothing", "[batch][plans]") {
  std::vector<Drawn> scenes;
  for (std::uint64_t seed = 20; seed < 20 + BatchLighter::kCachedPlans; ++seed) scenes.push_back(random_drawn(seed));
  BatchLighter lighter;
  for (const Drawn& d : scenes) lighter.prepare(d.state, d.modelview, Tier::Exact);  // one plan per key
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const std::size_t before = g_allocations;
  for (int step = 0; step < 2000; ++step) {
    Drawn& d = scenes[rng() % scenes.size()];
    d.state.front.diffuse = {u(rng), u(rng), u(rng), 1};  // a material change keeps the key
    d.state.front.shininess = std::round(100 * u(rng));
    d.state.lights[rng() % d.state.lights.size()].position.y = u(rng);
    lighter.prepare(d.state, d.modelview, Tier::Exact);
  }
  CHECK(g_allocations - before == 0);

  // A key it has not kept (light 12 exists in no random scene) is planned anew, and allocates.
  LightingState other(16);
  other.lighting = true;
  other.lights[12].enabled = true;
  const std::size_t at_new_key = g_allocations;
  lighter.prepare(other, glm::mat4(1.0f), Tier::Exact);
  CHECK(g_allocations > at_new_key);
}
