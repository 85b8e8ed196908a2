// Test harness: seeded random lighting scenes, written as call-script text so that a failing
// case can be saved as a .glc file and replayed by hand.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "ffl/capture.h"

namespace ffl::test {

struct RandomSceneOptions {
  int max_lights = 8;
  int vertices = 6;  // per scene, as GL_TRIANGLES
  // Draw one glutSolidSphere under a perspective projection instead, for image comparisons.
  bool sphere = false;
  // Never shininess exactly 0 (docs/MESA_DIFFERENCES.md 1 and 2), for comparisons against
  // OSMesa of paths that follow GL 2.1 only.
  bool avoid_mesa_departures = false;
};

// The same seed always gives the same text.
std::string random_scene(std::uint64_t seed, const RandomSceneOptions& options = {});

// The script text replayed into a fresh Context, with every vertex captured under the state it
// is lit with; nullopt when the text does not parse or replay.
std::optional<Capture> captured(const std::string& script_text);

// Appends "name value" to the measurement log that `./run test` prints after ctest.
void report_measurement(const std::string& name, double value, const std::string& detail = "");

}  // namespace ffl::test
