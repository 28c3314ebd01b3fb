// `loci query MODEL... --instances FILE.json [--kb FILE] [--query TERM ...]
// [--method jt|bp|bf] [--map] [--json]`: marginals (and MAP) of ground variables.
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "cli/command_registry.h"
#include "cli/model_inputs.h"
#include "engine/base/error.h"
#include "engine/inference.h"
#include "engine/io/result_json.h"

namespace loci::cli {
namespace {

struct QueryCommand {
  ModelInputs inputs;
  std::vector<std::string> queries;
  Method method = Method::JunctionTree;
  bool map = false;
  bool json = false;

  void run() const {
    runReportingModelErrors([&] {
      const dsl::GroundModel g = inputs.ground();
      std::vector<VarId> ids;
      for (const auto& q : queries) {
        auto v = g.graph.find(q);
        if (!v) throw InvalidArgument("--query: the grounding has no variable '" + q + "'");
        ids.push_back(*v);
      }
      if (queries.empty()) ids = g.modelVariables();  // auxiliaries are not part of the answer
      InferOptions options;
      options.method = method;
      options.map = map;
      inputs.timings.stage("solve");
      const InferenceResult r = infer(g.graph, Evidence{}, options);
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
    });
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<QueryCommand>();
  auto* cmd = app.add_subcommand("query", "Marginals (and MAP) of a grounded model");
  state->inputs.addOptions(*cmd, true);
  cmd->add_option("--query", state->queries, "Ground variable, e.g. On(A,B) or category(area3); repeatable (default: all)");
  const std::map<std::string, Method> methods{
      {"jt", Method::JunctionTree}, {"bp", Method::LoopyBP}, {"bf", Method::BruteForce}};
  cmd->add_option("--method", state->method, "Inference method: jt (exact), bp (loopy BP) or bf (enumeration)")
      ->transform(CLI::CheckedTransformer(methods, CLI::ignore_case));
  cmd->add_flag("--map", state->map, "Also compute the MAP assignment");
  cmd->add_flag("--json", state->json, "Print JSON (keys as in loci infer)");
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
