// The conceptual map: the knowledge base's default knowledge, the robot's instance
// knowledge (MapState), and inference over the graph of ConceptualMapGraph, kept up to
// date incrementally as instance updates arrive.
//
// Inference runs on the category graph (map/category_graph.h): each area's leaves
// (its places' properties, its object counts) are summed out exactly into a unary on its category
// (map/area_leaves.h), so BP works on one variable per area and its door links. Its
// fixed points are those of BP on the full graph; the leaves' beliefs follow in closed
// form from their category's cavity. The full graph (graph()) and its InferenceResult
// (result()) are built on demand, for export and cross-checks.
//
// Update rule (apply / applyAll). MapState applies the update(s) and reports a
// MapChange; the leaves of its dirty areas are summed out again.
//  - Evidence only (no area created or removed, no link added or removed): the dirty
//    areas' unaries are replaced by LoopyBP::setFactor, and BP runs from its previous
//    messages (warm start; with the residual schedule a local one: only the messages,
//    beliefs and log Z terms the change reaches are recomputed).
//  - Structural (areas created, removed, merged or split, links changed): edited in
//    place (Params::inPlaceStructure): removed links and areas are taken out of the
//    category graph and BP by tables of ones, new areas and links appended
//    (LoopyBP::extend), the dirty areas' unaries set; BP keeps every other message,
//    residual and belief, so the run is as local as an evidence update. Area ids are
//    stable (kb/instance/map_segmenter.h), so an area that grew or merged keeps its
//    messages. When the dead part outgrows Params::compactDeadShare (or with
//    inPlaceStructure off) the category graph is rebuilt instead and every link
//    message whose link (a, b) existed before is seeded (LoopyBP::setMessage).
//  - Rebuild (Params::incremental = false, or rebuild()): every area summed out again,
//    a fresh graph and a cold BP run, the baseline the benchmark compares against.
// Each call reports its wall time (including MapState's own work) in an UpdateReport.
//
// Queries: P(category(a)), P(property at place p), P(count(k, a)), P(count(k, a) >= 1)
// from the BP beliefs;
// P(k present | category) = 1 - exp(-lambda) from the knowledge; the MAP labelling of
// the areas' categories (marginal MAP: properties and counts summed out, which is exact
// because they hang off their category alone), by the junction tree on the category
// graph when its cliques are small, else by TRW-S, which says whether its labelling is
// certified optimal (MapLabelling::exact, gap).
//
// Not thread-safe: graph() and result() fill caches on first use.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/graph/inference_result.h"
#include "engine/approx/loopy_bp.h"
#include "engine/approx/trws_map.h"
#include "engine/base/stopwatch.h"
#include "kb/default/default_knowledge.h"
#include "kb/instance/map_state.h"
#include "map/area_leaves.h"
#include "map/area_model_tables.h"
#include "map/category_graph.h"
#include "map/conceptual_map_graph.h"

namespace loci {

struct ConceptualMapParams {
  ConceptualMapGraphParams graph;
  LoopyBPParams bp = [] {
    LoopyBPParams p;
    p.tolerance = 1e-9;
    // After a local change only the messages near it move: the residual schedule
    // recomputes those first (measured 2-3x faster per update than sequential sweeps).
    p.schedule = BPSchedule::Residual;
    p.maxIterations = 1000;
    p.factorBeliefs = false;
    return p;
  }();
  bool incremental = true;  // false: every update rebuilds and runs BP cold
  // Structural updates edit the category graph and BP in place (false: rebuild both).
  bool inPlaceStructure = true;
  // ... but only from this many areas: below it a rebuild is cheaper, because every BP
  // run on a small map reaches the whole graph, dead factors included
  // (bench_map_scale --baseline="bench_map_scale --rebuild": in place 0.6-0.7x at 100
  // areas, even at 1,000, 4-6x faster at 10,000).
  std::size_t inPlaceMinAreas = 1000;
  // In-place edits leave dead factors behind; the graph is rebuilt (compacted) when
  // they are more than this share of its factors.
  double compactDeadShare = 0.5;
  // The MAP labelling uses the junction tree while its largest clique table stays
  // below this many entries, else TRW-S (engine/approx/trws_map.h) with these limits.
  double exactMapMaxCliqueEntries = 1e6;
  TrwsMapParams trws;
};

struct UpdateReport {
  enum class Kind { None, Evidence, Structural, Rebuild };
  Kind kind = Kind::None;
  double milliseconds = 0;
  double bpMilliseconds = 0;       // of which in LoopyBP::run
  std::size_t iterations = 0;     // BP passes
  bool converged = true;
  std::size_t areas = 0;
  std::size_t seededMessages = 0;  // structural: link messages carried over
  bool inPlace = false;            // structural: edited in place (no rebuild)
  std::size_t areasSummedOut = 0;  // areas whose leaves were summed out again
};
std::string toString(UpdateReport::Kind k);

struct MapLabelling {
  std::map<AreaId, std::size_t> category;  // area -> category index
  std::string method;                      // "jt" (junction tree) or "trws" (TRW-S)
  // Proven optimal: always by the junction tree; by TRW-S when its gap closed.
  bool exact = false;
  double logScore = 0.0;  // of the labelling on the category graph
  double gap = 0.0;       // TRW-S: its upper bound minus logScore (0 for the junction tree)
  StopReason stop = StopReason::Exact;  // why TRW-S stopped
};

class ConceptualMap {
 public:
  using Params = ConceptualMapParams;

