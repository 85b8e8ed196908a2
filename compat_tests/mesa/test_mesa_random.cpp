// [mesa]: 2,000 seeded random states, and 300 random call sequences, diffed per vertex against
// OSMesa, front and back colours,
// tolerance 1e-4 absolute, in four shards of 500 so that ctest can run them in parallel.
// A failing seed's script is written out for replay with `ffl shade --match-mesa`.
#include <catch2/catch.hpp>

#include <fstream>

#include "harness/random_scene.h"
#include "render/shade.h"

using namespace ffl;

namespace {

constexpr int kShardSize = 500;  // 4 shards: 2,000 states
constexpr double kTolerance = 1e-4;

void run_shard(int shard) {
  double worst = 0;
  std::uint64_t worst_seed = 0;
  size_t vertices = 0;
  const std::uint64_t first = 1 + static_cast<std::uint64_t>(shard) * kShardSize;
  for (std::uint64_t seed = first; seed < first + kShardSize; ++seed) {
    const std::string text = test::random_scene(seed);
    const ParseResult parsed = parse_script(text, "random_" + std::to_string(seed) + ".glc");
    REQUIRE_FALSE(parsed.error);
    // Mesa's departures from the spec (docs/MESA_DIFFERENCES.md) are reproduced, so that every
    // other difference shows.
    const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact, {.match_mesa = true});
    const ShadeRun mesa = shade_osmesa(parsed.script);
    REQUIRE_FALSE(mesa.error);
    REQUIRE(ours.rows.size() == mesa.rows.size());
    const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
    vertices += ours.rows.size();
    if (d.max_primary > worst) {
      worst = d.max_primary;
      worst_seed = seed;
    }
    if (d.max_primary > kTolerance) {
      std::ofstream("random_failure_" + std::to_string(seed) + ".glc") << text;
      CAPTURE(seed, d.worst_row, text);
      CHECK(d.max_primary <= kTolerance);
    }
  }
  test::report_measurement("random states vs OSMesa, shard " + std::to_string(shard + 1) + "/4, max abs", worst,
                           std::to_string(kShardSize) + " states, " + std::to_string(vertices) +
                               " vertices, worst seed " + std::to_string(worst_seed));
}

}  // namespace

TEST_CASE("random states 1-500 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(0); }
TEST_CASE("random states 501-1000 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(1); }
TEST_CASE("random states 1001-1500 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(2); }
TEST_CASE("random states 1501-2000 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(3); }

TEST_CASE("random call sequences 1-300 match OSMesa per vertex within 1e-4", "[mesa][random][sequences]") {
  double worst = 0;
  std::uint64_t worst_seed = 0;
  size_t vertices = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const std::string text = test::random_call_sequence(seed);
    const ParseResult parsed = parse_script(text, "sequence_" + std::to_string(seed) + ".glc");
    REQUIRE_FALSE(parsed.error);
    const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact, {.match_mesa = true});
    const ShadeRun mesa = shade_osmesa(parsed.script);
    REQUIRE_FALSE(ours.error);
    REQUIRE_FALSE(mesa.error);
    REQUIRE(ours.warnings.size() == mesa.warnings.size());
    REQUIRE(ours.rows.size() == mesa.rows.size());
    const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
    vertices += ours.rows.size();
    if (d.max_primary > worst) worst = d.max_primary, worst_seed = seed;
    if (d.max_primary > kTolerance) {
      std::ofstream("sequence_failure_" + std::to_string(seed) + ".glc") << text;
      CAPTURE(seed, d.worst_row, text);
      CHECK(d.max_primary <= kTolerance);
    }
  }
  test::report_measurement("random call sequences vs OSMesa, max abs", worst,
                           "300 sequences of 40 steps, " + std::to_string(vertices) + " vertices, worst seed " +
                               std::to_string(worst_seed));
}
