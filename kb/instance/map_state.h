// The conceptual map's instance side, kept segmented: applies instance updates one at a
// time, re-segments after topological ones (place, edge, door), and reports what changed
// (MapChange) so that an incremental inference layer can add, drop or rebuild the
// variables and factors of the affected areas only. Gives each area's accumulated
// property and object evidence (kb/instance/area_evidence.h).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kb/instance/area_evidence.h"
#include "kb/default/default_knowledge.h"
#include "kb/instance/instance_knowledge.h"
#include "kb/instance/instance_update.h"
#include "kb/instance/map_change.h"
#include "kb/instance/map_segmentation.h"

namespace loci {

struct MapStateParams {
  // Incremental: updates whose effect is local skip the re-segmentation (a place added
  // from a non-door place joins its area; a new place with no neighbour is a new area;
  // a door place reached from a non-door place changes nothing; an edge inside one area
  // changes nothing), and the other topological updates re-segment only the region
  // around the changed places (kb/instance/map_region_segmenter.h); the result is the
  // same as Full, which re-segments the whole map after every topological update.
  enum class Resegmentation { Incremental, Full };
  Resegmentation resegmentation = Resegmentation::Incremental;
};

class MapState {
 public:
  // With `knowledge`, observations and detections are checked against it on apply
  // (property, values, object class); the pointer must outlive the MapState.
  explicit MapState(const DefaultKnowledge* knowledge = nullptr, MapStateParams params = {})
      : knowledge_(knowledge), params_(params) {}

  // Throws InvalidArgument on an update the store refuses; the state is then unchanged.
  MapChange apply(const InstanceUpdate& u);
  // Applies a batch and segments once at the end, so ids are handed out once for the
  // batch (an instance file) and the change is reported against the state before it.
  // An update the store refuses throws, leaving the earlier updates of the batch applied
  // and the segmentation stale until the next topological update.
  MapChange applyAll(const std::vector<InstanceUpdate>& us);

  const InstanceKnowledge& instance() const { return instance_; }
  const MapSegmentation& segmentation() const { return segmentation_; }

  AreaPropertyEvidence propertyEvidence(AreaId area, const PropertyModel& property) const;
  AreaObjectEvidence objectEvidence(AreaId area, const std::string& objectClass) const;
  // Object classes with any report in the area, sorted.
  std::vector<std::string> detectedClasses(AreaId area) const;

  // The segmentation, then each area's observation and detection counts.
  void print(std::ostream& os) const;

 private:
  void check(const InstanceUpdate& u) const;
  // The change of a local topological update, or nullopt when it needs re-segmenting.
  std::optional<MapChange> localChange(const InstanceUpdate& u);

  const DefaultKnowledge* knowledge_;
  MapStateParams params_;
  InstanceKnowledge instance_;
  MapSegmentation segmentation_;
  AreaId nextId_ = 0;
  std::map<PlaceId, std::vector<PropertyObservation>> observationsAt_;
  std::map<PlaceId, std::vector<ObjectDetection>> detectionsAt_;
};

}  // namespace loci
