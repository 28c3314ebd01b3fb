// Where a knowledge value came from: the file, its layer (0 = first file loaded), the
// YAML path inside the file and the line. `viaDefault` is set when the value asked for
// was not written anywhere and a default entry (whose origin this is) supplied it.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

namespace loci {

struct ValueOrigin {
  std::string file;
  std::size_t layer = 0;
  std::string yamlPath;
  std::size_t line = 0;
  bool viaDefault = false;

  void print(std::ostream& os) const;
  bool equals(const ValueOrigin& other) const;
};

std::ostream& operator<<(std::ostream& os, const ValueOrigin& o);

}  // namespace loci
