#include "kb/yaml/value_origin.h"

#include <ostream>

namespace loci {

void ValueOrigin::print(std::ostream& os) const {
  os << file << ":" << line << ": " << yamlPath;
  if (viaDefault) os << " (default)";
}

bool ValueOrigin::equals(const ValueOrigin& other) const {
  return file == other.file && layer == other.layer && yamlPath == other.yamlPath &&
         line == other.line && viaDefault == other.viaDefault;
}

std::ostream& operator<<(std::ostream& os, const ValueOrigin& o) {
  o.print(os);
  return os;
}

}  // namespace loci
