#include "geometry/geometry_spec.h"

namespace loci {

std::string geometryTypeName(GeometryType t) {
  switch (t) {
    case GeometryType::Box: return "box";
    case GeometryType::Convex: return "convex";
    case GeometryType::Compound: return "compound";
  }
  return "?";
}

GeometrySpec GeometrySpec::box(const Eigen::Vector3d& size) {
  GeometrySpec g;
  g.type = GeometryType::Box;
  g.size = size;
  return g;
}

GeometrySpec GeometrySpec::convex(std::vector<Eigen::Vector3d> vertices) {
  GeometrySpec g;
  g.type = GeometryType::Convex;
  g.parts.push_back(std::move(vertices));
  return g;
}

GeometrySpec GeometrySpec::compound(std::vector<std::vector<Eigen::Vector3d>> parts) {
  GeometrySpec g;
  g.type = GeometryType::Compound;
  g.parts = std::move(parts);
  return g;
}

std::vector<std::vector<Eigen::Vector3d>> GeometrySpec::localParts() const {
  if (type == GeometryType::Box) return {boxCorners(size)};
  return parts;
}

void GeometrySpec::print(std::ostream& os) const {
  os << "Geometry(" << geometryTypeName(type);
  if (type == GeometryType::Box) os << " [" << size.x() << ", " << size.y() << ", " << size.z() << "]";
  else os << ", " << parts.size() << " part(s)";
  os << ")";
}

bool GeometrySpec::equals(const GeometrySpec& other, double tol) const {
  if (type != other.type) return false;
  if (type == GeometryType::Box) return (size - other.size).cwiseAbs().maxCoeff() <= tol;
  if (parts.size() != other.parts.size()) return false;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].size() != other.parts[i].size()) return false;
    for (std::size_t j = 0; j < parts[i].size(); ++j)
      if ((parts[i][j] - other.parts[i][j]).norm() > tol) return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    out.push_back(centre + Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  return out;
}

}  // namespace loci
