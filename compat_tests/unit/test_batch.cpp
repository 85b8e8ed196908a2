// [batch]: every tier's accuracy contract against the long double reference, for every ISA
// compiled and supported here; results independent of the thread count and the input layout.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "ffl/batch.h"
#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/key.h"
#include "ffl/script.h"
#include "harness/random_scene.h"

using namespace ffl;

namespace {

struct Scene {
  LightingState state;
  glm::mat4 modelview;
  std::vector<float> positions, normals, colors;  // AoS: 4, 3, 4 floats per vertex
  float max_exponent = 0;
};

// A random scene from the harness, with GL_NORMALIZE on: the contracts are for unit normals.
Scene scene_for(std::uint64_t seed, int vertices = 64) {
  test::RandomSceneOptions options;
  options.vertices = vertices;
  const std::optional<Capture> capture = test::captured(test::random_scene(seed, options));
  REQUIRE(capture);
  Scene s{capture->states.front(), capture->vertices.front().modelview, {}, {}, {}, 0};
  s.state.normalize = true;
  for (const CapturedVertex& v : capture->vertices) {
    s.positions.insert(s.positions.end(), {v.position.x, v.position.y, v.position.z, v.position.w});
    s.normals.insert(s.normals.end(), {v.normal.x, v.normal.y, v.normal.z});
    s.colors.insert(s.colors.end(), {v.color.r, v.color.g, v.color.b, v.color.a});
  }
  s.max_exponent = std::max(s.state.front.shininess, s.state.back.shininess);
  for (const Light& l : s.state.lights)
    if (l.enabled && l.spot_cutoff != 180.0f) s.max_exponent = std::max(s.max_exponent, l.spot_exponent);
  return s;
}

struct Outputs {
  std::vector<float> fp, bp, fs, bs;
  explicit Outputs(size_t n) : fp(4 * n), bp(4 * n), fs(4 * n), bs(4 * n) {}
  BatchOutput view() { return {fp.data(), bp.data(), fs.data(), bs.data()}; }
};

// The scene's vertices repeated to n, each repetition's x moved a little (so that no two blocks
// are the same), with `position_components` (3 or 4) per position.
struct Vertices {
  std::vector<float> positions, normals, colors;
};
Vertices repeated_vertices(const Scene& s, size_t n, int position_components) {
  const size_t base = s.normals.size() / 3, pc = static_cast<size_t>(position_components);
  Vertices v{std::vector<float>(pc * n), std::vector<float>(3 * n), std::vector<float>(4 * n)};
  for (size_t i = 0; i < n; ++i) {
    const size_t k = i % base;
    std::copy_n(&s.positions[4 * k], pc, &v.positions[pc * i]);
    std::copy_n(&s.normals[3 * k], 3, &v.normals[3 * i]);
    std::copy_n(&s.colors[4 * k], 4, &v.colors[4 * i]);
    v.positions[pc * i] += 1e-4f * static_cast<float>(i % 97);
  }
  return v;
}

// Largest error of a batch run against light_vertex<long double> on the same inputs.
double batch_error(const Scene& s, Tier tier, Isa isa) {
  const size_t n = s.normals.size() / 3;
  BatchLighter lighter;
  lighter.prepare(s.state, s.modelview, tier, isa);
  Outputs out(n);
  lighter.run(BatchInput::aos(n, s.positions.data(), 4, s.normals.data(), s.colors.data()), out.view());
  double worst = 0;
  for (size_t i = 0; i < n; ++i) {
    VertexInput<long double> in;
    in.position = Vec4<long double>(s.positions[4 * i], s.positions[4 * i + 1], s.positions[4 * i + 2], s.positions[4 * i + 3]);
    in.normal = Vec3<long double>(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]);
    in.color = Vec4<long double>(s.colors[4 * i], s.colors[4 * i + 1], s.colors[4 * i + 2], s.colors[4 * i + 3]);
    in.modelview = Mat4<long double>(s.modelview);
    const LitColors<long double> ref = light_vertex(s.state, in);
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(double(out.fp[4 * i + c]) - double(ref.front_primary[c])));
      worst = std::max(worst, std::abs(double(out.bp[4 * i + c]) - double(ref.back_primary[c])));
    }
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(double(out.fs[4 * i + c]) - double(ref.front_secondary[c])));
      worst = std::max(worst, std::abs(double(out.bs[4 * i + c]) - double(ref.back_secondary[c])));
    }
  }
  return worst;
}

