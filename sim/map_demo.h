// The exploration demo: the shipped floor plan (examples/map/floorplan.json, 16 rooms),
// explored along its scripted walk by the seeded simulator (sim/exploration_simulator.h)
// with the shipped sensors (examples/map/sensors.json), under the default knowledge
// plus the site layer examples/map/site-example.yaml (two computers expected in a
// double office, as in the reference). After every step (all updates of one visited
// place, as one batch) the conceptual map updates incrementally; the demo records each
// step's latency and every area's category belief, for the report and the Fig. 5 style
// plot. Outputs (writeOutputs): beliefs.png, areas.dot and, when Graphviz is installed,
// areas.png.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sim/exploration_simulator.h"
#include "sim/floor_plan.h"
#include "kb/default/knowledge_base.h"
#include "sim/sensor_model.h"
#include "map/conceptual_map.h"
#include "map/map_report.h"

namespace loci {

struct MapDemoParams {
  std::uint64_t seed = 1;
  ConceptualMapParams map;
  // Called after each step with (steps done, steps in all): progress for long runs.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct MapDemoResult {
  MapReport report;
  // Per area (by id): the step indices at which it existed, and its belief then.
  std::map<AreaId, std::vector<double>> steps;
  std::map<AreaId, std::vector<std::vector<double>>> beliefs;
  std::vector<std::pair<AreaId, AreaId>> links;
  std::map<AreaId, std::pair<double, double>> positions;  // mean place position
  std::size_t numSteps = 0;
};

class MapDemo {
 public:
  // The shipped inputs (engine/base/data_files.h).
  static KnowledgeBase knowledgeBase();
  static FloorPlan floorPlan(const DefaultKnowledge& k);
  static SensorModel sensors(const DefaultKnowledge& k);

  static MapDemoResult run(const DefaultKnowledge& k, const FloorPlan& plan, const SensorModel& sensors,
                           const MapDemoParams& p = {});
  // Writes beliefs.png, areas.dot and (Graphviz permitting) areas.png into `dir`
  // (created when missing). Returns the files written.
  static std::vector<std::string> writeOutputs(const MapDemoResult& r, const std::string& dir);
};

}  // namespace loci
