// `loci check MODEL... [--kb FILE]`: parse and semantic pass of model files.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/model_inputs.h"

namespace loci::cli {
namespace {

struct CheckCommand {
  ModelInputs inputs;
  bool json = false;

  void run() const {
    const dsl::Model m = inputs.check();
    inputs.timings.stage("write");
    if (json) {
      nlohmann::ordered_json j;
      j["ok"] = true;
      j["files"] = m.program.sources.size();
      j["statements"] = m.program.statements.size();
      j["variable_templates"] = m.variables.size();
      j["factors"] = m.factors.size();
      j["formulas"] = m.formulas.size();
      j["parameters_checked"] = !inputs.kb.empty();
      inputs.timings.addTo(j);
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "ok: " << m.program.sources.size() << " file(s), " << m.variables.size()
                << " variable templates, " << m.factors.size() << " tables, " << m.formulas.size() << " formulas"
                << (inputs.kb.empty() ? " (parameter references not checked: no --kb)" : "") << "\n";
    }
    std::cout.flush();
    inputs.timings.report();
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<CheckCommand>();
  auto* cmd = app.add_subcommand("check", "Parse and check model files (references into the KB with --kb)");
  state->inputs.addOptions(*cmd, false);
  cmd->add_flag("--json", state->json, "Print a JSON summary");
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
