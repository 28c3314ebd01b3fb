#include "learn/likelihood_group.h"

#include <cmath>
#include <limits>
#include <optional>

#include "engine/base/error.h"
#include "engine/graph/clamped_graph.h"
#include "engine/inference.h"

namespace loci::learn {

Likelihood::Group::Group(TrainingGroup& group) : g(&group) {
  const FactorGraph& graph = g->model.graph;
  const std::size_t nf = graph.numFactors();
  usesOf.assign(nf, {});
  wanted.assign(nf, false);
  for (std::size_t u = 0; u < uses().size(); ++u) usesOf[uses()[u].factor].push_back(u);
  for (std::size_t a = 0; a < nf; ++a)
    if (!usesOf[a].empty()) {
      dependent.push_back(a);
      wanted[a] = true;
    }
  for (const dsl::ChainComponent& c : g->model.components) {
    if (!c.normaliser) continue;
    bool depends = false;
    for (std::size_t a : c.factors) depends = depends || wanted[a];
    if (!depends) continue;
    normalised.push_back(&c);
    wanted[*c.normaliser] = true;
  }
  const auto& comps = g->model.components;
  componentOf.assign(graph.numVariables(), 0);
  childComponents.assign(comps.size(), {});
  for (std::size_t c = 0; c < comps.size(); ++c)
    for (VarId v : comps[c].variables) componentOf[v] = c;
  for (std::size_t c = 0; c < comps.size(); ++c)
    for (VarId p : comps[c].parents) {
      std::vector<std::size_t>& kids = childComponents[componentOf[p]];
      if (kids.empty() || kids.back() != c) kids.push_back(c);
    }
  logTables.resize(nf);
  for (std::size_t a = 0; a < nf; ++a)
    for (double x : graph.factor(a).values())
      logTables[a].push_back(x > 0.0 ? std::log(x) : -std::numeric_limits<double>::infinity());
}

std::vector<double> Likelihood::Group::localValues(const std::vector<double>& values) const {
  std::vector<double> out;
  for (std::size_t k : g->toValue) out.push_back(k == TrainingGroup::kUnread ? 1.0 : values[k]);
  return out;
}

bool Likelihood::Group::onlyAuxiliaryHidden(const BoundRecord& r) const {
  for (VarId v = 0; v < r.states.size(); ++v)
    if (r.states[v] == BoundRecord::kHidden && !g->model.auxiliary[v]) return false;
  return true;
}

void Likelihood::Group::completeAuxiliaries(BoundRecord& r, const std::string& where) const {
  Evidence e;
  for (VarId v = 0; v < r.states.size(); ++v)
    if (r.states[v] != BoundRecord::kHidden) e.clamp(v, r.states[v]);
  const ClampedGraph cg(g->model.graph, e);
  InferOptions o;
  o.map = true;
  std::optional<MapResult> m;
  try {
    if (cg.logConstant() > -std::numeric_limits<double>::infinity()) m = loci::infer(cg.graph(), {}, o).map;
  } catch (const InconsistentEvidence&) {
  }
  if (!m || !m->feasible) throw DataError(where, "the record contradicts the model's hard constraints");
  r.states = cg.expand(m->assignment);
}

std::vector<bool> Likelihood::Group::barrenFactors(const BoundRecord& r) const {
  const auto& comps = g->model.components;
  std::vector<bool> barren(comps.size(), false);
  // Children come after their parents' components: decide them first.
  for (std::size_t c = comps.size(); c-- > 0;) {
    const dsl::ChainComponent& cc = comps[c];
    bool b = cc.selfNormalised;
    for (VarId v : cc.variables) b = b && r.states[v] == BoundRecord::kHidden;
    for (std::size_t k : childComponents[c]) b = b && barren[k];
    barren[c] = b;
  }
  for (VarId v = 0; v < r.states.size(); ++v)
    if (r.states[v] == BoundRecord::kHidden && !barren[componentOf[v]]) return {};
  std::vector<bool> skip(g->model.graph.numFactors(), false);
  for (std::size_t c = 0; c < comps.size(); ++c)
    if (barren[c])
      for (std::size_t a : comps[c].factors) skip[a] = true;
  return skip;
}

std::string Likelihood::Group::zeroFactor(const std::vector<std::size_t>& x, const std::vector<bool>& skip) const {
  const FactorGraph& graph = g->model.graph;
  for (std::size_t a = 0; a < graph.numFactors(); ++a) {
    if (!skip.empty() && skip[a]) continue;
    const Factor& f = graph.factor(a);
    std::size_t idx = 0;
    for (VarId v : f.vars()) idx += x[v] * f.stride(v);
    if (f[idx] > 0.0) continue;
    const dsl::Provenance& p = g->model.provenance[a];
    return "the " + dsl::toString(p.role) + " factor of '" + p.templateName() + "'" +
           (p.bindings.empty() ? "" : " (" + p.bindings + ")") + " at " + p.pos().str();
  }
  return "a factor";
}

}  // namespace loci::learn
