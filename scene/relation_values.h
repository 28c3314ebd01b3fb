// Truth values of On, In and On_t over all ordered pairs of n objects (a MAP assignment
// or any other world); atoms not set are false. Stored by trajector as the landmarks
// with a true atom, so memory is linear in the objects plus the true atoms.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

#include "perception/spatial_relation.h"

namespace loci {

class RelationValues {
 public:
  // A landmark with at least one true atom, and which: bit r (On 0, In 1, On_t 2).
  struct Entry {
    std::uint32_t landmark = 0;
    std::uint8_t bits = 0;
    bool has(SpatialRelation r) const { return (bits >> static_cast<int>(r)) & 1; }
  };

  explicit RelationValues(std::size_t n = 0);

  std::size_t size() const { return rows_.size(); }
  bool get(SpatialRelation r, std::size_t x, std::size_t y) const;
  void set(SpatialRelation r, std::size_t x, std::size_t y, bool value = true);
  // The landmarks of x's true atoms, ascending.
  const std::vector<Entry>& row(std::size_t x) const;

  void print(std::ostream& os) const;
  bool equals(const RelationValues& other) const;

 private:
  void check(std::size_t x, std::size_t y) const;

  std::vector<std::vector<Entry>> rows_;
};

}  // namespace loci
