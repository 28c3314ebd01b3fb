// The forward projection of the search MDP under repeated failure (eqs. 2, 5, 6), kept
// unnormalised so that planners push and pop actions without a division:
//   pi_a    = sum_c u(c) detect(a, c)                      (= Q_{n-1} p_n)
//   u(c)   <- u(c) (1 - detect(a, c))                      (the numerator of eq. 2)
//   C_n     = C_{n-1} + pi_a c_s(a) + (Q_{n-1} - pi_a) c_f(a)   (eq. 6)
//   Q_n     = Q_{n-1} - pi_a                               (eq. 5)
// where Q = sum_c u(c) + u(absent) is the probability that every pushed action failed
// (relative to the state the projection started from) and c_s, c_f include the travel
// from the robot's place to the action's room; after an action the robot is in its room.
// An action's own costs drop to those of an after_failed entry once that action was
// executed (the smallest of the base and every applicable entry, per cost).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "search/problem.h"

namespace loci::search {

struct ActionCosts {
  double success = 0;
  double failure = 0;
};

class Projection {
 public:
  // `belief`: one mass per configuration; `executed`: one flag per action.
  Projection(const Problem& problem, std::span<const double> belief, double absent, std::vector<char> executed,
             std::size_t place);

  const Problem& problem() const { return *problem_; }
  double mass(std::size_t configuration) const { return u_[configuration]; }
  double absentMass() const { return absent_; }
  double roomMass(std::size_t room) const { return room_[room]; }
  double failure() const { return q_; }  // Q
  double cost() const { return c_; }     // C
  std::size_t place() const { return place_; }
  std::size_t depth() const { return undo_.size(); }
  bool executed(std::size_t action) const { return done_[action] != 0; }

  double successMass(std::size_t action) const;  // pi_a
  bool available(std::size_t action) const { return !executed(action) && successMass(action) > 0; }
  bool anyAvailable() const;
  ActionCosts localCosts(std::size_t action) const;  // after the reductions, before travel
  ActionCosts costs(std::size_t action) const;       // with the travel from place()
  // Every room's probability (mass / Q) is below the threshold (or nothing is left).
  bool belowThreshold() const;

  // What push(action) would give, without pushing: pi_a, C and Q after it, and whether
  // every room would then be below the threshold.
  struct Step {
    double pi = 0, cost = 0, failure = 0;
    bool belowThreshold = false;
  };
  Step peek(std::size_t action) const;
  // The same for an action of `room` whose pi_a and costs (with travel) are known.
  Step peek(std::size_t room, double pi, ActionCosts costs) const;

  void push(std::size_t action);
  void pop();
  // Divides the masses by their sum and restarts Q = 1, C = 0 with an empty history.
  void normalize();

 private:
  Step advance(double pi, ActionCosts costs) const;  // peek without the threshold
  // Every room's mass (room `lowered` less `minus`) below threshold * q.
  bool below(double q, std::size_t lowered, double minus) const;

  struct Undo {
    std::size_t action, place, saved;
    double c, q, room;
  };
  const Problem* problem_;
  std::vector<double> u_;
  double absent_;
  std::vector<double> room_;
  std::vector<char> done_;
  std::size_t place_;
  double c_ = 0, q_ = 1;
  std::vector<Undo> undo_;
  std::vector<double> saved_;  // the masses a push overwrote
};

}  // namespace loci::search
