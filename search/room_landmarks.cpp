#include "search/room_landmarks.h"

#include <set>

#include "engine/base/error.h"

namespace loci {

std::vector<std::string> RoomLandmarks::classesFor(const RelationPriors& priors, const std::string& target,
                                                   std::size_t maxLinks) {
  std::set<std::string> found, frontier{target};
  for (std::size_t depth = 0; depth < maxLinks && !frontier.empty(); ++depth) {
    std::set<std::string> next;
    for (const std::string& t : frontier)
      for (const auto& list : {priors.onLandmarks(t), priors.inLandmarks(t)})
        for (const std::string& l : list)
          if (l != target && found.insert(l).second) next.insert(l);
    frontier = std::move(next);
  }
  return {found.begin(), found.end()};
}

std::vector<RoomLandmark> RoomLandmarks::perceived(const Scene& scene, const std::string& targetClass) {
  std::vector<RoomLandmark> out;
  for (const SceneObject& o : scene.objects) {
    if (!o.hasShape() || o.objectClass.empty() || o.objectClass == targetClass) continue;
    RoomLandmark l;
    l.object.id = o.id;
    l.object.geometry = *o.geometry;
    l.object.orientation = o.pose->orientation;
    l.object.pose = *o.pose;
    l.object.located = true;
    l.object.placement = o.base ? RoomPlacement::floor() : RoomPlacement::anywhere();
    l.objectClass = o.objectClass;
    l.perceived = true;
    out.push_back(std::move(l));
  }
  return out;
}

RelationMarginals RoomLandmarks::marginals(const PerceivedRoom& room, const SceneReasonerParams& params) {
  SceneReasoning reasoning;
  try {
    reasoning = SceneReasoner(params).run(room.scene);
  } catch (const DataError& e) {
    throw e.inFile(room.source);
  }
  if (!reasoning.feasible)
    throw InconsistentEvidence(room.source + ": the scene has no world that satisfies the spatial axioms");
  RelationMarginals out;
  for (const SceneRelation& r : reasoning.relations)
    if (r.relation != SpatialRelation::OnT)
      out[{r.relation, reasoning.objectIds[r.trajector], reasoning.objectIds[r.landmark]}] = r.marginal;
  return out;
}

}  // namespace loci
