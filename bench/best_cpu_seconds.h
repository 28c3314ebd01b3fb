// The benchmark programs' timer: the best CPU time of R runs of a function (CPU time is
// less disturbed than wall time on shared cores).
#pragma once

#include <algorithm>
#include <ctime>
#include <functional>

namespace loci::bench {

inline double bestCpuSeconds(int runs, const std::function<void()>& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const std::clock_t start = std::clock();
    f();
    best = std::min(best, static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
  }
  return best;
}

}  // namespace loci::bench