double contract(Tier tier, float max_exponent) {
  switch (tier) {
    case Tier::Double: return 1e-7;  // the float output's rounding (half an ulp <= 3e-8) dominates
    case Tier::Exact: return 2e-6 + 2.4e-7 * std::max(max_exponent, 1.0f);
    case Tier::Fast: return 0.5 / 255;
  }
  return 0;
}

std::vector<Isa> compiled_isas() {
  std::vector<Isa> out;
  for (Isa isa : {Isa::Baseline, Isa::Avx2, Isa::Avx512})
    if (isa_supported(isa)) out.push_back(isa);
  return out;
}

}  // namespace

// The scene with every shininess and spot exponent rounded to a whole number: the kernels raise
// to those by repeated squaring, to the others by the polynomial pow.
Scene with_whole_exponents(Scene s) {
  for (Material* m : {&s.state.front, &s.state.back}) m->shininess = std::round(m->shininess);
  for (Light& l : s.state.lights) l.spot_exponent = std::round(l.spot_exponent);
  s.max_exponent = std::round(s.max_exponent);
  return s;
}

TEST_CASE("every tier meets its accuracy contract on every supported ISA", "[batch]") {
  for (Isa isa : compiled_isas()) {
    for (Tier tier : {Tier::Double, Tier::Exact, Tier::Fast}) {
      for (bool whole : {false, true}) {
        double worst = 0, worst_ratio = 0;
        for (std::uint64_t seed = 1; seed <= 300; ++seed) {
          const Scene s = whole ? with_whole_exponents(scene_for(seed)) : scene_for(seed);
          const double e = batch_error(s, tier, isa);
          CAPTURE(isa_name(isa), tier_name(tier), seed, whole, s.max_exponent, to_string(make_key(s.state)));
          CHECK(e <= contract(tier, s.max_exponent));
          worst = std::max(worst, e);
          worst_ratio = std::max(worst_ratio, e / contract(tier, s.max_exponent));
        }
        test::report_measurement(std::string("batch ") + tier_name(tier) + "/" + isa_name(isa) +
                                     " vs long double, max abs (300 random scenes, unit normals" +
                                     (whole ? ", whole exponents)" : ")"),
                                 worst, "largest fraction of contract " + std::to_string(worst_ratio));
      }
    }
  }
}

TEST_CASE("batch results do not depend on the thread count or the input layout", "[batch]") {
  const Scene s = scene_for(7, 6);
  // Repeat the scene's vertices to 20,000 so that several threads get several blocks each.
  const size_t n = 20000;
  auto [pos, nrm, col] = repeated_vertices(s, n, 4);
  for (Isa isa : compiled_isas()) {
    for (Tier tier : {Tier::Exact, Tier::Fast}) {
      CAPTURE(isa_name(isa), tier_name(tier));
      BatchLighter lighter;
      lighter.prepare(s.state, s.modelview, tier, isa);
      const BatchInput aos = BatchInput::aos(n, pos.data(), 4, nrm.data(), col.data());
      Outputs one(n), three(n);
      lighter.run(aos, one.view(), 1);
      lighter.run(aos, three.view(), 3);
      CHECK(one.fp == three.fp);
      CHECK(one.bp == three.bp);
      CHECK(one.fs == three.fs);
      // The same data as separate arrays.
      std::vector<float> c[11];
      for (size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 4; ++k) c[k].push_back(pos[4 * i + k]);
        for (int k = 0; k < 3; ++k) c[4 + k].push_back(nrm[3 * i + k]);
        for (int k = 0; k < 4; ++k) c[7 + k].push_back(col[4 * i + k]);
      }
      BatchInput soa = BatchInput::soa(n, c[0].data(), c[1].data(), c[2].data(), c[4].data(), c[5].data(), c[6].data(),
                                       c[7].data(), c[8].data(), c[9].data(), c[10].data());
      soa.position[3] = {c[3].data(), 1};
      Outputs split(n);
      lighter.run(soa, split.view(), 2);
      CHECK(one.fp == split.fp);
      CHECK(one.bs == split.bs);
    }
  }
}

