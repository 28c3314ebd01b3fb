// The expected cost of executing a given action sequence under repeated failure, by
// eqs. (4)-(6) with E = 0 at the stop:
//   p_n = success probability of the n-th action given that all before it failed,
//   Q_n = Q_{n-1} (1 - p_n),  Q_0 = 1                                   (eq. 5)
//   C_n = C_{n-1} + Q_{n-1} (p_n c_s(n) + (1 - p_n) c_f(n)),  C_0 = 0     (eq. 6)
// with c_s, c_f including travel and after_failed reductions. The belief follows
// eq. (2) step by step (BeliefState::fail). The sequence is followed until the stop rule
// holds before an action (the rest is not executed), or until an action cannot fail.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "search/belief_state.h"

namespace loci::search {

struct SequenceStep {
  std::size_t action = 0;
  double successProbability = 0;  // p_n
  ActionCosts costs;              // c_s(n), c_f(n), with travel
  double failure = 1;             // Q_n
  double cost = 0;                // C_n
};

struct SequenceCost {
  std::vector<SequenceStep> steps;  // the executed prefix
  double expectedCost = 0;          // C at the end: eq. (4) with E = 0
  double failureProbability = 1;    // Q at the end (relative to the start state)
  StopReason stop = StopReason::None;  // None: the sequence ran out before the stop rule
};

// Throws InvalidArgument for an unknown, repeated or already executed action.
SequenceCost evaluateSequence(const BeliefState& from, std::span<const std::size_t> sequence);

}  // namespace loci::search
