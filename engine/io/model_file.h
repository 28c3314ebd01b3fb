// Reading a model or evidence file by its extension, for the CLI and the bindings.
//   .uai  UAI (MARKOV or BAYES), variables named "0", "1", ...
//   .fg   libDAI factor graph, variables named by their labels
// Evidence: .evid (UAI evidence, variables by index) or .json ({"name": state}, where a
// state is its index or its name).
#pragma once

#include <string>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"

namespace loci {

enum class ModelFormat { Uai, Fg };

// Throws FormatError for an unknown extension or a malformed file.
ModelFormat modelFormatOf(const std::string& path);
FactorGraph readModelFile(const std::string& path, const IoLimits& limits = {});
void writeModelFile(const std::string& path, const FactorGraph& g);
Evidence readEvidenceFile(const std::string& path, const FactorGraph& g, const IoLimits& limits = {});

}  // namespace loci
