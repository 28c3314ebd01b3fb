#include "search/simulation.h"

#include <cmath>
#include <ctime>

#include "engine/base/error.h"
#include "search/random_problem.h"

namespace loci::search {

const SimulationRow* SimulationResult::find(Policy policy, std::size_t depth) const {
  for (const SimulationRow& r : rows)
    if (r.policy == policy && r.depth == depth) return &r;
  return nullptr;
}

SimulationResult Simulation::run(const Params& params) {
  LOCI_REQUIRE(params.distributions >= 1, "simulation: at least one distribution");
  LOCI_REQUIRE(params.maxDepth >= 1, "simulation: the depth must be at least 1");
  const RandomProblem env({params.rooms, params.seed, params.stopThreshold});
  SimulationResult out;
  out.rooms = params.rooms;
  out.distributions = params.distributions;
  out.actions = env.environment().actions.size();
  out.configurations = env.environment().configurations.size();
  std::vector<double> ms, cpu, actions;
  for (Policy p : params.policies)
    for (std::size_t d = 1; d <= params.maxDepth; ++d)
      if (p != Policy::Exhaustive || d <= params.exhaustiveMaxDepth) {
        out.rows.push_back({p, d, 0, 0, 0, 0, 0, {}});
        ms.push_back(0);
        cpu.push_back(0);
        actions.push_back(0);
      }
  const std::size_t total = params.distributions * out.rows.size();
  std::size_t done = 0;
  for (std::size_t k = 0; k < params.distributions; ++k) {
    const Problem problem = env.draw(k);
    for (std::size_t i = 0; i < out.rows.size(); ++i) {
      SimulationRow& row = out.rows[i];
      const std::clock_t start = std::clock();
      const Plan plan = Planner({row.policy, row.depth}).plan(problem);
      cpu[i] += 1e3 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
      row.costs.push_back(plan.cost.expectedCost);
      ms[i] += plan.milliseconds;
      actions[i] += static_cast<double>(plan.sequence.size());
      if (params.progress) params.progress(++done, total);
    }
  }
  const double n = static_cast<double>(params.distributions);
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    SimulationRow& row = out.rows[i];
    for (double c : row.costs) row.mean += c / n;
    double ss = 0;
    for (double c : row.costs) ss += (c - row.mean) * (c - row.mean);
    row.stddev = row.costs.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    row.msPerAction = actions[i] > 0 ? ms[i] / actions[i] : 0.0;
    row.cpuMsPerAction = actions[i] > 0 ? cpu[i] / actions[i] : 0.0;
    row.meanActions = actions[i] / n;
  }
  return out;
}

}  // namespace loci::search
