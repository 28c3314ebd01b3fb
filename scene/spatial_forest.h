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
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "perception/perceive_relations.h"
#include "scene/relation_values.h"

namespace loci {

// P(true) of every On, In and On_t atom of n objects, at [x * n + y] (0 where the atom
// does not exist): what the enumeration computes and the sampler estimates.
struct SpatialMarginals {
  std::size_t n = 0;
  std::vector<double> on, in, onT;

  double marginal(SpatialRelation r, std::size_t x, std::size_t y) const;
};

class SpatialForest {
 public:
  using Mask = std::uint64_t;
  static Mask bit(int i) { return Mask{1} << i; }
  // f(i) for every i in m, lowest first.
  template <class F>
  static void forEachBit(Mask m, F&& f) {
    while (m) {
      f(std::countr_zero(m));
      m &= m - 1;
    }
  }

  // Throws InvalidArgument for more than 64 objects or a bad perceived entry.
  SpatialForest(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived);

  int size() const { return n_; }
  int nonBase() const { return m_; }
  bool isBase(int y) const { return base_[static_cast<std::size_t>(y)]; }
  // -1 first, then the objects whose On / In with y is not perceived as exactly 0.
  const std::vector<int>& supports(int y) const { return supports_[static_cast<std::size_t>(y)]; }
  const std::vector<int>& containers(int y) const { return containers_[static_cast<std::size_t>(y)]; }

  // In(y) and L(y) for y on p and in q, given the others' In and L; false when (8),
  // (11) or (13) fails.
  bool place(int y, int p, int q, const std::vector<Mask>& in, const std::vector<Mask>& l, Mask& inY, Mask& lY) const;
  // log weight of y's On and In rows: On(y, p) alone true, In(y, c) for c in inY.
  double rowWeight(int y, int p, Mask inY) const;
  // An upper bound of rowWeight over every choice of y.
  double upperBound(int y) const { return ub_[static_cast<std::size_t>(y)]; }

  // The world of the forests (p, q) with their In and L.
  RelationValues world(const std::vector<int>& p, const std::vector<Mask>& in, const std::vector<Mask>& l) const;

 private:
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(x) * base_.size() + static_cast<std::size_t>(y); }

  int n_ = 0, m_ = 0;
  std::vector<bool> base_;
  std::vector<double> onTrue_, onFalse_, inTrue_, inFalse_;  // log weights of each atom true / false
  std::vector<std::vector<int>> supports_, containers_;
  std::vector<double> ub_;
};

}  // namespace loci
