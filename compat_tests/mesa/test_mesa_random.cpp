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

// Diffs the scripts of seeds [first, first + count) against OSMesa per vertex, with Mesa's
// departures (docs/MESA_DIFFERENCES.md) reproduced so that every other difference shows, and
// reports the largest. A failing seed's script is written to NAME_failure_SEED.glc.
void diff_seeds(const std::string& name, std::string (*script_of)(std::uint64_t), std::uint64_t first,
                std::uint64_t count, const std::string& label, const std::string& what) {
  double worst = 0;
  std::uint64_t worst_seed = 0;
  size_t vertices = 0;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const std::string text = script_of(seed);
    const ParseResult parsed = parse_script(text, name + "_" + std::to_string(seed) + ".glc");
    REQUIRE_FALSE(parsed.error);
    const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact, {.match_mesa = true});
    const ShadeRun mesa = shade_osmesa(parsed.script);
    REQUIRE_FALSE(ours.error);
    REQUIRE_FALSE(mesa.error);
    REQUIRE(ours.warnings.size() == mesa.warnings.size());
    REQUIRE(ours.rows.size() == mesa.rows.size());
    const ShadeDiff d = diff_rows(ours.rows, mesa.rows);
    vertices += ours.rows.size();
    if (d.max_primary > worst) {
      worst = d.max_primary;
      worst_seed = seed;
    }
    if (d.max_primary > kTolerance) {
      std::ofstream(name + "_failure_" + std::to_string(seed) + ".glc") << text;
      CAPTURE(seed, d.worst_row, text);
      CHECK(d.max_primary <= kTolerance);
    }
  }
  test::report_measurement(label + ", max abs", worst, std::to_string(count) + " " + what + ", " +
                                                           std::to_string(vertices) + " vertices, worst seed " +
                                                           std::to_string(worst_seed));
}

std::string scene_of(std::uint64_t seed) { return test::random_scene(seed); }
std::string sequence_of(std::uint64_t seed) { return test::random_call_sequence(seed); }

void run_shard(int shard) {
  diff_seeds("random", scene_of, 1 + static_cast<std::uint64_t>(shard) * kShardSize, kShardSize,
             "random states vs OSMesa, shard " + std::to_string(shard + 1) + "/4", "states");
}

}  // namespace

TEST_CASE("random states 1-500 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(0); }
TEST_CASE("random states 501-1000 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(1); }
TEST_CASE("random states 1001-1500 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(2); }
TEST_CASE("random states 1501-2000 match OSMesa per vertex within 1e-4", "[mesa][random]") { run_shard(3); }

TEST_CASE("random call sequences 1-300 match OSMesa per vertex within 1e-4", "[mesa][random][sequences]") {
  diff_seeds("sequence", sequence_of, 1, 300, "random call sequences vs OSMesa", "sequences of 40 steps");
}
