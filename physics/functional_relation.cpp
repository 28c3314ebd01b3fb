#include "physics/functional_relation.h"

#include <algorithm>
#include <cctype>

namespace loci {

std::string functionalRelationName(FunctionalRelation r) {
  switch (r) {
    case FunctionalRelation::FOR: return "FOR";
    case FunctionalRelation::SUP: return "SUP";
    case FunctionalRelation::LOC: return "LOC";
    case FunctionalRelation::PRO: return "PRO";
    case FunctionalRelation::CON: return "CON";
  }
  return "?";
}

std::optional<FunctionalRelation> parseFunctionalRelation(const std::string& s) {
  std::string up = s;
  std::transform(up.begin(), up.end(), up.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (FunctionalRelation r : kFunctionalRelations)
    if (functionalRelationName(r) == up) return r;
  return std::nullopt;
}

}  // namespace loci
