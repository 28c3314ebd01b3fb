#include "geometry/pose.h"

#include <cmath>

namespace loci {

void Pose::print(std::ostream& os) const {
  os << "Pose(position [" << position.x() << ", " << position.y() << ", " << position.z() << "], orientation ["
     << orientation.w() << ", " << orientation.x() << ", " << orientation.y() << ", " << orientation.z() << "])";
}

bool Pose::equals(const Pose& other, double tol) const {
  return (position - other.position).norm() <= tol &&
         std::abs(std::abs(orientation.dot(other.orientation)) - 1.0) <= tol;
}

}  // namespace loci
