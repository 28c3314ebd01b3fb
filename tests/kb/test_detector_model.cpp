#include "kb/default/detector_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace loci {
namespace {

TEST(DetectorModel, CountModelIsADistributionAndMatchesSampling) {
  const DetectorModel d{0.7, 0.8};
  for (std::size_t n = 0; n <= 5; ++n) {
    double total = 0;
    for (std::size_t k = 0; k <= n + 1; ++k) total += d.countProbability(k, n);
    EXPECT_NEAR(total, 1.0, 1e-12) << n;
  }
  // Independent check: sample the generative story (thinning + one spurious detection).
  std::mt19937_64 rng(5);
  std::bernoulli_distribution hit(0.7), spurious(0.2);
  const std::size_t n = 3, draws = 200000;
  std::vector<double> freq(n + 2, 0.0);
  for (std::size_t i = 0; i < draws; ++i) {
    std::size_t k = spurious(rng) ? 1 : 0;
    for (std::size_t j = 0; j < n; ++j) k += hit(rng) ? 1 : 0;
    freq[k] += 1.0 / draws;
  }
  for (std::size_t k = 0; k < freq.size(); ++k) EXPECT_NEAR(freq[k], d.countProbability(k, n), 0.005) << k;
  EXPECT_DOUBLE_EQ(d.countProbability(0, 0), 0.8);  // true negative
  // A report above the last state is explained by it ("maxCount or more").
  const auto l = d.countLikelihood(6, 3);
  EXPECT_DOUBLE_EQ(l[2], 0.0);
  EXPECT_GT(l[3], 0.0);
}

TEST(DetectorModel, PresenceLikelihood) {
  const DetectorModel d{0.9, 0.7};
  const auto yes = d.presenceLikelihood(true, 4), no = d.presenceLikelihood(false, 4);
  ASSERT_EQ(yes.size(), 5u);
  EXPECT_DOUBLE_EQ(yes[0], 0.3);
  EXPECT_DOUBLE_EQ(no[0], 0.7);
  for (std::size_t n = 1; n < 5; ++n) {
    EXPECT_DOUBLE_EQ(yes[n], 0.9);
    EXPECT_NEAR(no[n], 0.1, 1e-12);
  }
}

}  // namespace
}  // namespace loci
