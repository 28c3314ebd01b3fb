// `loci search plan PROBLEM.json [--policy eq7|eq8|eq9|exhaustive] [--depth N] [--json]`:
// the action sequence under repeated failure for an explicit search problem
// (docs/object-search.md) and its expected cost by eq. (6). JSON form:
//   {"policy", "depth", "sequence": [action ids], "expected_cost", "ms_per_action", "stop"}.
// `loci search simulate [--rooms N] [--distributions K] [--max-depth D] [--seed S]
//   [--exhaustive-depth E] [--json] [--png FILE]`: the simulation of the paper's
// sec. VI-A (search/simulation.h): mean, standard deviation and time per action of every
// policy at every depth, and a PNG of expected cost against depth per policy (Fig. 1).
// `loci search problem` and `loci search run`: cli/search_commands.h.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "cli/search_commands.h"
#include "engine/base/stopwatch.h"
#include "search/planner.h"
#include "search/problem.h"
#include "search/simulation.h"
#include "viz/line_plot.h"

namespace loci::cli {

std::map<std::string, search::Policy> policyNames() {
  std::map<std::string, search::Policy> out;
  for (search::Policy p : search::kPolicies) out[search::toString(p)] = p;
  return out;
}

namespace {

using search::Policy;

struct PlanOptions {
  std::string problem;
  Policy policy = Policy::Eq8;
  std::size_t depth = 3;
  bool json = false;
};

struct SimulateOptions {
  search::SimulationParams sim;
  std::string png;
  bool json = false;
};

void runPlan(const PlanOptions& o) {
  const search::Problem problem = search::Problem::fromFile(o.problem);
  const search::Plan plan = search::Planner({o.policy, o.depth}).plan(problem);
  if (o.json) {
    nlohmann::ordered_json j;
    j["policy"] = search::toString(o.policy);
    j["depth"] = o.depth;
    j["sequence"] = nlohmann::ordered_json::array();
    for (std::size_t a : plan.sequence) j["sequence"].push_back(problem.action(a).id);
    j["expected_cost"] = plan.cost.expectedCost;
    j["ms_per_action"] = plan.msPerAction;
    j["stop"] = search::toString(plan.cost.stop);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "find " << problem.target() << " from " << problem.placeName(problem.startPlace()) << ": policy "
            << search::toString(o.policy) << ", depth " << o.depth << ", " << plan.sequence.size()
            << " actions, expected cost " << plan.cost.expectedCost << " (then " << search::toString(plan.cost.stop)
            << "), " << plan.msPerAction << " ms per action\n";
  int width = 8;
  for (std::size_t a : plan.sequence) width = std::max(width, static_cast<int>(problem.action(a).id.size()) + 2);
  std::cout << "   #  " << std::left << std::setw(width) << "action" << std::setw(12) << "room" << std::right
            << std::setw(11) << "p(success)" << std::setw(14) << "P(all failed)" << std::setw(12) << "cost so far"
            << "\n";
  for (std::size_t k = 0; k < plan.cost.steps.size(); ++k) {
    const search::SequenceStep& s = plan.cost.steps[k];
    const search::Action& a = problem.action(s.action);
    std::cout << std::setw(4) << k + 1 << "  " << std::left << std::setw(width) << a.id << std::setw(12)
              << problem.rooms()[a.room] << std::right << std::fixed << std::setprecision(4) << std::setw(11)
              << s.successProbability << std::setw(14) << s.failure << std::setprecision(2) << std::setw(12) << s.cost
              << std::defaultfloat << std::setprecision(6) << "\n";
  }
}

void writeFigure(const search::SimulationResult& r, const std::string& path) {
  std::vector<viz::LineSeries> series;
  for (Policy p : search::kPolicies) {
    viz::LineSeries s;
    s.name = search::toString(p);
    for (const search::SimulationRow& row : r.rows)
      if (row.policy == p) {
        s.x.push_back(static_cast<double>(row.depth));
        s.y.push_back(row.mean);
        s.spread.push_back(row.stddev / std::sqrt(static_cast<double>(r.distributions)));
      }
    if (!s.x.empty()) series.push_back(std::move(s));
  }
  viz::LinePlotParams p;
  p.title = "Expected search cost, " + std::to_string(r.rooms) + " rooms, " + std::to_string(r.distributions) +
            " priors (bars: standard error)";
  p.xLabel = "look-ahead depth n";
  p.yLabel = "mean expected cost";
  p.integerX = true;
  viz::LinePlot::writePng(path, series, p);
}

void runSimulate(SimulateOptions o) {
  const Stopwatch clock;
  std::size_t shown = 0;
  o.sim.progress = [&](std::size_t done, std::size_t total) {
    // Only runs longer than a second report, every 10%.
    if (10 * done / total > shown && clock.seconds() > 1) {
      shown = 10 * done / total;
      std::cerr << "loci search simulate: " << done << "/" << total << " plans (" << 10 * shown << "%)\n";
    }
  };
  const search::SimulationResult r = search::Simulation::run(o.sim);
  if (!o.png.empty()) writeFigure(r, o.png);
  if (o.json) {
    nlohmann::ordered_json j;
    j["rooms"] = r.rooms;
    j["distributions"] = r.distributions;
    j["seed"] = o.sim.seed;
    j["configurations"] = r.configurations;
    j["actions"] = r.actions;
    j["rows"] = nlohmann::ordered_json::array();
    for (const search::SimulationRow& row : r.rows)
      j["rows"].push_back({{"policy", search::toString(row.policy)},
                           {"depth", row.depth},
                           {"mean", row.mean},
                           {"std", row.stddev},
                           {"ms_per_action", row.msPerAction},
                           {"cpu_ms_per_action", row.cpuMsPerAction},
                           {"actions", row.meanActions}});
    j["png"] = o.png.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(o.png);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << r.rooms << " rooms (" << r.configurations << " configurations, " << r.actions << " actions), "
            << r.distributions << " random priors, seed " << o.sim.seed << "\n";
  std::cout << std::left << std::setw(12) << "policy" << std::right << std::setw(6) << "depth" << std::setw(12)
            << "mean cost" << std::setw(10) << "std" << std::setw(12) << "ms/action" << "\n";
  for (const search::SimulationRow& row : r.rows)
    std::cout << std::left << std::setw(12) << search::toString(row.policy) << std::right << std::setw(6) << row.depth
              << std::fixed << std::setprecision(1) << std::setw(12) << row.mean << std::setw(10) << row.stddev
              << std::setprecision(4) << std::setw(12) << row.msPerAction << std::defaultfloat << "\n";
  if (!o.png.empty()) std::cout << "wrote " << o.png << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  CLI::App* search =
      app.add_subcommand("search", "Object search: derive and plan explicit problems, simulate policies and episodes");
  search->require_subcommand(1);
  const auto names = policyNames();

  auto plan = std::make_shared<PlanOptions>();
  CLI::App* p = search->add_subcommand("plan", "The action sequence under repeated failure and its expected cost");
  p->add_option("problem", plan->problem, "explicit problem JSON (docs/object-search.md)")->required()->check(kReadableFile);
  p->add_option("--policy", plan->policy, "eq7, eq8, eq9 (decomposed, with that future cost) or exhaustive")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case).description(""))
      ->default_str("eq8");
  p->add_option("--depth", plan->depth, "look-ahead depth n")->check(CLI::Range(1, 64))->capture_default_str();
  p->add_flag("--json", plan->json, "print JSON instead of a table");
  p->callback([plan]() { runPlan(*plan); });

  auto sim = std::make_shared<SimulateOptions>();
  CLI::App* s = search->add_subcommand("simulate", "The paper's simulation: random priors, every policy and depth");
  s->add_option("--rooms", sim->sim.rooms, "rooms of the random environment")->check(CLI::Range(1, 100))->capture_default_str();
  s->add_option("--distributions", sim->sim.distributions, "random priors")->check(CLI::Range(1, 100000))->capture_default_str();
  s->add_option("--max-depth", sim->sim.maxDepth, "depths 1 to this")->check(CLI::Range(1, 12))->capture_default_str();
  s->add_option("--exhaustive-depth", sim->sim.exhaustiveMaxDepth, "deepest exhaustive search (it grows as A^depth)")
      ->check(CLI::Range(0, 12))
      ->capture_default_str();
  s->add_option("--seed", sim->sim.seed, "seed of the environment and the priors")->capture_default_str();
  s->add_option("--png", sim->png, "write expected cost against depth per policy (like the paper's Fig. 1)");
  s->add_flag("--json", sim->json, "print JSON instead of a table");
  s->callback([sim]() { runSimulate(*sim); });

  addSearchProblemCommand(*search);
  addSearchRunCommand(*search);
});

}  // namespace
}  // namespace loci::cli
