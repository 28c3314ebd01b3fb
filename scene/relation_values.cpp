#include "scene/relation_values.h"

#include <algorithm>
#include <string>

#include "engine/base/error.h"

namespace loci {

namespace {

std::uint8_t maskOf(SpatialRelation r) { return static_cast<std::uint8_t>(1u << static_cast<int>(r)); }

template <class Row>
auto findIn(Row& row, std::size_t y) {
  return std::lower_bound(row.begin(), row.end(), y,
                          [](const RelationValues::Entry& e, std::size_t v) { return e.landmark < v; });
}

}  // namespace

RelationValues::RelationValues(std::size_t n) : rows_(n) {}

void RelationValues::check(std::size_t x, std::size_t y) const {
  LOCI_REQUIRE(x < rows_.size() && y < rows_.size(), "RelationValues: object index out of range");
}

bool RelationValues::get(SpatialRelation r, std::size_t x, std::size_t y) const {
  check(x, y);
  const auto& row = rows_[x];
  const auto it = findIn(row, y);
  return it != row.end() && it->landmark == y && it->has(r);
}

void RelationValues::set(SpatialRelation r, std::size_t x, std::size_t y, bool value) {
  check(x, y);
  auto& row = rows_[x];
  auto it = findIn(row, y);
  const bool present = it != row.end() && it->landmark == y;
  if (value) {
    if (!present) it = row.insert(it, Entry{static_cast<std::uint32_t>(y), 0});
    it->bits |= maskOf(r);
  } else if (present) {
    it->bits &= static_cast<std::uint8_t>(~maskOf(r));
    if (it->bits == 0) row.erase(it);
  }
}

const std::vector<RelationValues::Entry>& RelationValues::row(std::size_t x) const {
  LOCI_REQUIRE(x < rows_.size(), "RelationValues: object index out of range");
  return rows_[x];
}

bool RelationValues::equals(const RelationValues& other) const {
  if (rows_.size() != other.rows_.size()) return false;
  for (std::size_t x = 0; x < rows_.size(); ++x) {
    const auto &a = rows_[x], &b = other.rows_[x];
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].landmark != b[i].landmark || a[i].bits != b[i].bits) return false;
  }
  return true;
}

void RelationValues::print(std::ostream& os) const {
  os << "RelationValues(" << rows_.size() << " objects):";
  for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT})
    for (std::size_t x = 0; x < rows_.size(); ++x)
      for (const Entry& e : rows_[x])
        if (e.has(r)) os << " " << relationName(r) << "(" << x << "," << e.landmark << ")";
}

}  // namespace loci
