// `loci plans --records N [--seed S] [--kb FILE]... [--floorplan FILE] [--sensors FILE]
// [--categories-only] --data DATA.json --instances INSTANCES.json`: labelled floor plans
// to learn the conceptual map's models from (sim/labelled_floor_plans.h): the plan's
// rooms relabelled once per record under the knowledge (categories by phi_rc, property
// values and object counts by the simulator's ground truth), written as `loci learn`
// reads them; learn with models/object_properties.loci, or with --categories-only
// models/room_topology.loci (docs/learning.md, "Uses").
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "engine/base/error.h"
#include "kb/default/knowledge_base.h"
#include "sim/labelled_floor_plans.h"
#include "sim/map_demo.h"

namespace loci::cli {
namespace {

struct PlansCommand {
  std::vector<std::string> kb;
  std::string floorplan, sensors, data, instances;
  std::size_t records = 1000;
  std::uint64_t seed = 1;
  bool categoriesOnly = false;

  static void write(const std::string& path, const nlohmann::json& j, const char* option) {
    std::ofstream f(path);
    if (!f) throw InvalidArgument(std::string(option) + ": cannot write '" + path + "'");
    f << j.dump(1) << "\n";
  }

  void run() const {
    const KnowledgeBase base = KnowledgeBase::load(kb.empty() ? std::vector<std::string>{KnowledgeBase::defaultFile()} : kb);
    const DefaultKnowledge& k = base.knowledge();
    const FloorPlan plan = floorplan.empty() ? MapDemo::floorPlan(k) : FloorPlan::fromFile(floorplan, &k);
    const SensorModel sensorModel = sensors.empty() ? MapDemo::sensors(k) : SensorModel::fromFile(sensors, &k);
    LabelledFloorPlansParams p;
    p.seed = seed;
    p.plans = records;
    p.properties = !categoriesOnly;
    write(data, LabelledFloorPlans::generate(plan, k, sensorModel, p).toJson(), "--data");
    write(instances, LabelledFloorPlans::instancesJson(plan, k, categoriesOnly), "--instances");
    std::cout << "wrote " << records << " labelled plans of " << plan.rooms().size() << " rooms to " << data
              << " and their instances to " << instances << "\n";
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<PlansCommand>();
  auto* cmd = app.add_subcommand("plans", "Labelled floor plans to learn the conceptual map's models from (docs/learning.md)");
  cmd->add_option("--records", state->records, "Labelled plans to draw")->capture_default_str();
  cmd->add_option("--seed", state->seed, "Random seed")->capture_default_str();
  cmd->add_option("--kb", state->kb, "Knowledge files generating the labels (default: the shipped knowledge)")
      ->check(kReadableFile);
  cmd->add_option("--floorplan", state->floorplan, "Floor plan JSON (default: the demo's)")->check(kReadableFile);
  cmd->add_option("--sensors", state->sensors, "Sensors JSON (default: the demo's)")->check(kReadableFile);
  cmd->add_flag("--categories-only", state->categoriesOnly, "Label the room categories only (models/room_topology.loci)");
  cmd->add_option("--data", state->data, "Write the records (loci learn --data)")->required();
  cmd->add_option("--instances", state->instances, "Write the plan's instances (loci learn --instances)")->required();
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