TEST_CASE("a batch large enough to stream its colours out gives the same colours as small ones", "[batch]") {
  // 2^18 vertices and more go out by streaming stores (streams_outputs), partial lines by plain
  // ones, and where the outputs start 16, 32 or 48 bytes into a line the first block is cut short
  // so that the others start on one (lead_vertices). Compared with the same vertices lit 1024 at
  // a time (plain stores, blocks from each run's start), into outputs aligned, one float off and
  // one to three vertices off 64-byte alignment, with two vertices the reference relights after
  // the block's streamed stores.
  const Scene multi = scene_for(7, 6);
  Scene single = multi;  // one directional light, one face: the single-light pass
  for (Light& l : single.state.lights) l.enabled = false;
  single.state.lights[0].enabled = true;
  single.state.lights[0].position = glm::vec4(0.3f, 0.5f, 1.0f, 0.0f);
  single.state.lights[0].spot_cutoff = 180;
  single.state.model.two_side = false;
  single.state.model.local_viewer = false;
  single.state.color_material.enabled = false;
  const size_t n = (size_t(1) << 18) + 300;
  auto [pos, nrm, col] = repeated_vertices(multi, n, 3);
  nrm[3 * 70001] = std::nanf("");
  std::fill_n(&nrm[3 * 140003], 3, 1e-41f);
  auto same = [](const std::vector<float>& a, const float* b, size_t count) {
    for (size_t i = 0; i < count; ++i)
      if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
    return true;
  };
  for (const Scene* s : {&multi, static_cast<const Scene*>(&single)}) {
    for (Isa isa : compiled_isas()) {
      for (Tier tier : {Tier::Exact, Tier::Double}) {
        BatchLighter lighter;
        lighter.prepare(s->state, s->modelview, tier, isa);
        CAPTURE(isa_name(isa), tier_name(tier), lighter.describe());
        if (s == &single && tier == Tier::Exact) REQUIRE(lighter.describe().find("single-light pass") != std::string::npos);
        Outputs small(n);
        for (size_t first = 0; first < n; first += 1024) {
          const size_t count = std::min<size_t>(1024, n - first);
          const BatchInput in = BatchInput::aos(count, &pos[3 * first], 3, &nrm[3 * first], &col[4 * first]);
          lighter.run(in, s == &single ? BatchOutput{&small.fp[4 * first]}
                                       : BatchOutput{&small.fp[4 * first], &small.bp[4 * first], &small.fs[4 * first],
                                                     &small.bs[4 * first]});
        }
        for (size_t offset : {0, 1, 4, 8, 12}) {
          CAPTURE(offset);
          std::vector<float> big[4];
          float* out[4];
          for (int k = 0; k < 4; ++k) {
            big[k].assign(4 * n + 16 + offset, -1.0f);
            out[k] = big[k].data() + (16 - reinterpret_cast<std::uintptr_t>(big[k].data()) / sizeof(float) % 16) % 16 + offset;
          }
          const BatchInput in = BatchInput::aos(n, pos.data(), 3, nrm.data(), col.data());
          lighter.run(in, s == &single ? BatchOutput{out[0]} : BatchOutput{out[0], out[1], out[2], out[3]}, 2);
          CHECK(same(small.fp, out[0], 4 * n));
          if (s == &multi) {
            CHECK(same(small.bp, out[1], 4 * n));
            CHECK(same(small.fs, out[2], 4 * n));
            CHECK(same(small.bs, out[3], 4 * n));
          }
          CHECK(std::isnan(out[0][4 * 70001]));
        }
      }
    }
  }
}

