// The tables a hard formula has already given (internal to the Grounder,
// dsl/ground/grounder.h), to drop a duplicate: f * f = f for a 0/1 table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci::dsl {

class HardTableIndex {
 public:
  // True when t equals (scope and entries) a table recorded earlier, a factor of
  // `graph`. Otherwise records t under the index it gets when added next to `graph`.
  bool isDuplicate(const Factor& t, const FactorGraph& graph);

 private:
  // Factor indices by table hash: open addressing, linear probing, at most half full.
  std::vector<std::pair<std::uint64_t, std::size_t>> slots_;  // (hash, factor index + 1); 0: empty
  std::size_t used_ = 0;
};

}  // namespace loci::dsl
