#include "geometry/world_shape.h"

#include <algorithm>
#include <limits>

#include "engine/base/error.h"

namespace loci {
namespace {

ConvexPolytope hullOfParts(const std::vector<ConvexPolytope>& parts) {
  LOCI_REQUIRE(!parts.empty(), "WorldShape: no parts");
  std::vector<Eigen::Vector3d> all;
  for (const auto& p : parts) all.insert(all.end(), p.vertices().begin(), p.vertices().end());
  return ConvexPolytope::hullOf(all);
}

}  // namespace

WorldShape::WorldShape(std::vector<ConvexPolytope> parts) : parts_(std::move(parts)), hull_(hullOfParts(parts_)) {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& p : parts_) {
    volume_ += p.volume();
    moment += p.volume() * p.centroid();
  }
  centreOfMass_ = moment / volume_;
}

WorldShape WorldShape::place(const GeometrySpec& geometry, const Pose& pose) {
  std::vector<ConvexPolytope> parts;
  for (const auto& local : geometry.localParts()) {
    std::vector<Eigen::Vector3d> world;
    world.reserve(local.size());
    for (const auto& v : local) world.push_back(pose.apply(v));
    parts.push_back(ConvexPolytope::hullOf(world));
  }
  return WorldShape(std::move(parts));
}

WorldShape WorldShape::translated(const Eigen::Vector3d& t) const {
  WorldShape out = *this;
  for (auto& p : out.parts_) p = p.translated(t);
  out.hull_ = out.hull_.translated(t);
  out.centreOfMass_ += t;
  return out;
}

void WorldShape::print(std::ostream& os) const {
  os << "WorldShape(" << parts_.size() << " part(s), volume " << volume_ << ", centre of mass ["
     << centreOfMass_.x() << ", " << centreOfMass_.y() << ", " << centreOfMass_.z() << "])";
}

bool WorldShape::equals(const WorldShape& other, double tol) const {
  if (parts_.size() != other.parts_.size()) return false;
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (!parts_[i].equals(other.parts_[i], tol)) return false;
  return true;
}

double boundingBoxGap(const WorldShape& a, const WorldShape& b) {
  const Eigen::Vector3d gap =
      (a.lower() - b.upper()).cwiseMax(b.lower() - a.upper()).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

std::vector<SignedDistance> partDistances(const WorldShape& a, const WorldShape& b) {
  std::vector<SignedDistance> out;
  out.reserve(a.parts().size() * b.parts().size());
  for (const auto& pa : a.parts())
    for (const auto& pb : b.parts()) out.push_back(signedDistance(pa, pb));
  return out;
}

NearestParts nearestParts(const WorldShape& a, const WorldShape& b) {
  const std::size_t nb = b.parts().size(), n = a.parts().size() * nb;
  std::vector<std::pair<double, std::size_t>> order;  // (box gap, pair index)
  order.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const ConvexPolytope &pa = a.parts()[k / nb], &pb = b.parts()[k % nb];
    const Eigen::Vector3d gap = (pa.lower() - pb.upper()).cwiseMax(pb.lower() - pa.upper()).cwiseMax(Eigen::Vector3d::Zero());
    order.emplace_back(gap.norm(), k);
  }
  std::sort(order.begin(), order.end());  // likely nearest first, so the bound bites early
  // Slack for the rounding of the hull's distances: a skipped pair is surely further.
  constexpr double slack = 1e-9;
  NearestParts best{n, SignedDistance{std::numeric_limits<double>::infinity(), Eigen::Vector3d::UnitZ()}};
  for (const auto& [gap, k] : order) {
    // Boxes that meet bound nothing (the parts may overlap): only a gap is a bound.
    if (gap > 0.0 && gap > best.distance.distance + slack) break;
    const SignedDistance d = signedDistance(a.parts()[k / nb], b.parts()[k % nb]);
    // Ties go to the lower index, as a scan in index order keeps the first minimum.
    if (d.distance < best.distance.distance || (d.distance == best.distance.distance && k < best.index))
      best = NearestParts{k, d};
  }
  return best;
}

SignedDistance nearest(const std::vector<SignedDistance>& distances) {
  SignedDistance best{std::numeric_limits<double>::infinity(), Eigen::Vector3d::UnitZ()};
  for (const auto& d : distances)
    if (d.distance < best.distance) best = d;
  return best;
}

SignedDistance shapeDistance(const WorldShape& a, const WorldShape& b) { return nearestParts(a, b).distance; }

}  // namespace loci
