// The conceptual map's category graph: one variable category(a) per area, its leaves
// summed out into a unary (map/area_leaves.h), and the connectivity potential
// phi(category(a), category(b)) for each door link a < b. BP on it has the fixed points
// of BP on the full graph (map/conceptual_map_graph.h), restricted to the
// categories, with about a tenth of the variables: the map's incremental inference runs
// here, and the MAP labelling is exact on it (the leaves hang off their category alone).
//
// Layout: areas sorted by id; variable i and factor i are the i-th area's category and
// unary; the link factors follow, in the segmentation's link order.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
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
  std::size_t unaryFactor(AreaId a) const { return var(a); }
  const std::vector<Link>& links() const { return links_; }
  // The link factors at area a's category.
  const std::vector<std::size_t>& linksOf(AreaId a) const { return linksOf_.at(var(a)); }
  std::optional<std::size_t> linkFactor(AreaId a, AreaId b) const;
  // Replaces area a's unary (new evidence); returns its factor index.
  std::size_t setUnary(AreaId a, const std::vector<double>& u);

 private:
  FactorGraph graph_;
  std::vector<AreaId> areas_;
  std::unordered_map<AreaId, VarId> index_;
  std::vector<Link> links_;
  std::vector<std::vector<std::size_t>> linksOf_;
  std::map<std::pair<AreaId, AreaId>, std::size_t> linkIndex_;
};

}  // namespace loci
