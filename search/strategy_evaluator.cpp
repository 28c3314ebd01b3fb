#include "search/strategy_evaluator.h"

#include <cmath>

#include "engine/base/error.h"
#include "search/view_coverage.h"

namespace loci {

StrategyEvaluator::StrategyEvaluator(SearchRegion region, DensityGrid grid, std::vector<ViewCone> candidates,
                                     Params params)
    : densities_(std::move(region), std::move(grid), params.density),
      candidates_(std::move(candidates)),
      nextBestView_(params.nextBestView),
      tour_(params.tour) {
  for (const auto& c : candidates_) c.check();
}

StepEvaluation StrategyEvaluator::evaluateStep(const std::string& object, StepDensity density,
                                               const Eigen::Vector2d& start) const {
  StepEvaluation s;
  s.object = object;
  s.start = start;
  const ViewCoverage coverage(density.cells, candidates_);
  const NbvResult picked = nextBestView_.run(coverage);
  s.stop = picked.stop;
  std::vector<ViewCone> chosen;
  for (std::size_t v : picked.views) chosen.push_back(candidates_[v]);
  s.tour = ViewTour::plan(start, chosen, tour_);
  // Gains in visiting order (the union is the pick's; its split among views is not).
  std::vector<std::uint8_t> mask(density.cells.size(), 0);
  const double mass = density.cells.mass();
  double weighted = 0.0;
  for (std::size_t m = 0; m < s.tour.order().size(); ++m) {
    const std::size_t v = s.tour.order()[m];
    s.views.push_back(chosen[v]);
    const double g = coverage.cover(picked.views[v], mask);
    s.coveredMass += g;
    s.gains.push_back(mass > 0 ? g / mass : 0.0);
    weighted += s.gains.back() * s.tour.prefixCosts()[m];
  }
  s.detection = mass > 0 ? s.coveredMass / mass : 0.0;
  s.cost = s.tour.cost();
  s.successCost = s.detection > 0 ? weighted / s.detection : s.cost;
  s.density = std::move(density);
  return s;
}

StrategyEvaluation StrategyEvaluator::evaluate(const SearchStrategy& strategy, const Eigen::Vector2d& start,
                                               double mass) const {
  strategy.check();
  LOCI_REQUIRE(std::isfinite(mass) && mass > 0, "StrategyEvaluator::evaluate: the mass must be > 0");
  StrategyEvaluation e;
  e.strategy = strategy.id;
  e.kind = strategy.kind();
  std::vector<ChainLink> links = strategy.configuration.links;
  Eigen::Vector2d at = start;
  for (std::size_t l : strategy.searchFirst) {
    ChainObject& landmark = links[l].landmark;
    const std::vector<ChainLink> outer(links.begin() + static_cast<std::ptrdiff_t>(l) + 1, links.end());
    StepDensity d = densities_.chain(landmark, outer, mass);
    Pose assumed;
    assumed.orientation = landmark.orientation.normalized();
    assumed.position = d.mean;
    if (landmark.pose) assumed = *landmark.pose;
    e.steps.push_back(evaluateStep(landmark.id, std::move(d), at));
    e.steps.back().assumedPose = assumed;
    at = e.steps.back().tour.end();
    landmark.pose = assumed;
    landmark.located = true;
  }
  const ChainObject& target = strategy.configuration.target;
  e.steps.push_back(evaluateStep(target.id, densities_.chain(target, links, mass), at));
  e.targetCovered = ViewCoverage::coveredMask(e.steps.back().views, densities_.lattice().grid());
  e.summarise();
  return e;
}

double StrategyEvaluator::detect(const StrategyEvaluation& evaluation, const SearchConfiguration& configuration) const {
  configuration.check();
  return evaluation.detect(densities_.chain(configuration.target, configuration.links).cells);
}

}  // namespace loci
