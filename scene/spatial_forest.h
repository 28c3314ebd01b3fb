// SpatialForest, the forest form of the spatial axioms' worlds shared by the exact
// enumeration and the sampler; SpatialMarginals, the atoms' P(true) they give.
//
// The forest holds the perceived unaries, each object's candidate supports and
// containers, and places one object given the objects it rests on and is in
// (scene/spatial_world_enumeration.h explains why the form is exact).
//
// For a non-base object y with direct support p and direct container q (-1: none),
// given In and L (On_t) of every other object:
//   In(y) = {q} ∪ In(q),   L(y) = {p} ∪ L(p) ∪ ⋃_{c ∈ In(y)} L(c),
// and y is placed when p or q exists (11), In(z) ⊆ In(y) for every z ∈ L(y) (8), and
// L(y) is a chain under L (13). Acyclicity ((3), (4)) is the caller's: the enumeration
// places bottom-up, the sampler checks the order.
//
// Sparse: an object's row lists only the landmarks it can be on or in (a perceived
// value other than exactly 0, or none) and those it can reach through them (its
// possible On_t landmarks); memory is linear in the objects plus those pairs, with
// object sets of ceil(n / 64) words (scene/object_sets.h), so any number of objects.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "perception/perceive_relations.h"
#include "scene/object_sets.h"
#include "scene/relation_values.h"

namespace loci {

// What a pair that the perceived list does not name is: unperceived (no unary, the
// dense convention of perceiveRelations and the grounding), or perceived as exactly 0
// (the sparse convention of perceiveSparse).
enum class UnlistedPairs { Unperceived, Zero };

// P(true) of the On, In and On_t atoms of n objects: per trajector the landmarks it can
// relate to, ascending; every atom not listed is 0. What the enumeration computes and
// the sampler estimates.
struct SpatialMarginals {
  struct Entry {
    std::uint32_t landmark = 0;
    double on = 0.0, in = 0.0, onT = 0.0;
  };
  std::size_t n = 0;
  std::vector<std::vector<Entry>> rows;

  double marginal(SpatialRelation r, std::size_t x, std::size_t y) const;
};

class SpatialForest {
 public:
  using Word = ObjectSets::Word;

  // Throws InvalidArgument for a bad perceived entry (object out of range, equal
  // arguments, a base first argument, p outside [0, 1]); On_t entries are ignored.
  SpatialForest(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                UnlistedPairs unlisted = UnlistedPairs::Unperceived);

  int size() const { return n_; }
  int nonBase() const { return m_; }
  bool isBase(int y) const { return base_[static_cast<std::size_t>(y)]; }
  std::size_t words() const { return words_; }  // per object set
  ObjectSets sets() const { return ObjectSets(static_cast<std::size_t>(n_), words_); }
  // -1 first, then, ascending, the objects whose On / In with y is not perceived as 0.
  const std::vector<int>& supports(int y) const { return row(y).supports; }
  const std::vector<int>& containers(int y) const { return row(y).containers; }
  // Ascending: every object reachable from y through supports and containers, the
  // only possible landmarks of y's On_t (and On, In) atoms.
  const std::vector<int>& landmarks(int y) const { return row(y).landmarks; }
  // The position of z in landmarks(y), -1 if absent.
  int slot(int y, int z) const;

  // In(y) and L(y) for y on p and in q, given the others' In and L; false when (8),
  // (11) or (13) fails, or y would be in its own In or L.
  bool place(int y, int p, int q, const ObjectSets& in, const ObjectSets& l, Word* inY, Word* lY) const;
  // log weight of y's On and In rows: On(y, p) alone true, In(y, c) for c in inY.
  double rowWeight(int y, int p, const Word* inY) const;
  // An upper bound of rowWeight over every choice of y.
  double upperBound(int y) const { return row(y).upperBound; }

  // The world of the forests (p, q) with their In and L.
  RelationValues world(const std::vector<int>& p, const ObjectSets& in, const ObjectSets& l) const;
  // Marginal rows of every object's landmarks, all 0.
  SpatialMarginals zeroMarginals() const;

 private:
  struct Row {
    double base = 0.0;  // sum of the finite log weights of every listed atom false
    std::vector<int> supports, containers, landmarks;
    std::vector<double> onGain, inGain;  // log weight gained by the atom true (parallel)
    int requiredOn = -1;                 // perceived as 1; -2: two of them (no world)
    std::vector<int> requiredIn;         // perceived as 1, ascending
    double upperBound = 0.0;
  };
  const Row& row(int y) const { return rows_[static_cast<std::size_t>(y)]; }
  void buildRow(int y, std::vector<PerceivedRelation>& atoms);
  void findLandmarks();

  int n_ = 0, m_ = 0;
  std::size_t words_ = 1;
  std::vector<bool> base_;
  std::vector<Row> rows_;
};

}  // namespace loci
