// The belief state of object search: a probability over the configurations plus
// "absent", the actions executed so far and the robot's place. A failed action updates
// it by Bayes' rule (eq. 2):
//   p = sum_c b(c) detect(a, c),   b(c) <- b(c) (1 - detect(a, c)) / (1 - p),
// marks the action executed (each runs at most once) and moves the robot to its room.
// The search stops when every room's probability sum_{c in room} b(c) is below the
// problem's stop_threshold, or when no action is left (none unexecuted with p > 0).
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "search/problem.h"
#include "search/projection.h"

namespace loci::search {

// Why a search (or a projected sequence) ended.
enum class StopReason {
  None,            // it has not: some room is at or above the threshold and an action is left
  BelowThreshold,  // every room's probability is below stop_threshold
  NoActionLeft,    // no unexecuted action can find the target (p > 0)
  CertainSuccess,  // the last action finds the target with probability 1: no failure to plan for
};
// "none", "below_threshold", "no_action_left", "certain_success".
std::string toString(StopReason r);

class BeliefState {
 public:
  // The prior, nothing executed, the robot at the start. The problem must outlive it.
  explicit BeliefState(const Problem& problem);
  // A given belief: one probability per configuration, then absent (sum 1 within 1e-9),
  // the executed actions and the robot's place. Throws InvalidArgument when inconsistent.
  BeliefState(const Problem& problem, const std::vector<double>& belief, const std::vector<std::size_t>& executed,
              std::size_t place);

  const Problem& problem() const { return projection_.problem(); }
  double probability(std::size_t configuration) const { return projection_.mass(configuration); }
  double absent() const { return projection_.absentMass(); }
  double roomProbability(std::size_t room) const { return projection_.roomMass(room); }
  std::size_t place() const { return projection_.place(); }
  bool executed(std::size_t action) const { return projection_.executed(action); }
  const std::vector<std::size_t>& history() const { return history_; }  // executed, in order

  double successProbability(std::size_t action) const { return projection_.successMass(action); }
  ActionCosts costs(std::size_t action) const { return projection_.costs(action); }  // with travel
  bool available(std::size_t action) const { return projection_.available(action); }
  StopReason stopReason() const;

  // Bayes' rule after the action failed. Throws InvalidArgument for an executed action
  // and InconsistentEvidence when the action cannot fail (p = 1).
  void fail(std::size_t action);

  // Normalised (Q = 1, C = 0): the start of every planner's projection.
  const Projection& projection() const { return projection_; }

  void print(std::ostream& os) const;
  bool equals(const BeliefState& other, double tol = 1e-9) const;

 private:
  Projection projection_;
  std::vector<std::size_t> history_;
};

}  // namespace loci::search
