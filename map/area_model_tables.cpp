#include "map/area_model_tables.h"

#include "engine/base/error.h"

namespace loci {

AreaModelTables::AreaModelTables(const DefaultKnowledge& k, std::size_t maxCount_)
    : numCategories(k.numCategories()), maxCount(maxCount_) {
  LOCI_REQUIRE(maxCount >= 1, "conceptual map: maxCount must be >= 1");
  const std::size_t nc = numCategories;
  for (const PropertyModel& pm : k.properties()) {
    std::vector<double> t(pm.numValues() * nc);
    for (std::size_t c = 0; c < nc; ++c)
      for (std::size_t x = 0; x < pm.numValues(); ++x) t[c + nc * x] = pm.p(x, c);
    property.push_back(std::move(t));
  }
  const std::size_t counts = maxCount + 1;
  for (const ObjectClassModel& oc : k.objectClasses()) {
    std::vector<double> t(counts * nc);
    for (std::size_t c = 0; c < nc; ++c) {
      const std::vector<double> d = oc.countDistribution(c, maxCount);
      for (std::size_t n = 0; n < counts; ++n) t[c + nc * n] = d[n];
    }
    count.push_back(std::move(t));
  }
  connectivity.resize(nc * nc);
  for (std::size_t y = 0; y < nc; ++y)
    for (std::size_t x = 0; x < nc; ++x) connectivity[x + nc * y] = k.connectivity(x, y);
}

}  // namespace loci