TEST_CASE("RGBA8 outputs are the float outputs rounded to nearest", "[batch]") {
  const Scene s = scene_for(11);
  const size_t n = s.normals.size() / 3;
  BatchLighter lighter;
  lighter.prepare(s.state, s.modelview, Tier::Exact);
  Outputs f(n);
  std::vector<std::uint8_t> fp8(4 * n), bs8(4 * n);
  BatchOutput out = f.view();
  out.front_primary_rgba8 = fp8.data();
  out.back_secondary_rgba8 = bs8.data();
  lighter.run(BatchInput::aos(n, s.positions.data(), 4, s.normals.data(), s.colors.data()), out);
  for (size_t i = 0; i < 4 * n; ++i) {
    CHECK(int(fp8[i]) == int(std::lround(f.fp[i] * 255.0f)));
    CHECK(int(bs8[i]) == int(std::lround(f.bs[i] * 255.0f)));
  }
}

TEST_CASE("the plan picks a kernel per light from the key", "[batch][key]") {
  LightingState s;
  s.lighting = true;
  s.lights[0].enabled = true;
  s.lights[1].enabled = true;
  s.lights[1].position = {1, 2, 3, 1};
  s.lights[1].spot_cutoff = 30;
  s.lights[1].linear_attenuation = 0.5f;
  const ShadingKey key = make_key(s);
  REQUIRE(key.lights.size() == 2);
  CHECK_FALSE(key.lights[0].positional);
  CHECK_FALSE(key.lights[0].specular);  // material specular is 0 by default
  CHECK(key.lights[1].positional);
  CHECK(key.lights[1].spot);
  CHECK(key.lights[1].attenuated);
  CHECK_FALSE(key.lights[1].diffuse);  // GL_LIGHT1's diffuse is 0 by default
  CHECK(to_string(key) ==
        "light0(directional,no_ambient,no_specular) light1(positional,spot,attenuated,no_ambient,no_diffuse,no_specular)");
  LightingState t = s;
  t.lights[0].diffuse = glm::vec4(0.5f);  // a value, not a decision: same key
  CHECK(make_key(t) == key);
  CHECK(ShadingKeyHash{}(make_key(t)) == ShadingKeyHash{}(key));
  t.model.two_side = true;
  CHECK_FALSE(make_key(t) == key);
}

TEST_CASE("a positional light's shared division meets the contracts at every distance", "[batch]") {
  // The block kernels take 1/d and the attenuation from one division, scaled per light by a
  // power of two; attenuations no such scale fits keep two divisions. Each case's light colour
  // puts its contribution inside (0, 1) over part of the distances, 2^-60 to 2^38: the light sits
  // at 2^-38 from the eye, so that the nearest vertices are distinct floats within the kernels'
  // range. A spot cone of 90 degrees with exponent 0 (a factor of 1) keeps the state off the
  // single-light pass.
  struct Case {
    float k0, k1, k2, colour;
    bool shared;
  };
  const Case cases[] = {
      {1, 0.5f, 0.25f, 1, true},
      {0x1p-100f, 1, 0, 1, true},    // k0 far below k1 d: att up to 2^100 near the light
      {1, 0, 0x1p40f, 1, true},      // att falls from 1 to 2^-40 between d = 2^-21 and 2^0
      {1e30f, 0, 1, 1e3f, true},     // att near 1e-30 (colours stay within policy 1's 1e3)
      {0, 1e-30f, 0, 1e-30f, false}, // the scale would be 2^133, beyond float
      {1, 0, 0x1p60f, 1, false},     // d * den spans more binades than float has
  };
  const glm::vec3 P(0x1p-38f, 0, 0), u(1.0f / 3, 2.0f / 3, 2.0f / 3);
  for (const Case& c : cases) {
    Scene s;
    s.state.lighting = true;
    s.state.normalize = true;
    s.state.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    s.state.front.shininess = 8;
    Light& l = s.state.lights[0];
    l.enabled = true;
    l.position = glm::vec4(P, 1);
    l.diffuse = l.specular = glm::vec4(glm::vec3(c.colour), 1);
    l.spot_cutoff = 90;
    l.spot_direction = u;
    l.constant_attenuation = c.k0;
    l.linear_attenuation = c.k1;
    l.quadratic_attenuation = c.k2;
    s.modelview = glm::mat4(1.0f);
    s.max_exponent = 8;
    for (double e = -60; e <= 38; e += 0.25) {
      const glm::vec3 v = P + float(std::exp2(e)) * u;
      s.positions.insert(s.positions.end(), {v.x, v.y, v.z, 1});
      s.normals.insert(s.normals.end(), {-u.x, -u.y, -u.z});  // facing the light
      s.colors.insert(s.colors.end(), {1, 1, 1, 1});
    }
    for (Isa isa : compiled_isas()) {
      for (Tier tier : {Tier::Exact, Tier::Fast}) {
        BatchLighter lighter;
        lighter.prepare(s.state, s.modelview, tier, isa);
        CAPTURE(c.k0, c.k1, c.k2, isa_name(isa), tier_name(tier), lighter.describe());
        CHECK((lighter.describe().find("from one division") != std::string::npos) == c.shared);
        CHECK(batch_error(s, tier, isa) <= contract(tier, s.max_exponent));
      }
    }
  }
}

