// `loci physics learn DATA --relation R --out MODEL.yaml`: a learned perceptual model of
// one functional relation (physics/relation_learner.h: targets thresholded at 0.5,
// standardised features, sparse Bayesian logistic regression with restarts), written as
// YAML that `loci perceive --model`, `loci scene --model` and `loci physics describe`
// load (perception/learned_relation_model.h).
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/physics_command.h"
#include "cli/readable_file.h"
#include "physics/relation_learner.h"

namespace loci::cli {
namespace {

struct LearnOptions {
  std::string data, relation, out;
  double threshold = 0.5;
  std::vector<std::string> excludeTypes;
  bool json = false;
};

void runLearn(const LearnOptions& o) {
  const FunctionalRelation r = relationOption(o.relation, "--relation");
  std::vector<BodyType> excluded;
  for (const auto& t : o.excludeTypes) excluded.push_back(typeOption(t, "--exclude-type"));
  const RelationDataset data = RelationDataset::load(o.data);
  const std::vector<std::size_t> rows =
      excluded.empty() ? RelationLearner::allRows(data) : data.rowsOfScenesWithout(excluded);
  RelationLearnerParams p;
  p.threshold = o.threshold;
  LearnedRelationModel model = RelationLearner(p).train(data, r, rows, o.data);
  for (BodyType t : excluded) model.provenance.excludedTypes.push_back(bodyTypeName(t));
  model.save(o.out);
  const LearnedModelProvenance& pv = model.provenance;
  if (o.json) {
    nlohmann::ordered_json j;
    j["relation"] = model.relation;
    j["scenes"] = pv.scenes;
    j["pairs"] = pv.pairs;
    j["positives"] = pv.positives;
    j["stop"] = pv.stop;
    j["iterations"] = pv.iterations;
    j["restarts"] = pv.restarts;
    j["bias"] = model.bias;
    j["features"] = nlohmann::ordered_json::array();
    for (const auto& t : model.terms) j["features"].push_back({{"index", t.index}, {"name", t.name}, {"weight", t.weight}});
    j["out"] = o.out;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << model.relation << ": " << pv.pairs << " pairs of " << pv.scenes << " scenes, " << pv.positives
            << " positive; sparse Bayes " << pv.stop << " after " << pv.iterations << " iterations, " << pv.restarts
            << " restart(s); " << model.terms.size() << " of 93 features\n";
  std::cout << "  " << std::setw(4) << 0 << "  " << std::left << std::setw(20) << "bias" << std::right << std::setw(10)
            << std::fixed << std::setprecision(3) << model.bias << "\n";
  for (const auto& t : model.terms)
    std::cout << "  " << std::setw(4) << t.index << "  " << std::left << std::setw(20) << t.name << std::right
              << std::setw(10) << t.weight << " +- " << t.stddev << "\n";
  std::cout << "wrote " << o.out << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<LearnOptions>();
  CLI::App* cmd = physicsCommand(app)->add_subcommand(
      "learn", "Learn a relation model (sparse Bayesian logistic regression) from relation data; write it as YAML");
  cmd->add_option("data", opts->data, "relation data file (loci physics simulate --out)")->required()->check(kReadableFile);
  cmd->add_option("--relation", opts->relation, "FOR, SUP, LOC, PRO or CON")->required();
  cmd->add_option("--out", opts->out, "model file to write (.yaml)")->required();
  cmd->add_option("--threshold", opts->threshold, "ground truth >= this is a positive target")
      ->default_val(0.5)
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--exclude-type", opts->excludeTypes,
                  "train without the scenes holding these object types (the generalisation test)")
      ->delimiter(',');
  cmd->add_flag("--json", opts->json, "print the summary as JSON");
  cmd->callback([opts]() { runLearn(*opts); });
});

}  // namespace
}  // namespace loci::cli
