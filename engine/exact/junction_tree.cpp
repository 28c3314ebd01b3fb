#include "engine/exact/junction_tree.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "engine/base/thread_pool.h"
#include "engine/exact/clique_tables.h"
#include "engine/exact/clique_tree.h"
#include "engine/exact/marginal_server.h"
#include "engine/graph/interaction_graph.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

std::string sci(double x) {
  std::ostringstream os;
  os << std::setprecision(3) << x;
  return os.str();
}

[[noreturn]] void inconsistent(const FactorGraph& g, const Evidence& e) {
  throw InconsistentEvidence("junction tree: " + zeroProbabilityReason(g, e));
}

// The order for the (conditioned) model; greedy heuristics give up above the table limit.
EliminationOrder orderFor(const FactorGraph& model, const JunctionTreeParams& params) {
  EliminationOrderParams op = params.ordering;
  op.giveUpAboveEntries = std::min(op.giveUpAboveEntries, params.maxCliqueEntries);
  return EliminationOrder::compute(InteractionGraph(model), model.cards(), op);
}

// Variable and factor marginals (after sumProduct) into r. Every marginal comes from the
// smallest clique holding its scope; each clique serves all of its targets together.
// g and e are the caller's model and evidence, gc the conditioned model the tree is of.
void serveMarginals(const FactorGraph& g, const Evidence& e, const FactorGraph& gc, const CliqueTree& tree,
                    jt::CliqueTables& tables, bool factorMarginals, InferenceResult& r) {
  std::vector<std::vector<std::size_t>> nodesOf(gc.numVariables());
  for (std::size_t c = 0; c < tree.nodes().size(); ++c)
    for (VarId v : tree.nodes()[c].vars) nodesOf[v].push_back(c);
  auto smallestHolding = [&](const std::vector<VarId>& scope) {
    std::size_t best = CliqueTree::kNone;
    for (std::size_t c : nodesOf[scope.front()]) {
      const auto& nv = tree.nodes()[c].vars;
      const bool all = std::all_of(scope.begin(), scope.end(),
                                   [&](VarId v) { return std::find(nv.begin(), nv.end(), v) != nv.end(); });
      if (all && (best == CliqueTree::kNone || tree.nodes()[c].size < tree.nodes()[best].size)) best = c;
    }
    return best;
  };
  const std::size_t nf = factorMarginals ? g.numFactors() : 0;
  std::vector<Factor> varMarg(gc.numVariables()), facMarg(nf, Factor::scalar(1.0));
  std::vector<MarginalTarget> targets;
  targets.reserve(gc.numVariables() + nf);
  std::vector<std::vector<MarginalTarget*>> perNode(tree.nodes().size());
  for (VarId v = 0; v < gc.numVariables(); ++v) targets.push_back({{v}, &varMarg[v]});
  for (std::size_t a = 0; a < nf; ++a)
    if (gc.factor(a).arity() > 0) targets.push_back({gc.factor(a).vars(), &facMarg[a]});  // condition() keeps indices
  for (MarginalTarget& t : targets) perNode[smallestHolding(t.scope)].push_back(&t);
  tables.marginals(perNode);  // max-product rebuilds the tables it needs
  r.marginals.resize(gc.numVariables());
  for (VarId v = 0; v < gc.numVariables(); ++v) r.marginals[v] = varMarg[v].values();
  for (std::size_t a = 0; a < nf; ++a) {
    Factor m = std::move(facMarg[a]);
    // Clamped variables left the conditioned scope: their marginal is the clamp.
    for (VarId v : g.factor(a).vars()) {
      auto it = e.hard().find(v);
      if (it == e.hard().end()) continue;
      const std::size_t card = g.variable(v).card();
      std::vector<double> delta(card, 0.0);
      delta[it->second] = 1.0;
      m *= Factor({v}, {card}, std::move(delta));
    }
    r.factorMarginals.push_back(std::move(m));
  }
}

}  // namespace

void JunctionTree::checkLimits(const EliminationOrder& order) const {
  const EliminationCost& cost = order.cost();
  if (cost.maxCliqueEntries > params_.maxCliqueEntries)
    throw ModelTooLarge("junction tree: the largest clique table would have " + sci(cost.maxCliqueEntries) +
                        " entries (induced width " + std::to_string(cost.width) + ", " + toString(order.method()) +
                        " order), above the limit of " + sci(params_.maxCliqueEntries) + " entries");
  if (cost.totalEntries > params_.maxTotalEntries)
    throw ModelTooLarge("junction tree: the clique tables would have " + sci(cost.totalEntries) +
                        " entries in total (largest " + sci(cost.maxCliqueEntries) + ", induced width " +
                        std::to_string(cost.width) + "), above the limit of " + sci(params_.maxTotalEntries));
}

EliminationOrder JunctionTree::plan(const FactorGraph& g, const Evidence& e) const {
  const FactorGraph gc = e.empty() ? FactorGraph() : condition(g, e);
  return orderFor(e.empty() ? g : gc, params_);
}

InferenceResult JunctionTree::run(const FactorGraph& g, const Evidence& e) const {
  const Stopwatch clock;
  std::optional<FactorGraph> conditioned;
  if (!e.empty()) conditioned = condition(g, e);
  const FactorGraph& gc = conditioned ? *conditioned : g;

  const EliminationOrder order = orderFor(gc, params_);
  checkLimits(order);
  const CliqueTree tree(gc, order);
  jt::CliqueTables tables(gc, tree);
  if (params_.progress) {
    JunctionTreeProgress p;
    for (const auto& node : tree.nodes()) p.total += static_cast<double>(node.size);
    p.total *= (params_.marginals ? 2.0 : 0.0) + (params_.map ? 1.0 : 0.0);
    params_.progress(p);
    tables.onProgress([p, &report = params_.progress](std::size_t entries) mutable {
      p.done += static_cast<double>(entries);
      report(p);
    });
  }
  InferenceResult r;
  r.method = "jt";
  r.stop = StopReason::Exact;
  if (params_.marginals) {
    double logZ = 0.0;
    std::optional<ThreadPool> pool;
    if (ThreadPool::resolve(params_.threads) > 1) pool.emplace(params_.threads);
    if (!tables.sumProduct(logZ, pool ? &*pool : nullptr)) inconsistent(g, e);
    r.logZ = logZ;
    serveMarginals(g, e, gc, tree, tables, params_.factorMarginals, r);
  }
  if (params_.map) {
    MapResult map;
    if (!tables.maxProduct(map.assignment)) inconsistent(g, e);
    map.logScore = gc.logScore(map.assignment);
    map.feasible = map.logScore != kNegInf;
    map.exact = true;
    if (r.logZ) map.logProbability = map.logScore - *r.logZ;
    r.map = std::move(map);
  }
  r.seconds = clock.seconds();
  return r;
}

}  // namespace loci
