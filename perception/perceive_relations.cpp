#include "perception/perceive_relations.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "geometry/box_pairs.h"
#include "geometry/world_shape.h"
#include "perception/learned_perception.h"

namespace loci {

std::string perceptionSourceName(PerceptionSource s) {
  switch (s) {
    case PerceptionSource::Observation: return "observation";
    case PerceptionSource::Geometry: return "geometry";
    case PerceptionSource::None: return "none";
  }
  return "?";
}

void PerceivedRelation::print(std::ostream& os, const Scene& scene) const {
  os << relationName(relation) << "(" << scene.objects[trajector].id << ", " << scene.objects[landmark].id << ") ";
  if (p) os << *p;
  else os << "-";
  os << " [" << perceptionSourceName(source) << "]";
}

namespace {

// Ordered pairs as x * n + y, so that sorting gives the output order.
using PairKey = std::uint64_t;

// The ordered pairs (x, y), x not base, that may be listed: near pairs of shaped
// objects (both ways), every pair with an object without geometry, every observed
// pair; sorted, without repeats.
std::vector<PairKey> candidatePairs(const Scene& scene, const std::vector<std::optional<WorldShape>>& shapes,
                                    double reach, PerceptionStats& stats) {
  const std::size_t n = scene.objects.size();
  std::vector<std::size_t> shaped;
  std::vector<AlignedBox> boxes;
  for (std::size_t i = 0; i < n; ++i)
    if (shapes[i]) {
      shaped.push_back(i);
      boxes.push_back({shapes[i]->lower(), shapes[i]->upper()});
    }
  std::vector<PairKey> keys;
  auto add = [&](std::size_t x, std::size_t y) {
    if (x != y && !scene.objects[x].base) keys.push_back(PairKey{x} * n + y);
  };
  const auto near = nearBoxPairs(boxes, reach);
  stats.nearPairs = near.size();
  for (const auto& [i, j] : near) {
    add(shaped[i], shaped[j]);
    add(shaped[j], shaped[i]);
  }
  for (std::size_t u = 0; u < n; ++u) {
    if (shapes[u]) continue;
    for (std::size_t o = 0; o < n; ++o) {
      add(u, o);
      add(o, u);
    }
  }
  for (const Observation& ob : scene.observations) add(ob.trajector, ob.landmark);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

}  // namespace

std::vector<PerceivedRelation> perceiveLearnedSparse(const Scene& scene, const PerceptionParams& params,
                                                     const LearnedPerception& learned, PerceptionStats* stats) {
  const std::size_t n = scene.objects.size();
  // Place every shape once; the pairwise loop then only evaluates the models.
  std::vector<std::optional<WorldShape>> shapes;
  shapes.reserve(n);
  for (const auto& o : scene.objects)
    shapes.push_back(o.hasShape() ? std::optional<WorldShape>(WorldShape::place(*o.geometry, *o.pose)) : std::nullopt);
  std::unordered_map<PairKey, const Observation*> observed;  // by 2 * pair + relation
  for (const Observation& ob : scene.observations)
    observed[2 * (PairKey{ob.trajector} * n + ob.landmark) + (ob.relation == SpatialRelation::On ? 0 : 1)] = &ob;

  const OnModel on(params.on);
  const InModel in(params.in);
  // Learned models: the features of a pair, from each object placed once for them.
  const RelationFeatures featureModel(learned.features);
  std::vector<std::optional<FeatureBody>> bodies(n);
  auto features = [&](std::size_t x, std::size_t y) {
    for (std::size_t i : {x, y})
      if (!bodies[i]) bodies[i] = featureModel.prepare(*scene.objects[i].geometry, *scene.objects[i].pose);
    return featureModel.compute(*bodies[x], *bodies[y]);
  };
  PerceptionStats local;
  PerceptionStats& st = stats ? *stats : local;
  st = PerceptionStats{};
  st.reach = on.zeroBeyondGap();
  std::vector<PerceivedRelation> out;
  for (const PairKey key : candidatePairs(scene, shapes, st.reach, st)) {
    const std::size_t x = key / n, y = key % n;
    const bool geometric = shapes[x].has_value() && shapes[y].has_value();
    // Bounding boxes further apart than the ON falloff can bridge: ON would be
    // reported 0 (D < negligible) and IN is 0 (no overlap with the hull).
    const bool far = geometric && [&] {
      const double gap = boundingBoxGap(*shapes[x], *shapes[y]);
      return gap > 0.0 && on.distanceTerm(gap) < params.on.negligible;
    }();
    std::optional<std::vector<SignedDistance>> pairs;  // shared by ON and IN of the pair
    std::optional<RelationFeatures::Vector> pairFeatures;  // shared by the learned models
    bool counted = false;
    auto evaluated = [&] {
      if (!counted) ++st.evaluatedPairs;
      counted = true;
    };
    for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In}) {
      PerceivedRelation pr{r, x, y, std::nullopt, PerceptionSource::None};
      if (const auto it = observed.find(2 * key + (r == SpatialRelation::On ? 0 : 1)); it != observed.end()) {
        pr.p = it->second->p;
        pr.source = PerceptionSource::Observation;
      } else if (far) {
        continue;  // a geometric zero
      } else if (const LearnedRelationModel* model =
                     geometric ? (r == SpatialRelation::On ? learned.on : learned.in).get() : nullptr) {
        if (!pairFeatures) pairFeatures = features(x, y);
        evaluated();
        pr.p = model->value(*pairFeatures);
        pr.source = PerceptionSource::Geometry;
        if (*pr.p == 0.0) continue;
      } else if (geometric) {
        if (!pairs) pairs = partDistances(*shapes[x], *shapes[y]);
        evaluated();
        const double v = r == SpatialRelation::On ? on.evaluate(*shapes[x], *shapes[y], on.contactOf(*pairs)).value
                                                  : in.evaluate(*shapes[x], *shapes[y], nearest(*pairs)).value;
        pr.p = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
        pr.source = PerceptionSource::Geometry;
        if (*pr.p == 0.0) continue;
      }
      out.push_back(pr);
    }
  }
  return out;
}

std::vector<PerceivedRelation> perceiveSparse(const Scene& scene, const PerceptionParams& params,
                                              PerceptionStats* stats) {
  return perceiveLearnedSparse(scene, params, LearnedPerception{}, stats);
}

std::vector<PerceivedRelation> perceiveRelations(const Scene& scene, const PerceptionParams& params) {
  return perceiveLearned(scene, params, LearnedPerception{});
}

std::vector<PerceivedRelation> perceiveLearned(const Scene& scene, const PerceptionParams& params,
                                               const LearnedPerception& learned) {
  const std::vector<PerceivedRelation> sparse = perceiveLearnedSparse(scene, params, learned);
  std::vector<PerceivedRelation> out;
  std::size_t next = 0;
  for (std::size_t x = 0; x < scene.objects.size(); ++x) {
    if (scene.objects[x].base) continue;
    for (std::size_t y = 0; y < scene.objects.size(); ++y) {
      if (x == y) continue;
      for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In}) {
        if (next < sparse.size() && sparse[next].trajector == x && sparse[next].landmark == y &&
            sparse[next].relation == r)
          out.push_back(sparse[next++]);
        else
          out.push_back(PerceivedRelation{r, x, y, 0.0, PerceptionSource::Geometry});
      }
    }
  }
  return out;
}

}  // namespace loci
