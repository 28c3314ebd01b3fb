#include "map/conceptual_map.h"
#include "engine/base/stopwatch.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"
#include "engine/exact/junction_tree.h"

namespace loci {
namespace {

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
    : knowledge_(knowledge), params_(std::move(p)), tables_(knowledge, params_.graph.maxCount), state_(&knowledge) {}

UpdateReport ConceptualMap::apply(const InstanceUpdate& u) {
  const Stopwatch clock;
  const MapChange change = state_.apply(u);
  return update(change, clock);
}

UpdateReport ConceptualMap::applyAll(const std::vector<InstanceUpdate>& us) {
  const Stopwatch clock;
  const MapChange change = state_.applyAll(us);
  return update(change, clock);
}

void ConceptualMap::sumOut(AreaId a) { leaves_.insert_or_assign(a, AreaLeaves::compute(knowledge_, state_, tables_, a)); }

UpdateReport ConceptualMap::rebuild() {
  const Stopwatch clock;
  UpdateReport r;
  r.kind = UpdateReport::Kind::Rebuild;
  full_.reset();
  fullResult_.reset();
  bp_.reset();  // if summing out throws, the next update rebuilds again
  leaves_.clear();
  for (const MapArea& area : state_.segmentation().areas()) sumOut(area.id);
  r.areasSummedOut = leaves_.size();
  cat_ = CategoryGraph::build(knowledge_, tables_, leaves_, state_.segmentation().links());
  bp_ = std::make_unique<LoopyBP>(cat_.graph(), params_.bp);
  runBP(r);
  r.milliseconds = clock.milliseconds();
  return r;
}

UpdateReport ConceptualMap::update(const MapChange& change, const Stopwatch& clock) {
  if (!params_.incremental || !bp_) {
    UpdateReport r = rebuild();
    r.milliseconds = clock.milliseconds();
    return r;
  }
  UpdateReport r;
  full_.reset();
  fullResult_.reset();
  try {
    if (structural(change))
      updateStructure(change, r);
    else
      updateEvidence(change, r);
  } catch (...) {
    bp_.reset();  // the leaves or messages may be half-updated: the next update rebuilds
    throw;
  }
  if (r.kind != UpdateReport::Kind::None) runBP(r);
  r.areas = cat_.areas().size();
  r.milliseconds = clock.milliseconds();
  return r;
}

void ConceptualMap::updateStructure(const MapChange& change, UpdateReport& r) {
  r.kind = UpdateReport::Kind::Structural;
  for (AreaId a : change.removed) leaves_.erase(a);
  for (AreaId a : change.dirtyAreas()) sumOut(a), ++r.areasSummedOut;
  const bool inPlace = params_.inPlaceStructure && state_.segmentation().areas().size() >= params_.inPlaceMinAreas;
  if (!inPlace || !editStructure(change, r)) rebuildStructure(r);
}

bool ConceptualMap::editStructure(const MapChange& change, UpdateReport& r) {
  const MapSegmentation& seg = state_.segmentation();
  const double factors = static_cast<double>(cat_.graph().numFactors());
  if (static_cast<double>(cat_.deadFactors()) > params_.compactDeadShare * factors) return false;
  // The leaves must match the new segmentation, and new areas need new names.
  if (seg.areas().size() != leaves_.size()) return false;
  for (AreaId a : change.created)
    if (!leaves_.count(a) || cat_.graph().find(ConceptualMapGraph::categoryName(a))) return false;
  try {
    for (const auto& [a, b] : change.linksRemoved) {
      const std::size_t f = cat_.removeLink(a, b);
      bp_->setFactor(f, cat_.graph().factor(f));
    }
    for (AreaId a : change.removed) {
      const std::size_t u = cat_.removeArea(a);
      bp_->setFactor(u, cat_.graph().factor(u));
    }
    const std::size_t n0 = cat_.graph().numVariables(), nf0 = cat_.graph().numFactors();
    for (AreaId a : change.created) cat_.addArea(a, leaves_.at(a).unary);
    for (const auto& [a, b] : change.linksAdded) cat_.addLink(a, b);
    const auto& vars = cat_.graph().variables();
    const auto& fs = cat_.graph().factors();
    bp_->extend({vars.begin() + static_cast<std::ptrdiff_t>(n0), vars.end()},
                {fs.begin() + static_cast<std::ptrdiff_t>(nf0), fs.end()});
    for (AreaId a : change.dirtyAreas()) {
      if (std::find(change.created.begin(), change.created.end(), a) != change.created.end()) continue;
      const std::size_t i = cat_.setUnary(a, leaves_.at(a).unary);
      bp_->setFactor(i, cat_.graph().factor(i));
    }
  } catch (const InvalidArgument&) {
    return false;  // a change the graph does not match: rebuilt from the segmentation
  }
  if (cat_.areas().size() != seg.areas().size() || cat_.links().size() != seg.links().size()) return false;
  r.seededMessages = 2 * (cat_.links().size() - change.linksAdded.size());
  r.inPlace = true;
  return true;
}

void ConceptualMap::rebuildStructure(UpdateReport& r) {
  // The leaves must match the new segmentation: the check against it also covers
  // merges and splits.
  const std::vector<MapArea>& areas = state_.segmentation().areas();
  if (areas.size() != leaves_.size() ||
      std::any_of(areas.begin(), areas.end(), [&](const MapArea& m) { return leaves_.count(m.id) == 0; })) {
    std::map<AreaId, AreaLeaves> kept;
    for (const MapArea& m : areas) {
      auto it = leaves_.find(m.id);
      if (it != leaves_.end()) {
        kept.emplace(m.id, std::move(it->second));
      } else {
        kept.emplace(m.id, AreaLeaves::compute(knowledge_, state_, tables_, m.id));
        ++r.areasSummedOut;
      }
    }
    leaves_ = std::move(kept);
  }
  CategoryGraph next = CategoryGraph::build(knowledge_, tables_, leaves_, state_.segmentation().links());
  auto bp = std::make_unique<LoopyBP>(next.graph(), params_.bp);
  // Carry every link message over whose link existed before.
  r.seededMessages = 0;
  for (const CategoryGraph::Link& l : next.links()) {
    const auto old = cat_.linkFactor(l.a, l.b);
    // A failed in-place edit may have left links in cat_ that BP never got.
    if (!old || *old >= bp_->graph().numFactors()) continue;
    for (AreaId a : {l.a, l.b}) {
      bp->setMessage(l.factor, next.var(a), bp_->message(*old, cat_.var(a)));
      ++r.seededMessages;
    }
  }
  cat_ = std::move(next);
  bp_ = std::move(bp);
}

void ConceptualMap::updateEvidence(const MapChange& change, UpdateReport& r) {
  const std::vector<AreaId> dirty = change.dirtyAreas();
  if (dirty.empty()) {
    r.kind = UpdateReport::Kind::None;
    return;
  }
  r.kind = UpdateReport::Kind::Evidence;
  for (AreaId a : dirty) {
    if (!cat_.hasArea(a)) continue;
    sumOut(a);
    ++r.areasSummedOut;
    const std::vector<double>& u = leaves_.at(a).unary;
    // The category graph keeps the current unary too (the MAP labelling reads it).
    const std::size_t i = cat_.setUnary(a, u);
    bp_->setFactor(i, cat_.graph().factor(i));
  }
}

void ConceptualMap::runBP(UpdateReport& r) {
  const Stopwatch clock;
  catResult_ = bp_->run();
  r.bpMilliseconds = clock.milliseconds();
  r.iterations = catResult_.iterations;
  r.converged = catResult_.converged();
  r.areas = cat_.areas().size();
}

const ConceptualMapGraph& ConceptualMap::graph() const {
  if (!full_) full_ = ConceptualMapGraph::build(knowledge_, state_, params_.graph);
  return *full_;
}

const InferenceResult& ConceptualMap::result() const {
  if (fullResult_) return *fullResult_;
  const ConceptualMapGraph& g = graph();
  InferenceResult r = catResult_;  // how the run ended; the beliefs follow per variable
  r.factorMarginals.clear();
  r.marginals.assign(g.graph().numVariables(), {});
  const std::size_t np = knowledge_.properties().size();
  for (AreaId a : cat_.areas()) {
    r.marginals[g.categoryVar(a)] = categoryBelief(a);
    const std::vector<double> L = linkProduct(a);
    const AreaLeaves& leaves = leaves_.at(a);
    for (PlaceId p : state_.segmentation().area(a).places)
      for (std::size_t l = 0; l < np; ++l) r.marginals[g.propertyVar(p, l)] = leaves.propertyBelief(tables_, l, p, L);
    for (std::size_t c = 0; c < knowledge_.objectClasses().size(); ++c)
      r.marginals[g.countVar(a, c)] = leaves.countBelief(tables_, c, L);
  }
  if (catResult_.logZ) {
    double lz = *catResult_.logZ - cat_.deadLogZ();
    for (const auto& entry : leaves_) lz += entry.second.logScale;
    r.logZ = lz;
  }
  fullResult_ = std::move(r);
  return *fullResult_;
}

std::vector<double> ConceptualMap::categoryBelief(AreaId a) const {
  const VarId v = cat_.var(a);
  LOCI_REQUIRE(v < catResult_.marginals.size(), "conceptual map: no beliefs yet");
  return catResult_.marginals[v];
}

std::vector<double> ConceptualMap::linkProduct(AreaId a) const {
  LOCI_REQUIRE(bp_ != nullptr, "conceptual map: no beliefs yet");
  const VarId v = cat_.var(a);
  std::vector<double> L(tables_.numCategories, 1.0);
  for (std::size_t f : cat_.linksOf(a)) {
    const std::vector<double> m = bp_->message(f, v);
    for (std::size_t c = 0; c < L.size(); ++c) L[c] *= m[c];
  }
  return L;
}

std::size_t ConceptualMap::propertyIndex(const std::string& property) const {
  for (std::size_t p = 0; p < knowledge_.properties().size(); ++p)
    if (knowledge_.properties()[p].name() == property) return p;
  throw InvalidArgument("conceptual map: unknown property '" + property + "'");
}

std::vector<double> ConceptualMap::propertyBelief(PlaceId p, const std::string& property) const {
  const std::size_t l = propertyIndex(property);
  const auto a = state_.segmentation().areaOf(p);
  if (!a) throw InvalidArgument("conceptual map: place " + std::to_string(p) + " is in no area (unknown or a door)");
  const std::vector<double> L = linkProduct(*a);  // throws InvalidArgument for an area without beliefs
  return leaves_.at(*a).propertyBelief(tables_, l, p, L);
}

std::size_t ConceptualMap::classIndex(const std::string& objectClass) const {
  for (std::size_t k = 0; k < knowledge_.objectClasses().size(); ++k)
    if (knowledge_.objectClasses()[k].name() == objectClass) return k;
  throw InvalidArgument("conceptual map: unknown object class '" + objectClass + "'");
}

std::vector<double> ConceptualMap::countBelief(AreaId a, const std::string& objectClass) const {
  const std::size_t c = classIndex(objectClass);
  const std::vector<double> L = linkProduct(a);  // throws InvalidArgument for an unknown area
  return leaves_.at(a).countBelief(tables_, c, L);
}

double ConceptualMap::presence(AreaId a, const std::string& objectClass) const {
  return 1.0 - countBelief(a, objectClass).at(0);
}

double ConceptualMap::presenceGivenCategory(const std::string& objectClass, const std::string& category) const {
  return knowledge_.objectClass(objectClass).presence(knowledge_.categoryIndexOrThrow(category));
}

void ConceptualMap::setExactMapMaxCliqueEntries(double entries) {
  if (!(entries > 0))  // NaN too
    throw InvalidArgument("conceptual map: the MAP labelling's clique limit must be positive, not " +
                          std::to_string(entries));
  params_.exactMapMaxCliqueEntries = entries;
}

MapLabelling ConceptualMap::mapLabelling() const {
  // The category graph is the marginal-MAP problem itself: the leaves are summed out.
  const FactorGraph& cg = cat_.graph();
  MapLabelling out;
  MapResult map;
  try {
    JunctionTreeParams jp;
    jp.marginals = false;
    jp.factorMarginals = false;
    jp.map = true;
    jp.maxCliqueEntries = params_.exactMapMaxCliqueEntries;
    map = JunctionTree(jp).run(cg).map.value();
    out.method = "jt";
    out.exact = true;
  } catch (const ModelTooLarge&) {
    const InferenceResult r = TrwsMap(cg, {}, params_.trws).run();
    map = r.map.value();
    out.method = "trws";
    out.exact = map.exact;
    out.gap = map.gap().value();
    out.stop = r.stop;
  }
  out.logScore = map.logScore;
  for (AreaId a : cat_.areas()) out.category[a] = map.assignment.at(cat_.var(a));
  return out;
}

}  // namespace loci
