#include "map/category_graph.h"

#include <algorithm>
#include <string>

#include "engine/base/error.h"
#include "map/conceptual_map_graph.h"

namespace loci {

CategoryGraph CategoryGraph::build(const DefaultKnowledge& k, const AreaModelTables& t,
                                   const std::map<AreaId, AreaLeaves>& leaves, const std::vector<AreaLink>& links) {
  const std::size_t nc = t.numCategories;
  CategoryGraph out;
  out.areas_.reserve(leaves.size());
  for (const auto& [a, l] : leaves) {  // std::map: sorted by id
    const VarId v = out.graph_.addVariable(Variable(ConceptualMapGraph::categoryName(a), k.categories()));
    out.graph_.addFactor(Factor({v}, {nc}, l.unary));
    out.index_.emplace(a, v);
    out.areas_.push_back(a);
  }
  out.linksOf_.resize(out.areas_.size());
  for (const AreaLink& l : links) {
    const AreaId a = std::min(l.a, l.b), b = std::max(l.a, l.b);
    const VarId va = out.var(a), vb = out.var(b);
    const std::size_t f = out.graph_.addFactor(Factor({va, vb}, {nc, nc}, t.connectivity));
    out.links_.push_back({a, b, f});
    out.linksOf_[va].push_back(f);
    out.linksOf_[vb].push_back(f);
    out.linkIndex_.emplace(std::make_pair(a, b), f);
  }
  return out;
}

VarId CategoryGraph::var(AreaId a) const {
  auto it = index_.find(a);
  if (it == index_.end()) throw InvalidArgument("conceptual map: no area " + std::to_string(a));
  return it->second;
}

std::optional<std::size_t> CategoryGraph::linkFactor(AreaId a, AreaId b) const {
  auto it = linkIndex_.find(std::make_pair(std::min(a, b), std::max(a, b)));
  if (it == linkIndex_.end()) return std::nullopt;
  return it->second;
}

std::size_t CategoryGraph::setUnary(AreaId a, const std::vector<double>& u) {
  const VarId v = var(a);
  graph_.setFactor(v, Factor({v}, {u.size()}, u));
  return v;
}

}  // namespace loci
