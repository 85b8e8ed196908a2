// Per-vertex shading of a call script, by ffl's reference evaluator (or its batch tiers) or by
// OSMesa, one row per glVertex in script order (the `ffl shade` contract, DESIGN.md section 5).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ffl/cpu.h"
#include "ffl/script.h"

namespace ffl {

// Exact, Double, LongDouble: the scalar reference evaluator in float, double, long double.
// Fast: the batch lighter's fast tier (ffl/batch.h), one vertex at a time; BatchExact and
// BatchDouble: its other two tiers (`ffl shade` offers exact, fast and double).
enum class Precision { Exact, Fast, Double, LongDouble, BatchExact, BatchDouble };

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

// Receives each row as soon as its vertex is lit; nothing is kept, so memory stays flat
// however many vertices a script makes.
using RowSink = std::function<void(const ShadeRow&)>;

// Replays the script into an ffl Context and lights every vertex as it is specified.
ShadeRun shade_ffl(const Script& script, Precision precision, const ReferenceOptions& options, const RowSink& sink);
// Replays the script into a fresh OSMesa context and reads every vertex back by feedback.
ShadeRun shade_osmesa(const Script& script, const RowSink& sink);

// The same, with the rows collected into ShadeRun::rows.
ShadeRun shade_ffl(const Script& script, Precision precision, const ReferenceOptions& options = {});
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
