// A position in a model file (1-based line and column), carried by every parsed node so
// that semantic and grounding errors can name file:line:column.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

namespace loci::dsl {

struct SourcePos {
  std::string file;
  std::size_t line = 0;
  std::size_t column = 0;

  std::string str() const { return file + ":" + std::to_string(line) + ":" + std::to_string(column); }
  void print(std::ostream& os) const;
};

}  // namespace loci::dsl
