// nearBoxPairs against the brute-force pair loop on seeded random boxes: every pair
// within the reach along each axis is returned, none further than the reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "engine/base/error.h"
#include "geometry/box_pairs.h"

namespace loci {
namespace {

// The largest gap between the boxes along one axis (0 when they overlap on every axis).
double axisGap(const AlignedBox& a, const AlignedBox& b) {
  double g = 0.0;
  for (int k = 0; k < 3; ++k) g = std::max({g, a.lower[k] - b.upper[k], b.lower[k] - a.upper[k]});
  return g;
}

std::vector<AlignedBox> randomBoxes(std::size_t n, double extent, std::mt19937& rng) {
  std::uniform_real_distribution<double> at(0.0, extent), size(0.0, 0.4);
  std::vector<AlignedBox> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d lo(at(rng), at(rng), at(rng));
    boxes.push_back({lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng))});
  }
  return boxes;
}

TEST(NearBoxPairs, SameAsTheBruteForcePairLoop) {
  std::mt19937 rng(11);
  std::size_t near = 0, far = 0;
  for (std::size_t n : {0u, 1u, 2u, 17u, 150u, 600u})
    for (double reach : {0.0, 0.05, 0.3}) {
      const auto boxes = randomBoxes(n, 4.0, rng);
      const auto pairs = nearBoxPairs(boxes, reach);
      EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
      const std::set<std::pair<std::size_t, std::size_t>> got(pairs.begin(), pairs.end());
      EXPECT_EQ(got.size(), pairs.size());  // no repeats
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const double g = axisGap(boxes[i], boxes[j]);
          // Returned: every pair within the reach, and (a superset only by rounding)
          // none clearly beyond it.
          if (g <= reach) {
            EXPECT_TRUE(got.count({i, j})) << i << " " << j << " gap " << g;
          }
          if (g > reach * (1 + 1e-6) + 1e-12) {
            EXPECT_FALSE(got.count({i, j})) << i << " " << j << " gap " << g;
          }
          (g <= reach ? near : far) += 1;
        }
      for (const auto& [i, j] : pairs) EXPECT_LT(i, j);
    }
  EXPECT_GT(near, 1000u);  // both sides exercised
  EXPECT_GT(far, 100000u);
}

TEST(NearBoxPairs, TouchingBoxesAndTheReachBoundary) {
  const AlignedBox a{{0, 0, 0}, {1, 1, 1}}, b{{1, 0, 0}, {2, 1, 1}}, c{{2.5, 0, 0}, {3, 1, 1}};
  EXPECT_EQ(nearBoxPairs({a, b, c}, 0.0), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}}));
  EXPECT_EQ(nearBoxPairs({a, b, c}, 0.5), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(nearBoxPairs({a, b, c}, std::numeric_limits<double>::infinity()).size(), 3u);
  EXPECT_THROW(nearBoxPairs({a, b}, -0.1), InvalidArgument);
  EXPECT_THROW(nearBoxPairs({a, b}, std::numeric_limits<double>::quiet_NaN()), InvalidArgument);
}

}  // namespace
}  // namespace loci
