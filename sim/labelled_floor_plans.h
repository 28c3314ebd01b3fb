// Labelled floor plans to learn the conceptual map's models from
// (models/object_properties.loci, which includes models/room_topology.loci): one floor
// plan (the demo's, examples/map/floorplan.json) relabelled once per record,
//   - the room categories drawn from the room-topology model under the knowledge's
//     connectivity phi (a pairwise model over the rooms joined by doors; Gibbs through
//     learn::ModelSampler);
//   - each room's property values, on one place of the room (its first non-door place,
//     the only place the instances list: the model gives every place its own property
//     variables), and object counts drawn by the exploration
//     simulator's ground truth (sim/exploration_simulator.h: p(value | category) and
//     n ~ Poisson(lambda(category)); a count above the model's Count domain is
//     recorded as its last state, which holds the tail P(n >= N)).
// Areas are named by room id, adjacent(a, b) lists each pair of rooms joined by an
// edge or through a door place once (FloorPlan::roomLinks), and the object classes
// are the knowledge's. Records name ground variables as `loci ground` does:
// category(R1), shape(place3), count(book,R1).
#pragma once

#include <cstddef>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "dsl/ground/instances.h"
#include "kb/default/default_knowledge.h"
#include "learn/learning_data.h"
#include "learn/model_sampler.h"
#include "sim/floor_plan.h"
#include "sim/sensor_model.h"

namespace loci {

struct LabelledFloorPlansParams {
  std::uint64_t seed = 1;
  std::size_t plans = 1000;
  bool properties = true;             // also the property values and object counts
  learn::ModelSamplerParams sampler;  // Gibbs burn-in and thinning (its seed is derived from `seed`)
};

class LabelledFloorPlans {
 public:
  // The instances of a plan's rooms (see above); with topologyOnly, only the areas and
  // their adjacency (models/room_topology.loci has no places or object classes).
  static dsl::Instances instances(const FloorPlan& plan, const DefaultKnowledge& k);
  static nlohmann::json instancesJson(const FloorPlan& plan, const DefaultKnowledge& k, bool topologyOnly = false);
  // `plans` records, each with the categories (and, with p.properties, the property
  // values and counts) of every room.
  static learn::LearningData generate(const FloorPlan& plan, const DefaultKnowledge& k, const SensorModel& sensors,
                                      const LabelledFloorPlansParams& p = {});
};

}  // namespace loci
