// Many simulated search episodes (sim/search_episode.h) summarised like the reference's
// robot tables: per hidden configuration how often it was drawn, how often the target
// was found and the mean number of views, and the same overall. Episode k draws its
// placement from the prior with the seed mixed with k, and runs with its own seed, so
// a table is reproducible and its rows do not depend on each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/search_episode.h"

namespace loci {

struct EpisodeTableRow {
  std::string configuration;  // its id, or "absent"
  std::size_t frequency = 0;
  std::size_t successes = 0;
  double meanViews = 0.0;
};

struct EpisodeTable {
  std::size_t episodes = 0;
  std::vector<EpisodeTableRow> rows;  // configurations in problem order, then absent
  EpisodeTableRow overall;

  // `episodes` placements drawn from the prior; params.seed seeds everything.
  static EpisodeTable run(const DerivedProblem& problem, std::size_t episodes, const SearchEpisodeParams& params);
  // The seed of episode k's placement and run.
  static std::uint64_t episodeSeed(std::uint64_t seed, std::size_t k);

  void print(std::ostream& os) const;
  nlohmann::ordered_json toJson() const;
};

}  // namespace loci
