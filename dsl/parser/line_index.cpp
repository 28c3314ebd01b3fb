#include "dsl/parser/line_index.h"

#include <algorithm>

namespace loci::dsl {

LineIndex::LineIndex(std::string_view text) : starts_{0}, size_(text.size()) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts_.push_back(i + 1);
}

LineIndex::LineColumn LineIndex::at(std::size_t offset) const {
  offset = std::min(offset, size_);
  // The last line start at or before offset.
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), offset) - 1;
  return LineColumn{static_cast<std::size_t>(it - starts_.begin()) + 1, offset - *it + 1};
}

}  // namespace loci::dsl
