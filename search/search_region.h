// The geometry of one room for object search: an axis-aligned box (floor rectangle from
// lower.xy to upper.xy, floor at lower.z, ceiling at upper.z) and the obstacles standing
// in it as axis-aligned boxes.
//
// Two rules use the obstacles:
//  - free volume (uniform "somewhere in the room" densities): a point is free when it
//    lies in the room box and inside no solid obstacle; hollow obstacles (a bookcase, an
//    open box) block the robot but may hold objects, so they do not reduce it;
//  - reachable floor (where the robot may stand to take a view): a floor point (x, y) is
//    reachable when it is at least `clearance` (the robot's radius) from every wall and
//    its Euclidean distance to every obstacle's footprint (its box seen from above,
//    hollow or not) is at least `clearance`. A disc-shaped robot fits there.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perception/relation_density.h"

namespace loci {

class WorldShape;

struct SearchObstacle {
  std::string id;
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
  bool hollow = false;

  // The bounding box of a placed shape.
  static SearchObstacle of(std::string id, const WorldShape& shape, bool hollow = false);
  bool contains(const Eigen::Vector3d& p) const;
  // Euclidean distance from a floor point to the footprint rectangle (0 inside it).
  double footprintDistance(const Eigen::Vector2d& xy) const;
};

class SearchRegion {
 public:
  // Throws InvalidArgument unless lower < upper on every axis (finite) and every
  // obstacle has lower <= upper.
  SearchRegion(std::string id, Eigen::Vector3d lower, Eigen::Vector3d upper,
               std::vector<SearchObstacle> obstacles = {});
  // A room whose floor is the rectangle [0, width] x [0, depth] at z = 0.
  static SearchRegion room(std::string id, double width, double depth, double height,
                           std::vector<SearchObstacle> obstacles = {});

  const std::string& id() const { return id_; }
  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }
  const std::vector<SearchObstacle>& obstacles() const { return obstacles_; }
  double floorZ() const { return lower_.z(); }

  bool contains(const Eigen::Vector3d& p) const;  // in the closed room box
  bool isFree(const Eigen::Vector3d& p) const;    // in the room and in no solid obstacle
  bool reachable(const Eigen::Vector2d& xy, double clearance) const;

  // The search grid over the room: along each axis n = max(1, round(extent / cellSize))
  // cells, so the cells tile the box exactly and are within half a cell of cellSize.
  // Throws InvalidArgument unless cellSize > 0.
  DensityGrid grid(double cellSize) const;

  void print(std::ostream& os) const;
  bool equals(const SearchRegion& other, double tol = 1e-9) const;

 private:
  std::string id_;
  Eigen::Vector3d lower_;
  Eigen::Vector3d upper_;
  std::vector<SearchObstacle> obstacles_;
};

}  // namespace loci