  // `knowledge` must outlive the map.
  explicit ConceptualMap(const DefaultKnowledge& knowledge, Params p = {});

  // Throws as MapState does on a refused update (the beliefs are then left as they
  // were) and InconsistentEvidence when the evidence is impossible.
  UpdateReport apply(const InstanceUpdate& u);
  UpdateReport applyAll(const std::vector<InstanceUpdate>& us);
  // Fresh graph, cold BP.
  UpdateReport rebuild();

  const DefaultKnowledge& knowledge() const { return knowledge_; }
  const MapState& state() const { return state_; }
  const Params& params() const { return params_; }
  std::vector<AreaId> areas() const { return cat_.areas(); }
  bool hasArea(AreaId a) const { return cat_.hasArea(a); }
  // The graph BP runs on, and its last result (indexed by the category graph's VarIds).
  const CategoryGraph& categoryGraph() const { return cat_; }
  const InferenceResult& categoryResult() const { return catResult_; }
  // The full graph (categories, properties, counts), as the shipped models ground to,
  // and the beliefs of all its variables, with log Z: built on first use after a change.
  const ConceptualMapGraph& graph() const;
  const InferenceResult& result() const;

  std::vector<double> categoryBelief(AreaId a) const;
  // P(property at place p); p must be a place of an area (not a door).
  std::vector<double> propertyBelief(PlaceId p, const std::string& property) const;
  std::vector<double> countBelief(AreaId a, const std::string& objectClass) const;
  // P(at least one object of the class in the area).
  double presence(AreaId a, const std::string& objectClass) const;
  // P(at least one | category), from the knowledge's Poisson rate.
  double presenceGivenCategory(const std::string& objectClass, const std::string& category) const;
  MapLabelling mapLabelling() const;
  // Sets Params::exactMapMaxCliqueEntries (positive; infinity: always the junction tree,
  // 1: never, the labelling comes from TRW-S); the beliefs do not depend on it.
  void setExactMapMaxCliqueEntries(double entries);

 private:
  UpdateReport update(const MapChange& change, const Stopwatch& clock);
  void updateStructure(const MapChange& change, UpdateReport& r);
  // False when the change cannot be made in place (the caller rebuilds the structure).
  bool editStructure(const MapChange& change, UpdateReport& r);
  void rebuildStructure(UpdateReport& r);
  void updateEvidence(const MapChange& change, UpdateReport& r);
  void sumOut(AreaId a);
  void runBP(UpdateReport& r);
  std::vector<double> linkProduct(AreaId a) const;
  std::size_t classIndex(const std::string& objectClass) const;
  std::size_t propertyIndex(const std::string& property) const;

  const DefaultKnowledge& knowledge_;
  Params params_;
  AreaModelTables tables_;
  MapState state_;
  std::map<AreaId, AreaLeaves> leaves_;
  CategoryGraph cat_;
  std::unique_ptr<LoopyBP> bp_;
  InferenceResult catResult_;
  mutable std::optional<ConceptualMapGraph> full_;
  mutable std::optional<InferenceResult> fullResult_;
};

}  // namespace loci
