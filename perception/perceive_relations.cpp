#include "perception/perceive_relations.h"

#include <algorithm>
#include <cmath>

#include "geometry/world_shape.h"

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

std::vector<PerceivedRelation> perceiveRelations(const Scene& scene, const PerceptionParams& params) {
  // Place every shape once; the pairwise loop then only evaluates the models.
  std::vector<std::optional<WorldShape>> shapes;
  shapes.reserve(scene.objects.size());
  for (const auto& o : scene.objects)
    shapes.push_back(o.hasShape() ? std::optional<WorldShape>(WorldShape::place(*o.geometry, *o.pose)) : std::nullopt);

  const OnModel on(params.on);
  const InModel in(params.in);
  std::vector<PerceivedRelation> out;
  for (std::size_t x = 0; x < scene.objects.size(); ++x) {
    if (scene.objects[x].base) continue;
    for (std::size_t y = 0; y < scene.objects.size(); ++y) {
      if (x == y) continue;
      const bool geometric = shapes[x].has_value() && shapes[y].has_value();
      // Far apart (bounding boxes further than the ON falloff can bridge): ON would be
      // reported 0 (D < negligible) and IN is 0 (no overlap with the hull), so skip the
      // exact geometry; the values are the same.
      const bool far = geometric && [&] {
        const double gap = boundingBoxGap(*shapes[x], *shapes[y]);
        return gap > 0.0 && on.distanceTerm(gap) < params.on.negligible;
      }();
      std::optional<std::vector<SignedDistance>> pairs;  // shared by ON and IN of the pair
      for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In}) {
        PerceivedRelation pr{r, x, y, std::nullopt, PerceptionSource::None};
        if (const Observation* ob = scene.observation(r, x, y)) {
          pr.p = ob->p;
          pr.source = PerceptionSource::Observation;
        } else if (far) {
          pr.p = 0.0;
          pr.source = PerceptionSource::Geometry;
        } else if (geometric) {
          if (!pairs) pairs = partDistances(*shapes[x], *shapes[y]);
          const double v = r == SpatialRelation::On ? on.evaluate(*shapes[x], *shapes[y], on.contactOf(*pairs)).value
                                                    : in.evaluate(*shapes[x], *shapes[y], nearest(*pairs)).value;
          pr.p = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
          pr.source = PerceptionSource::Geometry;
        }
        out.push_back(pr);
      }
    }
  }
  return out;
}

}  // namespace loci
