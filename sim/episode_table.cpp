#include "sim/episode_table.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>

namespace loci {

std::uint64_t EpisodeTable::episodeSeed(std::uint64_t seed, std::size_t k) {
  return seed ^ (0x9E3779B97F4A7C15ull * (k + 1));
}

EpisodeTable EpisodeTable::run(const DerivedProblem& problem, std::size_t episodes, const SearchEpisodeParams& params) {
  const std::size_t n = problem.configurations.size();
  std::vector<EpisodeTableRow> byConfiguration(n + 1);
  for (std::size_t c = 0; c < n; ++c) byConfiguration[c].configuration = problem.problem.configuration(c).id;
  byConfiguration[n].configuration = "absent";
  EpisodeTable t;
  t.episodes = episodes;
  t.overall.configuration = "overall";
  for (std::size_t k = 0; k < episodes; ++k) {
    SeededRandom rng(episodeSeed(params.seed, k));
    SearchEpisodeParams p = params;
    p.seed = rng.next();
    HiddenPlacement h = HiddenPlacement::draw(problem, rng);
    const std::size_t row = h.configuration.value_or(n);
    const EpisodeResult r = SearchEpisode(problem, std::move(h), p).run();
    for (EpisodeTableRow* x : {&byConfiguration[row], &t.overall}) {
      ++x->frequency;
      x->successes += r.success ? 1 : 0;
      x->meanViews += static_cast<double>(r.views);
    }
  }
  for (EpisodeTableRow& x : byConfiguration)
    if (x.frequency > 0) {
      x.meanViews /= static_cast<double>(x.frequency);
      t.rows.push_back(x);
    }
  if (t.overall.frequency > 0) t.overall.meanViews /= static_cast<double>(t.overall.frequency);
  return t;
}

void EpisodeTable::print(std::ostream& os) const {
  std::size_t width = 13;
  for (const EpisodeTableRow& r : rows) width = std::max(width, r.configuration.size() + 2);
  os << std::left << std::setw(static_cast<int>(width)) << "configuration" << std::right << std::setw(7) << "freq"
     << std::setw(9) << "success" << std::setw(11) << "avg views" << "\n";
  for (const EpisodeTableRow* r : [&] {
         std::vector<const EpisodeTableRow*> all;
         for (const EpisodeTableRow& x : rows) all.push_back(&x);
         all.push_back(&overall);
         return all;
       }())
    os << std::left << std::setw(static_cast<int>(width)) << r->configuration << std::right << std::setw(7)
       << r->frequency << std::setw(9) << r->successes << std::fixed << std::setprecision(2) << std::setw(11)
       << r->meanViews << std::defaultfloat << std::setprecision(6) << "\n";
}

nlohmann::ordered_json EpisodeTable::toJson() const {
  const auto row = [](const EpisodeTableRow& r) {
    return nlohmann::ordered_json{{"configuration", r.configuration},
                                  {"frequency", r.frequency},
                                  {"success", r.successes},
                                  {"average_views", r.meanViews}};
  };
  nlohmann::ordered_json j;
  j["episodes"] = episodes;
  j["rows"] = nlohmann::ordered_json::array();
  for (const EpisodeTableRow& r : rows) j["rows"].push_back(row(r));
  j["overall"] = row(overall);
  return j;
}

}  // namespace loci
