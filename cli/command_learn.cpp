// `loci learn MODEL... --data DATA.json --out PARAMS.yaml [--instances FILE.json]
// [--kb FILE]... [--method ml|pl|em] [--fix PATH]... [--symmetric PREFIX]... [--l2 X]
// [--optimiser NAME] [--max-evaluations N] [--tolerance X] [--inference jt|bp]
// [--from-scratch] [--no-standard-errors] [--json]`: learn the model's param("...")
// values from records (docs/learning.md).
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/method_option.h"
#include "cli/model_inputs.h"
#include "cli/readable_file.h"
#include "dsl/ground/instances.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/base/error.h"
#include "learn/learned_parameters.h"
#include "learn/learner.h"

namespace loci::cli {
namespace {

struct LearnCommand {
  ModelInputs inputs;
  std::string data, out, method = "ml", optimiser = "lbfgs";
  CliMethod inference = CliMethod::JunctionTree;
  std::vector<std::string> fixed, symmetric;
  double l2 = 0.0, tolerance = 1e-10;
  std::size_t maxEvaluations = 2000;
  bool fromScratch = false, noStandardErrors = false, json = false;

  learn::LearnerParams params() const {
    learn::LearnerParams p;
    const auto m = learn::parseLearnMethod(method);
    if (!m) throw CLI::ValidationError("--method", "expected ml, pl or em, got '" + method + "'");
    p.method = *m;
    const auto a = learn::parseOptimiserAlgorithm(optimiser);
    if (!a)
      throw CLI::ValidationError("--optimiser", "expected lbfgs, mma, ccsaq, slsqp, tnewton or var2, got '" + optimiser + "'");
    p.optimiser.algorithm = *a;
    p.optimiser.relativeTolerance = tolerance;
    p.optimiser.maxEvaluations = maxEvaluations;
    p.likelihood.inference.method = engineMethod(inference);
    p.parameters.fixed = fixed;
    p.parameters.symmetric = symmetric;
    p.l2 = l2;
    p.grounding.placeholderParameters = fromScratch;
    p.standardErrors = !noStandardErrors;
    return p;
  }

  void run() const {
    learn::LearnerParams p = params();
    inputs.timings.stage("read");
    const auto ps = inputs.parameters();
    const dsl::Model model = dsl::checkModel(dsl::loadModels(inputs.models), fromScratch ? nullptr : ps.get());
    const learn::LearningData records = learn::LearningData::fromFile(data);
    std::unique_ptr<dsl::Instances> defaults;
    if (!inputs.instances.empty()) defaults = std::make_unique<dsl::Instances>(dsl::Instances::fromFile(inputs.instances));
    // A line a second on long runs; quick runs print none.
    double shownAt = 1.0;
    p.progress = [&shownAt](const learn::LearnProgress& pr) {
      if (pr.seconds < shownAt) return;
      shownAt = pr.seconds + 1.0;
      std::cerr << "loci learn: " << pr.phase << " " << pr.step;
      if (pr.total) std::cerr << "/" << pr.total;
      if (pr.phase != "standard errors") std::cerr << ", objective " << pr.objective;
      std::cerr << ", " << static_cast<long>(pr.seconds) << " s\n";
    };
    learn::LearnResult r;
    inputs.timings.stage("solve");
    try {
      r = learn::Learner(p).learn(model, defaults.get(), ps.get(), records);
    } catch (const DataError& e) {
      // Record paths belong to the data file; others (instances) name their own.
      if (e.file().empty() && e.path().rfind("/records", 0) == 0) throw e.inFile(data);
      throw;
    }
    inputs.timings.stage("write");
    learn::writeLearnedParametersFile(out, r, learn::LearnedParametersSource{inputs.models, data, inputs.kb});
    if (json) {
      auto j = r.toJson();
      inputs.timings.addTo(j);
      std::cout << j.dump(2) << "\n";
    } else {
      r.print(std::cout);
      std::cout << "wrote " << out << "\n";
    }
    std::cout.flush();
    inputs.timings.report();
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<LearnCommand>();
  auto* cmd = app.add_subcommand("learn", "Learn a model's param(\"...\") values from data (docs/learning.md)");
  state->inputs.addOptions(*cmd, false);
  cmd->add_option("--instances", state->inputs.instances, "Instances JSON for records without their own")
      ->check(kReadableFile);
  cmd->add_option("--data", state->data, "Records: {\"records\": [{\"assignment\": {VAR: STATE}}]}")
      ->required()
      ->check(kReadableFile);
  cmd->add_option("--out", state->out, "Write the learned parameter layer (YAML)")->required();
  cmd->add_option("--method", state->method, "ml (maximum likelihood), em, or pl (pseudo-likelihood)")->capture_default_str();
  cmd->add_option("--fix", state->fixed, "Keep this parameter path at its given value (repeatable)");
  cmd->add_option("--symmetric", state->symmetric, "Tie P/A/B and P/B/A under prefix P into one value (repeatable)");
  cmd->add_option("--l2", state->l2, "Penalty weight (l2/2)|u|^2 on the free coordinates")->capture_default_str();
  cmd->add_option("--optimiser", state->optimiser, "NLopt algorithm: lbfgs, mma, ccsaq, slsqp, tnewton, var2")
      ->capture_default_str();
  cmd->add_option("--max-evaluations", state->maxEvaluations, "Objective evaluations per optimisation")->capture_default_str();
  cmd->add_option("--tolerance", state->tolerance, "Relative change of the objective that stops it")->capture_default_str();
  addMethodOption(*cmd, state->inference, {CliMethod::JunctionTree, CliMethod::LoopyBP},
                  "jt (junction tree, loopy BP where refused) or bp", "--inference");
  cmd->add_flag("--from-scratch", state->fromScratch, "Start parameters that have no value from placeholders");
  cmd->add_flag("--no-standard-errors", state->noStandardErrors, "Skip the standard errors");
  cmd->add_flag("--json", state->json, "Print the result as JSON");
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
