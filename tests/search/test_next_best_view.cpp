// Greedy next-best-view selection against brute force on small grids, and the 30% rule.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/base/error.h"
#include "search/next_best_view.h"
#include "search/search_region.h"
#include "search_fixtures.h"

namespace loci {
namespace {

struct Brute {
  std::vector<std::vector<bool>> cover;  // per view, per cell
  const CellDensity* d;
  double massOf(const std::vector<std::size_t>& views) const {
    double m = 0;
    for (std::size_t c = 0; c < d->size(); ++c) {
      bool any = false;
      for (std::size_t v : views) any = any || cover[v][c];
      if (any) m += d->values()[c];
    }
    return m;
  }
};

Brute brute(const CellDensity& d, const std::vector<ViewCone>& views) {
  Brute b{{}, &d};
  for (const auto& v : views) b.cover.push_back(testing::bruteCover(v, d.grid()));
  return b;
}

TEST(NextBestView, FirstPickIsTheBestSingleViewAndTheSecondTheBestCompletion) {
  const SearchRegion room = SearchRegion::room("r", 1.6, 1.2, 0.8);
  const DensityGrid g = room.grid(0.2);  // 8 x 6 x 4
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const CellDensity d = testing::randomDensity(g, seed);
    const std::vector<ViewCone> views = testing::randomViews(14, room.lower(), room.upper(), 100 + seed, 1.2);
    const Brute b = brute(d, views);
    NextBestViewParams p;
    p.remainingFraction = 0;
    p.maxViews = 2;
    const NbvResult r = NextBestView(p).run(ViewCoverage(d, views));
    ASSERT_EQ(r.views.size(), 2u);
    // Best single view, ties to the lower index.
    std::size_t best = 0;
    for (std::size_t j = 1; j < views.size(); ++j)
      if (b.massOf({j}) > b.massOf({best}) + 1e-15) best = j;
    EXPECT_EQ(r.views[0], best) << seed;
    EXPECT_NEAR(r.gains[0], b.massOf({best}), 1e-12);
    // The second pick is the best completion of the first.
    double bestPairWithFirst = 0, bestPair = 0;
    for (std::size_t j = 0; j < views.size(); ++j) {
      bestPairWithFirst = std::max(bestPairWithFirst, b.massOf({r.views[0], j}));
      for (std::size_t k = j + 1; k < views.size(); ++k) bestPair = std::max(bestPair, b.massOf({j, k}));
    }
    const double greedyPair = b.massOf({r.views[0], r.views[1]});
    EXPECT_NEAR(greedyPair, bestPairWithFirst, 1e-12) << seed;
    EXPECT_NEAR(r.coveredMass, greedyPair, 1e-12);
    // Greedy is within its 1 - (1 - 1/2)^2 = 3/4 guarantee of the best pair.
    EXPECT_LE(greedyPair, bestPair + 1e-12);
    EXPECT_GE(greedyPair, 0.75 * bestPair - 1e-12);
  }
}

TEST(NextBestView, LazyPicksEqualPlainGreedyToTheEnd) {
  const SearchRegion room = SearchRegion::room("r", 2.0, 1.6, 1.0);
  const DensityGrid g = room.grid(0.1);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const CellDensity d = testing::randomDensity(g, seed, 0.6);
    const std::vector<ViewCone> views = testing::randomViews(40, room.lower(), room.upper(), seed, 1.0);
    const Brute b = brute(d, views);
    NextBestViewParams p;
    p.remainingFraction = 0;
    const NbvResult r = NextBestView(p).run(ViewCoverage(d, views));
    // Plain greedy: every gain recomputed from the brute-force cover after each pick.
    std::vector<std::size_t> plain;
    std::vector<bool> covered(g.size(), false), used(views.size(), false);
    while (true) {
      std::size_t best = views.size();
      double bestGain = 0;
      for (std::size_t j = 0; j < views.size(); ++j) {
        if (used[j]) continue;
        double gain = 0;
        for (std::size_t c = 0; c < g.size(); ++c)
          if (b.cover[j][c] && !covered[c]) gain += d.values()[c];
        if (gain > bestGain) {
          bestGain = gain;
          best = j;
        }
      }
      if (best == views.size()) break;
      used[best] = true;
      plain.push_back(best);
      for (std::size_t c = 0; c < g.size(); ++c) covered[c] = covered[c] || b.cover[best][c];
    }
    EXPECT_EQ(r.views, plain) << seed;
    EXPECT_EQ(r.stop, NbvStop::NoGain);
  }
}

TEST(NextBestView, StopsOnceLessThanThirtyPercentRemainsAndCoverageIsMonotone) {
  const SearchRegion room = SearchRegion::room("r", 3.0, 2.0, 1.5);
  const DensityGrid g = room.grid(0.1);
  const CellDensity d = testing::randomDensity(g, 3).normalisedTo(0.6);
  const std::vector<ViewCone> views = testing::randomViews(200, room.lower(), room.upper(), 8, 1.5);
  const ViewCoverage cov(d, views);
  const NbvResult r = NextBestView().run(cov);
  ASSERT_EQ(r.stop, NbvStop::RemainingBelowThreshold);
  EXPECT_NEAR(r.initialMass, 0.6, 1e-12);
  double covered = 0, previousGain = 1e9;
  for (std::size_t m = 0; m < r.views.size(); ++m) {
    // Before each pick at least 30% remained; gains are positive and never grow.
    EXPECT_GE(r.initialMass - covered, 0.3 * r.initialMass);
    EXPECT_GT(r.gains[m], 0);
    EXPECT_LE(r.gains[m], previousGain + 1e-15);
    previousGain = r.gains[m];
    covered += r.gains[m];
    EXPECT_LE(covered, r.initialMass + 1e-12);
  }
  EXPECT_NEAR(covered, r.coveredMass, 1e-12);
  EXPECT_LT(r.initialMass - r.coveredMass, 0.3 * r.initialMass);
  EXPECT_GT(r.coveredFraction(), 0.7);
  // The flags are the union of the picked views' cells.
  std::vector<std::uint8_t> flags(d.size(), 0);
  for (std::size_t v : r.views) cov.cover(v, flags);
  EXPECT_EQ(flags, r.covered);

  NextBestViewParams limited;
  limited.maxViews = 3;
  const NbvResult l = NextBestView(limited).run(cov);
  EXPECT_EQ(l.stop, NbvStop::ViewLimit);
  EXPECT_EQ(l.views, std::vector<std::size_t>(r.views.begin(), r.views.begin() + 3));
  NextBestViewParams bad;
  bad.remainingFraction = 1.5;
  EXPECT_THROW((void)NextBestView(bad), InvalidArgument);
}

TEST(NextBestView, ReportsWhenNoViewCanReachTheThreshold) {
  const SearchRegion room = SearchRegion::room("r", 3.0, 2.0, 1.5);
  const DensityGrid g = room.grid(0.1);
  const CellDensity d = testing::randomDensity(g, 5);
  // Two short-range views cannot cover 70% of the room.
  const std::vector<ViewCone> views = testing::randomViews(2, room.lower(), room.upper(), 2, 0.8);
  const NbvResult r = NextBestView().run(ViewCoverage(d, views));
  EXPECT_EQ(r.stop, NbvStop::NoGain);
  EXPECT_LT(r.coveredFraction(), 0.7);
}

}  // namespace
}  // namespace loci
