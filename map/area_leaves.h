// One area's leaves of the conceptual map (the property variables of its places and its
// object-count variables) summed out exactly into messages to its category. The leaves
// hang off the category alone, so this is exact elimination, and at every BP fixed point
// of the full graph the leaf messages are these (a leaf is a tree branch): inference on
// the category graph (map/category_graph.h) gives the full graph's beliefs.
//
// For leaf l with model table p_l(x | c) and evidence e_l(x) (both from the knowledge
// and the observations, as ConceptualMapGraph builds them: a property leaf is one
// place's property, with the product of that place's observations of it; a count leaf
// is one object class in the area, with all of the area's reports of it):
//   message  m_l(c) = sum_x p_l(x | c) e_l(x)       scaled to a largest entry of 1
//   unary    u(c)   = prod_l m_l(c)                   scaled likewise
//   logScale = the log of the scales taken out, so prod_l sum_x ... = u(c) exp(logScale)
//   belief   b_l(x) ∝ e_l(x) sum_c p_l(x | c) q_l(c),  q_l(c) = L(c) prod_{g != l} m_g(c)
// where L(c) is the product of the messages the category receives from its links.
// A place's property without observations has e = 1, so m = 1 exactly (p_l(. | c)
// sums to 1): it is not stored, and its belief is the formula with e = 1 and no own
// message. Impossible evidence (a leaf's or the area's message all zero) throws
// InconsistentEvidence naming the variable or area.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "kb/instance/map_state.h"
#include "map/area_model_tables.h"

namespace loci {

struct AreaLeaf {
  std::size_t table = 0;         // AreaModelTables leaf: a property index, then numProperties + a class index
  std::optional<PlaceId> place;  // a property leaf's place
  std::vector<double> evidence;  // e_l
  std::vector<double> message;   // m_l, numCategories entries
};

struct AreaLeaves {
  static AreaLeaves compute(const DefaultKnowledge& k, const MapState& m, const AreaModelTables& t, AreaId a);

  // Per property, a leaf for each place with observations of it (places ascending);
  // then one leaf per object class.
  std::vector<AreaLeaf> leaves;
  std::vector<double> unary;  // u
  double logScale = 0.0;

  // b of property `property` at place p of the area, and of the count of class k,
  // given L (the product of the link messages into the category, any scale).
  std::vector<double> propertyBelief(const AreaModelTables& t, std::size_t property, PlaceId p,
                                     const std::vector<double>& linkProduct) const;
  std::vector<double> countBelief(const AreaModelTables& t, std::size_t objectClass,
                                  const std::vector<double>& linkProduct) const;

 private:
  // `own`: the leaf's stored entry, or null for a place's property without observations.
  std::vector<double> belief(const AreaModelTables& t, std::size_t table, const AreaLeaf* own,
                             const std::vector<double>& linkProduct) const;
};

}  // namespace loci
