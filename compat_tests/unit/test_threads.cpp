// [threads]: separate contexts on separate threads give exactly the results of one thread.
// Run under ThreadSanitizer by `./run tsan`.
#include <catch2/catch.hpp>

#include <cstring>
#include <thread>

#include "ffl/batch.h"
#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/script.h"
#include "harness/random_scene.h"

using namespace ffl;

namespace {

// Everything one scene produces: reference colours of every vertex, then the batch tiers.
std::vector<float> light_scene(std::uint64_t seed) {
  const ParseResult parsed = parse_script(test::random_scene(seed), "threads.glc");
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  replay(parsed.script, ctx);
  std::vector<float> out;
  std::vector<float> pos, nrm, col;
  for (const CapturedVertex& v : capture.vertices) {
    const LitColors<float> c = light_vertex(capture.states[v.state], VertexInput<float>{v.position, v.normal, v.color, v.modelview});
    for (int i = 0; i < 4; ++i) out.insert(out.end(), {c.front_primary[i], c.back_primary[i]});
    pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z, v.position.w});
    nrm.insert(nrm.end(), {v.normal.x, v.normal.y, v.normal.z});
    col.insert(col.end(), {v.color.r, v.color.g, v.color.b, v.color.a});
  }
  const size_t n = capture.vertices.size();
  for (Tier tier : {Tier::Exact, Tier::Fast}) {
    BatchLighter lighter;
    lighter.prepare(capture.states.front(), capture.vertices.front().modelview, tier);
    std::vector<float> fp(4 * n);
    lighter.run(BatchInput::aos(n, pos.data(), 4, nrm.data(), col.data()), BatchOutput{fp.data()}, 2);
    out.insert(out.end(), fp.begin(), fp.end());
  }
  return out;
}

}  // namespace

TEST_CASE("contexts on separate threads give the same results as one thread", "[threads]") {
  constexpr int kScenes = 120, kThreads = 4;
  std::vector<std::vector<float>> serial(kScenes), parallel(kScenes);
  for (int s = 0; s < kScenes; ++s) serial[s] = light_scene(static_cast<std::uint64_t>(s + 1));
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      for (int s = t; s < kScenes; s += kThreads) parallel[s] = light_scene(static_cast<std::uint64_t>(s + 1));
    });
  for (std::thread& th : pool) th.join();
  for (int s = 0; s < kScenes; ++s) {
    CAPTURE(s + 1);
    REQUIRE(serial[s].size() == parallel[s].size());
    CHECK(std::memcmp(serial[s].data(), parallel[s].data(), serial[s].size() * sizeof(float)) == 0);
  }
}
