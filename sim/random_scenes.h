// Seeded random scenes for the scene tests and benchmarks: n objects named A, B, ...,
// the last `bases` of them base objects, no geometry. Each On/In pair with a non-base
// first argument is, with probability `certain`, perceived as exactly 0 (or, with
// probability `certainOneShare` of those, exactly 1); else, with probability
// `observed`, perceived as p ~ U(0.02, 0.98); else not perceived.
#pragma once

#include <random>
#include <string>

#include "perception/scene.h"

namespace loci::testing {

inline Scene randomScene(std::size_t n, std::size_t bases, double observed, std::mt19937_64& rng, double certain = 0.0,
                         double certainOneShare = 0.0) {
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
        if (coin(rng) < certain) {
          const bool one = certainOneShare > 0.0 && coin(rng) >= 1.0 - certainOneShare;
          s.observations.push_back(Observation{r, x, y, one ? 1.0 : 0.0});
        } else if (coin(rng) < observed) {
          s.observations.push_back(Observation{r, x, y, u(rng)});
        }
      }
    }
  return s;
}

}  // namespace loci::testing
