// Records that hide barren parts of the model (here every count n(t), a poisson with no
// children) are counted without inference, and give the marginal log-likelihood and
// gradient of the model without those parts, which is what summing them out means.
// Checked against the model with n and its poisson removed, with and without other
// hidden variables (which still need inference).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "learn/likelihood.h"
#include "learn/training_set.h"
#include "tests/learn/learn_fixtures.h"

namespace loci::testing {
namespace {

std::string withoutCounts(std::string text) {
  for (const std::string line : {"var n(t: T): N;\n", "poisson pn: n(t) | x(t) for t: T { default: param(\"lambda/{$2}\") }\n"}) {
    const auto at = text.find(line);
    EXPECT_NE(at, std::string::npos) << line;
    text.erase(at, line.size());
  }
  return text;
}

struct Evaluated {
  double value = 0.0;
  std::vector<std::string> paths;
  std::vector<double> gradient;
  std::size_t incomplete = 0;
};

Evaluated evaluate(const dsl::Model& model, const dsl::Instances& in, const dsl::ParameterSet& at,
                   const learn::LearningData& data) {
  learn::TrainingSet set = learn::TrainingSet::build(model, &in, &at, data);
  learn::Likelihood lik(set, set.initial());
  Evaluated e;
  e.value = lik.logLikelihood(&e.gradient);
  e.paths = set.paths();
  e.incomplete = lik.numIncomplete();
  return e;
}

void expectSameObjective(double hideShare) {
  std::mt19937_64 rng(7);
  const dsl::Model full = learnModel();
  const dsl::Model marginal = learnModel(withoutCounts(kLearnModel));
  const dsl::ParameterSet truth = learnParameters(rng);
  const dsl::Instances in = learnInstances(3);
  const dsl::GroundModel g = dsl::Grounder().ground(full, in, &truth);
  const learn::LearningData data = drawRecords(g, 40, 11, hideShare, {"n(t0)", "n(t1)", "n(t2)"});
  const dsl::ParameterSet start = learnParameters(rng);
  const Evaluated a = evaluate(full, in, start, data);
  const Evaluated b = evaluate(marginal, in, start, data);
  EXPECT_EQ(a.incomplete, b.incomplete);
  if (hideShare == 0.0) {
    EXPECT_EQ(a.incomplete, 0u);  // every record hides only the barren counts
  } else {
    EXPECT_GT(a.incomplete, 0u);
  }
  EXPECT_NEAR(a.value, b.value, 1e-9 * std::abs(b.value));
  for (std::size_t k = 0; k < a.paths.size(); ++k) {
    const auto at = std::find(b.paths.begin(), b.paths.end(), a.paths[k]);
    const double expected = at == b.paths.end() ? 0.0 : b.gradient[static_cast<std::size_t>(at - b.paths.begin())];
    EXPECT_NEAR(a.gradient[k], expected, 1e-8 * std::max(1.0, std::abs(expected))) << a.paths[k];
  }
}

TEST(BarrenParts, HiddenCountsAloneAreSummedOutWithoutInference) { expectSameObjective(0.0); }

TEST(BarrenParts, HiddenCountsWithOtherHiddenVariables) { expectSameObjective(0.25); }

}  // namespace
}  // namespace loci::testing
