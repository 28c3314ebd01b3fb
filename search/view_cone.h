// A view cone: what one image taken from a camera pose can show (a sensing action s of
// the reference's eq. (1), without the recognition algorithm). The camera sits at
// `position`, looks along pan (radians about +z, from +x) and tilt (radians, up > 0):
//   forward = (cos t cos p, cos t sin p, sin t), left = (-sin p, cos p, 0),
//   up = forward x left = (-sin t cos p, -sin t sin p, cos t).
// A point x is covered when, with d = x - position and f = d . forward,
//   minRange <= |d| <= maxRange,  f > 0,
//   |d . left| <= f tan(horizontalFov / 2),  |d . up| <= f tan(verticalFov / 2),
// i.e. it lies in the image's rectangular pyramid between two spheres about the camera
// (all boundaries closed). A cell is covered when its centre is. Occlusion is not
// modelled.
#pragma once

#include <cmath>
#include <ostream>

#include <Eigen/Core>

namespace loci {

struct ViewCone {
  // The cone's axes and limits computed once, for testing many points.
  struct Frame {
    Eigen::Vector3d position, forward, left, up;
    double tanHalfH = 0, tanHalfV = 0, minRange2 = 0, maxRange2 = 0;
    bool covers(const Eigen::Vector3d& x) const {
      const Eigen::Vector3d d = x - position;
      const double r2 = d.squaredNorm();
      if (r2 > maxRange2 || r2 < minRange2) return false;
      const double f = d.dot(forward);
      return f > 0 && std::abs(d.dot(left)) <= f * tanHalfH && std::abs(d.dot(up)) <= f * tanHalfV;
    }
  };

  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double pan = 0.0;
  double tilt = 0.0;
  double horizontalFov = 1.0471975511965976;  // 60 degrees
  double verticalFov = 0.7853981633974483;    // 45 degrees
  double minRange = 0.3;
  double maxRange = 3.0;

  Eigen::Vector3d forward() const;
  Eigen::Vector3d left() const;
  Eigen::Vector3d up() const;

  // Throws InvalidArgument unless both fields of view are in (0, pi), 0 <= minRange <
  // maxRange and every value is finite.
  void check() const;
  Frame frame() const;
  bool covers(const Eigen::Vector3d& x) const { return frame().covers(x); }
  // An axis-aligned box holding every covered point: the pyramid cut at forward depth
  // maxRange, intersected with the box of the outer sphere.
  void bounds(Eigen::Vector3d& lower, Eigen::Vector3d& upper) const;

  void print(std::ostream& os) const;
  bool equals(const ViewCone& other, double tol = 1e-9) const;
};

}  // namespace loci
