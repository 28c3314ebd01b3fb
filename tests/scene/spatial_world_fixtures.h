// Helpers for the tests of the forest enumeration and the sampler.
#pragma once

#include <string>
#include <vector>

#include "scene/relation_values.h"
#include "perception/scene.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci::spatialtest {

inline std::vector<bool> bases(const Scene& s) {
  std::vector<bool> b;
  for (const auto& o : s.objects) b.push_back(o.base);
  return b;
}

inline testing::AxiomWorld toWorld(const Scene& s, const RelationValues& v) {
  testing::AxiomWorld w(s.objects.size());
  for (std::size_t x = 0; x < w.size(); ++x) {
    w.base[x] = s.objects[x].base;
    for (std::size_t y = 0; y < w.size(); ++y) {
      w.on[x][y] = v.get(SpatialRelation::On, x, y);
      w.in[x][y] = v.get(SpatialRelation::In, x, y);
      w.ont[x][y] = v.get(SpatialRelation::OnT, x, y);
    }
  }
  return w;
}

}  // namespace loci::spatialtest
