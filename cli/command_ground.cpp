// `loci ground MODEL... --instances FILE.json [--kb FILE] [--out FILE] [--dot FILE.dot]
// [--report] [--json]`: ground a model and report its size; --out writes the factor
// graph in any model format (names kept), --dot draws it with each factor labelled by
// its provenance (template, bindings, source line).
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/model_inputs.h"
#include "engine/base/error.h"
#include "engine/io/model_file.h"
#include "viz/area_graph_dot.h"
#include "viz/factor_graph_dot.h"

namespace loci::cli {
namespace {

// "cpt smoke(p=Ann) @ model.loci:12", and the role when it is not a model factor.
std::vector<std::string> provenanceLabels(const dsl::GroundModel& g) {
  std::vector<std::string> labels;
  labels.reserve(g.provenance.size());
  for (const dsl::Provenance& p : g.provenance) {
    std::string l = p.templateName();
    if (!p.bindings.empty()) l += "(" + p.bindings + ")";
    if (p.role != dsl::FactorRole::Model) l += " [" + dsl::toString(p.role) + "]";
    l += "\n" + std::filesystem::path(p.pos().file).filename().string() + ":" + std::to_string(p.pos().line);
    labels.push_back(std::move(l));
  }
  return labels;
}

struct GroundCommand {
  ModelInputs inputs;
  std::string out, dot;
  bool report = false;
  bool json = false;

  void run() const {
    const dsl::GroundModel g = inputs.ground();
    inputs.timings.stage("write");
    // .uai and .fg keep the ground names in their sidecar (OUT.names.json).
    if (!out.empty()) writeModelFile(out, g.graph);
    if (!dot.empty()) {
      viz::FactorGraphDotParams p;
      p.graphName = "ground";
      p.factorLabels = provenanceLabels(g);
      viz::writeTextFile(dot, viz::factorGraphDot(g.graph, p));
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
  cmd->add_option("--out", state->out,
                  "Write the factor graph: .uai or .fg (names in OUT.names.json), .bif or .xmlbif (a Bayesian "
                  "network only)")
      ->check([](const std::string& path) {
        try {
          modelFormatOf(path);
          return std::string();
        } catch (const FormatError&) {
          return "expected a .uai, .fg, .bif, .xmlbif or .xml file name, got '" + path + "'";
        }
      });
  cmd->add_option("--dot", state->dot, "Draw the factor graph as Graphviz DOT, each factor labelled by its provenance");
  cmd->add_flag("--report", state->report, "Print variables and factors per template");
  cmd->add_flag("--json", state->json, "Print the grounding report as JSON");
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
