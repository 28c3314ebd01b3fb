// The junction tree's knobs shared by the commands that run it (loci infer, loci query):
// --max-clique, and --progress, a bar on stderr (cli/progress_bar.h) while a large tree
// runs; and the hint a refused junction tree ends with.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>

#include "engine/exact/junction_tree.h"

namespace loci::cli {

enum class ProgressMode { Auto, Always, Never };

class JunctionTreeOptions {
 public:
  // Tables this large (entries, all passes) show progress under --progress auto.
  static constexpr double kAutoProgressEntries = double(std::size_t{1} << 24);
  // On a terminal, --progress auto shows progress once a run has taken this long.
  static constexpr double kAutoProgressSeconds = 1.0;

  void addTo(CLI::App& cmd);
  // Sets p's clique limit and, unless --progress never, its progress callback. auto:
  // shown when the tables reach kAutoProgressEntries (not with --json, whose readers
  // want stderr quiet) or, on a terminal, after kAutoProgressSeconds; always: shown.
  // Never on stdout.
  void applyTo(JunctionTreeParams& p, bool json) const;

 private:
  double maxClique_ = JunctionTreeParams{}.maxCliqueEntries;
  ProgressMode progress_ = ProgressMode::Auto;
};

// Runs body; a junction tree refused as too large (ModelTooLarge) is rethrown with a
// hint at the end: "(try --method bp, or raise --max-clique)".
void withJunctionTreeHint(const std::function<void()>& body);

}  // namespace loci::cli