TEST_CASE("the exact tier's error grows with the exponent no faster than its contract says", "[batch]") {
  // One light, specular only, unit normals spread around the half vector, so the specular power
  // carries the whole error: pow multiplies n.h's relative rounding by s. Three ways to the same
  // light vector (0.3, 0.2, 1) from every vertex: directional with the half vector precomputed;
  // directional with a local viewer and positional, whose h is per vertex and whose even
  // exponents go by the squared base (squares_specular_base).
  const char* setups[] = {"directional", "directional, local viewer", "positional"};
  const float exponents[] = {1.0f, 8.0f, 32.0f, 64.0f, 128.0f};
  for (int run = 0; run < 15; ++run) {
    const int setup = run / 5;
    const float s = exponents[run % 5];
    LightingState st;
    st.lighting = true;
    st.model.ambient = glm::vec4(0, 0, 0, 1);
    st.front.ambient = st.front.diffuse = glm::vec4(0, 0, 0, 1);
    st.front.specular = glm::vec4(1);
    st.front.shininess = s;
    st.lights[0].enabled = true;
    st.lights[0].position = glm::vec4(0.3f, 0.2f, 1, 0);
    st.model.local_viewer = setup == 1;
    if (setup == 2) st.lights[0].position = glm::vec4(0.3f, 0.2f, 0, 1);  // the vertices are at z = -1
    const size_t n = 4096;
    std::vector<float> pos(3 * n, 0.0f), nrm(3 * n);
    for (size_t i = 0; i < n; ++i) {
      const double a = 0.002 * static_cast<double>(i) / n * 100, b = 0.37 * static_cast<double>(i);
      const glm::dvec3 dir = glm::normalize(glm::dvec3(0.15, 0.1, 1) + glm::dvec3(a * std::cos(b), a * std::sin(b), 0));
      nrm[3 * i] = float(dir.x);
      nrm[3 * i + 1] = float(dir.y);
      nrm[3 * i + 2] = float(dir.z);
    }
    Scene scene{st, glm::mat4(1), {}, nrm, {}, s};
    for (size_t i = 0; i < n; ++i) scene.positions.insert(scene.positions.end(), {0.0f, 0.0f, -1.0f, 1.0f});
    scene.colors.assign(4 * n, 1.0f);
    double worst = 0;
    for (Isa isa : compiled_isas()) worst = std::max(worst, batch_error(scene, Tier::Exact, isa));
    CAPTURE(setups[setup], s);
    CHECK(worst <= contract(Tier::Exact, s));
    test::report_measurement("batch exact vs long double, " + std::string(setups[setup]) + " light, at shininess " +
                                 std::to_string(int(s)),
                             worst, "contract " + std::to_string(contract(Tier::Exact, s)));
  }
}

