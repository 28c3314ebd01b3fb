// The sparse Bayesian logistic regression recovers a known sparse weight vector from
// synthetic data, and predicts what a direct logistic computation gives.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"
#include "physics/sparse_bayes_logistic.h"

namespace loci {
namespace {

struct Synthetic {
  Eigen::MatrixXd phi;
  Eigen::VectorXd t, w;
};

// Column 0 the constant; 19 standard normal features of which 3 matter.
Synthetic synthetic(std::size_t n, std::uint64_t seed) {
  SeededRandom rng(seed);
  Synthetic s;
  s.w = Eigen::VectorXd::Zero(20);
  s.w(0) = -0.5;
  s.w(3) = 2.0;
  s.w(7) = -1.5;
  s.w(12) = 1.0;
  s.phi.resize(static_cast<Eigen::Index>(n), 20);
  s.t.resize(static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i < s.phi.rows(); ++i) {
    s.phi(i, 0) = 1.0;
    for (Eigen::Index j = 1; j < 20; ++j) s.phi(i, j) = rng.normal();
    const double p = 1.0 / (1.0 + std::exp(-s.phi.row(i).dot(s.w)));
    s.t(i) = rng.bernoulli(p) ? 1.0 : 0.0;
  }
  return s;
}

TEST(SparseBayesLogistic, RecoversAKnownSparseWeightVector) {
  const Synthetic s = synthetic(4000, 21);
  const SparseBayesFit fit = SparseBayesLogistic().fit(s.phi, s.t);
  ASSERT_EQ(fit.stop, SparseBayesStop::Converged);
  for (Eigen::Index j : {0, 3, 7, 12}) {
    EXPECT_NEAR(fit.weights(j), s.w(j), 0.2) << "weight " << j;
    EXPECT_GT(fit.stddev(j), 0.0);
    EXPECT_LT(fit.stddev(j), 0.2);
  }
  // The irrelevant features are out of the model, or in it (where q^2 > s by chance,
  // about a third of them) with a weight near 0 and within three posterior standard
  // deviations of it.
  std::size_t kept = 0;
  for (Eigen::Index j = 0; j < 20; ++j)
    if (s.w(j) == 0.0) {
      EXPECT_LT(std::abs(fit.weights(j)), 0.1) << "weight " << j;
      EXPECT_LE(std::abs(fit.weights(j)), 3.0 * fit.stddev(j)) << "weight " << j;
      kept += fit.weights(j) != 0.0 ? 1 : 0;
    }
  EXPECT_LE(kept, 8u);
  EXPECT_EQ(fit.active.size(), 4u + kept);
}

// The fit's own conditions, from the definitions on the dense design: w is the mode of
// the log posterior under the returned precisions, stddev is the Laplace covariance's,
// and no active feature's precision would move by the convergence tolerance.
void expectFitMeetsItsDefinitions(const Synthetic& s, const SparseBayesLogisticParams& params,
                                  const SparseBayesFit& fit) {
  ASSERT_EQ(fit.stop, SparseBayesStop::Converged);
  const auto k = static_cast<Eigen::Index>(fit.active.size());
  Eigen::MatrixXd phiA(s.phi.rows(), k);
  Eigen::VectorXd wA(k), alphaA(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto j = static_cast<Eigen::Index>(fit.active[static_cast<std::size_t>(i)]);
    phiA.col(i) = s.phi.col(j), wA(i) = fit.weights(j), alphaA(i) = fit.alpha(j);
    ASSERT_TRUE(std::isfinite(alphaA(i)));
  }
  for (Eigen::Index j = 0; j < 20; ++j) {
    if (fit.weights(j) == 0.0) {
      EXPECT_TRUE(std::isinf(fit.alpha(j))) << "feature " << j;
    }
  }
  Eigen::VectorXd y(s.phi.rows());
  for (Eigen::Index n = 0; n < y.size(); ++n) y(n) = 1.0 / (1.0 + std::exp(-phiA.row(n).dot(wA)));
  const Eigen::VectorXd grad = phiA.transpose() * (s.t - y) - alphaA.cwiseProduct(wA);
  EXPECT_LT(grad.cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::VectorXd b = y.array() * (1.0 - y.array());
  Eigen::MatrixXd h = phiA.transpose() * b.asDiagonal() * phiA;
  h.diagonal() += alphaA;
  const Eigen::MatrixXd sigma = h.llt().solve(Eigen::MatrixXd::Identity(k, k));
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto j = static_cast<Eigen::Index>(fit.active[static_cast<std::size_t>(i)]);
    EXPECT_NEAR(fit.stddev(j), std::sqrt(sigma(i, i)), 1e-9) << "feature " << j;
    const Eigen::VectorXd c = phiA.transpose() * b.asDiagonal() * s.phi.col(j);
    const double S = s.phi.col(j).cwiseAbs2().dot(b) - c.dot(sigma * c), Q = s.phi.col(j).dot(s.t - y);
    const double a = alphaA(i), sm = a * S / (a - S), qm = a * Q / (a - S), theta = qm * qm - sm;
    ASSERT_GT(theta, 0.0) << "feature " << j << " would be deleted";
    EXPECT_LT(std::abs(std::log(sm * sm / theta / a)), params.tolerance) << "feature " << j;
  }
}

TEST(SparseBayesLogistic, ConvergedFitMeetsItsDefinitions) {
  const Synthetic s = synthetic(3000, 24);
  const SparseBayesLogisticParams params;
  expectFitMeetsItsDefinitions(s, params, SparseBayesLogistic(params).fit(s.phi, s.t));
}

// A feature that sums two relevant ones comes in first (it is the most aligned with the
// targets) and goes once they are in: the deletion path, which refits from scratch.
TEST(SparseBayesLogistic, ARedundantFeatureIsDeletedAndTheFitStillMeetsItsDefinitions) {
  Synthetic s = synthetic(3000, 26);
  SeededRandom rng(27);
  for (Eigen::Index i = 0; i < s.phi.rows(); ++i) {
    s.phi(i, 5) = s.phi(i, 3) - s.phi(i, 7) + 0.3 * rng.normal();
    const double p = 1.0 / (1.0 + std::exp(-s.phi.row(i).dot(s.w)));
    s.t(i) = rng.bernoulli(p) ? 1.0 : 0.0;
  }
  const SparseBayesLogisticParams params;
  const SparseBayesFit fit = SparseBayesLogistic(params).fit(s.phi, s.t);
  EXPECT_GT(fit.deletions, 0u) << fit.additions << " additions";
  EXPECT_EQ(fit.additions + 1, fit.active.size() + fit.deletions);
  expectFitMeetsItsDefinitions(s, params, fit);
}

// The row blocks of the products change only the order of the sums.
TEST(SparseBayesLogistic, RowBlocksDoNotChangeTheFit) {
  const Synthetic s = synthetic(2500, 25);
  SparseBayesLogisticParams whole, blocks;
  whole.rowBlock = 100000;
  blocks.rowBlock = 7;  // many blocks and an uneven last one
  const SparseBayesFit a = SparseBayesLogistic(whole).fit(s.phi, s.t), b = SparseBayesLogistic(blocks).fit(s.phi, s.t);
  ASSERT_EQ(a.stop, SparseBayesStop::Converged);
  ASSERT_EQ(b.stop, SparseBayesStop::Converged);
  EXPECT_EQ(a.active, b.active);
  EXPECT_LT((a.weights - b.weights).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((a.stddev - b.stddev).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(SparseBayesLogistic, PredictionsAreTheLogisticOfTheWeightedSum) {
  const Synthetic s = synthetic(500, 22);
  const SparseBayesFit fit = SparseBayesLogistic().fit(s.phi, s.t);
  const Eigen::VectorXd p = SparseBayesLogistic::predict(s.phi, fit.weights);
  for (Eigen::Index i = 0; i < 50; ++i) {
    double a = 0.0;
    for (Eigen::Index j = 0; j < 20; ++j) a += s.phi(i, j) * fit.weights(j);
    EXPECT_NEAR(p(i), 1.0 / (1.0 + std::exp(-a)), 1e-12);
  }
  // Extreme sums stay finite and in [0, 1].
  Eigen::MatrixXd big(2, 1);
  big << 1000.0, -1000.0;
  const Eigen::VectorXd e = SparseBayesLogistic::predict(big, Eigen::VectorXd::Ones(1));
  EXPECT_EQ(e(0), 1.0);
  EXPECT_EQ(e(1), 0.0);
}

TEST(SparseBayesLogistic, BadInputIsRejected) {
  const Synthetic s = synthetic(50, 23);
  const SparseBayesLogistic learner;
  EXPECT_THROW(learner.fit(s.phi, s.t.head(10)), InvalidArgument);
  EXPECT_THROW(learner.fit(s.phi, Eigen::VectorXd::Ones(50)), InvalidArgument);  // one class
  Eigen::VectorXd half = s.t;
  half(0) = 0.5;
  EXPECT_THROW(learner.fit(s.phi, half), InvalidArgument);
  Eigen::MatrixXd nan = s.phi;
  nan(3, 3) = std::nan("");
  EXPECT_THROW(learner.fit(nan, s.t), InvalidArgument);
  SparseBayesLogisticParams noBlock;
  noBlock.rowBlock = 0;
  EXPECT_THROW(SparseBayesLogistic{noBlock}, InvalidArgument);
}

}  // namespace
}  // namespace loci
