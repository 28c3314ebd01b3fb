#include "dsl/ground/chain_components.h"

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
  // Without directed edges no component has parents: nothing to normalise or check.
  if (!anyParents_) return 0;
  LOCI_REQUIRE(links_.size() == g.graph.numFactors(), "chain components: a factor of the graph was not recorded");
  Components cs = components(g);
  checkAcyclic(g, cs);
  std::size_t added = 0;
  for (const auto& [c, fs] : cs.factorsOf) {
    const auto& pa = cs.parentsOf[c];
    if (pa.empty()) continue;
    if (fs.size() == 1 && links_[fs[0]].selfNormalised) continue;
    addNormaliser(g, fs, pa, maxStates);
    added++;
  }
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

void ChainComponents::checkAcyclic(const GroundModel& g, Components& cs) const {
  std::map<VarId, int> mark;  // 0 new, 1 on the stack, 2 done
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
  };
  for (const auto& [c, fs] : cs.factorsOf)
    if (mark[c] == 0) dfs(c);
}

void ChainComponents::addNormaliser(GroundModel& g, const std::vector<std::size_t>& fs, const std::set<VarId>& pa,
                                    std::size_t maxStates) const {
  // Z(x_pa) = sum_{x_tau} prod_{a in A(tau)} phi_a(x_a), exactly.
  std::vector<std::size_t> cards;
  std::set<VarId> members;
  for (std::size_t fi : fs)
    for (VarId v : g.graph.factor(fi).vars()) members.insert(v);
  for (VarId v : members) cards.push_back(g.graph.variable(v).card());
  double states = 1.0;
  for (std::size_t k : cards) states *= static_cast<double>(k);
  const VarId some = *members.begin();
  if (states > static_cast<double>(maxStates))
    throw ModelTooLarge("chain component containing '" + g.graph.variable(some).name() + "' (" +
                        std::to_string(members.size()) + " variables with its parents) needs " +
                        std::to_string(static_cast<long double>(states)) + " joint states to compute Z(x_pa), above the limit of " +
                        std::to_string(maxStates) + "; refusing to normalise it approximately");
  Factor prod;
  for (std::size_t fi : fs) prod *= g.graph.factor(fi);
  Factor z = prod.sumMarginal(std::vector<VarId>(pa.begin(), pa.end()));
  for (auto& x : z.values()) x = x > 0.0 ? 1.0 / x : 1.0;  // Z = 0: the rows are already all zero
  const std::size_t first = fs.front();
  g.graph.addFactor(std::move(z));
  g.provenance.push_back(Provenance{std::make_shared<Declaration>(Declaration{"chain component of " + g.graph.variable(some).name(),
                                                                              g.provenance[first].pos()}),
                                    "", FactorRole::Normaliser});
}

}  // namespace loci::dsl
