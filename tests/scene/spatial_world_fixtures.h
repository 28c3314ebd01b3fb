// Random scenes and helpers for the tests of the forest enumeration and the sampler.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "kb/scene/relation_values.h"
#include "kb/scene/scene.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci::spatialtest {

// n objects, the last `bases` of them base objects; each On/In pair perceived with
// probability `observed` (p ~ U(0.02, 0.98)), or exactly 0 / 1 with probability `certain`.
inline Scene randomScene(std::size_t n, std::size_t bases, double observed, double certain, std::mt19937_64& rng) {
  Scene s;
  for (std::size_t i = 0; i < n; ++i) {
    SceneObject o;
    o.id = std::string(1, static_cast<char>('A' + i));
    o.base = i >= n - bases;
    s.objects.push_back(o);
  }
  std::uniform_real_distribution<double> u(0.02, 0.98), coin(0.0, 1.0);
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y) {
      if (x == y || s.objects[x].base) continue;
      for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In}) {
        if (coin(rng) < certain) s.observations.push_back(Observation{r, x, y, coin(rng) < 0.8 ? 0.0 : 1.0});
        else if (coin(rng) < observed) s.observations.push_back(Observation{r, x, y, u(rng)});
      }
    }
  return s;
}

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
