#include "dsl/parser/program.h"

namespace loci::dsl {

std::string toString(FactorDecl::Kind k) {
  switch (k) {
    case FactorDecl::Kind::Cpt: return "cpt";
    case FactorDecl::Kind::Poisson: return "poisson";
    case FactorDecl::Kind::Function: return "function";
    case FactorDecl::Kind::Potential: return "potential";
  }
  return "?";
}

std::uint64_t rangeSpan(long lo, long hi) {
  // Unsigned subtraction is modular, so it is exact for any lo <= hi.
  return static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
}

std::string joinKey(const std::vector<std::string>& key) {
  std::string s = "(";
  for (std::size_t i = 0; i < key.size(); ++i) s += (i ? ", " : "") + key[i];
  return s + ")";
}

}  // namespace loci::dsl
