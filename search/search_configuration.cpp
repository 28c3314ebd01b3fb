#include "search/search_configuration.h"

#include <algorithm>

#include "engine/base/error.h"
#include "geometry/world_shape.h"
#include "search/search_region.h"

namespace loci {

std::pair<Eigen::Vector3d, Eigen::Vector3d> ChainObject::positionsIn(const SearchRegion& region) const {
  Pose origin;
  origin.orientation = orientation.normalized();
  const WorldShape at0 = WorldShape::place(geometry, origin);
  Eigen::Vector3d lo = region.lower() - at0.lower();
  Eigen::Vector3d hi = region.upper() - at0.upper();
  if (placement.kind == RoomPlacement::Kind::Floor) {
    hi.z() = lo.z();
  } else if (placement.kind == RoomPlacement::Kind::Band) {
    LOCI_REQUIRE(placement.zMin <= placement.zMax, "object '" + id + "': placement band needs zMin <= zMax");
    lo.z() = std::max(lo.z(), placement.zMin);
    hi.z() = std::min(hi.z(), placement.zMax);
  }
  LOCI_REQUIRE((lo.array() <= hi.array()).all(),
               "object '" + id + "' does not fit in room '" + region.id() + "' with its placement");
  return {lo, hi};
}

void SearchConfiguration::check() const {
  LOCI_REQUIRE(!target.located, "configuration '" + id + "': the target cannot be located already");
  for (const auto& l : links) {
    LOCI_REQUIRE(l.relation == SpatialRelation::On || l.relation == SpatialRelation::In,
                 "configuration '" + id + "': relations are On or In");
    LOCI_REQUIRE(!l.landmark.located || l.landmark.pose,
                 "configuration '" + id + "': located landmark '" + l.landmark.id + "' has no pose");
  }
}

void SearchConfiguration::print(std::ostream& os) const {
  os << id << ": " << target.id;
  for (const auto& l : links)
    os << " " << (l.relation == SpatialRelation::On ? "ON" : "IN") << " " << l.landmark.id
       << (l.landmark.located ? "*" : "");
  os << " IN room";
}

}  // namespace loci
