// Truth values of On, In and On_t over all ordered pairs of n objects (a MAP assignment
// or any other world); atoms not set are false.
#pragma once

#include <cstddef>
#include <ostream>
#include <vector>

#include "perception/spatial_relation.h"

namespace loci {

class RelationValues {
 public:
  explicit RelationValues(std::size_t n = 0);

  std::size_t size() const { return n_; }
  bool get(SpatialRelation r, std::size_t x, std::size_t y) const { return bits_[offset(r, x, y)]; }
  void set(SpatialRelation r, std::size_t x, std::size_t y, bool value = true);

  void print(std::ostream& os) const;
  bool equals(const RelationValues& other) const { return n_ == other.n_ && bits_ == other.bits_; }

 private:
  std::size_t offset(SpatialRelation r, std::size_t x, std::size_t y) const;

  std::size_t n_ = 0;
  std::vector<bool> bits_;
};

}  // namespace loci
