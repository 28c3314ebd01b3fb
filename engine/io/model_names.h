// The names sidecar of the formats that lose names (.uai: variables "0", "1", ...;
// .fg: variables by number): MODEL.names.json next to MODEL, documented in
// docs/formats.md:
//
//   {"format": "loci-names/1",
//    "variables": [{"name": "smoke", "states": ["yes", "no"]}, ...]}   in VarId order
//
// writeModelFile writes it when the graph has names other than the positional ones
// (and removes a stale one otherwise); readModelFile applies it when it exists.
#pragma once

#include <string>

#include "engine/graph/factor_graph.h"

namespace loci {

class ModelNames {
 public:
  static std::string sidecarPath(const std::string& modelPath) { return modelPath + ".names.json"; }
  // Whether every variable is named by its VarId and every state by its index.
  static bool positional(const FactorGraph& g);
  // Writes g's names to the sidecar of `modelPath`, or removes the sidecar when g's
  // names are positional. Throws Error when the file cannot be written.
  static void write(const std::string& modelPath, const FactorGraph& g);
  // g with the sidecar's names when the sidecar exists; g unchanged otherwise. A
  // sidecar that does not fit g (counts, duplicate names) is a DataError naming the
  // sidecar and the JSON path.
  static FactorGraph apply(const std::string& modelPath, FactorGraph g);
};

}  // namespace loci
