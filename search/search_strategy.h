// A search strategy for one configuration (an action of the reference's MDP, Sec. V):
// the landmarks to find first, outermost first, then the target.
//  - Direct: no landmark step; the target is searched with the density of the whole
//    chain (its unlocated landmarks marginalised over the room).
//  - Indirect: every unlocated landmark is found first, each step's density using only
//    located parents ("find the table, then the box on it, then the book in the box").
//  - Mixed: some but not all are found first, so some step uses a relation to a
//    landmark it has not located ("the box at a height compatible with being on the
//    table", then the book in the box).
// Located landmarks are never searched.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "search/search_configuration.h"

namespace loci {

enum class StrategyKind { Direct, Indirect, Mixed };

const char* strategyKindName(StrategyKind k);

struct SearchStrategy {
  std::string id;
  SearchConfiguration configuration;
  // Link indices (configuration.links) of the landmarks searched before the target,
  // outermost first: strictly decreasing.
  std::vector<std::size_t> searchFirst;

  StrategyKind kind() const;
  // Throws InvalidArgument for a bad configuration, an index out of range, indices not
  // strictly decreasing, or a located landmark in searchFirst.
  void check() const;

  // The direct strategy, then one per non-empty subset of the unlocated landmarks, with
  // ids "<configuration id> | direct" and "<configuration id> | table then box then book".
  static std::vector<SearchStrategy> allFor(const SearchConfiguration& configuration);

  void print(std::ostream& os) const;
};

}  // namespace loci
