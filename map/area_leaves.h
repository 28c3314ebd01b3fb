// One area's leaves of the conceptual map (its property and object-count variables)
// summed out exactly into messages to its category. The leaves hang off the category
// alone, so this is exact elimination, and at every BP fixed point of the full graph
// the leaf messages are these (a leaf is a tree branch): inference on the category
// graph (map/category_graph.h) gives the full graph's beliefs.
//
// For leaf l with model table p_l(x | c) and evidence e_l(x) (both from the knowledge
// and the area's accumulated observations, as ConceptualMapGraph builds them):
//   message  m_l(c) = sum_x p_l(x | c) e_l(x)       scaled to a largest entry of 1
//   unary    u(c)   = prod_l m_l(c)                   scaled likewise
//   logScale = the log of the scales taken out, so prod_l sum_x ... = u(c) exp(logScale)
//   belief   b_l(x) ∝ e_l(x) sum_c p_l(x | c) q_l(c),  q_l(c) = L(c) prod_{g != l} m_g(c)
// where L(c) is the product of the messages the category receives from its links.
// Impossible evidence (a leaf's or the area's message all zero) throws
// InconsistentEvidence naming the variable or area.
#pragma once

#include <cstddef>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "kb/instance/map_state.h"
#include "map/area_model_tables.h"

namespace loci {

struct AreaLeaves {
  static AreaLeaves compute(const DefaultKnowledge& k, const MapState& m, const AreaModelTables& t, AreaId a);

  std::vector<std::vector<double>> evidence;  // e_l, per leaf (properties, then classes)
  std::vector<std::vector<double>> message;   // m_l, numCategories entries each
  std::vector<double> unary;                  // u
  double logScale = 0.0;

  // b_l given L (the product of the link messages into the category, any scale).
  std::vector<double> leafBelief(const AreaModelTables& t, std::size_t l, const std::vector<double>& linkProduct) const;
};

}  // namespace loci
