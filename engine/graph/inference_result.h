// What an inference run returns: marginals, log Z, MAP, and how the run ended.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/graph/factor.h"

namespace loci {

class FactorGraph;

enum class StopReason {
  Exact,           // an exact method finished
  Converged,       // largest message change fell below the tolerance
  IterationLimit,  // ran out of iterations first
  TimeLimit,       // ran out of time first
  Oscillation,     // the change stopped decreasing: the stage was given up for the next
  BoundStalled,    // a bound stopped improving (TRW-S: its dual bound, gap still open)
};
std::string toString(StopReason r);

struct MapResult {
  std::vector<std::size_t> assignment;  // indexed by VarId
  double logScore = 0.0;                // sum_a log f_a(x*); -inf when infeasible
  std::optional<double> logProbability;  // logScore - log Z, when Z is known
  bool feasible = false;                 // the assignment has nonzero probability
  bool exact = false;                    // proven optimal (exact method, or a closed gap)
  // An upper bound on max_x sum_a log f_a(x), when the method gives one (TRW-S's dual
  // bound); upperBound - logScore is the gap, 0 when the assignment is optimal.
  std::optional<double> upperBound;
  std::optional<double> gap() const {
    return upperBound ? std::optional<double>(*upperBound - logScore) : std::nullopt;
  }
};

// One stage of a run that changes course on the way (loopy BP with a fallback): what
// ran, for how long, and why it ended.
struct RunStage {
  std::string what;            // e.g. "sequential", "sequential, damping 0.5", "residual"
  std::size_t iterations = 0;  // passes
  double maxDiff = 0.0;        // largest change of its last pass
  StopReason stop = StopReason::IterationLimit;
};

struct InferenceResult {
  std::string method;
  std::vector<std::vector<double>> marginals;  // per VarId, normalised
  std::vector<Factor> factorMarginals;         // per factor (when the method gives them)
  std::optional<double> logZ;                  // natural log of the partition function
  std::optional<MapResult> map;
  StopReason stop = StopReason::Exact;
  std::size_t iterations = 0;
  std::size_t updates = 0;  // elementary steps: BP message updates (0: not counted)
  double maxDiff = 0.0;  // final largest message change (0 for exact methods)
  double seconds = 0.0;
  std::vector<RunStage> stages;  // in order; empty when the method ran as one stage
  // The states (variable, state) whose marginal is exactly 0 although arc consistency
  // keeps them: no hard zero rules them out, so the method's belief there is positive
  // in exact arithmetic and only fell below the smallest double (loopy BP and TRW fill
  // it, docs/approximate-inference.md). A zero marginal not listed is a hard zero.
  std::vector<std::pair<VarId, std::size_t>> underflow;

  bool converged() const { return stop == StopReason::Exact || stop == StopReason::Converged; }
  // A readable table; names come from g when given.
  void print(std::ostream& os, const FactorGraph* g = nullptr) const;
  // Marginals within tol (and log Z within tol when both have it).
  bool equals(const InferenceResult& other, double tol = 1e-9) const;
};

// Largest absolute difference between two sets of marginals (same shapes required).
double maxMarginalDiff(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b);

}  // namespace loci
