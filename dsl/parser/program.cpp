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

}  // namespace loci::dsl
