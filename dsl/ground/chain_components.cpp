#include "dsl/ground/chain_components.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <string>

#include "engine/base/error.h"

namespace loci::dsl {

namespace {

VarId find(std::vector<VarId>& parent, VarId v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

void ChainComponents::add(std::vector<VarId> children, std::vector<VarId> parents, bool selfNormalised) {
  anyParents_ = anyParents_ || !parents.empty();
  links_.push_back(FactorLinks{std::move(children), std::move(parents), selfNormalised, false});
}

void ChainComponents::addUndirected() { links_.push_back(FactorLinks{{}, {}, false, true}); }

void ChainComponents::fail(const SourcePos& pos, const std::string& msg) const {
  throw GroundingError(pos, msg, m_.source(pos.file));
}

const std::vector<VarId>& ChainComponents::childrenOf(const GroundModel& g, std::size_t fi) const {
  return links_[fi].childrenAreScope ? g.graph.factor(fi).vars() : links_[fi].children;
}

// The chain components: a union-find over the variables joined by the factors'
// children, each component's factors and its parents outside it.
struct ChainComponents::Components {
  std::vector<VarId> parent;                            // union-find; find() gives the root
  std::map<VarId, std::vector<std::size_t>> factorsOf;  // component root -> factors
  std::map<VarId, std::set<VarId>> parentsOf;           // component root -> parents
};

std::size_t ChainComponents::normalise(GroundModel& g, std::size_t maxStates) const {
  LOCI_REQUIRE(links_.size() == g.graph.numFactors(), "chain components: a factor of the graph was not recorded");
  Components cs = components(g);
  // Without directed edges no component has parents: nothing to order or normalise.
  std::vector<VarId> order;
  if (anyParents_) order = topologicalOrder(g, cs);
  std::map<VarId, ChainComponent> byRoot;
  std::size_t added = 0;
  for (const auto& [c, fs] : cs.factorsOf) {
    const auto& pa = cs.parentsOf[c];
    ChainComponent& comp = byRoot[c];
    comp.factors = fs;
    comp.parents.assign(pa.begin(), pa.end());
    comp.selfNormalised = fs.size() == 1 && links_[fs[0]].selfNormalised;
    if (pa.empty() || comp.selfNormalised) continue;
    comp.normaliser = g.graph.numFactors();
    addNormaliser(g, fs, pa, maxStates);
    added++;
  }
  for (VarId v = 0; v < g.graph.numVariables(); ++v) byRoot[find(cs.parent, v)].variables.push_back(v);
  if (!anyParents_)
    for (const auto& [c, comp] : byRoot) order.push_back(c);
  // Components without factors (variables no table mentions) have no parents: first.
  const std::set<VarId> placed(order.begin(), order.end());
  for (auto& [c, comp] : byRoot)
    if (!placed.count(c)) g.components.push_back(std::move(comp));
  for (VarId c : order) g.components.push_back(std::move(byRoot[c]));
  return added;
}

ChainComponents::Components ChainComponents::components(const GroundModel& g) const {
  Components cs;
  auto& parent = cs.parent;
  parent.resize(g.graph.numVariables());
  std::iota(parent.begin(), parent.end(), VarId{0});
  for (std::size_t fi = 0; fi < links_.size(); ++fi) {
    const auto& children = childrenOf(g, fi);
    for (std::size_t i = 1; i < children.size(); ++i) parent[find(parent, children[i])] = find(parent, children[0]);
  }
  for (std::size_t fi = 0; fi < links_.size(); ++fi) {
    const auto& l = links_[fi];
    const auto& children = childrenOf(g, fi);
    if (children.empty()) continue;
    const VarId c = find(parent, children[0]);
    cs.factorsOf[c].push_back(fi);
    for (VarId p : l.parents) {
      if (find(parent, p) == c)
        fail(g.provenance[fi].pos(), "directed edge " + g.graph.variable(p).name() + " -> " +
                                         g.graph.variable(children[0]).name() +
                                         " inside one chain component (undirected factors also join them)");
      cs.parentsOf[c].insert(p);
    }
  }
  return cs;
}

std::vector<VarId> ChainComponents::topologicalOrder(const GroundModel& g, Components& cs) const {
  std::map<VarId, int> mark;  // 0 new, 1 on the stack, 2 done
  std::vector<VarId> order;   // postorder: a component after its parents' components
  std::function<void(VarId)> dfs = [&](VarId c) {
    mark[c] = 1;
    for (VarId p : cs.parentsOf[c]) {
      const VarId pc = find(cs.parent, p);
      if (mark[pc] == 1) {
        const std::size_t fi = cs.factorsOf[c].front();
        fail(g.provenance[fi].pos(), "directed cycle between chain components through " + g.graph.variable(p).name());
      }
      if (mark[pc] == 0) dfs(pc);
    }
    mark[c] = 2;
    order.push_back(c);
  };
  for (const auto& [c, fs] : cs.factorsOf)
    if (mark[c] == 0) dfs(c);
  return order;
}

Factor ChainComponents::normaliserTable(const FactorGraph& g, const std::vector<std::size_t>& fs,
                                        const std::vector<VarId>& pa, std::size_t maxStates) {
  // Z(x_pa) = sum_{x_tau} prod_{a in A(tau)} phi_a(x_a), exactly.
  std::set<VarId> members;
  for (std::size_t fi : fs)
    for (VarId v : g.factor(fi).vars()) members.insert(v);
  double states = 1.0;
  for (VarId v : members) states *= static_cast<double>(g.variable(v).card());
  if (states > static_cast<double>(maxStates)) {
    const VarId some = *members.begin();
    throw ModelTooLarge("chain component containing '" + g.variable(some).name() + "' (" +
                        std::to_string(members.size()) + " variables with its parents) needs " +
                        std::to_string(static_cast<long double>(states)) + " joint states to compute Z(x_pa), above the limit of " +
                        std::to_string(maxStates) + "; refusing to normalise it approximately");
  }
  Factor prod;
  for (std::size_t fi : fs) prod *= g.factor(fi);
  Factor z = prod.sumMarginal(pa);
  for (auto& x : z.values()) x = x > 0.0 ? 1.0 / x : 1.0;  // Z = 0: the rows are already all zero
  return z;
}

void ChainComponents::addNormaliser(GroundModel& g, const std::vector<std::size_t>& fs, const std::set<VarId>& pa,
                                    std::size_t maxStates) const {
  Factor z = normaliserTable(g.graph, fs, std::vector<VarId>(pa.begin(), pa.end()), maxStates);
  const std::size_t first = fs.front();
  VarId some = *pa.begin();  // the smallest variable of the component with its parents, as in the message above
  for (std::size_t fi : fs) some = std::min(some, g.graph.factor(fi).vars().front());
  g.graph.addFactor(std::move(z));
  g.provenance.push_back(Provenance{std::make_shared<Declaration>(Declaration{"chain component of " + g.graph.variable(some).name(),
                                                                              g.provenance[first].pos()}),
                                    "", FactorRole::Normaliser});
}

}  // namespace loci::dsl
