// `loci search run --plan FLOORPLAN.json --target CLASS [--kb FILE]... [--sensors FILE]
//   [--explore-steps K] [--scene ROOM=PERCEPTION.json]... [--policy P] [--depth N]
//   [--episodes N] [--configuration ID] [--detection P] [--seed S] [--json] ...`:
// simulated object search in a floor plan (sim/search_episode.h). The robot's map is the
// exploration simulator's walk through the plan (all of it, or its first K steps), the
// problem is derived from it (search/problem_derivation.h), and the target's hidden
// placement is drawn from that problem's prior (or put in --configuration). One episode
// prints every action and view and the belief after each failure; --episodes N runs N
// placements and prints the table of the reference's robot experiment (configuration,
// frequency, success, average views).
#include <iostream>
#include <memory>

#include "cli/readable_file.h"
#include "cli/search_commands.h"
#include "engine/base/error.h"
#include "sim/episode_table.h"
#include "sim/explored_map.h"
#include "sim/floor_plan.h"
#include "sim/map_demo.h"
#include "sim/search_episode.h"
#include "sim/sensor_model.h"

namespace loci::cli {
namespace {

struct RunOptions {
  DeriveOptions derive;
  std::string plan;
  std::string sensors;
  ExploredMapParams explore;
  SearchEpisodeParams episode;
  std::size_t episodes = 0;
  std::string configuration;
  bool json = false;
};

void runEpisodes(const RunOptions& o) {
  const KnowledgeBase kb = o.derive.knowledge();
  const FloorPlan plan = FloorPlan::fromFile(o.plan, &kb.knowledge());
  const SensorModel sensors = o.sensors.empty() ? MapDemo::sensors(kb.knowledge())
                                                : SensorModel::fromFile(o.sensors, &kb.knowledge());
  ExploredMapParams ep = o.explore;
  ep.seed = o.episode.seed;
  const std::unique_ptr<ConceptualMap> map = exploreFloorPlan(plan, kb.knowledge(), sensors, ep);
  const DerivedProblem d = ProblemDerivation::derive(*map, o.derive.prototypes(), o.derive.target,
                                                     o.derive.perceivedRooms(), o.derive.derivationParams());
  if (o.episodes > 0) {
    const EpisodeTable t = EpisodeTable::run(d, o.episodes, o.episode);
    if (o.json) {
      nlohmann::ordered_json j = t.toJson();
      j["seed"] = o.episode.seed;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << o.episodes << " episodes, seed " << o.episode.seed << ", policy "
              << search::toString(o.episode.planner.policy) << " depth " << o.episode.planner.depth << "\n";
    t.print(std::cout);
    return;
  }
  SeededRandom rng(EpisodeTable::episodeSeed(o.episode.seed, 0));
  SearchEpisodeParams p = o.episode;
  p.seed = rng.next();
  HiddenPlacement h;
  if (o.configuration.empty()) {
    h = HiddenPlacement::draw(d, rng);
  } else if (o.configuration == "absent") {
    h = HiddenPlacement::absent();
  } else {
    const auto c = d.problem.findConfiguration(o.configuration);
    LOCI_REQUIRE(c.has_value(), "--configuration: no configuration '" + o.configuration + "'");
    h = HiddenPlacement::place(d, *c, rng);
  }
  const EpisodeResult r = SearchEpisode(d, std::move(h), p).run();
  if (o.json) {
    std::cout << r.toJson(d).dump(2) << "\n";
    return;
  }
  d.print(std::cout);
  r.print(std::cout, d);
}

}  // namespace

void addSearchRunCommand(CLI::App& search) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* r = search.add_subcommand("run", "Simulated search episodes in a floor plan with hidden placements");
  r->add_option("--plan", o->plan, "floor plan JSON (docs/map-instances-json.md)")->required()->check(kReadableFile);
  o->derive.addOptions(*r);
  r->add_option("--sensors", o->sensors, "sensor model of the exploration (default: examples/map/sensors.json)")
      ->check(kReadableFile);
  r->add_option("--explore-steps", o->explore.steps, "explore only the first K steps of the walk (0: all)")
      ->capture_default_str();
  r->add_option("--policy", o->episode.planner.policy, "eq7, eq8, eq9 or exhaustive")
      ->transform(CLI::CheckedTransformer(policyNames(), CLI::ignore_case).description(""))
      ->default_str("eq8");
  r->add_option("--depth", o->episode.planner.depth, "look-ahead depth n")->check(CLI::Range(1, 64))->capture_default_str();
  r->add_option("--episodes", o->episodes, "run N placements drawn from the prior and print the table")
      ->check(CLI::Range(1, 100000));
  r->add_option("--configuration", o->configuration, "put the target in this configuration (or 'absent')")
      ->excludes("--episodes");
  r->add_option("--detection", o->episode.detection, "P(a view covering the object detects it)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  r->add_option("--seed", o->episode.seed, "seed of the exploration, the placements and the detections")
      ->capture_default_str();
  r->add_flag("--json", o->json, "print JSON instead of text");
  r->callback([o]() { runEpisodes(*o); });
}

}  // namespace loci::cli
