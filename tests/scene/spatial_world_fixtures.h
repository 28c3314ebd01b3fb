// Helpers for the tests of the forest enumeration and the sampler.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "scene/relation_values.h"
#include "perception/scene.h"
#include "sim/random_scenes.h"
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

// A random scene that falls apart into independent components: most pairs perceived
// as exactly 0 (share `certain`), the pairs to base objects that came out 0 observed
// with values of their own instead (continuous: no ties for the MAP); of the other
// pairs, the share `observed` perceived, the rest unperceived.
inline Scene scatteredScene(std::size_t n, std::size_t bases, double certain, std::mt19937_64& rng,
                            double observed = 1.0) {
  Scene s = testing::randomScene(n, bases, observed, rng, certain);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (Observation& o : s.observations)
    if (s.objects[o.landmark].base && o.p == 0.0) o.p = u(rng);
  return s;
}

}  // namespace loci::spatialtest
