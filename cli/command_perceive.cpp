// `loci perceive FILE.json [--json]`: the perceived values of On and In for every
// ordered pair with a non-base trajector (observation, geometric model, or none), as
// the scene grounding will use them. A debugging aid for perception input.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"

namespace loci::cli {
namespace {

struct PerceiveOptions {
  std::string file;
  bool json = false;
};

void runPerceive(const PerceiveOptions& o) {
  const Scene scene = loadPerceptionFile(o.file);
  const auto relations = perceiveRelations(scene);
  if (o.json) {
    nlohmann::ordered_json out;
    out["objects"] = nlohmann::ordered_json::array();
    for (const auto& ob : scene.objects)
      out["objects"].push_back({{"id", ob.id}, {"class", ob.objectClass}, {"base", ob.base}, {"geometry", ob.hasShape()}});
    out["relations"] = nlohmann::ordered_json::array();
    for (const auto& r : relations) {
      nlohmann::ordered_json j;
      j["relation"] = relationName(r.relation);
      j["args"] = {scene.objects[r.trajector].id, scene.objects[r.landmark].id};
      j["perceived"] = r.p ? nlohmann::ordered_json(*r.p) : nlohmann::ordered_json(nullptr);
      j["source"] = perceptionSourceName(r.source);
      out["relations"].push_back(j);
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << std::left << std::setw(36) << "relation" << std::setw(12) << "perceived" << "source\n";
  for (const auto& r : relations) {
    const std::string name =
        relationName(r.relation) + "(" + scene.objects[r.trajector].id + ", " + scene.objects[r.landmark].id + ")";
    std::ostringstream p;
    if (r.p) p << std::fixed << std::setprecision(4) << *r.p;
    else p << "-";
    std::cout << std::setw(36) << name << std::setw(12) << p.str() << perceptionSourceName(r.source) << "\n";
  }
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<PerceiveOptions>();
  CLI::App* cmd = app.add_subcommand("perceive", "Perceived On/In values of a perception JSON scene");
  cmd->add_option("file", opts->file, "perception JSON file (docs/perception-json.md)")->required();
  cmd->add_flag("--json", opts->json, "print JSON instead of a table");
  cmd->callback([opts]() { runPerceive(*opts); });
});

}  // namespace
}  // namespace loci::cli
