#include "scene/scene_description.h"

#include "engine/base/error.h"

namespace loci {

std::vector<DescriptionSentence> describeScene(const std::vector<std::string>& names, const RelationValues& truth,
                                               const DescriptionParams& params) {
  LOCI_REQUIRE(names.size() == truth.size(), "describeScene: one name per object required");
  const std::size_t n = truth.size();
  using R = SpatialRelation;
  auto impliedIn = [&](std::size_t x, std::size_t y) {
    for (std::size_t z = 0; z < n; ++z)
      if (z != x && z != y && (truth.get(R::In, x, z) || truth.get(R::OnT, x, z)) && truth.get(R::In, z, y)) return true;
    return false;
  };
  std::vector<DescriptionSentence> out;
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y) {
      if (x == y) continue;
      const bool sayIn = truth.get(R::In, x, y) && !impliedIn(x, y);
      if (sayIn) out.push_back({R::In, x, y, names[x] + " in " + names[y]});
      if (truth.get(R::On, x, y) && !(sayIn && params.inTakesPrecedence))
        out.push_back({R::On, x, y, names[x] + " on " + names[y]});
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
