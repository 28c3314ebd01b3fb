// Whether a factor graph is a Bayesian network, and each factor's child if so: the
// BIF, XMLBIF and UAI BAYES writers need one conditional table (CPT) per variable,
// each normalised over its child for every parent row, and no directed cycle.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci {

// Largest |row sum - 1| of f read as the conditional table of the scope variable at
// `childPos` given the others (linear values; a log-space factor is converted).
double cptRowError(const Factor& f, std::size_t childPos);

struct BayesNetStructure {
  std::vector<VarId> child;  // per factor: the variable it is the CPT of
  std::string refusal;       // why g is not a Bayesian network ("" when it is)
  bool isBayesNet() const { return refusal.empty(); }
};

// Peels the graph from its sinks: a variable that only one remaining factor holds, and
// over which that factor is a CPT within `tolerance`, is that factor's child. This finds
// the network whenever one exists (a sink's CPT is the only factor that holds it), and
// otherwise names why not: the factor and variable counts differ, an empty factor, or
// the factors left where no variable is a CPT's child alone (a cycle or an
// unnormalised table).
BayesNetStructure findBayesNet(const FactorGraph& g, double tolerance = 1e-6);

// A CPT in the order BIF and XMLBIF list it: the parents (scope order without the
// child) and the values row by row, the rows over the parents' states with the LAST
// parent fastest, in each row the child's states.
struct CptRows {
  VarId child = 0;
  std::vector<VarId> parents;
  std::vector<double> values;  // linear
};
CptRows cptRows(const Factor& f, VarId child);

// The shortest decimal form of x that reads back as x (the BIF and XMLBIF writers).
std::string shortestDouble(double x);

}  // namespace loci
