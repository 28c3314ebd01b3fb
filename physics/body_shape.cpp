#include "physics/body_shape.h"

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include <Eigen/Geometry>

#include "engine/base/error.h"
#include "geometry/convex_polytope.h"

namespace loci {
namespace {

constexpr int kCylinderSides = 16;
constexpr int kSphereSubdivisions = 2;

// Icosahedron subdivided `levels` times, vertices on the unit sphere.
std::vector<Eigen::Vector3d> icosphere(int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                       {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                       {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& [a, b, c] : f) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  return v;
}

Eigen::Vector3d extentOf(const std::vector<std::vector<Eigen::Vector3d>>& parts) {
  Eigen::Vector3d lo = parts.front().front(), hi = lo;
  for (const auto& p : parts)
    for (const auto& v : p) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  return hi - lo;
}

}  // namespace

std::string bodyTypeName(BodyType t) {
  switch (t) {
    case BodyType::Box: return "box";
    case BodyType::Cylinder: return "cylinder";
    case BodyType::Sphere: return "sphere";
    case BodyType::Polyhedron: return "polyhedron";
    case BodyType::HollowBox: return "hollow-box";
    case BodyType::HollowPolyhedron: return "hollow-polyhedron";
    case BodyType::Table: return "table";
  }
  return "?";
}

std::optional<BodyType> parseBodyType(const std::string& s) {
  for (BodyType t : {BodyType::Box, BodyType::Cylinder, BodyType::Sphere, BodyType::Polyhedron, BodyType::HollowBox,
                     BodyType::HollowPolyhedron, BodyType::Table})
    if (bodyTypeName(t) == s) return t;
  return std::nullopt;
}

const std::vector<BodyType>& objectTypes() {
  static const std::vector<BodyType> types = {BodyType::Box,        BodyType::Cylinder,  BodyType::Sphere,
                                              BodyType::Polyhedron, BodyType::HollowBox, BodyType::HollowPolyhedron};
  return types;
}

BodyShape BodyShape::make(BodyType type, std::vector<std::vector<Eigen::Vector3d>> parts, const Eigen::Vector3d& extent,
                          bool convex) {
  BodyShape s;
  s.type_ = type;
  s.extent_ = extent;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& p : parts) {
    const ConvexPolytope hull = ConvexPolytope::hullOf(p);
    s.partVolumes_.push_back(hull.volume());
    s.volume_ += hull.volume();
    moment += hull.volume() * hull.centroid();
  }
  const Eigen::Vector3d com = moment / s.volume_;
  for (auto& p : parts)
    for (auto& v : p) v -= com;
  s.geometry_ = convex ? GeometrySpec::convex(std::move(parts.front())) : GeometrySpec::compound(std::move(parts));
  return s;
}

BodyShape BodyShape::box(const Eigen::Vector3d& size) {
  LOCI_REQUIRE((size.array() > 0).all(), "BodyShape::box: edge lengths must be positive");
  BodyShape s;
  s.type_ = BodyType::Box;
  s.geometry_ = GeometrySpec::box(size);
  s.extent_ = size;
  s.volume_ = size.prod();
  s.partVolumes_ = {s.volume_};
  return s;
}

BodyShape BodyShape::table(const Eigen::Vector3d& size) {
  BodyShape s = box(size);
  s.type_ = BodyType::Table;
  return s;
}

BodyShape BodyShape::cylinder(double radius, double height) {
  LOCI_REQUIRE(radius > 0 && height > 0, "BodyShape::cylinder: radius and height must be positive");
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < kCylinderSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kCylinderSides;
    for (double z : {-0.5 * height, 0.5 * height}) pts.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
  return make(BodyType::Cylinder, {pts}, Eigen::Vector3d(2 * radius, 2 * radius, height), true);
}

BodyShape BodyShape::sphere(double radius) {
  LOCI_REQUIRE(radius > 0, "BodyShape::sphere: radius must be positive");
  std::vector<Eigen::Vector3d> pts = icosphere(kSphereSubdivisions);
  for (auto& p : pts) p *= radius;
  return make(BodyType::Sphere, {pts}, Eigen::Vector3d::Constant(2 * radius), true);
}

BodyShape BodyShape::polyhedron(const std::vector<Eigen::Vector3d>& points) {
  const ConvexPolytope hull = ConvexPolytope::hullOf(points);
  return make(BodyType::Polyhedron, {hull.vertices()}, extentOf({hull.vertices()}), true);
}

BodyShape BodyShape::hollowBox(const Eigen::Vector3d& size, double wall) {
  LOCI_REQUIRE((size.array() > 2 * wall).all() && wall > 0, "BodyShape::hollowBox: walls must be thinner than half the box");
  const double sx = size.x(), sy = size.y(), sz = size.z(), h = sz - wall, zc = -0.5 * sz + wall + 0.5 * h;
  std::vector<std::vector<Eigen::Vector3d>> parts = {
      boxCorners({sx, sy, wall}, {0, 0, -0.5 * sz + 0.5 * wall}),
      boxCorners({wall, sy, h}, {0.5 * (sx - wall), 0, zc}),
      boxCorners({wall, sy, h}, {-0.5 * (sx - wall), 0, zc}),
      boxCorners({sx - 2 * wall, wall, h}, {0, 0.5 * (sy - wall), zc}),
      boxCorners({sx - 2 * wall, wall, h}, {0, -0.5 * (sy - wall), zc})};
  return make(BodyType::HollowBox, std::move(parts), size, false);
}

BodyShape BodyShape::hollowPolyhedron(const std::vector<Eigen::Vector3d>& points, double wall, double openBelow) {
  LOCI_REQUIRE(wall > 0, "BodyShape::hollowPolyhedron: wall must be positive");
  const ConvexPolytope hull = ConvexPolytope::hullOf(points);
  std::vector<std::vector<Eigen::Vector3d>> parts;
  for (const auto& tri : hull.triangles()) {
    const Eigen::Vector3d n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
    if (n.norm() < 1e-12) continue;
    Eigen::Vector3d u = n.normalized();
    if (u.dot(tri[0] - hull.centroid()) < 0) u = -u;  // outward
    if (u.z() > openBelow) continue;
    // A slab thinner than the triangle is wide: skip slivers that would be degenerate.
    std::vector<Eigen::Vector3d> slab(tri.begin(), tri.end());
    for (const auto& v : tri) slab.push_back(v - wall * u);
    if (ConvexPolytope::spansVolume(slab)) parts.push_back(std::move(slab));
  }
  LOCI_REQUIRE(!parts.empty(), "BodyShape::hollowPolyhedron: no facet is left");
  return make(BodyType::HollowPolyhedron, std::move(parts), extentOf({hull.vertices()}), false);
}

void BodyShape::print(std::ostream& os) const {
  os << "BodyShape(" << bodyTypeName(type_) << ", extent [" << extent_.x() << ", " << extent_.y() << ", " << extent_.z()
     << "], volume " << volume_ << ", " << geometry_.localParts().size() << " part(s))";
}

bool BodyShape::equals(const BodyShape& other, double tol) const {
  return type_ == other.type_ && (extent_ - other.extent_).norm() <= tol && std::abs(volume_ - other.volume_) <= tol &&
         geometry_.equals(other.geometry_, tol);
}

}  // namespace loci
