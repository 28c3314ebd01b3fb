#include "scene/scene_description.h"

#include "engine/base/error.h"

namespace loci {

std::vector<DescriptionSentence> describeScene(const std::vector<std::string>& names, const RelationValues& truth,
                                               const DescriptionParams& params) {
  LOCI_REQUIRE(names.size() == truth.size(), "describeScene: one name per object required");
  using R = SpatialRelation;
  // Only the true atoms are visited: x's row holds the z with In(x, z) or On_t(x, z).
  auto impliedIn = [&](std::size_t x, std::size_t y) {
    for (const RelationValues::Entry& e : truth.row(x)) {
      const std::size_t z = e.landmark;
      if (z != x && z != y && (e.has(R::In) || e.has(R::OnT)) && truth.get(R::In, z, y)) return true;
    }
    return false;
  };
  std::vector<DescriptionSentence> out;
  for (std::size_t x = 0; x < truth.size(); ++x)
    for (const RelationValues::Entry& e : truth.row(x)) {
      const std::size_t y = e.landmark;
      if (x == y) continue;
      const bool sayIn = e.has(R::In) && !impliedIn(x, y);
      if (sayIn) out.push_back({R::In, x, y, names[x] + " in " + names[y]});
      if (e.has(R::On) && !(sayIn && params.inTakesPrecedence)) out.push_back({R::On, x, y, names[x] + " on " + names[y]});
    }
  return out;
}

std::vector<std::string> describeSceneText(const std::vector<std::string>& names, const RelationValues& truth,
                                           const DescriptionParams& params) {
  std::vector<std::string> out;
  for (const auto& s : describeScene(names, truth, params)) out.push_back(s.text);
  return out;
}

}  // namespace loci
