// A pairwise factor graph in the log domain, as the pairwise message-passing methods
// (tree-reweighted BP, TRW-S) read it: per variable i, theta_i = log of the product of
// its unary factors; per pair u < v holding a factor, one edge with
// theta_uv = log of the product of every factor on that pair; constant factors summed
// into logConstant. A hard zero is -inf, never NaN.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci {

class PairwiseLogModel {
 public:
  struct Edge {
    VarId u = 0, v = 0;  // u < v
  };

  PairwiseLogModel() = default;
  // Throws InvalidArgument, the message starting with `who`, for a factor of arity > 2.
  PairwiseLogModel(const FactorGraph& g, const std::string& who);

  std::size_t numVariables() const { return card.size(); }
  const double* unary(VarId v) const { return logPsi.data() + psiOff[v]; }
  // theta_e at index x_u * card[v] + x_v.
  const double* pair(std::size_t e) const { return theta.data() + thetaOff[e]; }

  std::vector<std::size_t> card;
  std::vector<std::size_t> psiOff;  // theta_v at psiOff[v]; psiOff[n] = total
  std::vector<double> logPsi;
  std::vector<Edge> edges;             // in order of the first factor on each pair
  std::vector<std::size_t> thetaOff;   // per edge
  std::vector<double> theta;
  double logConstant = 0.0;
};

}  // namespace loci
