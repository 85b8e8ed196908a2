// [mesa]: 2,000 seeded random states diffed per vertex against OSMesa, front and back colours,
// tolerance 1e-4 absolute. A failing seed's script is written out for replay with `ffl shade`.
#include <catch2/catch.hpp>

#include <fstream>

#include "harness/random_scene.h"
#include "shade.h"

using namespace ffl;

TEST_CASE("2000 random states match OSMesa per vertex within 1e-4", "[mesa][random]") {
  constexpr int kScenes = 2000;
  constexpr double kTolerance = 1e-4;
  double worst = 0;
  std::uint64_t worst_seed = 0;
  size_t vertices = 0;
  for (std::uint64_t seed = 1; seed <= kScenes; ++seed) {
    const std::string text = test::random_scene(seed);
    const ParseResult parsed = parse_script(text, "random_" + std::to_string(seed) + ".glc");
    REQUIRE_FALSE(parsed.error);
    const ShadeRun ours = shade_ffl(parsed.script, Precision::Exact);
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
  test::report_measurement("random states vs OSMesa, max abs", worst,
                           std::to_string(kScenes) + " states, " + std::to_string(vertices) + " vertices, worst seed " +
                               std::to_string(worst_seed));
}
