#include "sim/hidden_placement.h"

#include "engine/base/error.h"

namespace loci {

std::size_t HiddenPlacement::drawCell(const CellDensity& d, SeededRandom& rng) { return rng.categorical(d.values()); }

Eigen::Vector3d HiddenPlacement::positionIn(const ChainObject& o, const SearchRegion& region, const DensityGrid& grid,
                                            std::size_t cell) {
  const auto [lo, hi] = o.positionsIn(region);
  return grid.cellCentre(cell).cwiseMax(lo).cwiseMin(hi);
}

HiddenPlacement HiddenPlacement::draw(const DerivedProblem& problem, SeededRandom& rng) {
  const search::Problem& p = problem.problem;
  std::vector<double> weights;
  for (std::size_t c = 0; c < p.numConfigurations(); ++c) weights.push_back(p.configuration(c).p);
  weights.push_back(p.absent());
  const std::size_t c = rng.categorical(weights);
  return c == p.numConfigurations() ? absent() : place(problem, c, rng);
}

HiddenPlacement HiddenPlacement::place(const DerivedProblem& problem, std::size_t c, SeededRandom& rng) {
  LOCI_REQUIRE(c < problem.configurations.size(), "HiddenPlacement: no configuration " + std::to_string(c));
  const DerivedConfiguration& dc = problem.configurations[c];
  const StepDensityBuilder& densities = problem.evaluators.at(dc.room).densities();
  const SearchRegion& region = densities.region();
  const DensityGrid& grid = densities.lattice().grid();
  HiddenPlacement h;
  h.configuration = c;
  h.room = dc.room;
  std::vector<ChainLink> links = dc.configuration.links;
  for (std::size_t l = links.size(); l-- > 0;) {
    ChainObject& landmark = links[l].landmark;
    if (landmark.located) continue;
    const std::vector<ChainLink> outer(links.begin() + static_cast<std::ptrdiff_t>(l) + 1, links.end());
    const std::size_t cell = drawCell(densities.chain(landmark, outer).cells, rng);
    Pose pose;
    pose.position = positionIn(landmark, region, grid, cell);
    pose.orientation = landmark.orientation.normalized();
    landmark.pose = pose;
    landmark.located = true;
    h.landmarks[{dc.room, landmark.id}] = pose.position;
  }
  h.targetCell = drawCell(densities.chain(dc.configuration.target, links).cells, rng);
  h.target = grid.cellCentre(h.targetCell);
  return h;
}

}  // namespace loci
