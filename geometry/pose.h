// Rigid pose of an object: world = orientation * local + position. The orientation is a
// unit quaternion (w, x, y, z) as in the perception JSON.
#pragma once

#include <ostream>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace loci {

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Eigen::Vector3d apply(const Eigen::Vector3d& local) const { return orientation * local + position; }
  void print(std::ostream& os) const;
  // Same position and rotation (q and -q are the same rotation).
  bool equals(const Pose& other, double tol = 1e-9) const;
};

}  // namespace loci
