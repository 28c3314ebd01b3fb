// `loci query MODEL... --instances FILE.json [--kb FILE] [--query TERM ...]
// [--evidence VAR=STATE|FILE ...] [--method jt|bp|brute] [--map] [--json]`: marginals
// (and MAP) of ground variables, given evidence.
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/evidence_option.h"
#include "cli/junction_tree_options.h"
#include "cli/method_option.h"
#include "cli/model_inputs.h"
#include "cli/variable_lookup.h"
#include "engine/base/error.h"
#include "engine/inference.h"
#include "engine/io/result_json.h"

namespace loci::cli {
namespace {

struct QueryCommand {
  ModelInputs inputs;
  std::vector<std::string> queries;
  EvidenceOption evidence;
  JunctionTreeOptions jt;
  CliMethod method = CliMethod::JunctionTree;
  bool map = false;
  bool json = false;

  void run() const {
    const dsl::GroundModel g = inputs.ground();
    std::vector<VarId> ids;
    for (const auto& q : queries) {
      const auto v = findVariable(g.graph, q);
      if (!v) throw CLI::ValidationError("--query", "the grounding has no variable '" + q + "' (nor one of that id)");
      ids.push_back(*v);
    }
    if (queries.empty()) ids = g.modelVariables();  // auxiliaries are not part of the answer
    const Evidence e = evidence.evidenceFor(g.graph);
    InferOptions options;
    options.method = engineMethod(method);
    options.map = map;
    jt.applyTo(options.jt, json);
    inputs.timings.stage("solve");
    InferenceResult r;
    withJunctionTreeHint([&] { r = infer(g.graph, e, options); });
    inputs.timings.stage("write");
    if (json) {
      writeResultJson(std::cout, r, g.graph, &ids, [&] {
        nlohmann::ordered_json j;
        inputs.timings.addTo(j);
        return j;
      });
      std::cout.flush();
      inputs.timings.report();
      return;
    }
    for (VarId v : ids) {
      const auto& var = g.graph.variable(v);
      std::cout << var.name() << ":";
      for (std::size_t s = 0; s < var.card(); ++s)
        std::cout << " " << var.states()[s] << "=" << std::fixed << std::setprecision(4) << r.marginals[v][s];
      if (r.map && v < r.map->assignment.size()) std::cout << "   map: " << var.states()[r.map->assignment[v]];
      std::cout << "\n";
    }
    if (r.logZ) std::cout << "log Z = " << std::setprecision(6) << *r.logZ << " (" << r.method << ")\n";
    std::cout.flush();
    inputs.timings.report();
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<QueryCommand>();
  auto* cmd = app.add_subcommand("query", "Marginals (and MAP) of a grounded model");
  state->inputs.addOptions(*cmd, true);
  cmd->add_option("--query", state->queries, "Ground variable, e.g. On(A,B) or category(area3); repeatable (default: all)");
  state->evidence.addTo(*cmd);
  addMethodOption(*cmd, state->method, {CliMethod::JunctionTree, CliMethod::LoopyBP, CliMethod::BruteForce},
                  "Inference method: jt (exact junction tree), bp (loopy BP) or brute (enumeration)");
  state->jt.addTo(*cmd);
  cmd->add_flag("--map", state->map, "Also compute the MAP assignment");
  cmd->add_flag("--json", state->json, "Print JSON (keys as in loci infer)");
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
