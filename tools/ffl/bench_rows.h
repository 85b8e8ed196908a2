// What every `ffl bench` configuration produces: rows of the JSON/CSV contract, each timed in
// alternating rounds (bench.cpp for the single-state configurations, bench_draws.cpp for the
// draw-by-draw ones).
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace ffl::bench {

struct Row {
  std::string config, tier, isa;
  int threads = 1;
  double mvps = 0, osmesa_mvps = 0, max_abs_error = -1;
  std::string unit = "vertices";  // what mvps counts: glsl-fragment rows count fragments
  std::vector<double> round_mvps{};  // each round's best, in round order; mvps is the largest
};

// One row's measurement: its best time this round, and its error against long double.
struct Timed {
  Row row;
  std::function<double()> seconds;  // best of the repetitions, this round
  std::function<double()> error;    // runs once more and measures against long double
};

// Times every measurement in `rounds` rounds, every other one in reverse order, so that no row
// always runs right after the same one (a 2-thread row, say) and keeps the advantage or the
// handicap of its place; each row keeps its best round. `items` vertices per measurement.
inline void run_rounds(std::vector<Timed>& timed, int rounds, double items) {
  for (int round = 0; round < rounds; ++round)
    for (std::size_t k = 0; k < timed.size(); ++k) {
      Timed& t = timed[round % 2 == 0 ? k : timed.size() - 1 - k];
      const double mvps = items / t.seconds() / 1e6;
      t.row.round_mvps.push_back(mvps);
      if (mvps > t.row.mvps) t.row.mvps = mvps;
    }
}

// The values, each printed by `format`, separated by `separator`.
inline std::string joined(const std::vector<double>& values, const char* format, const char* separator) {
  std::string s;
  for (double value : values) {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, value);
    if (!s.empty()) s += separator;
    s += buf;
  }
  return s;
}

// A vertex as call-script text, for the back ends that read colours back per vertex.
inline std::string point_calls(const float* normal, const float* position) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "glNormal3f(%.9g, %.9g, %.9g); glVertex3f(%.9g, %.9g, %.9g);\n", normal[0], normal[1],
                normal[2], position[0], position[1], position[2]);
  return buf;
}

// The draw-by-draw configurations (bench_draws.cpp): many small draws with state changes between
// them. `vertices` scales draws100 (vertices / 100 draws); draws24 and keys64 draw up to 1,000
// vertices a draw. `notes` gets what the rows do not carry: prepare()'s cost per change, the
// GLSL programs compiled and their time.
struct DrawNotes {
  std::vector<std::string> lines;
  double prepare_ns = -1;  // draws100: BatchLighter::prepare after a material change
};
const std::vector<std::string>& draw_config_names();
bool run_draw_config(const std::string& name, std::size_t vertices, int repetitions, int rounds, bool with_osmesa,
                     std::vector<Row>& rows, DrawNotes& notes);

}  // namespace ffl::bench
