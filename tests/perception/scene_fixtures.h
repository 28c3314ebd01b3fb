// Constructed objects for the perceptual-model tests: boxes, a faceted ball, a bowl and
// an open box as compounds of convex parts. Sizes in metres.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/world_shape.h"
#include "geometry/geometry_spec.h"
#include "geometry/pose.h"

namespace loci::testing {

inline Pose poseAt(const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Pose pose;
  pose.position = p;
  pose.orientation = q;
  return pose;
}

inline WorldShape boxAt(const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                        const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return WorldShape::place(GeometrySpec::box(size), poseAt(centre, q));
}

// Latitude-longitude polyhedron inscribed in a sphere; includes both poles.
inline GeometrySpec ballGeometry(double radius, int rings = 8, int sectors = 12) {
  std::vector<Eigen::Vector3d> v = {{0, 0, radius}, {0, 0, -radius}};
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double phi = 2 * M_PI * j / sectors;
      v.emplace_back(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                     radius * std::cos(theta));
    }
  }
  return GeometrySpec::convex(v);
}

// A bowl with its bottom at z = 0: an octagonal plate (radius r0, thickness t) and eight
// wall slabs flaring out to radius r1 at height h.
inline GeometrySpec bowlGeometry(double r0 = 0.06, double r1 = 0.1, double h = 0.12, double t = 0.01, int sides = 8) {
  std::vector<std::vector<Eigen::Vector3d>> parts;
  std::vector<Eigen::Vector3d> plate;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * M_PI * k / sides;
    plate.emplace_back(r0 * std::cos(a), r0 * std::sin(a), 0.0);
    plate.emplace_back(r0 * std::cos(a), r0 * std::sin(a), t);
  }
  parts.push_back(plate);
  for (int k = 0; k < sides; ++k) {
    std::vector<Eigen::Vector3d> wall;
    for (int e = 0; e < 2; ++e) {
      const double a = 2 * M_PI * (k + e) / sides;
      const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
      for (double off : {0.0, t}) {
        wall.push_back((r0 + off) * dir + Eigen::Vector3d(0, 0, t));
        wall.push_back((r1 + off) * dir + Eigen::Vector3d(0, 0, h));
      }
    }
    parts.push_back(wall);
  }
  return GeometrySpec::compound(parts);
}

// An open box (no lid) of five plates of thickness t, outer size (sx, sy, sz), bottom at z = 0.
inline GeometrySpec openBoxGeometry(double sx = 0.4, double sy = 0.3, double sz = 0.2, double t = 0.01) {
  return GeometrySpec::compound({
      boxCorners({sx, sy, t}, {0, 0, t / 2}),
      boxCorners({t, sy, sz - t}, {sx / 2 - t / 2, 0, t + (sz - t) / 2}),
      boxCorners({t, sy, sz - t}, {-sx / 2 + t / 2, 0, t + (sz - t) / 2}),
      boxCorners({sx - 2 * t, t, sz - t}, {0, sy / 2 - t / 2, t + (sz - t) / 2}),
      boxCorners({sx - 2 * t, t, sz - t}, {0, -sy / 2 + t / 2, t + (sz - t) / 2}),
  });
}

}  // namespace loci::testing
