// The small simulation runs the simulator tests share: 2 or 3 objects and few trials,
// for the structure of a run (seeding, threads, files), not its statistics.
#pragma once

#include <cstddef>

#include "physics/relation_simulator.h"

namespace loci::testing {

inline RelationSimulatorParams smallRun(std::size_t scenes, std::size_t threads = 1) {
  RelationSimulatorParams p;
  p.seed = 42;
  p.scenes = scenes;
  p.threads = threads;
  p.scene.minObjects = 2;
  p.scene.maxObjects = 3;
  p.location.trials = 2;
  p.protection.trials = 3;
  p.constraint.trials = 2;
  return p;
}

}  // namespace loci::testing
