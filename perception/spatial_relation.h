// The three spatial relation symbols of the reference axiom system: support (On),
// containment (In) and transitive support (On_t, derived only, never perceived).
#pragma once

#include <optional>
#include <string>

namespace loci {

enum class SpatialRelation { On, In, OnT };

// "On", "In", "On_t"
std::string relationName(SpatialRelation r);
std::optional<SpatialRelation> parseRelationName(const std::string& s);

}  // namespace loci
