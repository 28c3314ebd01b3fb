// The hidden-variable encoding against brute force (the junction tree on the encoding,
// whose hidden domains are too large to enumerate): the same Z and marginals of the
// original variables on random models with factors of arity 3 and 4 and hard zeros,
// a pairwise result with one hidden state per nonzero entry, and Z = 0 reported.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "engine/exact/junction_tree.h"
#include "engine/graph/hidden_variable_encoding.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

class HiddenVariableEncodingSeeds : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(HiddenVariableEncodingSeeds, SameDistributionAsTheModel) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.25;
  testing::RandomModels rm(GetParam(), o);
  const FactorGraph g = rm.dense(5, 5, 4);
  const HiddenVariableEncoding enc(g);
  const FactorGraph& p = enc.graph();
  ASSERT_EQ(enc.numOriginalVariables(), g.numVariables());
  for (VarId v = 0; v < g.numVariables(); ++v) EXPECT_EQ(p.variable(v).name(), g.variable(v).name());
  for (const Factor& f : p.factors()) EXPECT_LE(f.arity(), 2u);
  for (VarId h = static_cast<VarId>(g.numVariables()); h < p.numVariables(); ++h) {
    const Factor& f = g.factor(enc.factorOf(h));
    EXPECT_GT(f.arity(), 2u);
    std::size_t nonzero = 0;
    for (double x : f.values()) nonzero += x != 0.0;
    EXPECT_LE(p.variable(h).card(), nonzero);  // fewer where an absorbed factor adds zeros
    EXPECT_GE(p.variable(h).card(), 1u);
  }
  InferenceResult exact, encoded;
  bool feasible = true;
  try {
    exact = BruteForce().run(g);
  } catch (const InconsistentEvidence&) {
    feasible = false;
  }
  if (!feasible) {
    EXPECT_THROW(JunctionTree().run(p), InconsistentEvidence);
    return;
  }
  encoded = JunctionTree().run(p);  // exact; the hidden domains are too large to enumerate
  EXPECT_NEAR(*encoded.logZ, *exact.logZ, 1e-9);
  encoded.marginals.resize(g.numVariables());
  EXPECT_LT(maxMarginalDiff(encoded.marginals, exact.marginals), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Seeds, HiddenVariableEncodingSeeds, ::testing::Range<std::uint64_t>(1, 31));

TEST(HiddenVariableEncoding, KeepsPairwiseModelsAndLogFactors) {
  testing::RandomModels rm(3);
  const FactorGraph chain = rm.chain(4);
  EXPECT_TRUE(HiddenVariableEncoding(chain).graph().equals(chain));
  FactorGraph g;
  for (std::size_t i = 0; i < 3; ++i) g.addVariable(Variable("#factor0" + std::string(i, '#'), 2));
  const double ninf = -std::numeric_limits<double>::infinity();
  g.addFactor(Factor({0, 1, 2}, {2, 2, 2}, {0.0, ninf, 1.0, ninf, ninf, ninf, ninf, 2.0}, Space::Log));
  const HiddenVariableEncoding enc(g);
  ASSERT_EQ(enc.graph().numVariables(), 4u);
  EXPECT_EQ(enc.graph().variable(3).name(), "#factor0###");  // no clash with the model's names
  EXPECT_EQ(enc.graph().variable(3).card(), 3u);
  EXPECT_NEAR(*BruteForce().run(enc.graph()).logZ, *BruteForce().run(g).logZ, 1e-12);
}

TEST(HiddenVariableEncoding, AllZeroFactorIsInconsistent) {
  FactorGraph g;
  for (int i = 0; i < 3; ++i) g.addVariable(Variable("v" + std::to_string(i), 2));
  g.addFactor(Factor::constant({0, 1, 2}, {2, 2, 2}, 0.0));
  EXPECT_THROW(HiddenVariableEncoding{g}, InconsistentEvidence);
}

}  // namespace
}  // namespace loci
