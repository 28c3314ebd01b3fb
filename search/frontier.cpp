#include "search/frontier.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/base/error.h"

namespace loci {

std::vector<Frontier> findFrontiers(const MapState& state) {
  const InstanceKnowledge& k = state.instance();
  const MapSegmentation& seg = state.segmentation();
  std::set<PlaceId> seen;
  std::vector<Frontier> out;
  for (const Place& p : k.places()) {  // by id, so clusters come out by smallest door place
    if (!p.door || seen.count(p.id)) continue;
    // The cluster of door places joined to p, and the areas next to it.
    std::vector<PlaceId> cluster, todo{p.id};
    std::set<AreaId> areas;
    seen.insert(p.id);
    while (!todo.empty()) {
      const PlaceId d = todo.back();
      todo.pop_back();
      cluster.push_back(d);
      for (PlaceId n : k.neighbours(d)) {
        if (k.place(n).door) {
          if (seen.insert(n).second) todo.push_back(n);
        } else if (const auto a = seg.areaOf(n)) {
          areas.insert(*a);
        }
      }
    }
    if (areas.size() != 1) continue;
    std::sort(cluster.begin(), cluster.end());
    out.push_back({cluster, *areas.begin()});
  }
  return out;
}

std::vector<double> placeholderCategoryBelief(const DefaultKnowledge& knowledge, const std::vector<double>& neighbour) {
  const std::size_t n = knowledge.numCategories();
  LOCI_REQUIRE(neighbour.size() == n, "placeholderCategoryBelief: one probability per category expected");
  double total = 0;
  for (double p : neighbour) {
    LOCI_REQUIRE(std::isfinite(p) && p >= 0, "placeholderCategoryBelief: probabilities must be >= 0");
    total += p;
  }
  LOCI_REQUIRE(std::abs(total - 1) < 1e-6, "placeholderCategoryBelief: the neighbour's belief must sum to 1");
  std::vector<double> out(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    if (neighbour[c] == 0) continue;
    double row = 0;
    for (std::size_t d = 0; d < n; ++d) row += knowledge.connectivity(c, d);
    LOCI_REQUIRE(row > 0, "placeholderCategoryBelief: category '" + knowledge.categories()[c] +
                              "' has no connectivity to any category");
    for (std::size_t d = 0; d < n; ++d) out[d] += neighbour[c] * knowledge.connectivity(c, d) / row;
  }
  return out;
}

double presenceUnderBelief(const DefaultKnowledge& knowledge, const std::vector<double>& categoryBelief,
                           const std::string& objectClass) {
  const ObjectClassModel& m = knowledge.objectClass(objectClass);
  LOCI_REQUIRE(categoryBelief.size() == knowledge.numCategories(), "presenceUnderBelief: one probability per category expected");
  double p = 0;
  for (std::size_t c = 0; c < categoryBelief.size(); ++c) p += categoryBelief[c] * m.presence(c);
  return p;
}

}  // namespace loci
