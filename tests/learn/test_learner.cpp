// Learning end to end: the closed form of maximum likelihood on a small fully observed
// model (frequencies, log-odds, and the binomial standard error), recovery of the
// generating values from records sampled from the model (within their standard
// errors), EM and gradient ML on hidden-variable data, pseudo-likelihood against ML.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "learn/learner.h"
#include "tests/learn/learn_fixtures.h"

namespace loci::testing {
namespace {

// ux a unary potential (its scale fixed by ux/a), py a cpt row per x, w the log-odds of b.
const char* kClosedFormModel = R"(
domain C = {a, b, c};
type T;
var x(t: T): C;
var y(t: T): bool;
var b(t: T): bool;
potential ux: x(t) for t: T { default: param("ux/{$1}") }
cpt py: y(t) | x(t) for t: T { default: [param("py/{$2}/0"), param("py/{$2}/1")] }
formula fb weight param("w"): forall t: T. b(t);
)";

double valueOf(const learn::LearnResult& r, const std::string& path) {
  const learn::LearnedValue* v = r.find(path);
  if (!v) throw std::runtime_error("no learned value " + path);
  return v->value;
}

TEST(Learner, FullyObservedMaximumLikelihoodIsTheClosedForm) {
  const dsl::Model model = learnModel(kClosedFormModel);
  const dsl::Instances in = learnInstances(1);
  // Counts per (x, y) and of b: n(a,1)=3, n(a,0)=7, n(b,1)=12, n(b,0)=8, n(c,1)=1, n(c,0)=4; b true 9 of 35.
  const std::vector<std::tuple<std::string, int, int>> cells{{"a", 1, 3}, {"a", 0, 7}, {"b", 1, 12},
                                                            {"b", 0, 8}, {"c", 1, 1}, {"c", 0, 4}};
  learn::LearningData data;
  std::size_t i = 0;
  for (const auto& [x, y, n] : cells)
    for (int k = 0; k < n; ++k, ++i)
      data.add({{{"x(t0)", x}, {"y(t0)", y ? "true" : "false"}, {"b(t0)", i < 9 ? "true" : "false"}}, std::nullopt});
  learn::LearnerParams p;
  p.grounding.placeholderParameters = true;
  p.parameters.fixed = {"ux/a"};
  const learn::LearnResult r = learn::Learner(p).learn(model, &in, nullptr, data);
  EXPECT_NEAR(valueOf(r, "ux/a"), 1.0, 1e-12);
  EXPECT_NEAR(valueOf(r, "ux/b"), 20.0 / 10.0, 1e-5);
  EXPECT_NEAR(valueOf(r, "ux/c"), 5.0 / 10.0, 1e-5);
  EXPECT_NEAR(valueOf(r, "py/a/1"), 0.3, 1e-5);
  EXPECT_NEAR(valueOf(r, "py/b/1"), 0.6, 1e-5);
  EXPECT_NEAR(valueOf(r, "py/c/0"), 0.8, 1e-5);
  EXPECT_NEAR(valueOf(r, "w"), std::log(9.0 / 26.0), 1e-5);
  // Standard errors: binomial sqrt(p(1-p)/n) for a cpt entry, 1/sqrt(n p (1-p)) for the log-odds.
  ASSERT_TRUE(r.find("py/b/1")->standardError);
  EXPECT_NEAR(*r.find("py/b/1")->standardError, std::sqrt(0.6 * 0.4 / 20.0), 1e-4);
  ASSERT_TRUE(r.find("w")->standardError);
  const double pb = 9.0 / 35.0;
  EXPECT_NEAR(*r.find("w")->standardError, 1.0 / std::sqrt(35.0 * pb * (1 - pb)), 1e-4);
  EXPECT_FALSE(r.find("ux/a")->standardError);  // fixed
  EXPECT_EQ(r.records, 35u);
  EXPECT_EQ(r.incompleteRecords, 0u);
}

// The generating values of kLearnModel, the scales the data cannot see fixed at them.
struct Generated {
  dsl::Model model = learnModel();
  dsl::ParameterSet truth, start;
  learn::LearnerParams params;
};

Generated generated(std::uint64_t seed) {
  Generated g;
  std::mt19937_64 rng(seed);
  g.truth = learnParameters(rng);
  g.start = learnParameters(rng);
  // phi's scale, q's scale per x and w (which trades off against py and p over {y, z}).
  g.params.parameters.fixed = {"phi/a/a", "q/false/a", "q/false/b", "q/false/c", "w"};
  for (const std::string& f : g.params.parameters.fixed) g.start.set(f, *g.truth.lookup(f));
  return g;
}

TEST(Learner, RecoversGeneratingValuesWithinTheirStandardErrors) {
  Generated gen = generated(11);
  const dsl::Instances in = learnInstances(4);
  const dsl::GroundModel g = dsl::Grounder().ground(gen.model, in, &gen.truth);
  const learn::LearningData data = drawRecords(g, 3000, 11);
  const learn::LearnResult r = learn::Learner(gen.params).learn(gen.model, &in, &gen.start, data);
  std::size_t checked = 0, within2 = 0;
  for (const learn::LearnedValue& v : r.values) {
    ASSERT_TRUE(std::isfinite(v.value));
    if (v.status != learn::ValueStatus::Learned) continue;
    ASSERT_TRUE(v.standardError) << v.paths.front();
    const double err = std::abs(v.value - *gen.truth.lookup(v.paths.front()));
    // 4 standard errors: two-sided 6e-5 per value, under 2e-3 over the ~30 values.
    EXPECT_LT(err, 4.0 * *v.standardError) << v.paths.front() << " = " << v.value << " +- " << *v.standardError;
    ++checked;
    within2 += err < 2.0 * *v.standardError;
  }
  EXPECT_GE(checked, 20u);
  EXPECT_GE(within2, checked * 8 / 10);  // about 95% expected
}

TEST(Learner, EmAndGradientMlAgreeOnHiddenVariableData) {
  Generated gen = generated(12);
  const dsl::Instances in = learnInstances(3);
  const dsl::GroundModel g = dsl::Grounder().ground(gen.model, in, &gen.truth);
  const learn::LearningData data = drawRecords(g, 400, 12, 0.3);
  learn::LearnerParams ml = gen.params, em = gen.params;
  em.method = learn::LearnMethod::EM;
  const learn::LearnResult a = learn::Learner(ml).learn(gen.model, &in, &gen.start, data);
  const learn::LearnResult b = learn::Learner(em).learn(gen.model, &in, &gen.start, data);
  EXPECT_GT(a.incompleteRecords, 300u);
  EXPECT_GT(b.emIterations, 2u);
  EXPECT_NEAR(a.logLikelihood, b.logLikelihood, 1e-3);
  for (const learn::LearnedValue& v : a.values) {
    if (v.status != learn::ValueStatus::Learned || !v.standardError) continue;
    EXPECT_NEAR(v.value, valueOf(b, v.paths.front()), 0.1 * *v.standardError) << v.paths.front();
  }
}

TEST(Learner, PseudoLikelihoodIsCloseToMlOnLargeData) {
  Generated gen = generated(13);
  const dsl::Instances in = learnInstances(4, true);
  const dsl::GroundModel g = dsl::Grounder().ground(gen.model, in, &gen.truth);
  const learn::LearningData data = drawRecords(g, 4000, 13);
  learn::LearnerParams pl = gen.params;
  pl.method = learn::LearnMethod::PseudoLikelihood;
  const learn::LearnResult a = learn::Learner(gen.params).learn(gen.model, &in, &gen.start, data);
  const learn::LearnResult b = learn::Learner(pl).learn(gen.model, &in, &gen.start, data);
  std::size_t checked = 0;
  for (const learn::LearnedValue& v : a.values) {
    if (v.status != learn::ValueStatus::Learned || !v.standardError) continue;
    const learn::LearnedValue* w = b.find(v.paths.front());
    ASSERT_TRUE(w && w->standardError);
    // Both consistent: they differ by about their sampling error; PL's is no smaller.
    EXPECT_NEAR(v.value, w->value, 3.0 * *w->standardError) << v.paths.front();
    EXPECT_GT(*w->standardError, 0.9 * *v.standardError) << v.paths.front();
    ++checked;
  }
  EXPECT_GE(checked, 12u);
}

}  // namespace
}  // namespace loci::testing
