// Where the target of a simulated search episode really is (sim/search_episode.h): a
// configuration of a derived search problem (search/derived_problem.h), or absent, and
// the positions its objects take, drawn from the geometric side's own densities.
//
// draw(): the configuration with its prior probability p (absent with P(absent)). Then
// place(): for its chain, outermost first, each unlocated landmark's reference point is
// the centre of a cell drawn from the density of its step with the landmarks outside it
// placed already (StepDensityBuilder::chain), clamped into its allowed positions, and it
// counts as located there for the rest; last, the target's cell from the target's
// density given the placed chain. The lattice of the derived problems is the grid, so
// cell centres are the points the relation densities are evaluated at.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "engine/base/seeded_random.h"
#include "search/derived_problem.h"

namespace loci {

struct HiddenPlacement {
  std::optional<std::size_t> configuration;  // none: the target is not in the environment
  std::size_t room = 0;
  std::size_t targetCell = 0;  // in the room's grid
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  // (room, landmark id) -> reference point, for the chain's unlocated landmarks; an
  // episode adds the landmarks it searches that are not in the chain.
  std::map<std::pair<std::size_t, std::string>, Eigen::Vector3d> landmarks;

  // A configuration drawn from the prior, then placed.
  static HiddenPlacement draw(const DerivedProblem& problem, SeededRandom& rng);
  // Configuration `c` placed. Throws InvalidArgument for an index out of range.
  static HiddenPlacement place(const DerivedProblem& problem, std::size_t c, SeededRandom& rng);
  static HiddenPlacement absent() { return {}; }

  // A cell drawn with probability p(cell) / mass.
  static std::size_t drawCell(const CellDensity& d, SeededRandom& rng);
  // The centre of a cell clamped into the object's allowed positions in the region.
  static Eigen::Vector3d positionIn(const ChainObject& o, const SearchRegion& region, const DensityGrid& grid,
                                    std::size_t cell);
};

}  // namespace loci
