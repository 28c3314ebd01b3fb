// `loci scene FILE.json [--json] [--method auto|exact|approximate] [--kb FILE.yaml ...]`: reasoning on a
// perception JSON scene (issue 4). Perceived On/In values (observation, else geometry)
// become unary factors of the grounded spatial axioms; the output is the MAP world's
// qualitative description, every grounded relation's perceived value, marginal P(true)
// and MAP value, and which method ran (exact or approximate). With --kb (knowledge
// files, layered), objects with a "class" get the knowledge's class-pair priors
// (models/spatial_classes.loci, eq. (15) of the reference). --model puts learned
// relation models in place of the hand-coded ON / IN (docs/physics.md). The scene is
// split into independent components, each solved alone (scene/scene_split.h).
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "cli/timings_option.h"
#include "kb/default/knowledge_base.h"
#include "perception/learned_perception.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"

namespace loci::cli {
namespace {

struct SceneOptions {
  std::string file;
  bool json = false;
  SceneMethod method = SceneMethod::Auto;
  std::vector<std::string> kb;
  std::vector<std::string> models;
  TimingsOption timings;
};

void runScene(const SceneOptions& o) {
  o.timings.stage("read");
  const Scene scene = loadPerceptionFile(o.file);
  SceneReasonerParams p;
  p.method = o.method;
  o.timings.stage("solve");  // grounding, perception and inference together
  const SceneReasoner reasoner = o.kb.empty() ? SceneReasoner(p)
                                             : SceneReasoner(p, KnowledgeBase::load(o.kb).knowledge().relations());
  const LearnedPerception learned = LearnedPerception::from(LearnedRelationModel::loadAll(o.models));
  const SceneReasoning result =
      o.models.empty() ? reasoner.run(scene) : reasoner.runSparse(scene, perceiveLearnedSparse(scene, p.perception, learned));
  o.timings.stage("write");
  if (o.json) {
    auto j = result.toJson();
    o.timings.addTo(j);
    std::cout << j.dump(2) << "\n";
  } else {
    result.print(std::cout);
  }
  std::cout.flush();
  o.timings.report();
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<SceneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "scene", "MAP world, marginals and a qualitative description of a perception JSON scene under the spatial axioms");
  cmd->add_option("file", opts->file, "perception JSON file (docs/perception-json.md)")->required()->check(kReadableFile);
  cmd->add_flag("--json", opts->json, "print JSON (method, relations, description, map_log_probability, ...)");
  const std::map<std::string, SceneMethod> methods{
      {"auto", SceneMethod::Auto}, {"exact", SceneMethod::Exact}, {"approximate", SceneMethod::Approximate}};
  cmd->add_option("--method", opts->method,
                  "per independent component of the scene: auto (exact up to 5 non-base objects when it fits, "
                  "else approximate), exact (forest enumeration), approximate (loopy BP + local search + sampling)")
      ->transform(CLI::CheckedTransformer(methods, CLI::ignore_case))
      ->default_str("auto");
  cmd->add_option("--kb", opts->kb,
                  "knowledge file (schema: loci-knowledge/1; repeatable, later ones override): its class-pair priors "
                  "(relations) apply to objects with a \"class\" (models/spatial_classes.loci)")
      ->check(kReadableFile);
  cmd->add_option("--model", opts->models,
                  "learned relation models (loci physics learn) in place of the hand-coded ON (FOR, else SUP) and IN "
                  "(CON, else PRO)")
      ->check(kReadableFile);
  opts->timings.addTo(*cmd);
  cmd->callback([opts]() { runScene(*opts); });
});

}  // namespace
}  // namespace loci::cli
