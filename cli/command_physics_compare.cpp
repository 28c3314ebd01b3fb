// `loci physics compare SCENE.json... --model M.yaml...`: scene reasoning on each
// perception JSON scene twice, with the hand-coded ON and IN and with the learned
// models in their place (ON from FOR, else SUP; IN from CON, else PRO;
// LearnedPerception::from), and a Markdown table of the two MAP descriptions
// (docs/physics.md shows it on examples/scenes).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/physics_command.h"
#include "cli/readable_file.h"
#include "perception/learned_perception.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"

namespace loci::cli {
namespace {

struct CompareOptions {
  std::vector<std::string> scenes, models;
};

std::string joined(const SceneReasoning& r) {
  if (!r.feasible) return "(no feasible world)";
  std::string s;
  for (const auto& d : r.description) s += (s.empty() ? "" : "; ") + d;
  return s.empty() ? "(nothing)" : s;
}

void runCompare(const CompareOptions& o) {
  const LearnedPerception learned = LearnedPerception::from(LearnedRelationModel::loadAll(o.models));
  const std::string on = learned.on ? learned.on->relation : "hand-coded";
  const std::string in = learned.in ? learned.in->relation : "hand-coded";
  const SceneReasoner reasoner{SceneReasonerParams{}};
  std::cout << "| scene | hand-coded ON and IN | learned (ON from " << on << ", IN from " << in << ") | same |\n"
            << "|---|---|---|---|\n";
  for (const auto& file : o.scenes) {
    const Scene scene = loadPerceptionFile(file);
    const SceneReasoning a = reasoner.run(scene);
    const SceneReasoning b = reasoner.run(scene, perceiveLearned(scene, reasoner.params().perception, learned));
    const std::string da = joined(a), db = joined(b);
    std::cout << "| " << file << " | " << da << " | " << db << " | " << (da == db ? "yes" : "no") << " |\n";
  }
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* cmd = physicsCommand(app)->add_subcommand(
      "compare", "Scene descriptions with the hand-coded ON / IN and with learned models in their place");
  cmd->add_option("scenes", opts->scenes, "perception JSON scenes")->required()->check(kReadableFile);
  cmd->add_option("--model", opts->models, "learned model files (loci physics learn --out)")->required()->check(kReadableFile);
  cmd->callback([opts]() { runCompare(*opts); });
});

}  // namespace
}  // namespace loci::cli
