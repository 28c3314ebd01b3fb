// A wall-clock stopwatch on the steady clock: the one way loci times a run (the
// seconds an InferenceResult reports, time limits, per-update latencies).
#pragma once

#include <chrono>

namespace loci {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}

  void restart() { start_ = Clock::now(); }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double milliseconds() const { return 1e3 * seconds(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace loci
