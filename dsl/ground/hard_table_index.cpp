#include "dsl/ground/hard_table_index.h"

#include <algorithm>

namespace loci::dsl {

bool HardTableIndex::isDuplicate(const Factor& t, const FactorGraph& graph) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) { h = (h ^ x) * 1099511628211ull; };
  for (VarId v : t.vars()) mix(v);
  for (double x : t.values()) mix(x != 0.0 ? 1 : 2);
  if (2 * (used_ + 1) > slots_.size()) {
    std::vector<std::pair<std::uint64_t, std::size_t>> old(std::max<std::size_t>(64, 2 * slots_.size()));
    old.swap(slots_);
    for (const auto& e : old)
      if (e.second) {
        std::size_t i = e.first & (slots_.size() - 1);
        while (slots_[i].second) i = (i + 1) & (slots_.size() - 1);
        slots_[i] = e;
      }
  }
  std::size_t i = h & (slots_.size() - 1);
  for (; slots_[i].second; i = (i + 1) & (slots_.size() - 1)) {
    if (slots_[i].first != h) continue;
    const Factor& other = graph.factor(slots_[i].second - 1);
    if (other.vars() == t.vars() && other.values() == t.values()) return true;
  }
  slots_[i] = {h, graph.numFactors() + 1};
  ++used_;
  return false;
}

}  // namespace loci::dsl
