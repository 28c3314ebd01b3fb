// The robot's conceptual map of a floor plan for simulated search episodes: the
// exploration simulator's scripted walk (sim/exploration_simulator.h), all of it or its
// first steps (leaving the rest unexplored, with frontiers where the walk stopped at a
// door), applied step by step to a fresh map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "map/conceptual_map.h"
#include "sim/floor_plan.h"
#include "sim/sensor_model.h"

namespace loci {

struct ExploredMapParams {
  std::uint64_t seed = 1;  // the simulator's
  std::size_t steps = 0;   // steps of the walk; 0: all of it
};

// The knowledge must outlive the map. Throws InvalidArgument when steps exceeds the walk.
std::unique_ptr<ConceptualMap> exploreFloorPlan(const FloorPlan& plan, const DefaultKnowledge& knowledge,
                                                const SensorModel& sensors, const ExploredMapParams& params = {});

}  // namespace loci
