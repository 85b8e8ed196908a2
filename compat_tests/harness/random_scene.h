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

// A random sequence of `steps` calls in the orders programs make them, where GL's state depends
// on the order: lights set under the modelview current then, matrices pushed and popped,
// materials and colours with colour material on and off (and glMaterial between glBegin and
// glEnd), display lists compiled under one state and called under another, attributes pushed
// and popped, and triangles drawn between them. Colour-material modes are chosen while tracking
// is off and followed by a changed colour, the orders where Mesa keeps to GL 2.1
// (docs/MESA_DIFFERENCES.md case 6), so that the diff checks everything else.
std::string random_call_sequence(std::uint64_t seed, int steps = 40);

// The script text replayed into a fresh Context, with every vertex captured under the state it
// is lit with; nullopt when the text does not parse or replay.
std::optional<Capture> captured(const std::string& script_text);

// Appends "name value" to the measurement log that `./run test` prints after ctest.
void report_measurement(const std::string& name, double value, const std::string& detail = "");

}  // namespace ffl::test
