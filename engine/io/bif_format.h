// The BIF Bayesian-network format (the interchange format of the bnlearn repository,
// pgmpy, aGrUM and JavaBayes), read and written with variable and state names kept.
//
//   network NAME { property ...; }
//   variable X { type discrete [ 2 ] { s1, s2 }; property ...; }
//   probability ( X | A, B ) {        also ( X A B ): the first variable is the child
//     (a1, b1) 0.2, 0.8;              one row per parent state, the child's states
//     default 0.5, 0.5;               every row not listed (optional)
//   }
//   probability ( A ) { table 0.3, 0.7; }
//                                     `table` lists all values, the child slowest and
//                                     the last parent fastest (JavaBayes' order)
//
// Names are words (no whitespace or any of {}()[];,|") or "quoted"; commas between
// list items are optional; // and /* */ comments anywhere; `property` lines are
// skipped. A network becomes a FactorGraph of the variables in declaration order and one
// factor per probability block in file order. The checks are BayesNetBuilder's (rows
// sum to 1 within 1e-6, parents declared, no duplicates, no missing rows, acyclic);
// every error is a FormatError at file:line:column.
//
// Writing: the graph must be a Bayesian network (findBayesNet); the values are
// written in the shortest form that reads back to the same double.
#pragma once

#include <iosfwd>
#include <string>

#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"

namespace loci {

class TextTokens;
class BayesNetBuilder;

class BifFormat {
 public:
  static FactorGraph read(const std::string& path, const IoLimits& limits = {});
  static FactorGraph parse(const std::string& text, const std::string& name = "<bif>", const IoLimits& limits = {});

  // Throws InvalidArgument naming why g is not a Bayesian network, or a name BIF
  // cannot hold (one with a '"' or a line break).
  static void write(std::ostream& os, const FactorGraph& g, const std::string& networkName = "loci");
  static void writeFile(const std::string& path, const FactorGraph& g);

 private:
  static FactorGraph parseTokens(TextTokens& t);
  static void readVariable(TextTokens& t, BayesNetBuilder& b);
  static void readProbability(TextTokens& t, BayesNetBuilder& b);
  static void readEntries(TextTokens& t, BayesNetBuilder& b, std::size_t cpt, const std::vector<VarId>& parents);
};

}  // namespace loci
