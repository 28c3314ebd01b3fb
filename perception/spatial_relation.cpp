#include "perception/spatial_relation.h"

namespace loci {

std::string relationName(SpatialRelation r) {
  switch (r) {
    case SpatialRelation::On: return "On";
    case SpatialRelation::In: return "In";
    case SpatialRelation::OnT: return "On_t";
  }
  return "?";
}

std::optional<SpatialRelation> parseRelationName(const std::string& s) {
  if (s == "On") return SpatialRelation::On;
  if (s == "In") return SpatialRelation::In;
  if (s == "On_t") return SpatialRelation::OnT;
  return std::nullopt;
}

}  // namespace loci
