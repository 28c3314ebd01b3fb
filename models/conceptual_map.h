// The conceptual map: the knowledge base's default knowledge, the robot's instance
// knowledge (MapState), and inference over the graph of ConceptualMapGraph, kept up to
// date incrementally as instance updates arrive.
//
// Update rule (apply / applyAll). MapState applies the update(s) and reports a
// MapChange.
//  - Evidence only (no area created or removed, no link added or removed): the evidence
//    unaries of the dirty areas are recomputed and replaced by LoopyBP::setFactor, and
//    BP runs from its previous messages (warm start).
//  - Structural (areas created, removed, merged or split, links changed): the graph is
//    rebuilt, and every message of the new graph whose factor key and variable name
//    existed before (category(area3), connectivity(area1,area3), ...) is seeded with
//    its previous value (LoopyBP::setMessage); the rest start uniform. Area ids are
//    stable (kb/map_segmenter.h), so an area that grew or merged keeps its messages.
//  - Rebuild (Params::incremental = false, or rebuild()): a fresh graph and a cold BP
//    run, the baseline the benchmark compares against.
// Each call reports its wall time (including MapState's own work) in an UpdateReport.
//
// Queries: P(category(a)), P(count(k, a)), P(count(k, a) >= 1) from the BP marginals;
// P(k present | category) = 1 - exp(-lambda) from the knowledge; the MAP labelling of
// the areas' categories (marginal MAP: properties and counts summed out, which is exact
// because they hang off their category alone), by the junction tree on the category
// graph when its cliques are small, else by max-product BP.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/inference_result.h"
#include "engine/loopy_bp.h"
#include "kb/default_knowledge.h"
#include "kb/map_state.h"
#include "models/conceptual_map_graph.h"

namespace loci {

struct ConceptualMapParams {
  ConceptualMapGraphParams graph;
  BPParams bp = [] {
    BPParams p;
    p.tolerance = 1e-9;
    // After a local change only the messages near it move: the residual schedule
    // recomputes those first (measured 2-3x faster per update than sequential sweeps).
    p.schedule = BPSchedule::Residual;
    p.maxIterations = 1000;
    p.factorBeliefs = false;
    return p;
  }();
  bool incremental = true;  // false: every update rebuilds and runs BP cold
  // The MAP labelling uses the junction tree while its largest clique table stays
  // below this many entries, else max-product BP.
  double exactMapMaxCliqueEntries = 1e6;
};

struct UpdateReport {
  enum class Kind { None, Evidence, Structural, Rebuild };
  Kind kind = Kind::None;
  double milliseconds = 0;
  double bpMilliseconds = 0;       // of which in LoopyBP::run
  std::size_t iterations = 0;     // BP passes
  bool converged = true;
  std::size_t areas = 0;
  std::size_t seededMessages = 0;  // structural: messages carried over by name
};
std::string toString(UpdateReport::Kind k);

struct MapLabelling {
  std::map<AreaId, std::size_t> category;  // area -> category index
  bool exact = false;                      // junction tree (true) or max-product BP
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
  const ConceptualMapGraph& graph() const { return graph_; }
  const InferenceResult& result() const { return result_; }
  const Params& params() const { return params_; }
  std::vector<AreaId> areas() const { return graph_.areas(); }

  std::vector<double> categoryBelief(AreaId a) const;
  std::vector<double> propertyBelief(AreaId a, const std::string& property) const;
  std::vector<double> countBelief(AreaId a, const std::string& objectClass) const;
  // P(at least one object of the class in the area).
  double presence(AreaId a, const std::string& objectClass) const;
  // P(at least one | category), from the knowledge's Poisson rate.
  double presenceGivenCategory(const std::string& objectClass, const std::string& category) const;
  MapLabelling mapLabelling() const;

 private:
  UpdateReport update(const MapChange& change, double startedMs);
  void runBP(UpdateReport& r);
  std::size_t classIndex(const std::string& objectClass) const;

  const DefaultKnowledge& knowledge_;
  Params params_;
  MapState state_;
  ConceptualMapGraph graph_;
  std::unique_ptr<LoopyBP> bp_;
  InferenceResult result_;
};

}  // namespace loci
