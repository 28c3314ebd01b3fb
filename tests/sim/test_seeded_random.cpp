#include "engine/base/seeded_random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/base/error.h"
#include "sim/confusion_matrix.h"
#include "kb/default/object_class_model.h"

namespace loci {
namespace {

TEST(SeededRandom, SameSeedSameStream) {
  SeededRandom a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(SeededRandom, PoissonMatchesItsPmf) {
  SeededRandom r(11);
  for (double lambda : {0.0, 0.1, 0.6, 2.0, 7.5}) {
    const std::size_t n = 40000;
    std::vector<double> freq(40, 0.0);
    double mean = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = r.poisson(lambda);
      mean += static_cast<double>(k) / n;
      if (k < freq.size()) freq[k] += 1.0 / n;
    }
    EXPECT_NEAR(mean, lambda, 5 * std::sqrt(std::max(lambda, 1e-3) / n)) << lambda;
    for (std::size_t k = 0; k < 12; ++k) {
      const double q = poissonPmf(k, lambda);
      EXPECT_NEAR(freq[k], q, 5 * std::sqrt(q * (1 - q) / n) + 1e-9) << lambda << " " << k;
    }
  }
}

TEST(SeededRandom, CategoricalAndIndex) {
  SeededRandom r(3);
  const std::vector<double> w = {0.5, 0.0, 1.5, 2.0};
  std::vector<double> freq(w.size(), 0.0), idx(5, 0.0);
  const std::size_t n = 40000;
  for (std::size_t i = 0; i < n; ++i) {
    freq[r.categorical(w)] += 1.0 / n;
    idx[r.index(5)] += 1.0 / n;
  }
  EXPECT_EQ(freq[1], 0.0);  // zero weight is never drawn
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(freq[i], w[i] / 4.0, 0.01);
  for (double f : idx) EXPECT_NEAR(f, 0.2, 0.01);
  EXPECT_THROW(r.categorical(std::vector<double>{0.0, 0.0}), InvalidArgument);
  EXPECT_THROW(r.index(0), InvalidArgument);
}

TEST(SeededRandom, NormalHasUnitMomentsAndGaussianTails) {
  SeededRandom r(5);
  const std::size_t n = 200000;
  double mean = 0, var = 0, beyond2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = r.normal();
    ASSERT_TRUE(std::isfinite(x));
    mean += x / n;
    var += x * x / n;
    beyond2 += std::abs(x) > 2.0 ? 1.0 / n : 0.0;
  }
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(double(n)));
  EXPECT_NEAR(var, 1.0, 0.02);
  EXPECT_NEAR(beyond2, std::erfc(2.0 / std::sqrt(2.0)), 0.003);  // P(|X| > 2) = 0.0455
  const double u = r.uniform(-3.0, -1.0);
  EXPECT_GE(u, -3.0);
  EXPECT_LT(u, -1.0);
}

TEST(ConfusionMatrix, LikelihoodAndConfidence) {
  const ConfusionMatrix m("size", {"small", "large"}, {{0.9, 0.1}, {0.3, 0.7}});
  const auto l = m.likelihoodOf(0);  // observed small: P(small | t) over t, normalised
  EXPECT_NEAR(l[0], 0.9 / 1.2, 1e-12);
  EXPECT_NEAR(l[1], 0.3 / 1.2, 1e-12);
  EXPECT_NEAR(m.confidenceOf(1), 0.7 / 0.8, 1e-12);
  EXPECT_NEAR(m.meanAccuracy(), 0.8, 1e-12);
  EXPECT_THROW(ConfusionMatrix("x", {"a", "b"}, {{0.9, 0.2}, {0.3, 0.7}}), InvalidArgument);
  EXPECT_THROW(ConfusionMatrix("x", {"a", "b"}, {{1.0, 0.0}}), InvalidArgument);
}

}  // namespace
}  // namespace loci
