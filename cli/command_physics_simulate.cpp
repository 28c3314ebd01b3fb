// `loci physics simulate --scenes N --seed S --out DATA [--threads T] [--resume]`: random
// table scenes in Bullet, the micro-experiments of the ground truths and the 93 features
// of every pair, written as a relation data file (docs/physics.md) and, with --csv, as a
// CSV table. Reproducible: the same seed gives the same file for any thread count, and
// --resume continues an interrupted run into the same file a single run would write.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/physics_command.h"
#include "cli/progress_bar.h"
#include "physics/relation_simulator.h"

namespace loci::cli {
namespace {

struct SimulateOptions {
  std::size_t scenes = 0;
  std::uint64_t seed = 1;
  std::string out, csv;
  std::size_t threads = 1;
  std::vector<std::string> relations;
  std::vector<std::string> excludeTypes;
  std::size_t minObjects = 2, maxObjects = 10;
  bool json = false, quiet = false, resume = false;
};

void runSimulate(const SimulateOptions& o) {
  RelationSimulatorParams p;
  p.scenes = o.scenes;
  p.seed = o.seed;
  p.threads = o.threads;
  p.scene.minObjects = o.minObjects;
  p.scene.maxObjects = o.maxObjects;
  if (!o.relations.empty()) {
    p.relations.clear();
    for (const auto& r : o.relations) p.relations.push_back(relationOption(r, "--relations"));
  }
  for (const auto& t : o.excludeTypes) std::erase(p.scene.types, typeOption(t, "--exclude-type"));
  if (p.scene.types.empty()) throw CLI::ValidationError("--exclude-type", "every object type is excluded");
  ProgressBar bar("simulate", o.scenes, "scenes");
  if (!o.quiet)
    p.progress = [&bar, started = false](std::size_t done, std::size_t) mutable {
      if (!started) bar.startAt(done);  // the first call says where the run starts
      else bar.update(done);
      started = true;
    };
  const RelationSimulator sim(p);
  const SimulationSummary s = o.resume ? sim.resume(o.out) : sim.write(o.out);
  if (!o.csv.empty()) RelationDataset::load(o.out).writeCsv(o.csv);
  const double pairsPerSecond = s.seconds > 0 ? static_cast<double>(s.pairs) / s.seconds : 0.0;
  if (o.json) {
    nlohmann::ordered_json j;
    j["first_scene"] = s.first;
    j["scenes"] = s.scenes;
    j["unsettled"] = s.unsettled;
    j["pairs"] = s.pairs;
    j["steps"] = s.steps;
    j["seconds"] = s.seconds;
    j["pairs_per_second"] = pairsPerSecond;
    j["threads"] = o.threads;
    j["seed"] = o.seed;
    j["out"] = o.out;
    if (!o.csv.empty()) j["csv"] = o.csv;
    std::cout << j.dump(2) << "\n";
    return;
  }
  if (s.first > 0) std::cout << "resumed at scene " << s.first << " of " << o.scenes << ": ";
  std::cout << "simulated " << s.scenes << " scenes (" << s.unsettled << " unsettled), " << s.pairs << " pairs, "
            << s.steps << " physics steps in " << s.seconds << " s on " << o.threads << " thread(s): " << pairsPerSecond
            << " pairs/s\nwrote " << o.out << (o.csv.empty() ? "" : " and " + o.csv) << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = physicsCommand(app)->add_subcommand(
      "simulate", "Simulate random table scenes, measure the ground truths and write the relation data (JSON Lines)");
  cmd->add_option("--scenes", opts->scenes, "number of scenes")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opts->seed, "random seed (same seed, same data)")->default_val(1);
  cmd->add_option("--out", opts->out, "relation data file to write (.jsonl)")->required();
  cmd->add_option("--csv", opts->csv, "also write the pairs as one CSV table (docs/physics.md)");
  cmd->add_option("--threads", opts->threads, "worker threads (scenes run in parallel)")
      ->default_val(1)
      ->check(CLI::Range(1, 256));
  cmd->add_option("--relations", opts->relations, "ground truths to measure (default all): FOR SUP LOC PRO CON")
      ->delimiter(',');
  cmd->add_option("--exclude-type", opts->excludeTypes,
                  "object types not drawn (box, cylinder, sphere, polyhedron, hollow-box, hollow-polyhedron)")
      ->delimiter(',');
  cmd->add_option("--min-objects", opts->minObjects, "fewest objects per scene")->default_val(2)->check(CLI::Range(1, 30));
  cmd->add_option("--max-objects", opts->maxObjects, "most objects per scene")->default_val(10)->check(CLI::Range(1, 30));
  cmd->add_flag("--resume", opts->resume,
                "continue an interrupted run: keep the complete scenes of --out (same seed and settings), "
                "simulate the rest");
  cmd->add_flag("--json", opts->json, "print the summary as JSON");
  cmd->add_flag("--quiet", opts->quiet, "no progress bar");
  cmd->callback([opts]() { runSimulate(*opts); });
});

}  // namespace
}  // namespace loci::cli
