// The paper's policy (sec. V): the search decomposed into rooms. Each room's available
// actions are put in one list (room_sequencer.h: the index order, or the restricted
// forward projection when the room has special configurations); the look-ahead then
// enumerates every sequence of room choices up to `depth`, each choice taking the next
// available action from that room's list, values each sequence by eqs. (4)-(6) with the
// chosen future-cost approximation (lookahead.h), and executes the first action of the
// cheapest. That is R^depth sequences for R rooms instead of A^depth for A actions.
//
// Sequences of room choices that lead to the same belief state (the same number of
// entries taken from each list, the robot in the same room) have the same future: the
// same Q_n and the same costs to come, so their E_0 differ only through C. With
// mergeStates (and when a state packs into 128 bits) a sequence reaching a state already reached at no greater C is not
// extended. This prunes nothing the plain enumeration would choose (every E_0 of
// lookahead.h grows with C_n); it turns R^depth leaves into about one per distinct
// state. Ties go to the sequence enumerated first (rooms in index order).
#pragma once

#include <cstddef>
#include <optional>

#include "search/belief_state.h"
#include "search/lookahead.h"

namespace loci::search {

struct DecomposedPlannerParams {
  std::size_t depth = 3;  // >= 1
  FutureCost futureCost = FutureCost::SelfConsistent;
  bool mergeStates = true;  // false: the plain enumeration of every room sequence
  // A look-ahead of more sequences than this (an upper bound: R^depth, or with merging
  // the distinct states times R) is refused (ModelTooLarge), never a hang.
  double maxSequences = 1e8;
};

class DecomposedPlanner {
 public:
  using Params = DecomposedPlannerParams;
  explicit DecomposedPlanner(const Params& params = {});

  Lookahead lookahead(const BeliefState& state) const;
  std::optional<std::size_t> nextAction(const BeliefState& state) const { return lookahead(state).first(); }
  // The room lists the look-ahead chooses from, one per room (empty: nothing to do).
  static std::vector<std::vector<std::size_t>> roomLists(const BeliefState& state);

 private:
  Params params_;
};

}  // namespace loci::search
