// The UAI inference-competition model format (MARKOV and BAYES) and its .evid files.
//
//   MARKOV | BAYES
//   n                      number of variables
//   c_0 ... c_{n-1}        cardinalities
//   m                      number of factors
//   k v_1 ... v_k          scope of each factor (0-based variable indices), m lines
//   then per factor: the entry count and the entries, the LAST scope variable fastest.
// loci's factors have the first variable fastest, so tables are permuted on read and
// write. In a BAYES file each factor is the CPT of its last scope variable given the
// others; the reader checks that every row sums to 1 (within 1e-3). Variables are named
// "0", "1", ... with states "0", "1", ...
//
// Evidence (.evid): `k v_1 x_1 ... v_k x_k`; the older multi-sample form, a sample
// count (which must be 1) followed by one such record, is accepted as well.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"


namespace loci {

class TextTokens;

enum class UaiNetwork { Markov, Bayes };

struct UaiModel {
  UaiNetwork type = UaiNetwork::Markov;
  FactorGraph graph;
  std::vector<VarId> cptChild;  // BAYES: the child variable of each factor
};

class UaiFormat {
 public:
  // Throw FormatError naming the file, line and column. Sizes are checked against the
  // bytes left and `limits` before they are allocated.
  static UaiModel read(const std::string& path, const IoLimits& limits = {});
  static UaiModel parse(const std::string& text, const std::string& name = "<uai>", const IoLimits& limits = {});

  // Writes g (linear-space values, 17 significant digits). For BAYES, cptChild gives
  // each factor's child; when empty, the child is the scope variable (the highest id
  // first) whose conditional table is normalised. Throws InvalidArgument if none is.
  static void write(std::ostream& os, const FactorGraph& g, UaiNetwork type = UaiNetwork::Markov,
                    const std::vector<VarId>& cptChild = {});
  static void writeFile(const std::string& path, const FactorGraph& g, UaiNetwork type = UaiNetwork::Markov,
                        const std::vector<VarId>& cptChild = {});

  // Hard evidence for g's variables (indices and states checked against g).
  static Evidence readEvidence(const std::string& path, const FactorGraph& g, const IoLimits& limits = {});
  static Evidence parseEvidence(const std::string& text, const FactorGraph& g, const std::string& name = "<evid>",
                                const IoLimits& limits = {});
  // Writes the hard clamps of e; soft evidence has no UAI form (InvalidArgument).
  static void writeEvidence(std::ostream& os, const Evidence& e);

 private:
  static UaiModel parseTokens(TextTokens&& t);
  static std::vector<std::vector<VarId>> readScopes(TextTokens& t, UaiNetwork type, std::size_t n, std::size_t nf);
  static void readTable(TextTokens& t, UaiModel& m, const std::vector<std::size_t>& cards,
                        const std::vector<VarId>& scope, std::size_t a);
  static Evidence parseEvidenceTokens(TextTokens&& t, const FactorGraph& g);
};

}  // namespace loci
