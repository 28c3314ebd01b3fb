// The map demo's inputs (examples/map: the default knowledge, the floor plan and the
// sensor model), loaded once per test program, for the tests that simulate or learn
// from the demo building.
#pragma once

#include <string>

#include "kb/default/knowledge_base.h"
#include "sim/floor_plan.h"
#include "sim/sensor_model.h"

namespace loci::testing {

struct MapDemoInputs {
  KnowledgeBase kb = KnowledgeBase::load({KnowledgeBase::defaultFile()});
  FloorPlan plan = FloorPlan::fromFile(dir() + "/floorplan.json", &kb.knowledge());
  SensorModel sensors = SensorModel::fromFile(dir() + "/sensors.json", &kb.knowledge());
  static std::string dir() { return std::string(LOCI_SOURCE_DIR) + "/examples/map"; }
};

inline const MapDemoInputs& mapDemo() {
  static const MapDemoInputs d;
  return d;
}

}  // namespace loci::testing
