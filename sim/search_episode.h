// One simulated object-search episode (docs/object-search.md, "Episodes"): the robot
// plans on a derived problem (search/derived_problem.h), executes the chosen action by
// running the views of its steps against a hidden placement (sim/hidden_placement.h),
// and after a failure updates its belief by the planner's Bayes rule (eq. 2) and plans
// again, until it finds the target or the planner stops.
//
// Executing an action (a strategy: landmark steps, then the target's). Each step's views
// are those of the strategy evaluated from the room's entry (the first step) or from
// where the previous step found its object, with the landmarks found so far located
// where they really are, so a found table is searched where it stands. The step's
// views are taken in tour order; a view finds the step's object when it covers the cell
// of the object's reference point (its centre in the view cone) and a draw with
// probability `detection` succeeds. A step that finds its object ends there; a step that
// runs out of views fails the action. A landmark searched but not in the hidden chain
// (the book lies elsewhere, yet the room has a table) is placed on first search from
// that step's own density, and stays there for the episode.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/base/seeded_random.h"
#include "search/belief_state.h"
#include "search/derived_problem.h"
#include "search/planner.h"
#include "sim/hidden_placement.h"

namespace loci {

struct SearchEpisodeParams {
  search::PlannerParams planner;
  double detection = 1.0;  // P(a view covering the object's cell detects it), in [0, 1]
  std::uint64_t seed = 1;  // the detection draws and the landmarks placed on first search
};

struct EpisodeView {
  std::string object;     // what its step searched for
  ViewCone view;
  bool covers = false;    // the view covers the object's cell
  bool found = false;
  double coveredFraction = 0.0;  // of the step's density, by its views so far
};

struct EpisodeAction {
  std::size_t action = 0;
  double successProbability = 0.0;  // the planner's p = sum_c b(c) detect(a, c) before it
  std::vector<EpisodeView> views;
  std::vector<std::string> landmarksFound;
  bool success = false;
  std::vector<double> roomBelief;  // after it (unchanged when it succeeded): per room, then absent

  // {"action", "room", "success_probability", "views": [{"object", "position", "pan",
  // "tilt", "covers", "found", "covered"}], "landmarks_found", "success", "belief"}.
  nlohmann::ordered_json toJson(const DerivedProblem& problem) const;
  void print(std::ostream& os, const DerivedProblem& problem) const;
};

struct EpisodeResult {
  HiddenPlacement placement;
  std::vector<EpisodeAction> actions;
  bool success = false;
  std::size_t views = 0;
  search::StopReason stop = search::StopReason::None;  // why it ended without the target

  // {"placement": {"configuration", "room", "target"}, "actions", "success", "views",
  // "stop"}.
  nlohmann::ordered_json toJson(const DerivedProblem& problem) const;
  void print(std::ostream& os, const DerivedProblem& problem) const;
};

class SearchEpisode {
 public:
  using Params = SearchEpisodeParams;

  // The problem must outlive the episode. Throws InvalidArgument for a detection
  // outside [0, 1].
  SearchEpisode(const DerivedProblem& problem, HiddenPlacement placement, Params params = {});

  const search::BeliefState& state() const { return state_; }
  const HiddenPlacement& placement() const { return placement_; }
  bool found() const { return found_; }
  std::size_t views() const { return views_; }

  // Runs the action against the placement and, when it fails, applies Bayes' rule.
  // Throws InvalidArgument for an executed action or once the target was found.
  EpisodeAction execute(std::size_t action);
  // The planner's loop: next action, execute, until found or stopped.
  EpisodeResult run();

 private:
  // Where a searched landmark of room r really is: the placement's, else drawn now
  // from the step's density (and kept).
  Eigen::Vector3d landmarkPosition(std::size_t room, const StepEvaluation& step, const ChainObject& searched);
  std::vector<double> roomBelief() const;

  const DerivedProblem& problem_;
  HiddenPlacement placement_;
  Params params_;
  SeededRandom rng_;
  search::BeliefState state_;
  search::Planner planner_;
  bool found_ = false;
  std::size_t views_ = 0;
  std::vector<EpisodeAction> log_;
};

}  // namespace loci
