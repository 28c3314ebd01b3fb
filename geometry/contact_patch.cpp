#include "geometry/contact_patch.h"

#include <Eigen/Geometry>

#include <limits>

namespace loci {

std::vector<Eigen::Vector3d> clipPolygon(std::vector<Eigen::Vector3d> poly, const std::vector<Plane>& planes) {
  for (const Plane& h : planes) {
    if (poly.empty()) break;
    std::vector<Eigen::Vector3d> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector3d& p = poly[i];
      const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
      const double dp = h.distance(p), dq = h.distance(q);
      if (dp <= 0.0) next.push_back(p);
      if ((dp <= 0.0) != (dq <= 0.0)) next.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    poly = std::move(next);
  }
  return poly.size() >= 3 ? poly : std::vector<Eigen::Vector3d>{};
}

double polygonArea(const std::vector<Eigen::Vector3d>& poly) {
  Eigen::Vector3d twice = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) twice += (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);
  return 0.5 * twice.norm();
}

Eigen::Vector3d polygonCentroid(const std::vector<Eigen::Vector3d>& poly) {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const double a = 0.5 * (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]).norm();
    moment += a * (poly[0] + poly[i] + poly[i + 1]) / 3.0;
    area += a;
  }
  if (area > 0.0) return moment / area;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : poly) mean += p;
  return poly.empty() ? mean : Eigen::Vector3d(mean / static_cast<double>(poly.size()));
}

std::vector<ContactPatch> contactPatches(const WorldShape& a, const WorldShape& b, const ContactPatchParams& params) {
  std::vector<ContactPatch> out;
  const double tol = params.tolerance;
  for (const auto& pa : a.parts())
    for (const auto& pb : b.parts()) {
      if (((pa.lower().array() - tol) > pb.upper().array()).any() ||
          ((pb.lower().array() - tol) > pa.upper().array()).any())
        continue;
      for (const auto& t : pa.triangles()) {
        Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
        if (n.dot(t[0] - pa.centroid()) < 0.0) n = -n;  // outward
        // Only the facets of B that face the triangle are moved out: the piece reaches
        // across the gap to them but not past B's sides.
        std::vector<Plane> planes;
        for (const Plane& h : pb.planes()) planes.push_back(n.dot(h.normal) <= -params.minOpposition ? h.dilated(tol) : h);
        std::vector<Eigen::Vector3d> piece = clipPolygon({t[0], t[1], t[2]}, planes);
        if (piece.empty()) continue;
        ContactPatch patch;
        patch.area = polygonArea(piece);
        if (!(patch.area > 0.0)) continue;
        patch.centroid = polygonCentroid(piece);
        // B's facet nearest the piece: the plane the centroid lies farthest out of.
        double worst = -std::numeric_limits<double>::infinity();
        for (const Plane& h : pb.planes())
          if (h.distance(patch.centroid) > worst) worst = h.distance(patch.centroid), patch.opposing = h.normal;
        if (n.dot(patch.opposing) > -params.minOpposition) continue;
        patch.normal = n;
        patch.polygon = std::move(piece);
        out.push_back(std::move(patch));
      }
    }
  return out;
}

}  // namespace loci
