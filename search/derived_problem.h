// An explicit object-search problem derived from the conceptual map
// (search/problem_derivation.h), with the geometry behind its numbers: per room its
// box and the evaluator of its strategies, per configuration its chain, per action its
// strategy and evaluation. Index i of configurations and actions is index i of the
// problem's. What a simulated episode (sim/search_episode.h) runs against.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "search/map_rooms.h"
#include "search/problem.h"
#include "search/search_strategy.h"
#include "search/strategy_evaluation.h"
#include "search/strategy_evaluator.h"

namespace loci {

struct DerivedRoom {
  explicit DerivedRoom(SearchRoom r) : room(std::move(r)) {}

  SearchRoom room;
  double targetPresence = 0.0;   // q_r: P(at least one object of the target class)
  std::vector<std::string> landmarks;  // ids of its landmarks
  bool perceived = false;        // its landmarks come from a perceived scene
};

struct DerivedConfiguration {
  SearchConfiguration configuration;
  std::size_t room = 0;
  double weight = 0.0;  // P(chain | target in the room)
};

struct DerivedAction {
  SearchStrategy strategy;
  StrategyEvaluation evaluation;  // from the room's entry, mass 1
  std::size_t room = 0;
  double explorationCost = 0.0;   // added to both costs until the room was explored (placeholders)
};

struct DerivedProblem {
  search::Problem problem;
  std::string targetClass;
  std::vector<std::string> categories;         // the knowledge's, for the rooms' beliefs
  std::vector<DerivedRoom> rooms;              // the problem's rooms, in order
  std::vector<StrategyEvaluator> evaluators;   // one per room
  std::vector<DerivedConfiguration> configurations;
  std::vector<DerivedAction> actions;
  std::vector<std::string> notes;              // what was left out, and why

  // Rooms (MAP category, q_r, P(room), landmarks), then the notes.
  void print(std::ostream& os) const;
};

}  // namespace loci
