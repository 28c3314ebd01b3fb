// `loci sample MODEL... --instances FILE.json [--kb FILE]... --records N --seed S
// [--hide VAR]... --out DATA.json [--burn-in N] [--thinning N]`: draw records from a
// model (forward over chain components, Gibbs inside large ones; docs/learning.md),
// written in the form `loci learn --data` reads.
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

#include "cli/command_registry.h"
#include "cli/model_inputs.h"
#include "engine/base/error.h"
#include "learn/learning_data.h"
#include "learn/model_sampler.h"

namespace loci::cli {
namespace {

struct SampleCommand {
  ModelInputs inputs;
  std::string out;
  std::size_t records = 100, burnIn = 200, thinning = 20;
  std::uint64_t seed = 1;
  std::vector<std::string> hide;

  // The variables left out: ground variable names, or templates (all their variables).
  std::set<VarId> hidden(const dsl::GroundModel& g) const {
    std::set<VarId> left;
    for (const auto& h : hide) {
      if (const auto v = g.graph.find(h)) {
        left.insert(*v);
        continue;
      }
      bool any = false;
      for (VarId v = 0; v < g.graph.numVariables(); ++v)
        if (g.variableTemplate[v] == h && !g.auxiliary[v]) {
          left.insert(v);
          any = true;
        }
      if (!any) throw CLI::ValidationError("--hide", "'" + h + "' is neither a ground variable nor a variable template");
    }
    return left;
  }

  void run() const {
    const dsl::GroundModel g = inputs.ground();
    const std::set<VarId> leftOut = hidden(g);
    inputs.timings.stage("solve");
    learn::ModelSamplerParams p;
    p.seed = seed;
    p.gibbs.burnIn = burnIn;
    p.gibbs.thinning = thinning;
    learn::ModelSampler sampler(g, p);
    learn::LearningData data;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < records; ++i) {
      const std::vector<std::size_t> x = sampler.draw();
      learn::DataRecord r;
      for (VarId v = 0; v < x.size(); ++v)
        if (!g.auxiliary[v] && !leftOut.count(v)) r.assignment[g.graph.variable(v).name()] = g.graph.variable(v).states()[x[v]];
      data.add(std::move(r));
      if (records >= 1000 && 10 * (i + 1) / records > shown) {
        shown = 10 * (i + 1) / records;
        std::cerr << "loci sample: " << i + 1 << "/" << records << " records\n";
      }
    }
    inputs.timings.stage("write");
    std::ofstream f(out);
    if (!f) throw InvalidArgument("--out: cannot write '" + out + "'");
    f << data.toJson().dump(1) << "\n";
    std::cout << "wrote " << records << " records of " << g.graph.numVariables() - leftOut.size() << " variables to " << out
              << " (" << sampler.forwardComponents() << " components forward, " << sampler.exactComponents()
              << " exact, " << sampler.gibbsComponents() << " by Gibbs)\n";
    inputs.timings.report();
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<SampleCommand>();
  auto* cmd = app.add_subcommand("sample", "Draw records from a model, as `loci learn --data` reads them");
  state->inputs.addOptions(*cmd, true);
  cmd->add_option("--records", state->records, "How many records")->capture_default_str();
  cmd->add_option("--seed", state->seed, "Seed of the draws")->capture_default_str();
  cmd->add_option("--hide", state->hide, "Leave out a ground variable or all of a template's (repeatable)");
  cmd->add_option("--out", state->out, "The data file to write (JSON)")->required();
  cmd->add_option("--burn-in", state->burnIn, "Gibbs sweeps before a chain's first record")->capture_default_str();
  cmd->add_option("--thinning", state->thinning, "Gibbs sweeps between records")->capture_default_str();
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
