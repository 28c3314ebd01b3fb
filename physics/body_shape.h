// The rigid bodies of the simulated table scenes: the reference's six object types
// (Sec. III-A: solid box, cylinder, sphere and random convex polyhedron; a box with one
// face removed; a random convex polyhedron with the faces of one side removed) and the
// table. Each holds its loci geometry in the body frame, whose origin is the centre of
// mass (uniform density), and what Bullet simulates: the primitive for boxes, cylinders
// and spheres (their geometry is the polyhedral approximation loci's convex code needs:
// a 16-sided prism, a twice-subdivided icosahedron, within 2% of the radius), the convex
// parts themselves otherwise.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/geometry_spec.h"

namespace loci {

enum class BodyType { Box, Cylinder, Sphere, Polyhedron, HollowBox, HollowPolyhedron, Table };

// "box", "cylinder", "sphere", "polyhedron", "hollow-box", "hollow-polyhedron", "table".
std::string bodyTypeName(BodyType t);
std::optional<BodyType> parseBodyType(const std::string& s);
// The six object types (every type but the table), in declaration order.
const std::vector<BodyType>& objectTypes();

class BodyShape {
 public:
  // Edge lengths, centred.
  static BodyShape box(const Eigen::Vector3d& size);
  // Axis along the body z axis.
  static BodyShape cylinder(double radius, double height);
  static BodyShape sphere(double radius);
  // The convex hull of the points (at least 4, not coplanar).
  static BodyShape polyhedron(const std::vector<Eigen::Vector3d>& points);
  // Outer edge lengths; the face at +z is open; walls `wall` thick.
  static BodyShape hollowBox(const Eigen::Vector3d& size, double wall);
  // The hull of the points as a shell `wall` thick, without the facets whose outward
  // normal has a z component above openBelow (the open side faces +z). Each kept facet
  // triangle is one slab part: the triangle and its copy moved `wall` inwards.
  static BodyShape hollowPolyhedron(const std::vector<Eigen::Vector3d>& points, double wall, double openBelow = 0.3);
  static BodyShape table(const Eigen::Vector3d& size);

  BodyType type() const { return type_; }
  // Parts in the body frame (centre of mass at the origin).
  const GeometrySpec& geometry() const { return geometry_; }
  // Box and table: edge lengths; cylinder: (2r, 2r, h); sphere: (2r, 2r, 2r); others:
  // the extent of the geometry's bounding box.
  const Eigen::Vector3d& extent() const { return extent_; }
  double volume() const { return volume_; }
  // The parts' volumes (Bullet distributes the mass of a compound by them).
  const std::vector<double>& partVolumes() const { return partVolumes_; }
  bool hollow() const { return type_ == BodyType::HollowBox || type_ == BodyType::HollowPolyhedron; }

  void print(std::ostream& os) const;
  bool equals(const BodyShape& other, double tol = 1e-9) const;

 private:
  // Shifts the parts so the centre of mass is the origin and fills the volumes.
  static BodyShape make(BodyType type, std::vector<std::vector<Eigen::Vector3d>> parts, const Eigen::Vector3d& extent,
                        bool convex);

  BodyType type_ = BodyType::Box;
  GeometrySpec geometry_;
  Eigen::Vector3d extent_ = Eigen::Vector3d::Ones();
  double volume_ = 0.0;
  std::vector<double> partVolumes_;
};

}  // namespace loci
