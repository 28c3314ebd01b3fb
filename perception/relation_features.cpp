#include "perception/relation_features.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "perception/in_model.h"

namespace loci {
namespace {

using Vector = RelationFeatures::Vector;

// Coordinates of v: x, y, z, r, phi, theta, rho, phi, z (the header's order).
std::array<double, 9> coordinates(const Eigen::Vector3d& v) {
  const double r = v.norm(), rho = std::hypot(v.x(), v.y());
  const double phi = rho > 0.0 ? std::atan2(v.y(), v.x()) : 0.0;
  const double theta = r > 0.0 ? std::acos(std::clamp(v.z() / r, -1.0, 1.0)) : 0.5 * std::numbers::pi;
  return {v.x(), v.y(), v.z(), r, phi, theta, rho, phi, v.z()};
}

// Features first..first+count-1 (1-based) from the coordinates of v.
void put(Vector& f, std::size_t first, std::size_t count, const Eigen::Vector3d& v) {
  const auto c = coordinates(v);
  for (std::size_t k = 0; k < count; ++k) f(static_cast<Eigen::Index>(first - 1 + k)) = c[k];
}

// A unit vector: x, y, z, phi, theta.
void putUnit(Vector& f, std::size_t first, const Eigen::Vector3d& u) {
  const auto c = coordinates(u);
  const std::array<double, 5> v = {c[0], c[1], c[2], c[4], c[5]};
  for (std::size_t k = 0; k < 5; ++k) f(static_cast<Eigen::Index>(first - 1 + k)) = v[k];
}

void putPose(Vector& f, std::size_t first, const WorldShape& shape, const Pose& pose) {
  put(f, first, 3, shape.centreOfMass());
  const Eigen::Matrix3d R = pose.orientation.normalized().toRotationMatrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f(static_cast<Eigen::Index>(first + 2 + 3 * i + j)) = R(i, j);
}

// The midpoint of the closest vertex-to-part pair between parts a and b.
Eigen::Vector3d vertexWitness(const ConvexPolytope& a, const ConvexPolytope& b) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d mid = 0.5 * (a.centroid() + b.centroid());
  auto scan = [&](const ConvexPolytope& from, const ConvexPolytope& to) {
    for (const auto& v : from.vertices()) {
      const PointQuery q = to.query(v);
      if (q.signedDistance < best) best = q.signedDistance, mid = v - 0.5 * q.signedDistance * q.direction;
    }
  };
  scan(a, b);
  scan(b, a);
  return mid;
}

struct PatchSummary {
  double area = 0.0, normalZ = 0.0, opposition = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), vectorSum = Eigen::Vector3d::Zero();
  std::vector<std::vector<Eigen::Vector3d>> polygons;
};

PatchSummary summarise(const std::vector<ContactPatch>& patches, const Eigen::Vector3d& target) {
  PatchSummary s;
  for (const auto& p : patches) {
    s.area += p.area;
    s.normalZ += p.area * p.normal.z();
    s.opposition += p.area * p.normal.dot(p.opposing);
    s.centroid += p.area * p.centroid;
    s.vectorSum += p.area * (target - p.centroid);  // exact: the integrand is linear
    s.polygons.push_back(p.polygon);
  }
  if (s.area > 0.0) {
    s.normalZ /= s.area;
    s.opposition /= s.area;
    s.centroid /= s.area;
  }
  return s;
}

}  // namespace

FeatureBody RelationFeatures::prepare(const GeometrySpec& geometry, const Pose& pose) const {
  return FeatureBody{WorldShape::place(geometry, pose), pose};
}

