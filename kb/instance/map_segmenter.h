// Segments the places into areas and doorways, and keeps area ids stable across
// re-segmentation.
//
// Areas are the connected components of non-door places over travelled edges (an edge
// touching a door place joins nothing). Doorways are connected clusters of door places;
// each links the areas of its non-door neighbours pairwise (MapSegmentation).
//
// Stable ids. Let overlap(A, C) be the number of places an old area A shares with a new
// component C. Pairs with overlap > 0 are taken in order of decreasing overlap, then
// increasing old id, then increasing smallest place of C; a pair gives C the id of A when
// neither A's id nor C has been given yet. So an area that grows, shrinks or merges with
// smaller areas keeps its id; on a split, the part holding most of its places keeps it;
// on a merge, the id of the old area contributing most places survives (ties: the older,
// i.e. smaller, id). Components left without an id take fresh ids (never reused), in
// order of their smallest place. Cost: O(places + edges) per call.
#pragma once

#include <vector>

#include "kb/instance/instance_knowledge.h"
#include "kb/instance/map_change.h"
#include "kb/instance/map_segmentation.h"

namespace loci {

class MapSegmenter {
 public:
  struct Result {
    MapSegmentation segmentation;
    MapChange change;  // everything but evidenceChanged
  };
  // `nextId` is the smallest id never handed out; fresh ids advance it.
  static Result segment(const InstanceKnowledge& k, const MapSegmentation& previous, AreaId& nextId);

  // The id rule above for some new components (each sorted, in order of their smallest
  // place) against the previous segmentation: one id per component, and the change's
  // created, merged and split. Used by segment() and by the local re-segmentation
  // (kb/instance/map_region_segmenter.h) on the components of a region.
  struct Ids {
    std::vector<AreaId> ids;
    MapChange change;
  };
  static Ids assignIds(const std::vector<std::vector<PlaceId>>& comps, const MapSegmentation& previous,
                       AreaId& nextId);
};

}  // namespace loci
