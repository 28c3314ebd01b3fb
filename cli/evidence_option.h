// --evidence, the same on every command that takes evidence (loci infer, loci query).
// Repeatable: a value holding '=' (with no '/' before it) is VAR=STATE (VAR by name,
// else numeric id; STATE by name, else index), any other value an evidence file (UAI
// .evid, or JSON {"variable": state}), at most one. The file is read first; each VAR=STATE then
// replaces whatever the file says of VAR (a clamp or a likelihood): the command line
// overrides the file. One VAR given two different states on the command line, an
// unknown variable or state, a second file: usage errors (exit 2). docs/cli.md.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"

namespace loci::cli {

class EvidenceOption {
 public:
  // Registers --evidence on cmd; a malformed VAR=STATE or a missing file fails the parse.
  void addTo(CLI::App& cmd);
  bool empty() const { return values_.empty(); }
  // The evidence on g. Throws CLI::ValidationError for what the header lists, and the
  // readers' errors (FormatError, DataError) for a malformed file.
  Evidence evidenceFor(const FactorGraph& g, const IoLimits& limits = {}) const;

 private:
  std::vector<std::string> values_;
};

}  // namespace loci::cli
