// PARAMS.yaml, what `loci learn` writes: a plain parameter layer (docs/learning.md)
// holding every learned value at its param path (map keys split at '/'), so that
// `--kb PARAMS.yaml` stacks it over the knowledge like any parameter file, and a
// `provenance` section: learned, from which data and models, by which method and
// optimiser, with the standard error of each value where it is known and how it was
// computed. Only the values section is read back (dsl::ParameterSet).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "learn/learner.h"

namespace loci::learn {

struct LearnedParametersSource {
  std::vector<std::string> models;
  std::string data;                  // the data file
  std::vector<std::string> initial;  // the parameter and knowledge files learning started from
};

// Throws InvalidArgument when two paths collide (one a prefix of the other, or a path
// under the reserved key `provenance`).
void writeLearnedParameters(std::ostream& os, const LearnResult& result, const LearnedParametersSource& source);
void writeLearnedParametersFile(const std::string& path, const LearnResult& result, const LearnedParametersSource& source);

}  // namespace loci::learn
