// `loci map demo [--seed N] [--out DIR] [--json]`: the exploration demo on the shipped
// floor plan (sim/map_demo.h): per room the ground truth, the MAP category with its
// probability and the accuracy; writes beliefs.png, areas.dot (and areas.png with
// Graphviz) into DIR.
// `loci map run --kb FILE.yaml... --instances FILE.json [--scene AREA=SCENE.json]...
// [--query "book ON table IN area3"]... [--json]`: loads a layered knowledge base and an
// instance file (docs/map-instances-json.md), updates the conceptual map once with all of
// it, then once with the scenes' object classes as detections of their areas
// (search/scene_detections.h), and prints the beliefs, the scenes' detections and the
// queries' probabilities (search/relation_query.h).
// JSON form: map/map_report.h, plus "scenes" and "queries".
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/map_inputs.h"
#include "cli/readable_file.h"
#include "cli/timings_option.h"
#include "engine/base/error.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"
#include "sim/map_demo.h"
#include "map/map_report.h"
#include "search/relation_query.h"
#include "search/scene_detections.h"

namespace loci::cli {
namespace {

struct DemoOptions {
  std::uint64_t seed = 1;
  std::string out;
  bool json = false;
};

struct RunOptions {
  std::vector<std::string> kb;
  std::string instances;
  std::vector<std::string> scenes;   // AREA=PERCEPTION.json
  std::vector<std::string> queries;  // "book ON table IN area3"
  bool json = false;
  TimingsOption timings;
};

// Malformed queries are usage errors, found before any work.
std::vector<RelationQuery> parseQueries(const std::vector<std::string>& texts) {
  std::vector<RelationQuery> out;
  for (const std::string& t : texts) {
    try {
      out.push_back(RelationQuery::parse(t));
    } catch (const InvalidArgument& e) {
      throw CLI::ValidationError("--query", e.what());
    }
  }
  return out;
}

void runDemo(const DemoOptions& o) {
  const KnowledgeBase kb = MapDemo::knowledgeBase();
  const FloorPlan plan = MapDemo::floorPlan(kb.knowledge());
  const SensorModel sensors = MapDemo::sensors(kb.knowledge());
  MapDemoParams p;
  p.seed = o.seed;
  std::size_t shown = 0;
  p.progress = [&shown](std::size_t done, std::size_t total) {
    const std::size_t quarter = 4 * done / total;
    if (quarter > shown || done == total) {
      shown = quarter;
      std::cerr << "loci map demo: step " << done << "/" << total << "\n";
    }
  };
  const MapDemoResult r = MapDemo::run(kb.knowledge(), plan, sensors, p);
  std::vector<std::string> written;
  if (!o.out.empty()) written = MapDemo::writeOutputs(r, o.out);
  if (o.json) {
    nlohmann::ordered_json j = r.report.toJson();
    j["seed"] = o.seed;
    j["steps"] = r.numSteps;
    j["files"] = written;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "exploration of " << plan.rooms().size() << " rooms, " << r.numSteps << " steps, seed " << o.seed
            << "\n";
  r.report.print(std::cout);
  for (const auto& f : written) std::cout << "wrote " << f << "\n";
}

void runMap(const RunOptions& o) {
  const std::vector<RelationQuery> queries = parseQueries(o.queries);
  o.timings.stage("read");
  const KnowledgeBase kb = KnowledgeBase::load(o.kb);
  const std::vector<PerceivedRoom> scenes = readPerceivedRooms(o.scenes);
  UpdateReport u;
  o.timings.stage("solve");  // reading the instances, grounding and inference together
  const std::unique_ptr<ConceptualMap> map = loadMap(kb, o.instances, &u);
  std::vector<double> updateMs{u.milliseconds};
  const std::vector<SceneDetections> detections = SceneDetections::of(*map, scenes);
  if (!detections.empty()) updateMs.push_back(map->applyAll(SceneDetections::updates(detections)).milliseconds);
  std::vector<RelationAnswer> answers;
  for (const RelationQuery& q : queries) answers.push_back(q.probability(*map, scenes));
  o.timings.stage("write");
  const MapReport rep = MapReport::of(*map, nullptr, updateMs);
  if (o.json) {
    auto j = rep.toJson();
    j["scenes"] = nlohmann::ordered_json::array();
    for (const SceneDetections& d : detections) j["scenes"].push_back(d.toJson());
    j["queries"] = nlohmann::ordered_json::array();
    for (const RelationAnswer& a : answers) j["queries"].push_back(a.toJson());
    o.timings.addTo(j);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "knowledge: ";
    for (std::size_t i = 0; i < kb.files().size(); ++i) std::cout << (i ? " + " : "") << kb.files()[i];
    std::cout << "\ninstances: " << o.instances << " (" << map->state().instance().numPlaces() << " places, "
              << map->areas().size() << " areas)\n";
    for (const SceneDetections& d : detections) d.print(std::cout);
    rep.print(std::cout);
    for (const RelationAnswer& a : answers) a.print(std::cout);
  }
  std::cout.flush();
  o.timings.report();
}

const CommandRegistrar registrar([](CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "The conceptual map: exploration demo and beliefs of an instance file");
  map->require_subcommand(1);

  auto demo = std::make_shared<DemoOptions>();
  CLI::App* d = map->add_subcommand("demo", "Explore the shipped floor plan with simulated sensors, updating after each step");
  d->add_option("--seed", demo->seed, "seed of the observation simulator")->capture_default_str();
  d->add_option("--out", demo->out, "directory for beliefs.png, areas.dot and areas.png");
  d->add_flag("--json", demo->json, "print JSON instead of a table");
  d->callback([demo]() { runDemo(*demo); });

  auto run = std::make_shared<RunOptions>();
  CLI::App* r = map->add_subcommand("run", "Beliefs of a layered knowledge base and an instance file");
  r->add_option("--kb", run->kb, "knowledge files, generic first (later files override)")
      ->required()
      ->expected(1, -1)
      ->check(kReadableFile);
  r->add_option("--instances", run->instances, "instance JSON file (docs/map-instances-json.md)")->required()->check(kReadableFile);
  r->add_option("--scene", run->scenes,
                 "AREA=PERCEPTION.json: a scene perceived in an area (area<A> or a place id); its object classes "
                 "are count detections of that area (repeatable)")
      ->check(roomAndFileValidator());
  r->add_option("--query", run->queries,
                "a relation query, e.g. \"book ON table IN area3\" or \"book IN box ON table IN 7\": prints "
                "P(the area holds the target and it is ON|IN the landmarks named) (repeatable)");
  r->add_flag("--json", run->json, "print JSON instead of a table");
  run->timings.addTo(*r);
  r->callback([run]() { runMap(*run); });
});

}  // namespace
}  // namespace loci::cli
