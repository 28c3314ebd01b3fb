#include "sim/explored_map.h"

#include "engine/base/error.h"
#include "sim/exploration_simulator.h"

namespace loci {

std::unique_ptr<ConceptualMap> exploreFloorPlan(const FloorPlan& plan, const DefaultKnowledge& knowledge,
                                                const SensorModel& sensors, const ExploredMapParams& params) {
  ExplorationSimulatorParams sp;
  sp.seed = params.seed;
  const std::vector<SimulationStep> steps = ExplorationSimulator(plan, knowledge, sensors, sp).run();
  LOCI_REQUIRE(params.steps <= steps.size(), "exploreFloorPlan: the walk has only " + std::to_string(steps.size()) +
                                                 " steps, not " + std::to_string(params.steps));
  const std::size_t n = params.steps == 0 ? steps.size() : params.steps;
  auto map = std::make_unique<ConceptualMap>(knowledge);
  for (std::size_t i = 0; i < n; ++i) map->applyAll(steps[i].updates);
  return map;
}

}  // namespace loci
