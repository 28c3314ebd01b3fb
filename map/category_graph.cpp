#include "map/category_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/base/error.h"
#include "map/conceptual_map_graph.h"

namespace loci {

CategoryGraph CategoryGraph::build(const DefaultKnowledge& k, const AreaModelTables& t,
                                   const std::map<AreaId, AreaLeaves>& leaves, const std::vector<AreaLink>& links) {
  const std::size_t nc = t.numCategories;
  CategoryGraph out;
  out.categories_ = k.categories();
  out.connectivity_ = t.connectivity;
  LOCI_REQUIRE(out.connectivity_.size() == nc * nc, "conceptual map: connectivity table of the wrong size");
  out.areas_.reserve(leaves.size());
  for (const auto& [a, l] : leaves) out.addArea(a, l.unary);  // std::map: sorted by id
  for (const AreaLink& l : links) out.addLink(l.a, l.b);
  return out;
}

void CategoryGraph::addArea(AreaId a, const std::vector<double>& unary) {
  LOCI_REQUIRE(!hasArea(a), "conceptual map: area " + std::to_string(a) + " is in the category graph");
  const VarId v = graph_.addVariable(Variable(ConceptualMapGraph::categoryName(a), categories_));
  unary_.push_back(graph_.addFactor(Factor({v}, {categories_.size()}, unary)));
  linksOf_.emplace_back();
  index_.emplace(a, v);
  areas_.insert(std::upper_bound(areas_.begin(), areas_.end(), a), a);
}

std::size_t CategoryGraph::addLink(AreaId x, AreaId y) {
  const AreaId a = std::min(x, y), b = std::max(x, y);
  LOCI_REQUIRE(a != b && !linkFactor(a, b), "conceptual map: link " + std::to_string(a) + " - " + std::to_string(b) +
                                                 " is in the category graph");
  const VarId va = var(a), vb = var(b);
  const std::size_t nc = categories_.size();
  const std::size_t f = graph_.addFactor(Factor({va, vb}, {nc, nc}, connectivity_));
  links_.push_back({a, b, f});
  linksOf_[va].push_back(f);
  linksOf_[vb].push_back(f);
  linkIndex_.emplace(std::make_pair(a, b), f);
  return f;
}

std::size_t CategoryGraph::removeLink(AreaId x, AreaId y) {
  const AreaId a = std::min(x, y), b = std::max(x, y);
  const auto f = linkFactor(a, b);
  if (!f) throw InvalidArgument("conceptual map: no link " + std::to_string(a) + " - " + std::to_string(b));
  const std::size_t nc = categories_.size();
  graph_.setFactor(*f, Factor(graph_.factor(*f).vars(), {nc, nc}, std::vector<double>(nc * nc, 1.0)));
  linkIndex_.erase(std::make_pair(a, b));
  links_.erase(std::find_if(links_.begin(), links_.end(), [&](const Link& l) { return l.factor == *f; }));
  for (AreaId end : {a, b}) {
    std::vector<std::size_t>& of = linksOf_[var(end)];
    of.erase(std::find(of.begin(), of.end(), *f));
  }
  return *f;
}

std::size_t CategoryGraph::removeArea(AreaId a) {
  const VarId v = var(a);
  LOCI_REQUIRE(linksOf_[v].empty(), "conceptual map: area " + std::to_string(a) + " still has links");
  const std::size_t u = unary_[v];
  graph_.setFactor(u, Factor({v}, {categories_.size()}, std::vector<double>(categories_.size(), 1.0)));
  index_.erase(a);
  areas_.erase(std::lower_bound(areas_.begin(), areas_.end(), a));
  return u;
}

double CategoryGraph::deadLogZ() const {
  return static_cast<double>(deadVariables()) * std::log(static_cast<double>(categories_.size()));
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
  graph_.setFactor(unary_[v], Factor({v}, {u.size()}, u));
  return unary_[v];
}

}  // namespace loci
