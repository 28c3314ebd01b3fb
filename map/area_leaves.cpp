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
  for (std::size_t l = 0; l < t.numLeaves(); ++l) {
    const Factor e = l < np ? ConceptualMapGraph::propertyEvidence(k, m, a, l, 0)
                            : ConceptualMapGraph::detectionEvidence(k, m, a, l - np, 0, t.maxCount);
    const std::vector<double>& table = t.leafTable(l);
    const std::size_t card = t.leafCard(l);
    std::vector<double> msg(nc, 0.0);
    for (std::size_t x = 0; x < card; ++x) {
      const double ex = e.values()[x];
      if (ex == 0.0) continue;
      for (std::size_t c = 0; c < nc; ++c) msg[c] += table[c + nc * x] * ex;
    }
    const double s = scaleToMaxOne(msg);
    if (std::isinf(s)) {
      const std::string name = l < np ? ConceptualMapGraph::propertyName(k.properties()[l].name(), a)
                                      : ConceptualMapGraph::countName(k.objectClasses()[l - np].name(), a);
      throw InconsistentEvidence("conceptual map: the evidence on " + name + " has probability zero under the knowledge");
    }
    out.logScale += s;
    for (std::size_t c = 0; c < nc; ++c) out.unary[c] *= msg[c];
    out.evidence.push_back(e.values());
    out.message.push_back(std::move(msg));
  }
  const double s = scaleToMaxOne(out.unary);
  if (std::isinf(s))
    throw InconsistentEvidence("conceptual map: the evidence on " + ConceptualMapGraph::areaName(a) +
                               " has probability zero: no category fits all of it");
  out.logScale += s;
  return out;
}

std::vector<double> AreaLeaves::leafBelief(const AreaModelTables& t, std::size_t l,
                                           const std::vector<double>& linkProduct) const {
  const std::size_t nc = t.numCategories;
  std::vector<double> q = linkProduct;
  for (std::size_t g = 0; g < message.size(); ++g) {
    if (g == l) continue;
    for (std::size_t c = 0; c < nc; ++c) q[c] *= message[g][c];
    scaleToMaxOne(q);  // only q's shape matters: keep it away from underflow
  }
  const std::vector<double>& table = t.leafTable(l);
  const std::size_t card = t.leafCard(l);
  std::vector<double> b(card, 0.0);
  double total = 0.0;
  for (std::size_t x = 0; x < card; ++x) {
    double s = 0.0;
    for (std::size_t c = 0; c < nc; ++c) s += table[c + nc * x] * q[c];
    b[x] = evidence[l][x] * s;
    total += b[x];
  }
  LOCI_REQUIRE(total > 0.0, "conceptual map: a leaf belief has zero mass");
  for (double& x : b) x /= total;
  return b;
}

}  // namespace loci
