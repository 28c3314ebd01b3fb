// Evaluates search strategies in one room: builds each step's density
// (search/step_density_builder.h), picks its views greedily from a fixed candidate set
// (search/next_best_view.h), plans their tour (search/view_tour.h) and summarises the
// strategy (search/strategy_evaluation.h).
//
// Steps run in the strategy's order from `start` (the robot's floor position in the
// room); each later step starts where the previous tour ends. Every step density has
// the mass given to evaluate() (the configuration's probability; 1 by default), so
// covered masses are probabilities and detections fractions of it. A landmark found by
// a step is treated as located by the later steps, at its pose when the configuration
// gives one (a planning hypothesis, e.g. a perceived or mapped pose) and otherwise at
// the mean of the density it was searched with, at its own orientation.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "search/next_best_view.h"
#include "search/search_region.h"
#include "search/search_strategy.h"
#include "search/step_density_builder.h"
#include "search/strategy_evaluation.h"
#include "search/view_cone.h"
#include "search/view_tour.h"

namespace loci {

struct StrategyEvaluatorParams {
  StepDensityParams density;
  NextBestViewParams nextBestView;
  ViewTourParams tour;
};

class StrategyEvaluator {
 public:
  using Params = StrategyEvaluatorParams;

  // Throws InvalidArgument when the grid is not the region's or a candidate is bad.
  StrategyEvaluator(SearchRegion region, DensityGrid grid, std::vector<ViewCone> candidates, Params params = {});

  const StepDensityBuilder& densities() const { return densities_; }
  const std::vector<ViewCone>& candidates() const { return candidates_; }

  // Throws InvalidArgument for a bad strategy or mass <= 0, ZeroMass when a step's
  // density is empty.
  StrategyEvaluation evaluate(const SearchStrategy& strategy, const Eigen::Vector2d& start, double mass = 1.0) const;
  // One step: its views, tour, gains and costs.
  StepEvaluation evaluateStep(const std::string& object, StepDensity density, const Eigen::Vector2d& start) const;
  // detect(configuration) of an evaluated strategy, with the configuration's direct
  // density (its landmarks as the configuration says: located or marginalised).
  double detect(const StrategyEvaluation& evaluation, const SearchConfiguration& configuration) const;

 private:
  StepDensityBuilder densities_;
  std::vector<ViewCone> candidates_;
  NextBestView nextBestView_;
  ViewTourParams tour_;
};

}  // namespace loci
