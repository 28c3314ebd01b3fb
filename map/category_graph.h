// The conceptual map's category graph: one variable category(a) per area, its leaves
// summed out into a unary (map/area_leaves.h), and the connectivity potential
// phi(category(a), category(b)) for each door link a < b. BP on it has the fixed points
// of BP on the full graph (map/conceptual_map_graph.h), restricted to the
// categories, with about a tenth of the variables: the map's incremental inference runs
// here, and the MAP labelling is exact on it (the leaves hang off their category alone).
//
// Layout after build(): areas sorted by id; variable i and factor i are the i-th area's
// category and unary; the link factors follow, in the segmentation's link order.
// In-place edits (the map's local structural updates) append areas and links at the
// end and take removed ones out by a table of ones (LoopyBP, "Structural growth"): a
// removed area's variable stays as a dead one, with no live factor. Each edit returns
// the factor index it changed, for the caller to mirror in its LoopyBP; compact by
// building afresh when the dead part grows (deadVariables, deadFactors).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "kb/default/default_knowledge.h"
#include "kb/instance/map_segmentation.h"
#include "map/area_leaves.h"
#include "map/area_model_tables.h"

namespace loci {

class CategoryGraph {
 public:
  struct Link {
    AreaId a = 0, b = 0;  // a < b
    std::size_t factor = 0;
  };

  CategoryGraph() = default;
  // `leaves` must hold every area the links name.
  static CategoryGraph build(const DefaultKnowledge& k, const AreaModelTables& t,
                             const std::map<AreaId, AreaLeaves>& leaves, const std::vector<AreaLink>& links);

  const FactorGraph& graph() const { return graph_; }
  const std::vector<AreaId>& areas() const { return areas_; }
  bool hasArea(AreaId a) const { return index_.count(a) > 0; }
  VarId var(AreaId a) const;
  std::size_t unaryFactor(AreaId a) const { return unary_.at(var(a)); }
  const std::vector<Link>& links() const { return links_; }
  // The link factors at area a's category.
  const std::vector<std::size_t>& linksOf(AreaId a) const { return linksOf_.at(var(a)); }
  std::optional<std::size_t> linkFactor(AreaId a, AreaId b) const;
  // Replaces area a's unary (new evidence); returns its factor index.
  std::size_t setUnary(AreaId a, const std::vector<double>& u);

  // In-place edits. addArea appends a variable and its unary factor, addLink a link
  // factor (both areas live); removeLink and removeArea (no live link left) set the
  // factor to a table of ones and return its index. Throw InvalidArgument on an area
  // or link that is not (or already) there.
  void addArea(AreaId a, const std::vector<double>& unary);
  std::size_t addLink(AreaId a, AreaId b);
  std::size_t removeLink(AreaId a, AreaId b);
  std::size_t removeArea(AreaId a);
  std::size_t deadVariables() const { return graph_.numVariables() - areas_.size(); }
  std::size_t deadFactors() const { return graph_.numFactors() - areas_.size() - links_.size(); }
  // What the dead variables add to BP's log Z (log(card) each), to subtract.
  double deadLogZ() const;

 private:
  FactorGraph graph_;
  std::vector<AreaId> areas_;
  std::unordered_map<AreaId, VarId> index_;
  std::vector<Link> links_;
  std::vector<std::vector<std::size_t>> linksOf_;  // by variable
  std::vector<std::size_t> unary_;                   // by variable: its unary factor
  std::vector<std::string> categories_;
  std::vector<double> connectivity_;
  std::map<std::pair<AreaId, AreaId>, std::size_t> linkIndex_;
};

}  // namespace loci
