// An object's known geometry in its own frame, as given by the perception JSON:
// a box (edge lengths, centred on the frame origin), a convex vertex set, or a compound
// of convex parts (for non-convex objects such as an open box made of five plates).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace loci {

enum class GeometryType { Box, Convex, Compound };

std::string geometryTypeName(GeometryType t);

struct GeometrySpec {
  GeometryType type = GeometryType::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();      // Box only
  std::vector<std::vector<Eigen::Vector3d>> parts;     // Convex: one part; Compound: several

  static GeometrySpec box(const Eigen::Vector3d& size);
  static GeometrySpec convex(std::vector<Eigen::Vector3d> vertices);
  static GeometrySpec compound(std::vector<std::vector<Eigen::Vector3d>> parts);

  // Vertex sets of the convex pieces in the object frame (a box gives its 8 corners).
  std::vector<std::vector<Eigen::Vector3d>> localParts() const;

  void print(std::ostream& os) const;
  bool equals(const GeometrySpec& other, double tol = 1e-9) const;
};

// The 8 corners of a box with the given edge lengths, centred at centre.
std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d& size,
                                        const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

}  // namespace loci
