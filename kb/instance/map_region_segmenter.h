// Local re-segmentation after a topological update (a door marked or unmarked, a place
// or an edge added or removed): only the areas around the changed places are segmented
// again, with the rules and ids of MapSegmenter::segment (kb/instance/map_segmenter.h),
// so the segmentation and the change equal those of a full re-segmentation; the cost
// follows the region (the changed places' areas and the doorways around them), plus a
// scan of the link list, instead of the whole map.
//
// Why it is exact: areas are connected components of non-door places, so an update
// changes only the components holding a changed place or one of its (former)
// neighbours; every other area keeps its places, its id (the overlap rule gives an
// unchanged component its old id, and fresh ids go only to the region's components),
// and its links, except links through a doorway next to the region or holding a changed
// place, which are worked out again from those doorways.
#pragma once

#include <optional>
#include <vector>

#include "kb/instance/instance_knowledge.h"
#include "kb/instance/map_change.h"
#include "kb/instance/map_segmentation.h"

namespace loci {

class MapRegionSegmenter {
 public:
  // `k` is the store after the update; `changed` the places whose door flag, edges or
  // existence changed (removed ones too), `formerNeighbours` the neighbours removed
  // places or edges had. Edits `seg` in place and returns the change (all but
  // evidenceChanged); nullopt, with `seg` and `nextId` untouched, when the region is
  // not closed (a place outside every area), for the caller to re-segment everything.
  static std::optional<MapChange> resegment(const InstanceKnowledge& k, MapSegmentation& seg, AreaId& nextId,
                                             const std::vector<PlaceId>& changed,
                                             const std::vector<PlaceId>& formerNeighbours);
};

}  // namespace loci
