// The simulation of sec. VI-A: random priors on one random environment
// (random_problem.h); for each prior, every policy at every depth plans the whole
// sequence under repeated failure and is scored by its expected cost by eq. (6)
// (E = 0 at the stop). Rows give, per policy and depth, the mean and standard deviation
// of the expected cost over the priors and the planning time per action (wall clock,
// and CPU time, which a machine shared with other jobs does not inflate).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "search/planner.h"

namespace loci::search {

struct SimulationParams {
  std::size_t rooms = 4;
  std::size_t distributions = 100;
  std::size_t maxDepth = 5;  // depths 1..maxDepth
  std::uint64_t seed = 1;
  // Exhaustive search grows as A^depth: deeper exhaustive rows are left out.
  std::size_t exhaustiveMaxDepth = 3;
  std::vector<Policy> policies = {Policy::Eq7, Policy::Eq8, Policy::Eq9, Policy::Exhaustive};
  double stopThreshold = 0.05;
  // Called after each (prior, policy, depth) plan with the plans done and the total.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct SimulationRow {
  Policy policy = Policy::Eq8;
  std::size_t depth = 1;
  double mean = 0, stddev = 0;  // of the expected cost over the priors (stddev: n - 1)
  double msPerAction = 0;       // planning time over all priors / actions over all priors
  double cpuMsPerAction = 0;    // the same in process CPU time (robust on a loaded machine)
  double meanActions = 0;       // actions per plan
  std::vector<double> costs;    // per prior, for paired comparisons
};

struct SimulationResult {
  std::size_t rooms = 0, distributions = 0, actions = 0, configurations = 0;
  std::vector<SimulationRow> rows;  // policies in the given order, depths ascending
  const SimulationRow* find(Policy policy, std::size_t depth) const;
};

class Simulation {
 public:
  using Params = SimulationParams;
  static SimulationResult run(const Params& params);
};

}  // namespace loci::search
