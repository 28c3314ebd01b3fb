// What one instance update changed in the segmented map, for an incremental inference
// layer: which area variables to create or drop, which areas' evidence to rebuild, and
// which connectivity factors to add or remove.
#pragma once

#include <iosfwd>
#include <utility>
#include <vector>

#include "kb/instance/map_types.h"

namespace loci {

struct AreaMerge {
  AreaId into = 0;            // the id the merged area keeps
  std::vector<AreaId> from;   // the old areas now inside it (including `into` if it existed)
};

struct AreaSplit {
  AreaId from = 0;            // the old area
  std::vector<AreaId> into;   // the areas holding its places now (may include `from`)
};

struct MapChange {
  std::vector<AreaId> created;   // ids new in this segmentation
  std::vector<AreaId> removed;   // ids gone from it (merged away, emptied, ...)
  std::vector<AreaMerge> merged;
  std::vector<AreaSplit> split;
  std::vector<AreaId> placesChanged;    // surviving ids whose set of places changed
  std::vector<AreaId> evidenceChanged;  // surviving ids with new observations or detections
  std::vector<std::pair<AreaId, AreaId>> linksAdded;    // (a < b)
  std::vector<std::pair<AreaId, AreaId>> linksRemoved;  // (a < b)

  bool empty() const;
  // Areas whose factors must be rebuilt: created, placesChanged and evidenceChanged.
  std::vector<AreaId> dirtyAreas() const;
  void print(std::ostream& os) const;
  bool equals(const MapChange& other) const;
};

std::ostream& operator<<(std::ostream& os, const MapChange& c);

}  // namespace loci
