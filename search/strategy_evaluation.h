// What a planner action needs from the geometry of one strategy: each step's views and
// covered mass, its cost, and the strategy's detection probability and costs of success
// and failure. The planner's simplification (the reference's Sec. V: transitions only to
// success, or to failure at the final step) is not assumed here; the costs follow from
// the steps as below, the steps running one after another, each ending the strategy
// when it fails.
//
// Step k (k = 1 .. K, K the target's step) visits its views in tour order; g_{k,m} is
// the fraction of the step's mass the m-th view adds, q_k = sum_m g_{k,m} the chance
// the step finds its object if the configuration holds, T_k(m) the tour cost up to view
// m (search/view_tour.h), C_k = T_k(n_k) its full cost and
//     S_k = sum_m g_{k,m} T_k(m) / q_k          (C_k when q_k = 0)
// its expected cost when it finds the object. Then
//     detection     = prod_k q_k
//     cost_success  = sum_k S_k
//     cost_failure  = sum_k P_k (sum_{j<k} S_j + C_k) / (1 - detection),
//                     P_k = prod_{j<k} q_j (1 - q_k)   (sum_k C_k when detection = 1)
//     P(landmark of step k found | failure) = prod_{j<=k} q_j (1 - prod_{j>k} q_j) / (1 - detection)
// detect(configuration c): the target step's covered cells hold a fraction f(c) of c's
// density, and the landmark steps must succeed first: prod_{k<K} q_k * f(c).
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose.h"
#include "search/next_best_view.h"
#include "search/search_strategy.h"
#include "search/step_density_builder.h"
#include "search/view_tour.h"

namespace loci {

struct StepEvaluation {
  std::string object;  // what the step searches for
  StepDensity density;
  std::vector<ViewCone> views;  // in visiting order
  std::vector<double> gains;    // g_{k,m}: fraction of the step's mass, in visiting order
  double coveredMass = 0.0;     // probability mass the views cover
  double detection = 0.0;       // q_k
  NbvStop stop = NbvStop::NoGain;
  ViewTour tour;
  double cost = 0.0;         // C_k
  double successCost = 0.0;  // S_k
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  // For a landmark step: the pose later steps assume (the landmark's pose if it had
  // one, else the density's mean at its orientation).
  std::optional<Pose> assumedPose;

  void print(std::ostream& os) const;
};

struct FoundLandmark {
  std::string id;
  double probabilityGivenFailure = 0.0;
};

struct StrategyEvaluation {
  std::string strategy;
  StrategyKind kind = StrategyKind::Direct;
  std::vector<StepEvaluation> steps;  // landmark steps, then the target's
  double detection = 0.0;
  double costSuccess = 0.0;
  double costFailure = 0.0;
  std::vector<FoundLandmark> foundOnFailure;  // one per landmark step
  std::vector<std::uint8_t> targetCovered;    // every grid cell the target step's views cover

  // Fills detection, the costs and foundOnFailure from the steps (formulas above).
  void summarise();
  // prod_{k<K} q_k * (fraction of `density` on targetCovered). Throws InvalidArgument
  // when the density is on another grid.
  double detect(const CellDensity& density) const;

  void print(std::ostream& os) const;
};

}  // namespace loci
