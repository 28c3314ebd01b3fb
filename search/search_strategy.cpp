#include "search/search_strategy.h"

#include "engine/base/error.h"

namespace loci {

const char* strategyKindName(StrategyKind k) {
  switch (k) {
    case StrategyKind::Direct: return "direct";
    case StrategyKind::Indirect: return "indirect";
    case StrategyKind::Mixed: return "mixed";
  }
  return "?";
}

StrategyKind SearchStrategy::kind() const {
  if (searchFirst.empty()) return StrategyKind::Direct;
  std::size_t unlocated = 0;
  for (const auto& l : configuration.links) unlocated += l.landmark.located ? 0 : 1;
  return searchFirst.size() == unlocated ? StrategyKind::Indirect : StrategyKind::Mixed;
}

void SearchStrategy::check() const {
  configuration.check();
  for (std::size_t i = 0; i < searchFirst.size(); ++i) {
    const std::size_t l = searchFirst[i];
    LOCI_REQUIRE(l < configuration.links.size(), "strategy '" + id + "': landmark index out of range");
    LOCI_REQUIRE(i == 0 || l < searchFirst[i - 1], "strategy '" + id + "': landmarks must be listed outermost first");
    LOCI_REQUIRE(!configuration.links[l].landmark.located,
                 "strategy '" + id + "': landmark '" + configuration.links[l].landmark.id + "' is located already");
  }
}

std::vector<SearchStrategy> SearchStrategy::allFor(const SearchConfiguration& configuration) {
  configuration.check();
  std::vector<std::size_t> unlocated;  // outermost first
  for (std::size_t l = configuration.links.size(); l-- > 0;)
    if (!configuration.links[l].landmark.located) unlocated.push_back(l);
  LOCI_REQUIRE(unlocated.size() < 20, "SearchStrategy::allFor: too many unlocated landmarks");
  std::vector<SearchStrategy> out;
  for (std::size_t mask = 0; mask < (std::size_t{1} << unlocated.size()); ++mask) {
    SearchStrategy s;
    s.configuration = configuration;
    std::string steps;
    for (std::size_t b = 0; b < unlocated.size(); ++b)
      if (mask & (std::size_t{1} << b)) {
        s.searchFirst.push_back(unlocated[b]);
        steps += configuration.links[unlocated[b]].landmark.id + " then ";
      }
    s.id = configuration.id + " | " + (steps.empty() ? "direct" : steps + configuration.target.id);
    out.push_back(std::move(s));
  }
  return out;
}

void SearchStrategy::print(std::ostream& os) const {
  os << "SearchStrategy(" << id << ", " << strategyKindName(kind()) << ")";
}

}  // namespace loci
