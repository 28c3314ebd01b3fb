// What the planners share: the three approximations of the future cost E_n after the
// n-th projected failure (sec. V), the value of a projected sequence, and the result of a
// look-ahead. With C_n, Q_n of eqs. (5)-(6) counted from the planning state (Q_0 = 1),
// Qbar = b(absent) there (the limit of Q_n) and Ebar = the problem's future_cost:
//   eq. (7)  E_0 = C_n + Q_n Ebar                                  (Constant)
//   eq. (8)  E_0 = C_n / (1 - Q_n)                                 (SelfConsistent: E_n = E_0)
//   eq. (9)  E_0 = C_n / (1 - Q_n (Q_n - Qbar) / (1 - Qbar))       (Proportional: E_n ~ Q_n - Qbar)
// A projected sequence that reaches the stop rule before depth n is valued exactly,
// E_0 = C_k (E = 0 at the stop, as in eq. 6); so is one after which no action is left.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "search/projection.h"

namespace loci::search {

enum class FutureCost { Constant, SelfConsistent, Proportional };

struct FutureCostModel {
  FutureCost kind = FutureCost::SelfConsistent;
  double absent = 0;      // Qbar
  double futureCost = 0;  // Ebar

  // E_0 of a sequence projected to depth n that has not stopped.
  double estimate(double cn, double qn) const;
  // The value of a projection at a leaf of the look-ahead: exact when it stopped.
  double leafValue(const Projection& pr, bool stopped) const {
    return stopped ? pr.cost() : estimate(pr.cost(), pr.failure());
  }
};

// Throws ModelTooLarge when a look-ahead would evaluate more than `limit` sequences;
// `what` says what (e.g. "exhaustive planner: depth 5 over 24 actions").
void requireLookaheadSize(double sequences, double limit, const std::string& what);

// The best projected sequence of a look-ahead from one belief state.
struct Lookahead {
  std::vector<std::size_t> sequence;  // empty when the search has stopped
  double value = std::numeric_limits<double>::infinity();  // its E_0
  std::size_t leaves = 0;                                  // sequences evaluated

  // The action to execute: the sequence's first, none when the search has stopped.
  std::optional<std::size_t> first() const {
    if (sequence.empty()) return std::nullopt;
    return sequence.front();
  }
};

}  // namespace loci::search
