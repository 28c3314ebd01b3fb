#include "engine/exact/calibrated_tree.h"

#include <algorithm>
#include <optional>

#include "engine/base/error.h"
#include "engine/base/thread_pool.h"
#include "engine/exact/clique_tables.h"
#include "engine/exact/clique_tree.h"

namespace loci {

// The conditioned graph, its tree and tables (which refer to both), at stable addresses.
struct CalibratedTree::State {
  FactorGraph gc;
  EliminationOrder order;
  CliqueTree tree;
  jt::CliqueTables tables;
  std::vector<std::vector<std::size_t>> nodesOf;  // per variable, the cliques holding it
  double logZ = 0.0;

  State(FactorGraph g, EliminationOrder o)
      : gc(std::move(g)), order(std::move(o)), tree(gc, order), tables(gc, tree), nodesOf(gc.numVariables()) {
    for (std::size_t c = 0; c < tree.nodes().size(); ++c)
      for (VarId v : tree.nodes()[c].vars) nodesOf[v].push_back(c);
  }
};

CalibratedTree::CalibratedTree(const FactorGraph& g, const Evidence& e, JunctionTreeParams p) {
  FactorGraph gc = e.empty() ? g : condition(g, e);
  const JunctionTree jt(p);
  EliminationOrder order = jt.plan(gc);
  jt.checkLimits(order);
  s_ = std::make_unique<State>(std::move(gc), std::move(order));
  std::optional<ThreadPool> pool;
  if (ThreadPool::resolve(p.threads) > 1) pool.emplace(p.threads);
  if (!s_->tables.sumProduct(s_->logZ, pool ? &*pool : nullptr))
    throw InconsistentEvidence("calibrated junction tree: " + zeroProbabilityReason(g, e));
}

CalibratedTree::~CalibratedTree() = default;
CalibratedTree::CalibratedTree(CalibratedTree&&) noexcept = default;
CalibratedTree& CalibratedTree::operator=(CalibratedTree&&) noexcept = default;

double CalibratedTree::logZ() const { return s_->logZ; }
std::size_t CalibratedTree::numVariables() const { return s_->gc.numVariables(); }

std::size_t CalibratedTree::smallestHolding(const std::vector<VarId>& scope) const {
  for (VarId v : scope)
    LOCI_REQUIRE(v < s_->gc.numVariables(), "calibrated junction tree: unknown variable id " + std::to_string(v));
  LOCI_REQUIRE(!scope.empty(), "calibrated junction tree: a marginal needs at least one variable");
  const auto& nodes = s_->tree.nodes();
  std::size_t best = CliqueTree::kNone;
  for (std::size_t c : s_->nodesOf[scope.front()]) {
    const auto& nv = nodes[c].vars;
    const bool all = std::all_of(scope.begin(), scope.end(),
                                 [&](VarId v) { return std::find(nv.begin(), nv.end(), v) != nv.end(); });
    if (all && (best == CliqueTree::kNone || nodes[c].size < nodes[best].size)) best = c;
  }
  return best;
}

bool CalibratedTree::holdsJointly(const std::vector<VarId>& scope) const {
  return smallestHolding(scope) != CliqueTree::kNone;
}

Factor CalibratedTree::joint(const std::vector<VarId>& scope) const {
  const std::size_t c = smallestHolding(scope);
  if (c == CliqueTree::kNone)
    throw InvalidArgument("calibrated junction tree: no clique holds all of the " + std::to_string(scope.size()) +
                          " variables asked for jointly");
  const CliqueTree::Node& node = s_->tree.nodes()[c];
  const double* t = s_->tables.cliqueTable(c);
  const Factor clique(node.vars, node.cards, std::vector<double>(t, t + node.size));
  return clique.sumMarginal(scope).normalized();
}

std::vector<double> CalibratedTree::marginal(VarId v) const { return joint({v}).values(); }

}  // namespace loci