RelationFeatures::Vector RelationFeatures::compute(const FeatureBody& o, const FeatureBody& l) const {
  Vector f = Vector::Zero();
  const Eigen::Vector3d ro = o.shape.centreOfMass(), rl = l.shape.centreOfMass();
  putPose(f, 1, o.shape, o.pose);
  putPose(f, 13, l.shape, l.pose);
  put(f, 25, 8, ro - rl);
  f(32) = (ro - rl).norm();
  put(f, 34, 6, attentionVectorSum(l.shape, ro, params_.attention));

  const NearestParts nearestPart = nearestParts(o.shape, l.shape);
  const std::size_t nearestPair = nearestPart.index;
  f(39) = nearestPart.distance.distance;
  putUnit(f, 41, nearestPart.distance.normal);

  const PatchSummary on = summarise(contactPatches(o.shape, l.shape, params_.patches), ro);
  const PatchSummary onLandmark = summarise(contactPatches(l.shape, o.shape, params_.patches), ro);
  f(45) = on.area;
  f(46) = onLandmark.area;
  f(47) = on.normalZ;
  f(48) = onLandmark.normalZ;
  put(f, 50, 6, attentionVectorSum(on.polygons, ro, params_.attention));
  put(f, 56, 6, attentionVectorSum(onLandmark.polygons, ro, params_.attention));
  f(61) = on.opposition;

  const std::size_t nl = l.shape.parts().size();
  const Eigen::Vector3d c = on.area > 0.0 ? on.centroid
                                          : vertexWitness(o.shape.parts()[nearestPair / nl], l.shape.parts()[nearestPair % nl]);
  put(f, 63, 9, ro - c);
  put(f, 72, 9, rl - c);
  InParams in;
  in.intersection = params_.intersection;
  f(80) = InModel(in).containment(o.shape, l.shape);
  put(f, 82, 6, on.vectorSum);
  put(f, 88, 6, onLandmark.vectorSum);
  return f;
}

const std::vector<RelationFeatures::Group>& RelationFeatures::groups() {
  static const std::vector<Group> g = {
      {1, 3, "o.r", "centroid r_o of o (x, y, z)"},
      {4, 9, "o.R", "rotation matrix of o, row by row"},
      {13, 3, "o2.r", "centroid r_o' of o'"},
      {16, 9, "o2.R", "rotation matrix of o', row by row"},
      {25, 8, "d", "r_o - r_o' (x, y, z, r, phi, theta, rho, phi)"},
      {33, 1, "dist", "|r_o - r_o'|"},
      {34, 6, "avs_body", "AVS from the body (volume) of o' to r_o (x, y, z, r, phi, theta)"},
      {40, 1, "sep", "closest separation: signed distance of o to o' (m; negative: overlap)"},
      {41, 5, "normal", "contact normal of the closest contact, from o' to o (x, y, z, phi, theta)"},
      {46, 1, "area_o", "total contact patch area on o (m^2)"},
      {47, 1, "area_o2", "total contact patch area on o' (m^2)"},
      {48, 1, "nz_o", "area-weighted mean z component of the patch normals on o"},
      {49, 1, "nz_o2", "area-weighted mean z component of the patch normals on o'"},
      {50, 6, "avs_patch_o", "AVS from the contact patches on o to r_o"},
      {56, 6, "avs_patch_o2", "AVS from the contact patches on o' to r_o"},
      {62, 1, "opposition", "area-weighted mean dot product of o's patch normals and the facing normals of o'"},
      {63, 9, "c_o", "r_o - c, c the closest contact point (x, y, z, r, phi, theta, rho, phi, z)"},
      {72, 9, "c_o2", "r_o' - c"},
      {81, 1, "containment", "share of o's volume inside the convex hull of o'"},
      {82, 6, "sum_patch_o", "vector sum over o's patches of area * (r_o - point) (m^3)"},
      {88, 6, "sum_patch_o2", "vector sum over the patches of o' of area * (r_o - point) (m^3)"},
  };
  return g;
}

const std::array<std::string, RelationFeatures::kCount>& RelationFeatures::names() {
  static const std::array<std::string, kCount> n = [] {
    std::array<std::string, kCount> out;
    const std::array<const char*, 9> coords = {"x", "y", "z", "r", "phi", "theta", "rho", "cyl_phi", "cyl_z"};
    const std::array<const char*, 5> unit = {"x", "y", "z", "phi", "theta"};
    for (const Group& g : groups())
      for (std::size_t k = 0; k < g.count; ++k) {
        std::string suffix;
        if (g.count == 9 && (g.name == "o.R" || g.name == "o2.R")) suffix = std::to_string(k / 3) + std::to_string(k % 3);
        else if (g.count == 5) suffix = unit[k];
        else if (g.count > 1) suffix = coords[k];
        out[g.first - 1 + k] = suffix.empty() ? g.name : g.name + "." + suffix;
      }
    return out;
  }();
  return n;
}

}  // namespace loci
