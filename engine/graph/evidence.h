// Evidence: hard clamps (x = s) and soft likelihoods (a weight per state).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci {

class Evidence {
 public:
  // Clamps v to `state`; a later clamp of v replaces the earlier one.
  void clamp(VarId v, std::size_t state);
  // Multiplies a likelihood vector (>= 0, not all zero) into v's evidence.
  void likelihood(VarId v, std::vector<double> weights);

  const std::map<VarId, std::size_t>& hard() const { return hard_; }
  const std::map<VarId, std::vector<double>>& soft() const { return soft_; }
  bool empty() const { return hard_.empty() && soft_.empty(); }

  // Checks ids, states and vector sizes against g; throws InvalidArgument.
  void validate(const FactorGraph& g) const;
  // "rain=yes, sprinkler=off, wet~[0.2, 0.8]"
  std::string describe(const FactorGraph& g) const;
  void print(std::ostream& os) const;
  bool equals(const Evidence& other, double tol = 1e-12) const;

 private:
  std::map<VarId, std::size_t> hard_;
  std::map<VarId, std::vector<double>> soft_;
};

// Why Z = 0, in words for an InconsistentEvidence message: names the evidence, or says
// that the model's hard constraints admit no assignment when there is none.
std::string zeroProbabilityReason(const FactorGraph& g, const Evidence& e);

// The graph conditioned on e, with the same variables and ids. Every factor is reduced
// by the clamps (clamped variables leave its scope; a factor left with no variables
// keeps its constant, so log Z stays right), each clamped variable gets a delta unary
// (its marginal is the clamp), and each soft likelihood becomes a unary factor.
FactorGraph condition(const FactorGraph& g, const Evidence& e);

}  // namespace loci
