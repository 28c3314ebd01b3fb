// `loci ground MODEL... --instances FILE.json [--kb FILE] [--out FILE.fg|FILE.uai]
// [--report] [--json]`: ground a model and report its size.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/model_inputs.h"
#include "engine/base/error.h"
#include "engine/io/model_file.h"

namespace loci::cli {
namespace {

struct GroundCommand {
  ModelInputs inputs;
  std::string out;
  bool report = false;
  bool json = false;

  void run() const {
    const dsl::GroundModel g = inputs.ground();
    inputs.timings.stage("write");
    if (!out.empty()) {
      const auto ext = std::filesystem::path(out).extension().string();
      if (ext != ".fg" && ext != ".uai")
        throw CLI::ValidationError("--out", "expected a .fg or .uai file name, got '" + out + "'");
      // Both formats name variables by position: variable i of the file is VarId i,
      // whose ground name the report lists.
      writeModelFile(out, g.graph);
    }
    if (json) {
      auto j = g.report.toJson();
      inputs.timings.addTo(j);
      std::cout << j.dump(2) << "\n";
    } else if (report) {
      g.report.print(std::cout);
    } else {
      std::cout << g.graph.numVariables() << " variables, " << g.graph.numFactors() << " factors\n";
    }
    std::cout.flush();
    inputs.timings.report();
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<GroundCommand>();
  auto* cmd = app.add_subcommand("ground", "Ground model files against an instances file");
  state->inputs.addOptions(*cmd, true);
  cmd->add_option("--out", state->out, "Write the factor graph (.fg or .uai)");
  cmd->add_flag("--report", state->report, "Print variables and factors per template");
  cmd->add_flag("--json", state->json, "Print the grounding report as JSON");
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
