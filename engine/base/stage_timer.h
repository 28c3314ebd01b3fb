// The stages of one command run (read, ground, solve, write) and their wall-clock
// seconds, for `--timings`: one timer shared by every command, on the Stopwatch.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/base/stopwatch.h"

namespace loci {

class StageTimer {
 public:
  // Ends the running stage, if any, and starts `name`.
  void start(std::string name);
  // Ends the running stage.
  void stop();
  // Finished stages in order, a running one with its time so far.
  std::vector<std::pair<std::string, double>> stages() const;
  double totalSeconds() const { return total_.seconds(); }

  // "loci: timings: read 0.81 s, solve 0.47 s, write 0.02 s, total 1.3 s"
  void print(std::ostream& os) const;
  // {"read": s, ..., "total": s}
  nlohmann::ordered_json toJson() const;

 private:
  Stopwatch total_, stage_;
  std::vector<std::pair<std::string, double>> done_;
  std::string running_;
};

}  // namespace loci
