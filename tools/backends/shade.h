// Tool back end: per-vertex shading of a call script, by ffl's reference evaluator or by
// OSMesa, one row per glVertex in script order (the `ffl shade` contract, DESIGN.md section 5).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/capture.h"
#include "ffl/cpu.h"
#include "ffl/script.h"

namespace ffl {

enum class Precision { Exact, Double, LongDouble };

struct ShadeRow {
  glm::dvec4 front{0}, back{0};
  glm::dvec3 front_secondary{0}, back_secondary{0};
  bool has_secondary = true;  // false for OSMesa: feedback carries no secondary colour
};

struct ShadeRun {
  std::vector<ShadeRow> rows;
  std::vector<Diagnostic> warnings;   // GL errors met while replaying (in script order)
  std::optional<Diagnostic> error;    // the script could not be replayed
};

// Replays the script into an ffl Context and lights every captured vertex.
ShadeRun shade_ffl(const Script& script, Precision precision, const ReferenceOptions& options = {});
// The same, from a capture already made.
std::vector<ShadeRow> shade_capture(const Capture& capture, Precision precision,
                                    const ReferenceOptions& options = {});
// Replays the script into a fresh OSMesa context and reads every vertex back by feedback.
ShadeRun shade_osmesa(const Script& script);

// Largest absolute difference over the primary colours (front and back) of two runs, and over
// the secondary colours where both have them. Rows must correspond one to one.
struct ShadeDiff {
  double max_primary = 0;
  double max_secondary = 0;
  size_t worst_row = 0;
  bool same_row_count = true;
};
ShadeDiff diff_rows(const std::vector<ShadeRow>& a, const std::vector<ShadeRow>& b);

}  // namespace ffl
