// `loci perceive FILE.json [--json] [--all] [--model M.yaml...]`: the perceived values of
// On and In for the ordered pairs with a non-base trajector (observation, geometric
// model, or none), as scene reasoning will use them; --model puts learned models in
// place of the hand-coded ON / IN (docs/physics.md). A debugging aid for perception input. Pairs that
// geometry gives exactly 0 are counted, not listed, unless --all.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "perception/learned_perception.h"
#include "perception/perception_json.h"

namespace loci::cli {
namespace {

struct PerceiveOptions {
  std::string file;
  bool json = false;
  bool all = false;
  std::vector<std::string> models;
};

void runPerceive(const PerceiveOptions& o) {
  const Scene scene = loadPerceptionFile(o.file);
  const LearnedPerception learned = LearnedPerception::from(LearnedRelationModel::loadAll(o.models));
  const auto relations =
      o.all ? perceiveLearned(scene, PerceptionParams{}, learned) : perceiveLearnedSparse(scene, PerceptionParams{}, learned);
  std::size_t pairs = 0;
  for (const auto& ob : scene.objects) pairs += ob.base ? 0 : 2 * (scene.objects.size() - 1);
  const std::size_t omitted = pairs - relations.size();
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
    out["omitted_geometric_zeros"] = omitted;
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
  if (omitted > 0) std::cout << omitted << " more relations perceived as exactly 0 by geometry (--all lists them)\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<PerceiveOptions>();
  CLI::App* cmd = app.add_subcommand("perceive", "Perceived On/In values of a perception JSON scene");
  cmd->add_option("file", opts->file, "perception JSON file (docs/perception-json.md)")->required()->check(kReadableFile);
  cmd->add_flag("--json", opts->json, "print JSON instead of a table");
  cmd->add_flag("--all", opts->all, "list every pair, also those geometry gives exactly 0");
  cmd->add_option("--model", opts->models,
                  "learned relation models (loci physics learn) in place of the hand-coded ON (FOR, else SUP) and IN "
                  "(CON, else PRO)")
      ->check(kReadableFile);
  cmd->callback([opts]() { runPerceive(*opts); });
});

}  // namespace
}  // namespace loci::cli
