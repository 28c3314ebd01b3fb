// SpatialWorldEnumeration: exact inference for the shipped spatial-axiom model
// (models/spatial_axioms.loci) by enumerating its worlds directly, as two forests.
//
// It searches no grounded variables: orders of magnitude fewer search nodes than the
// generic ConstrainedEnumeration on the same scenes (docs/scene-reasoning.md, the
// uninformative-perception table), with the same answers
// (tests/scene/test_spatial_world_enumeration.cpp checks log Z, every marginal and the
// MAP against the generic solvers on the grounded model).
//
// Why a world is two forests. For a non-base object x let p(x) be its direct support
// (On(x, p), at most one by (12)) and q(x) its direct container (the innermost y with
// In(x, y): by (7) and (14) the containers of x form a chain, so In is the transitive
// closure of q). On_t is then fixed: (5), (6) and (9) force the least set L with
//   L(x) = {p(x)} ∪ L(p(x)) ∪ ⋃_{c ∈ In(x)} L(c)     (L(base) = ∅),
// and (10), with R = On ∪ In acyclic in every world, allows no more. The remaining
// axioms become conditions on (p, q):
//   R acyclic                          (3), (4) and irreflexivity of On_t
//   p(x) or q(x) exists                (11)
//   In(y) ⊆ In(x) for y ∈ L(x)         (8)
//   L(x) is a chain under L            (13)  (so x rests on at most one base)
// and every such (p, q) is a world. Objects are placed bottom-up (p(x) and q(x) placed
// before x), so L(x) and In(x) are known, and checked, when x is placed; each world is
// generated once by taking its topological orders' lexicographically smallest
// (at every step the smallest-index object that could be placed is).
//
// Pruning (Params::pruneBelow > 0): each unplaced object's weight is bounded above by
// its best On row plus, per In atom, the larger of p and 1 - p; a partial world whose
// weight times those bounds times n^(2k) (k objects left, at most n^2 choices each)
// falls below pruneBelow times the best world so far is dropped, and that bound is
// added to droppedMass. For peaked perception (geometry: most pairs exactly 0) almost
// everything is pruned and marginals stay within ~1e-9 of exact.
//
// Components (Params::byComponents, sparse convention, no pruning): the worlds are
// the products of the independent components' worlds, so each is enumerated alone
// (time the sum of theirs, not the product) and log Z, worlds, nodes and the MAP
// score add up (worlds multiply); marginals and the MAP world are the components'.
//
// Weights: the perceived values' unaries, p^On(x,y) (1-p)^(1-On(x,y)) and the same for
// In (On_t has none). Sums are kept in the linear domain against a running offset
// (the largest world log weight so far; rescaled when it grows), so nothing underflows
// that matters: a world below e^-700 of the best is dropped from the sums only.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "perception/perceive_relations.h"
#include "scene/relation_values.h"
#include "scene/spatial_forest.h"

namespace loci {

struct SpatialWorldEnumerationParams {
  UnlistedPairs unlisted = UnlistedPairs::Unperceived;  // what a pair not in `perceived` is
  // With unlisted = Zero and no pruning: each independent component
  // (scene/spatial_components.h) enumerated on its own, the results combined exactly.
  bool byComponents = true;
  double maxNodes = 2e9;  // placements tried before giving up (ModelTooLarge); <= 0: no limit
  // Pruning (0: none, exact). A partial world is dropped when even its best completion,
  // times the number of completions it could have, weighs less than pruneBelow times the
  // best world found so far (or knownLogWeight, the log weight of a world the caller
  // already has, e.g. an approximate MAP). What is dropped is bounded and reported
  // (SpatialWorlds::droppedMass), so marginals are certified to within that bound.
  double pruneBelow = 0.0;
  double knownLogWeight = -std::numeric_limits<double>::infinity();
};

struct SpatialWorlds : SpatialMarginals {
  RelationValues map;        // a most probable world (ties: the first found)
  double logZ = 0.0;         // log of the sum of the world weights
  double mapLogScore = 0.0;  // log weight of the MAP world
  double worlds = 0;         // worlds of nonzero weight
  double nodes = 0;          // placements tried
  // Upper bound on the weight of the pruned worlds relative to Z (0 without pruning):
  // every marginal and exp(logZ) is within this fraction of the exact value.
  double droppedMass = 0.0;
  bool exact() const { return droppedMass == 0.0; }
};

class SpatialWorldEnumeration {
 public:
  using Params = SpatialWorldEnumerationParams;

  // base[i]: object i is a base object (never a first argument). perceived: values of
  // On/In(x, y) (On_t entries are ignored; with Params::unlisted = Unperceived, the
  // default, so are entries without p). Throws InvalidArgument for a bad entry,
  // InconsistentEvidence when no world has nonzero weight, ModelTooLarge past maxNodes.
  static SpatialWorlds run(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                           const Params& p = {});
};

}  // namespace loci
