// The learning objectives' gradients against central finite differences, on random
// small models with every parameter role: the marginal log-likelihood (hidden
// variables), EM's expected complete-data log-likelihood, the pseudo-log-likelihood,
// and the chain rule through the box-keeping parameterisation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "learn/likelihood.h"
#include "learn/parameterisation.h"
#include "learn/training_set.h"
#include "tests/learn/learn_fixtures.h"

namespace loci::testing {
namespace {

enum class Surface { Marginal, Expected, Pseudo };

struct Case {
  std::uint64_t seed;
  Surface surface;
};

// Objective at path values v (EM: the expected counts fixed at the start values).
double objective(learn::Likelihood& lik, const std::vector<double>& v, Surface s, const learn::FactorTables& e,
                 std::vector<double>* grad) {
  lik.setValues(v);
  if (s == Surface::Marginal) return lik.logLikelihood(grad);
  if (s == Surface::Expected) return lik.expectedLogLikelihood(e, grad);
  return lik.pseudoLogLikelihood(grad);
}

class LikelihoodGradient : public ::testing::TestWithParam<Case> {};

TEST_P(LikelihoodGradient, PathGradientMatchesFiniteDifferences) {
  const Case c = GetParam();
  std::mt19937_64 rng(c.seed);
  const dsl::Model model = learnModel();
  const dsl::ParameterSet truth = learnParameters(rng);
  const dsl::Instances in = learnInstances(3, c.seed % 2 == 0);
  const dsl::GroundModel g = dsl::Grounder().ground(model, in, &truth);
  const double hide = c.surface == Surface::Pseudo ? 0.0 : 0.3;
  const learn::LearningData data = drawRecords(g, 25, c.seed, hide);
  // Start away from the generating values so the gradient is not near zero.
  dsl::ParameterSet start = learnParameters(rng);
  learn::TrainingSet set = learn::TrainingSet::build(model, &in, &start, data);
  std::vector<double> v = set.initial();
  learn::Likelihood lik(set, v);
  ASSERT_EQ(c.surface == Surface::Pseudo, lik.numIncomplete() == 0);
  const learn::FactorTables expected = c.surface == Surface::Expected ? lik.expectedCounts(nullptr) : learn::FactorTables{};
  std::vector<double> grad;
  const double f0 = objective(lik, v, c.surface, expected, &grad);
  ASSERT_TRUE(std::isfinite(f0));
  ASSERT_EQ(grad.size(), v.size());
  double largest = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(v[k]));
    std::vector<double> up = v, down = v;
    up[k] += h;
    down[k] -= h;
    const double fd = (objective(lik, up, c.surface, expected, nullptr) - objective(lik, down, c.surface, expected, nullptr)) / (2 * h);
    EXPECT_NEAR(grad[k], fd, 1e-4 * std::max(1.0, std::abs(fd))) << set.paths()[k];
    largest = std::max(largest, std::abs(grad[k]));
  }
  EXPECT_GT(largest, 1e-2);  // the check is not vacuous
}

TEST_P(LikelihoodGradient, CoordinateGradientMatchesFiniteDifferences) {
  const Case c = GetParam();
  std::mt19937_64 rng(c.seed + 100);
  const dsl::Model model = learnModel();
  const dsl::ParameterSet truth = learnParameters(rng);
  const dsl::Instances in = learnInstances(3);
  const dsl::GroundModel g = dsl::Grounder().ground(model, in, &truth);
  const learn::LearningData data = drawRecords(g, 25, c.seed, c.surface == Surface::Pseudo ? 0.0 : 0.3);
  learn::TrainingSet set = learn::TrainingSet::build(model, &in, &truth, data);
  learn::ParameterisationParams pp;
  pp.fixed = {"phi/a/a"};
  const learn::Parameterisation par(set, pp);
  std::vector<double> u = par.initial();
  for (double& x : u) x += std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
  learn::Likelihood lik(set, par.pathValues(u));
  const learn::FactorTables expected = c.surface == Surface::Expected ? lik.expectedCounts(nullptr) : learn::FactorTables{};
  std::vector<double> pathGrad;
  objective(lik, par.pathValues(u), c.surface, expected, &pathGrad);
  const std::vector<double> grad = par.chain(u, pathGrad);
  ASSERT_EQ(grad.size(), u.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double h = 1e-6;
    std::vector<double> up = u, down = u;
    up[k] += h;
    down[k] -= h;
    const double fd = (objective(lik, par.pathValues(up), c.surface, expected, nullptr) -
                       objective(lik, par.pathValues(down), c.surface, expected, nullptr)) /
                      (2 * h);
    EXPECT_NEAR(grad[k], fd, 1e-4 * std::max(1.0, std::abs(fd))) << "coordinate " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(RandomModels, LikelihoodGradient,
                         ::testing::Values(Case{1, Surface::Marginal}, Case{2, Surface::Marginal}, Case{3, Surface::Expected},
                                           Case{4, Surface::Expected}, Case{5, Surface::Pseudo}, Case{6, Surface::Pseudo}));

// The parameterisation keeps every value in range whatever the coordinates: cpt rows
// sum to 1, potentials and rates stay positive, probabilities inside (0, 1).
TEST(Parameterisation, ValuesStayInRange) {
  std::mt19937_64 rng(7);
  const dsl::Model model = learnModel();
  const dsl::ParameterSet truth = learnParameters(rng);
  const dsl::Instances in = learnInstances(2);
  const dsl::GroundModel g = dsl::Grounder().ground(model, in, &truth);
  learn::TrainingSet set = learn::TrainingSet::build(model, &in, &truth, drawRecords(g, 5, 7));
  const learn::Parameterisation par(set);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> u(par.numCoordinates());
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = std::uniform_real_distribution<double>(par.lower()[k], par.upper()[k])(rng);
    const std::vector<double> v = par.pathValues(u);
    auto at = [&](const std::string& p) { return v[std::find(set.paths().begin(), set.paths().end(), p) - set.paths().begin()]; };
    for (const std::string x : {"a", "b", "c"}) {
      EXPECT_NEAR(at("py/" + x + "/0") + at("py/" + x + "/1"), 1.0, 1e-12);
      EXPECT_GT(at("lambda/" + x), 0.0);
      EXPECT_GE(at("phi/a/" + x), 0.0);
    }
    EXPECT_GT(at("p"), 0.0);
    EXPECT_LT(at("p"), 1.0);
  }
}

}  // namespace
}  // namespace loci::testing
