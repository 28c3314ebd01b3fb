#include "scene/relation_values.h"

#include <string>

#include "engine/base/error.h"

namespace loci {

RelationValues::RelationValues(std::size_t n) : n_(n), bits_(3 * n * n, false) {}

std::size_t RelationValues::offset(SpatialRelation r, std::size_t x, std::size_t y) const {
  LOCI_REQUIRE(x < n_ && y < n_, "RelationValues: object index out of range");
  return (static_cast<std::size_t>(r) * n_ + x) * n_ + y;
}

void RelationValues::set(SpatialRelation r, std::size_t x, std::size_t y, bool value) { bits_[offset(r, x, y)] = value; }

void RelationValues::print(std::ostream& os) const {
  os << "RelationValues(" << n_ << " objects):";
  for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT})
    for (std::size_t x = 0; x < n_; ++x)
      for (std::size_t y = 0; y < n_; ++y)
        if (get(r, x, y)) os << " " << relationName(r) << "(" << x << "," << y << ")";
}

}  // namespace loci
