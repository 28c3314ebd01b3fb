// Line and column of a byte offset in a text, in O(log lines) per lookup: the line
// starts are found in one scan when the index is built (positions of parsed nodes
// used to be found by scanning from the start of the text, which made parsing quadratic).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace loci::dsl {

class LineIndex {
 public:
  explicit LineIndex(std::string_view text);

  struct LineColumn {
    std::size_t line = 1;    // 1-based
    std::size_t column = 1;  // 1-based, in bytes
  };
  // Offsets past the end are clamped to the end of the text.
  LineColumn at(std::size_t offset) const;
  std::size_t lines() const { return starts_.size(); }

 private:
  std::vector<std::size_t> starts_;  // offset of the first byte of each line
  std::size_t size_ = 0;
};

}  // namespace loci::dsl
