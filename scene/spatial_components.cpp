#include "scene/spatial_components.h"

#include <algorithm>
#include <numeric>

namespace loci {

namespace {

// Union-find with path halving.
std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

bool linking(const PerceivedRelation& r) { return r.relation != SpatialRelation::OnT && (!r.p || *r.p != 0.0); }

}  // namespace

std::vector<SpatialComponent> spatialComponents(const std::vector<bool>& base,
                                                const std::vector<PerceivedRelation>& perceived) {
  const std::size_t n = base.size();
  const bool bad = std::any_of(perceived.begin(), perceived.end(), [&](const PerceivedRelation& r) {
    return r.trajector >= n || r.landmark >= n || r.trajector == r.landmark || base[r.trajector];
  });
  if (bad) {  // one component of everything: the solver reports the entry
    SpatialComponent all;
    all.objects.resize(n);
    std::iota(all.objects.begin(), all.objects.end(), std::size_t{0});
    all.base = base;
    all.perceived = perceived;
    return {all};
  }
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const PerceivedRelation& r : perceived)
    if (linking(r) && !base[r.landmark]) parent[findRoot(parent, r.trajector)] = findRoot(parent, r.landmark);
  // Components numbered by their smallest non-base object.
  std::vector<std::size_t> component(n, n);
  std::vector<SpatialComponent> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (base[i]) continue;
    const std::size_t root = findRoot(parent, i);
    if (component[root] == n) {
      component[root] = out.size();
      out.emplace_back();
    }
    component[i] = component[root];
  }
  // Each component's objects: its non-base objects and the base objects it names.
  std::vector<std::vector<std::size_t>> named(out.size());
  for (const PerceivedRelation& r : perceived)
    if (base[r.landmark]) named[component[r.trajector]].push_back(r.landmark);
  for (std::size_t i = 0; i < n; ++i)
    if (!base[i]) out[component[i]].objects.push_back(i);
  for (std::size_t c = 0; c < out.size(); ++c) {
    auto& objects = out[c].objects;
    objects.insert(objects.end(), named[c].begin(), named[c].end());
    std::sort(objects.begin(), objects.end());
    objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
    for (std::size_t g : objects) out[c].base.push_back(base[g]);
  }
  // A base object in several components has a position in each: entries are
  // renumbered per component. An entry that links nothing (On_t, or exactly 0) to an
  // object of another component is dropped: unlisted means exactly 0 as well.
  for (const PerceivedRelation& r : perceived) {
    SpatialComponent& c = out[component[r.trajector]];
    if (!base[r.landmark] && component[r.landmark] != component[r.trajector]) continue;
    auto at = [&](std::size_t g) {
      return static_cast<std::size_t>(std::lower_bound(c.objects.begin(), c.objects.end(), g) - c.objects.begin());
    };
    PerceivedRelation local = r;
    local.trajector = at(r.trajector);
    local.landmark = at(r.landmark);
    c.perceived.push_back(local);
  }
  return out;
}

}  // namespace loci
