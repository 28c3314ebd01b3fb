#include "cli/junction_tree_options.h"

#include <unistd.h>

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "cli/progress_bar.h"
#include "engine/base/error.h"
#include "engine/base/stopwatch.h"

namespace loci::cli {

void JunctionTreeOptions::addTo(CLI::App& cmd) {
  cmd.add_option("--max-clique", maxClique_, "JT: refuse when a clique table would exceed this many entries")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  const std::map<std::string, ProgressMode> modes{
      {"auto", ProgressMode::Auto}, {"always", ProgressMode::Always}, {"never", ProgressMode::Never}};
  cmd.add_option("--progress", progress_,
                 "JT progress bar on stderr: auto (large tables, or a run past 1 s on a terminal), always or never")
      ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case).description(""))
      ->type_name("auto|always|never")
      ->default_str("auto");
}

void JunctionTreeOptions::applyTo(JunctionTreeParams& p, bool json) const {
  p.maxCliqueEntries = maxClique_;
  if (progress_ == ProgressMode::Never) return;
  struct State {
    bool always = false, watch = false;  // watch: a terminal, waiting for the run to take long
    Stopwatch clock;
    std::optional<ProgressBar> bar;
  };
  auto s = std::make_shared<State>();
  s->always = progress_ == ProgressMode::Always;
  p.progress = [s, json](const JunctionTreeProgress& at) {
    if (!s->bar) {
      const bool large = !json && at.total >= kAutoProgressEntries;
      if (at.done == 0.0) s->watch = isatty(fileno(stderr)) != 0;
      const bool late = s->watch && s->clock.seconds() >= kAutoProgressSeconds;
      if (!s->always && !large && !late) return;
      s->bar.emplace("loci: junction tree", static_cast<std::size_t>(at.total), "table entries");
    }
    s->bar->update(static_cast<std::size_t>(at.done));
  };
}

void withJunctionTreeHint(const std::function<void()>& body) {
  try {
    body();
  } catch (const ModelTooLarge& e) {
    const std::string what = e.what();
    if (what.rfind("junction tree:", 0) != 0) throw;
    // Only the largest clique has a command-line limit; the total has none.
    const bool clique = what.find("largest clique table would have") != std::string::npos;
    throw ModelTooLarge(what + (clique ? " (try --method bp, or raise --max-clique)" : " (try --method bp)"));
  }
}

}  // namespace loci::cli