TEST_CASE("colour material goes after the light sums where it tracks whole sums that stay finite", "[batch]") {
  struct Case {
    const char* name;
    GLenum mode;
    bool normalize;
    float diffuse;  // the light's
    bool after;
  };
  const Case cases[] = {
      {"ambient and diffuse", gl::AMBIENT_AND_DIFFUSE, false, 1, true},
      {"emission", gl::EMISSION, false, 1, true},
      {"ambient alone: part of the primary sum", gl::AMBIENT, true, 1, false},
      {"diffuse alone", gl::DIFFUSE, true, 1, false},
      {"specular, normalised: the power is about 1", gl::SPECULAR, true, 1, true},
      {"specular, not normalised: the power is unbounded", gl::SPECULAR, false, 1, false},
      {"a diffuse sum that may pass float's range", gl::AMBIENT_AND_DIFFUSE, true, 1e36f, false},
  };
  for (const Case& c : cases) {
    Scene s = scene_for(3);
    s.state.color_material = ColorMaterial{true, gl::FRONT_AND_BACK, c.mode};
    s.state.normalize = c.normalize;
    for (Light& l : s.state.lights) {
      l.diffuse = glm::vec4(c.diffuse, c.diffuse, c.diffuse, 1);
      if (l.position.w != 0) l.constant_attenuation = 1;  // attenuation at most 1
    }
    BatchLighter lighter;
    lighter.prepare(s.state, s.modelview, Tier::Exact);
    CAPTURE(c.name, lighter.describe());
    CHECK((lighter.describe().find("after the light sums") != std::string::npos) == c.after);
    if (c.normalize && c.diffuse == 1)
      for (Isa isa : compiled_isas()) CHECK(batch_error(s, Tier::Exact, isa) <= contract(Tier::Exact, s.max_exponent));
  }
}

