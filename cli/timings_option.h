// --timings, shared by every command that reads a model: the run's stage times
// (engine/base/stage_timer.h) on stderr, and under "timings" in its JSON.
#pragma once

#include <CLI/CLI.hpp>

#include <iostream>

#include "engine/base/stage_timer.h"

namespace loci::cli {

struct TimingsOption {
  bool enabled = false;
  mutable StageTimer timer;  // the commands' run() is const

  void addTo(CLI::App& cmd) {
    cmd.add_flag("--timings", enabled, "Print the time of each stage (read, ground, solve, write) on stderr");
  }
  void stage(const char* name) const { timer.start(name); }
  // Prints the stages on stderr when --timings was given.
  void report() const {
    timer.stop();
    if (enabled) timer.print(std::cerr);
  }
  // Adds "timings" to a command's JSON when --timings was given.
  void addTo(nlohmann::ordered_json& j) const {
    if (enabled) j["timings"] = timer.toJson();
  }
};

}  // namespace loci::cli
