#include "map/area_leaves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/base/error.h"
#include "map/conceptual_map_graph.h"

namespace loci {
namespace {

// Scales v to a largest entry of 1 and returns the log of the factor taken out
// (-inf when v is all zero; v is then left as it is).
double scaleToMaxOne(std::vector<double>& v) {
  const double mx = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  if (!(mx > 0.0)) return -std::numeric_limits<double>::infinity();
  for (double& x : v) x /= mx;
  return std::log(mx);
}

}  // namespace

AreaLeaves AreaLeaves::compute(const DefaultKnowledge& k, const MapState& m, const AreaModelTables& t, AreaId a) {
  const std::size_t nc = t.numCategories;
  const std::size_t np = k.properties().size();
  AreaLeaves out;
  out.unary.assign(nc, 1.0);
  auto addLeaf = [&](AreaLeaf leaf, const std::string& name) {
    const std::vector<double>& table = t.leafTable(leaf.table);
    const std::size_t card = t.leafCard(leaf.table);
    leaf.message.assign(nc, 0.0);
    for (std::size_t x = 0; x < card; ++x) {
      const double ex = leaf.evidence[x];
      if (ex == 0.0) continue;
      for (std::size_t c = 0; c < nc; ++c) leaf.message[c] += table[c + nc * x] * ex;
    }
    const double s = scaleToMaxOne(leaf.message);
    if (std::isinf(s))
      throw InconsistentEvidence("conceptual map: the evidence on " + name + " has probability zero under the knowledge");
    out.logScale += s;
    for (std::size_t c = 0; c < nc; ++c) out.unary[c] *= leaf.message[c];
    out.leaves.push_back(std::move(leaf));
  };
  for (std::size_t p = 0; p < np; ++p)
    for (auto& [place, e] : ConceptualMapGraph::placeEvidence(k, m, a, p))
      addLeaf(AreaLeaf{p, place, std::move(e), {}}, ConceptualMapGraph::propertyName(k.properties()[p].name(), place));
  for (std::size_t c = 0; c < k.objectClasses().size(); ++c)
    addLeaf(AreaLeaf{np + c, std::nullopt, ConceptualMapGraph::detectionEvidence(k, m, a, c, 0, t.maxCount).values(), {}},
            ConceptualMapGraph::countName(k.objectClasses()[c].name(), a));
  const double s = scaleToMaxOne(out.unary);
  if (std::isinf(s))
    throw InconsistentEvidence("conceptual map: the evidence on " + ConceptualMapGraph::areaName(a) +
                               " has probability zero: no category fits all of it");
  out.logScale += s;
  return out;
}

std::vector<double> AreaLeaves::propertyBelief(const AreaModelTables& t, std::size_t property, PlaceId p,
                                               const std::vector<double>& linkProduct) const {
  const auto it = std::find_if(leaves.begin(), leaves.end(),
                               [&](const AreaLeaf& l) { return l.table == property && l.place == p; });
  return belief(t, property, it == leaves.end() ? nullptr : &*it, linkProduct);
}

std::vector<double> AreaLeaves::countBelief(const AreaModelTables& t, std::size_t objectClass,
                                            const std::vector<double>& linkProduct) const {
  const std::size_t table = t.property.size() + objectClass;
  const auto it = std::find_if(leaves.begin(), leaves.end(), [&](const AreaLeaf& l) { return l.table == table; });
  LOCI_REQUIRE(it != leaves.end(), "conceptual map: no count leaf for class " + std::to_string(objectClass));
  return belief(t, table, &*it, linkProduct);
}

std::vector<double> AreaLeaves::belief(const AreaModelTables& t, std::size_t table, const AreaLeaf* own,
                                       const std::vector<double>& linkProduct) const {
  const std::size_t nc = t.numCategories;
  std::vector<double> q = linkProduct;
  for (const AreaLeaf& g : leaves) {
    if (&g == own) continue;
    for (std::size_t c = 0; c < nc; ++c) q[c] *= g.message[c];
    scaleToMaxOne(q);  // only q's shape matters: keep it away from underflow
  }
  const std::vector<double>& p = t.leafTable(table);
  const std::size_t card = t.leafCard(table);
  std::vector<double> b(card, 0.0);
  double total = 0.0;
  for (std::size_t x = 0; x < card; ++x) {
    double s = 0.0;
    for (std::size_t c = 0; c < nc; ++c) s += p[c + nc * x] * q[c];
    b[x] = (own ? own->evidence[x] : 1.0) * s;
    total += b[x];
  }
  LOCI_REQUIRE(total > 0.0, "conceptual map: a leaf belief has zero mass");
  for (double& x : b) x /= total;
  return b;
}

}  // namespace loci