TEST_CASE("the single-light pass agrees with the general kernels and meets the contracts", "[batch]") {
  // One light (the scene's first, its spot cone removed), one face, no colour material or (every
  // third seed) GL_AMBIENT_AND_DIFFUSE with per-vertex colours, read as 3-component positions,
  // written to the front primary colour only: the single-light pass. The same inputs with a
  // secondary output requested take the general kernels.
  double worst_vs_general = 0, worst_ratio = 0;
  int scenes = 0;
  for (Isa isa : compiled_isas()) {
    for (Tier tier : {Tier::Exact, Tier::Fast}) {  // the double tier always takes the block kernels
      for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        Scene s = scene_for(seed);
        bool kept = false;
        for (Light& l : s.state.lights) {
          if (!l.enabled) continue;
          l.enabled = !kept;
          kept = true;
          l.spot_cutoff = 180;
          if (l.position.w != 0 && l.constant_attenuation == 0) l.constant_attenuation = 0.5f;
        }
        if (!kept) continue;
        s.state.model.two_side = false;
        s.state.model.local_viewer = false;
        const bool colour = seed % 3 == 0;
        s.state.color_material = ColorMaterial{colour, gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE};
        s.state.normalize = seed % 4 != 0;  // off: compared with the general kernels only
        const size_t n = s.normals.size() / 3;
        std::vector<float> pos3(3 * n), sx(n), sy(n), sz(n), nx(n), ny(n), nz(n), cr(n), cg(n), cb(n), ca(n);
        for (size_t i = 0; i < n; ++i) {
          for (int c = 0; c < 3; ++c) pos3[3 * i + c] = s.positions[4 * i + c];
          sx[i] = pos3[3 * i], sy[i] = pos3[3 * i + 1], sz[i] = pos3[3 * i + 2];
          nx[i] = s.normals[3 * i], ny[i] = s.normals[3 * i + 1], nz[i] = s.normals[3 * i + 2];
          cr[i] = s.colors[4 * i], cg[i] = s.colors[4 * i + 1], cb[i] = s.colors[4 * i + 2], ca[i] = s.colors[4 * i + 3];
        }
        // A NaN colour comes out NaN, as from the general kernels (docs/STABILITY.md, rule 7).
        if (colour) cg[7] = s.colors[4 * 7 + 1] = std::nanf("");
        const float* colours = colour ? s.colors.data() : nullptr;
        // Vertices the kernels must hand to the reference: a NaN normal, a denormal one, a
        // position far out of range.
        nx[5] = s.normals[15] = std::nanf("");
        for (int c = 0; c < 3; ++c) nx[9] = s.normals[27 + c] = 1e-41f;
        ny[9] = nz[9] = 1e-41f;
        pos3[3 * 12] = sx[12] = 1e30f;
        BatchLighter lighter;
        lighter.prepare(s.state, s.modelview, tier, isa);
        CAPTURE(isa_name(isa), tier_name(tier), seed, lighter.describe());
        REQUIRE(lighter.describe().find("single-light pass") != std::string::npos);
        const BatchInput aos = BatchInput::aos(n, pos3.data(), 3, s.normals.data(), colours);
        Outputs single(n), both(n), soa(n), general(n);
        lighter.run(aos, {single.fp.data()});
        lighter.run(aos, {both.fp.data(), both.bp.data()});
        lighter.run(colour ? BatchInput::soa(n, sx.data(), sy.data(), sz.data(), nx.data(), ny.data(), nz.data(),
                                             cr.data(), cg.data(), cb.data(), ca.data())
                           : BatchInput::soa(n, sx.data(), sy.data(), sz.data(), nx.data(), ny.data(), nz.data()),
                    {soa.fp.data()});
        lighter.run(aos, general.view());
        auto same = [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); };
        for (size_t i = 0; i < 4 * n; ++i) {
          CHECK(same(both.fp[i], single.fp[i]));
          CHECK(same(both.bp[i], single.fp[i]));
          CHECK(same(soa.fp[i], single.fp[i]));
          if (std::isnan(general.fp[i]) || std::isnan(single.fp[i])) CHECK(same(general.fp[i], single.fp[i]));
          else {
            // Both paths are the same arithmetic; only the compiler's fusing of multiply-adds
            // differs, which pow multiplies by the exponent as it does float's rounding: the
            // exact tier's contract is that budget.
            const double d = std::abs(general.fp[i] - single.fp[i]);
            CHECK(d <= contract(Tier::Exact, s.state.front.shininess));
            worst_vs_general = std::max(worst_vs_general, d);
          }
        }
        CHECK(std::isnan(single.fp[4 * 5]));
        if (colour) CHECK(std::isnan(single.fp[4 * 7 + 1]));
        if (s.state.normalize) {
          for (size_t i = 0; i < n; ++i) {
            if (i == 5 || (colour && i == 7)) continue;
            VertexInput<long double> in;
            in.position = Vec4<long double>(pos3[3 * i], pos3[3 * i + 1], pos3[3 * i + 2], 1);
            in.normal = Vec3<long double>(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]);
            if (colour) in.color = Vec4<long double>(cr[i], cg[i], cb[i], ca[i]);
            in.modelview = Mat4<long double>(s.modelview);
            const LitColors<long double> ref = light_vertex(s.state, in);
            for (int c = 0; c < 4; ++c) {
              const double e = std::abs(double(single.fp[4 * i + c]) - double(ref.front_primary[c]));
              CHECK(e <= contract(tier, s.state.front.shininess));
              worst_ratio = std::max(worst_ratio, e / contract(tier, s.state.front.shininess));
            }
          }
        }
        ++scenes;
      }
    }
  }
  CHECK(scenes > 100);
  test::report_measurement("batch single-light pass vs general kernels, max abs (" + std::to_string(scenes) +
                               " scene runs, float tiers, every ISA)",
                           worst_vs_general, "largest fraction of contract " + std::to_string(worst_ratio));
}
