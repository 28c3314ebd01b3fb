// A factor graph as a bipartite Graphviz DOT graph: each variable an ellipse labelled
// with its name (and its number of states), each factor a box labelled with its index
// or a caller's label (loci ground --dot passes each factor's provenance), an edge
// between a factor and each variable of its scope. Takes an engine FactorGraph only:
// labels that need the model language come from the caller.
#pragma once

#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci::viz {

struct FactorGraphDotParams {
  std::string graphName = "factor_graph";
  // Per factor (empty: "f<index>"); when given, one per factor.
  std::vector<std::string> factorLabels;
  bool showCards = true;  // "name (k)" on variables
};

std::string factorGraphDot(const FactorGraph& g, const FactorGraphDotParams& p = {});

}  // namespace loci::viz
