#include "sim/labelled_floor_plans.h"

#include "dsl/ground/grounder.h"
#include "engine/base/error.h"
#include "map/conceptual_map_graph.h"
#include "map/conceptual_map_grounding.h"
#include "sim/exploration_simulator.h"

namespace loci {

namespace {

// The place that carries a room's property values: its first non-door place.
PlaceId recordedPlace(const FloorPlan& plan, std::size_t room) {
  const std::vector<PlaceId> places = plan.placesOf(room);
  LOCI_REQUIRE(!places.empty(), "labelled floor plans: room '" + plan.rooms()[room].id + "' has no place");
  return places.front();
}

}  // namespace

nlohmann::json LabelledFloorPlans::instancesJson(const FloorPlan& plan, const DefaultKnowledge& k, bool topologyOnly) {
  nlohmann::json areas = nlohmann::json::array(), adjacent = nlohmann::json::array();
  for (const PlanRoom& r : plan.rooms()) areas.push_back(r.id);
  for (const auto& [a, b] : plan.roomLinks()) adjacent.push_back({plan.rooms()[a].id, plan.rooms()[b].id});
  nlohmann::json out = {{"instances", {{"Area", areas}}}, {"relations", {{"adjacent", adjacent}}}};
  if (topologyOnly) return out;
  nlohmann::json places = nlohmann::json::array(), inArea = nlohmann::json::array(), classes = nlohmann::json::array();
  for (std::size_t r = 0; r < plan.rooms().size(); ++r) {
    const std::string place = ConceptualMapGraph::placeName(recordedPlace(plan, r));
    places.push_back(place);
    inArea.push_back({place, plan.rooms()[r].id});
  }
  for (const ObjectClassModel& o : k.objectClasses()) classes.push_back(o.name());
  out["instances"]["Place"] = places;
  out["instances"]["ObjectClass"] = classes;
  out["relations"]["in_area"] = inArea;
  return out;
}

dsl::Instances LabelledFloorPlans::instances(const FloorPlan& plan, const DefaultKnowledge& k) {
  return dsl::Instances::fromJson(instancesJson(plan, k));
}

learn::LearningData LabelledFloorPlans::generate(const FloorPlan& plan, const DefaultKnowledge& k, const SensorModel& sensors,
                                                 const LabelledFloorPlansParams& p) {
  const dsl::Model model = ConceptualMapGrounding::loadModel(k);
  const dsl::ParameterSet params = ConceptualMapGrounding::parameters(k);
  const dsl::GroundModel g = dsl::Grounder().ground(model, instances(plan, k), &params);
  const std::size_t maxCount = static_cast<std::size_t>(model.domains.at("Count").hi);
  learn::ModelSamplerParams sp = p.sampler;
  sp.seed = p.seed;
  learn::ModelSampler sampler(g, sp);
  const auto& rooms = plan.rooms();
  std::vector<VarId> categoryVar;
  for (const PlanRoom& r : rooms) categoryVar.push_back(g.graph.id("category(" + r.id + ")"));
  learn::LearningData data;
  for (std::size_t i = 0; i < p.plans; ++i) {
    const std::vector<std::size_t> x = sampler.draw();
    learn::DataRecord rec;
    std::vector<std::string> categories;
    for (std::size_t r = 0; r < rooms.size(); ++r) {
      categories.push_back(k.categories()[x[categoryVar[r]]]);
      rec.assignment["category(" + rooms[r].id + ")"] = categories.back();
    }
    if (p.properties) {
      const FloorPlan labelled = plan.relabelled(categories);
      ExplorationSimulatorParams simp;
      simp.seed = p.seed * 1000003ull + i;
      const ExplorationSimulator sim(labelled, k, sensors, simp);
      for (std::size_t r = 0; r < rooms.size(); ++r) {
        const RoomTruth& t = sim.truth()[r];
        LOCI_REQUIRE(t.room == rooms[r].id, "labelled floor plans: the simulator's rooms are out of order");
        const PlaceId place = recordedPlace(plan, r);
        for (const auto& [prop, value] : t.values)
          rec.assignment[ConceptualMapGraph::propertyName(prop, place)] = k.findProperty(prop)->values()[value];
        for (std::size_t c = 0; c < t.objectCount.size(); ++c)
          rec.assignment["count(" + k.objectClasses()[c].name() + "," + t.room + ")"] =
              std::to_string(std::min(t.objectCount[c], maxCount));
      }
    }
    data.add(std::move(rec));
  }
  return data;
}

}  // namespace loci
