// A configuration of object search: a relational description of where the target may
// be, always ending in a room ("book IN box ON table1 IN room1"), as the geometric side
// needs it: the target and each landmark with geometry, and whether the robot has
// located the landmark.
//
//   links[0] relates the target to links[0].landmark; links[i] relates
//   links[i - 1].landmark to links[i].landmark; the last object (the last landmark, or
//   the target when there are no links) is IN the room, placed by its RoomPlacement.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/geometry_spec.h"
#include "geometry/pose.h"
#include "perception/spatial_relation.h"

namespace loci {

class SearchRegion;

// Where an object whose position nothing else constrains may have its reference point
// (the origin of its geometry frame, at its orientation), within the room box:
//  - Anywhere: wherever its bounding box fits inside the room;
//  - Floor:    standing on the floor (lowest point at floor height), footprint inside;
//  - Band:     as Anywhere, with the reference point's height in [zMin, zMax].
struct RoomPlacement {
  enum class Kind { Anywhere, Floor, Band };
  Kind kind = Kind::Anywhere;
  double zMin = 0.0;
  double zMax = 0.0;

  static RoomPlacement anywhere() { return {}; }
  static RoomPlacement floor() { return {Kind::Floor, 0.0, 0.0}; }
  static RoomPlacement band(double zMin, double zMax) { return {Kind::Band, zMin, zMax}; }
};

struct ChainObject {
  std::string id;
  GeometrySpec geometry;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  // When `located`, where the robot knows the object is. Otherwise optional: a planning
  // hypothesis for the steps that follow a search for it (search/strategy_evaluator.h).
  std::optional<Pose> pose;
  bool located = false;
  RoomPlacement placement;

  // The box of allowed reference-point positions in the region (lower, upper; equal
  // heights for Floor). Throws InvalidArgument when the object does not fit.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> positionsIn(const SearchRegion& region) const;
};

struct ChainLink {
  SpatialRelation relation = SpatialRelation::On;  // On or In
  ChainObject landmark;
};

struct SearchConfiguration {
  std::string id;
  ChainObject target;
  std::vector<ChainLink> links;

  // Throws InvalidArgument for a relation other than On or In, a located object without
  // a pose, or a located target.
  void check() const;
  void print(std::ostream& os) const;
};

}  // namespace loci
