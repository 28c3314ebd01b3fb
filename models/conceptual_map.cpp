#include "models/conceptual_map.h"

#include <chrono>
#include <cmath>

#include "engine/error.h"
#include "engine/junction_tree.h"

namespace loci {
namespace {

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

bool structural(const MapChange& c) {
  return !c.created.empty() || !c.removed.empty() || !c.linksAdded.empty() || !c.linksRemoved.empty();
}

}  // namespace

std::string toString(UpdateReport::Kind k) {
  switch (k) {
    case UpdateReport::Kind::None: return "none";
    case UpdateReport::Kind::Evidence: return "evidence";
    case UpdateReport::Kind::Structural: return "structural";
    case UpdateReport::Kind::Rebuild: return "rebuild";
  }
  return "?";
}

ConceptualMap::ConceptualMap(const DefaultKnowledge& knowledge, Params p)
    : knowledge_(knowledge), params_(std::move(p)), state_(&knowledge) {
  graph_ = ConceptualMapGraph::build(knowledge_, state_, params_.graph);
}

UpdateReport ConceptualMap::apply(const InstanceUpdate& u) {
  const double t0 = nowMs();
  const MapChange change = state_.apply(u);
  return update(change, t0);
}

UpdateReport ConceptualMap::applyAll(const std::vector<InstanceUpdate>& us) {
  const double t0 = nowMs();
  const MapChange change = state_.applyAll(us);
  return update(change, t0);
}

UpdateReport ConceptualMap::rebuild() {
  const double t0 = nowMs();
  UpdateReport r;
  r.kind = UpdateReport::Kind::Rebuild;
  graph_ = ConceptualMapGraph::build(knowledge_, state_, params_.graph);
  bp_ = std::make_unique<LoopyBP>(graph_.graph(), params_.bp);
  runBP(r);
  r.milliseconds = nowMs() - t0;
  return r;
}

UpdateReport ConceptualMap::update(const MapChange& change, double startedMs) {
  if (!params_.incremental || !bp_) {
    UpdateReport r = rebuild();
    r.milliseconds = nowMs() - startedMs;
    return r;
  }
  UpdateReport r;
  if (structural(change)) {
    r.kind = UpdateReport::Kind::Structural;
    ConceptualMapGraph next = ConceptualMapGraph::build(knowledge_, state_, params_.graph);
    auto bp = std::make_unique<LoopyBP>(next.graph(), params_.bp);
    // Carry every message over whose factor and variable exist by name in both graphs.
    const FactorGraph& og = graph_.graph();
    const FactorGraph& ng = next.graph();
    for (std::size_t a = 0; a < ng.numFactors(); ++a) {
      const Factor& f = ng.factor(a);
      if (f.arity() < 2) continue;
      const auto oa = graph_.factorIndex(next.factorKeys()[a]);
      if (!oa) continue;
      for (VarId v : f.vars()) {
        const auto ov = og.find(ng.variable(v).name());
        if (!ov) continue;
        bp->setMessage(a, v, bp_->message(*oa, *ov));
        ++r.seededMessages;
      }
    }
    graph_ = std::move(next);
    bp_ = std::move(bp);
  } else {
    const std::vector<AreaId> dirty = change.dirtyAreas();
    if (dirty.empty()) {
      r.kind = UpdateReport::Kind::None;
      r.areas = graph_.areas().size();
      r.milliseconds = nowMs() - startedMs;
      return r;
    }
    r.kind = UpdateReport::Kind::Evidence;
    // The graph keeps the current factors too (queries read it), BP its own copy.
    auto set = [&](std::size_t i, Factor f) {
      graph_.setFactor(i, f);
      bp_->setFactor(i, std::move(f));
    };
    for (AreaId a : dirty) {
      if (!graph_.hasArea(a)) continue;
      for (std::size_t p = 0; p < knowledge_.properties().size(); ++p)
        set(graph_.propertyEvidenceFactor(a, p),
            ConceptualMapGraph::propertyEvidence(knowledge_, state_, a, p, graph_.propertyVar(a, p)));
      for (std::size_t k = 0; k < knowledge_.objectClasses().size(); ++k)
        set(graph_.detectionFactor(a, k), ConceptualMapGraph::detectionEvidence(knowledge_, state_, a, k,
                                                                               graph_.countVar(a, k),
                                                                               params_.graph.maxCount));
    }
  }
  runBP(r);
  r.milliseconds = nowMs() - startedMs;
  return r;
}

void ConceptualMap::runBP(UpdateReport& r) {
  const double t0 = nowMs();
  result_ = bp_->run();
  r.bpMilliseconds = nowMs() - t0;
  r.iterations = result_.iterations;
  r.converged = result_.converged();
  r.areas = graph_.areas().size();
}

std::vector<double> ConceptualMap::categoryBelief(AreaId a) const {
  const VarId v = graph_.categoryVar(a);
  LOCI_REQUIRE(v < result_.marginals.size(), "conceptual map: no beliefs yet");
  return result_.marginals[v];
}

std::vector<double> ConceptualMap::propertyBelief(AreaId a, const std::string& property) const {
  for (std::size_t p = 0; p < knowledge_.properties().size(); ++p)
    if (knowledge_.properties()[p].name() == property) return result_.marginals.at(graph_.propertyVar(a, p));
  throw InvalidArgument("conceptual map: unknown property '" + property + "'");
}

std::size_t ConceptualMap::classIndex(const std::string& objectClass) const {
  for (std::size_t k = 0; k < knowledge_.objectClasses().size(); ++k)
    if (knowledge_.objectClasses()[k].name() == objectClass) return k;
  throw InvalidArgument("conceptual map: unknown object class '" + objectClass + "'");
}

std::vector<double> ConceptualMap::countBelief(AreaId a, const std::string& objectClass) const {
  return result_.marginals.at(graph_.countVar(a, classIndex(objectClass)));
}

double ConceptualMap::presence(AreaId a, const std::string& objectClass) const {
  return 1.0 - countBelief(a, objectClass).at(0);
}

double ConceptualMap::presenceGivenCategory(const std::string& objectClass, const std::string& category) const {
  return knowledge_.objectClass(objectClass).presence(knowledge_.categoryIndexOrThrow(category));
}

MapLabelling ConceptualMap::mapLabelling() const {
  // The category graph with each area's leaves summed out into a unary:
  //   u_a(c) = prod_P sum_x p(x | c) e_P(x) * prod_k sum_n p(n | c) e_k(n).
  const FactorGraph& g = graph_.graph();
  FactorGraph cg;
  std::map<AreaId, VarId> cv;
  for (AreaId a : graph_.areas()) {
    const VarId c = graph_.categoryVar(a);
    const VarId id = cg.addVariable(g.variable(c));
    cv[a] = id;
    Factor u = Factor::constant({c}, {knowledge_.numCategories()}, 1.0);
    auto fold = [&](VarId leaf) {
      Factor joint = Factor::constant({leaf}, {g.variable(leaf).card()}, 1.0);
      for (std::size_t fi : g.factorsOf(leaf)) joint = joint * g.factor(fi);
      Factor m = joint.sumOut(leaf);
      const double mx = m.maxValue();
      LOCI_REQUIRE(mx > 0.0, "conceptual map: evidence of " + g.variable(leaf).name() + " is impossible");
      for (double& x : m.values()) x /= mx;
      u = u * m;
    };
    for (std::size_t p = 0; p < knowledge_.properties().size(); ++p) fold(graph_.propertyVar(a, p));
    for (std::size_t k = 0; k < knowledge_.objectClasses().size(); ++k) fold(graph_.countVar(a, k));
    cg.addFactor(Factor({id}, {knowledge_.numCategories()}, u.values()));
  }
  for (const auto& l : graph_.links()) {
    const Factor& f = g.factor(l.factor);
    cg.addFactor(Factor({cv.at(l.a), cv.at(l.b)}, f.cards(), f.values()));
  }
  MapLabelling out;
  std::vector<std::size_t> assignment;
  try {
    JunctionTree::Params jp;
    jp.marginals = false;
    jp.factorMarginals = false;
    jp.map = true;
    jp.maxCliqueEntries = params_.exactMapMaxCliqueEntries;
    const InferenceResult r = JunctionTree(jp).run(cg);
    assignment = r.map.value().assignment;
    out.exact = true;
  } catch (const ModelTooLarge&) {
    BPParams bp = params_.bp;
    bp.semiring = BPSemiring::MaxProduct;
    const InferenceResult r = LoopyBP(cg, bp).run();
    assignment = r.map.value().assignment;
  }
  for (const auto& [a, id] : cv) out.category[a] = assignment.at(id);
  return out;
}

}  // namespace loci
