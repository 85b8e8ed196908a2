// The best wall-clock time of `repetitions` calls of f, which is what every throughput figure
// here reports (on a shared machine, noise only ever adds time).
#pragma once

#include <algorithm>
#include <chrono>

namespace ffl {

template <class F>
double best_seconds_of(int repetitions, F&& f) {
  double best = 1e30;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace ffl
