// Hand-built table scenes whose ground truths are known: a book on the table, a stack of
// two boxes, a ball in an open box (a cup), two boxes apart. Bodies rest exactly on
// what holds them (the lowest vertex of the loci geometry on the supporting face).
#pragma once

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>

#include "physics/table_scene.h"

namespace loci::testing {

inline constexpr double kTableTop = 0.725;

// Just the table of the default parameters.
inline TableScene emptyTable() {
  const TableSceneParams p;
  TableScene s;
  SimBody table{BodyShape::table(p.tableSize), Pose{}, p.tableFriction, 0.0};
  table.pose.position = Eigen::Vector3d(0, 0, p.tableTop - 0.5 * p.tableSize.z());
  s.bodies.push_back(std::move(table));
  s.settled = true;
  return s;
}

// Adds `shape` upright with its lowest point at height `bottom`, centred over (x, y);
// returns its index.
inline std::size_t addResting(TableScene& s, const BodyShape& shape, double x, double y, double bottom,
                              double friction = 0.6, double density = 500.0) {
  double low = std::numeric_limits<double>::infinity();
  for (const auto& part : shape.geometry().localParts())
    for (const auto& v : part) low = std::min(low, v.z());
  SimBody b{shape, Pose{}, friction, density * shape.volume()};
  b.pose.position = Eigen::Vector3d(x, y, bottom - low);
  s.bodies.push_back(std::move(b));
  return s.bodies.size() - 1;
}

// 1: a 20 x 15 x 4 cm book lying on the table.
inline TableScene bookOnTable() {
  TableScene s = emptyTable();
  addResting(s, BodyShape::box({0.2, 0.15, 0.04}), 0.0, 0.0, kTableTop);
  return s;
}

// 1: a 12 cm cube on the table, 2: an 8 cm cube on top of it.
inline TableScene stackOfTwo() {
  TableScene s = emptyTable();
  addResting(s, BodyShape::box({0.12, 0.12, 0.12}), 0.0, 0.0, kTableTop);
  addResting(s, BodyShape::box({0.08, 0.08, 0.08}), 0.0, 0.0, kTableTop + 0.12);
  return s;
}

// 1: an open box 14 x 14 x 10 cm (walls and floor 1.5 cm, so that the ball drops more
// than causal support's 1 cm when the cup goes), 2: a ball of radius 3 cm on its floor.
inline TableScene ballInCup() {
  TableScene s = emptyTable();
  const double wall = 0.015;
  addResting(s, BodyShape::hollowBox({0.14, 0.14, 0.10}, wall), 0.0, 0.0, kTableTop);
  addResting(s, BodyShape::sphere(0.03), 0.0, 0.0, kTableTop + wall);
  return s;
}

// 1 and 2: two 8 cm cubes 30 cm apart on the table.
inline TableScene boxBesideBox() {
  TableScene s = emptyTable();
  addResting(s, BodyShape::box({0.08, 0.08, 0.08}), -0.15, 0.0, kTableTop);
  addResting(s, BodyShape::box({0.08, 0.08, 0.08}), 0.15, 0.0, kTableTop);
  return s;
}

}  // namespace loci::testing
