// The junction tree at several thread counts (the same marginals and log Z), and the
// calibrated tree's reads: equal to the junction tree's results, and the same when many
// threads read at once. Meant for a ThreadSanitizer run too (docs/approximate-inference.md).
#include <gtest/gtest.h>

#include <thread>

#include "engine/base/error.h"
#include "engine/exact/calibrated_tree.h"
#include "engine/exact/junction_tree.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

std::vector<FactorGraph> models(std::uint64_t seed) {
  testing::RandomModels rm(seed);
  return {rm.tree(300), rm.dense(40, 55, 3), rm.grid(6, 7), rm.chain(50)};
}

JunctionTreeParams withThreads(std::size_t n) {
  JunctionTreeParams p;
  p.threads = n;
  return p;
}

class JtThreads : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(JtThreads, SameAtAnyThreadCount) {
  for (const FactorGraph& g : models(GetParam())) {
    const InferenceResult one = JunctionTree(withThreads(1)).run(g);
    for (std::size_t t : {2u, 3u, 0u}) {
      const InferenceResult many = JunctionTree(withThreads(t)).run(g);
      EXPECT_LT(maxMarginalDiff(one.marginals, many.marginals), 1e-12) << t << " threads";
      EXPECT_NEAR(*one.logZ, *many.logZ, 1e-12);
      ASSERT_EQ(one.factorMarginals.size(), many.factorMarginals.size());
      for (std::size_t a = 0; a < one.factorMarginals.size(); ++a)
        EXPECT_TRUE(one.factorMarginals[a].equals(many.factorMarginals[a], 1e-12));
    }
  }
}

TEST_P(JtThreads, SameWithEvidence) {
  testing::RandomModels rm(GetParam() + 50);
  const FactorGraph g = rm.tree(200);
  Evidence e;
  e.clamp(7, 1);
  e.clamp(120, 0);
  const InferenceResult one = JunctionTree(withThreads(1)).run(g, e);
  const InferenceResult two = JunctionTree(withThreads(2)).run(g, e);
  EXPECT_LT(maxMarginalDiff(one.marginals, two.marginals), 1e-12);
  EXPECT_NEAR(*one.logZ, *two.logZ, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Seeds, JtThreads, ::testing::Values(1, 2, 3));

TEST(CalibratedTree, ReadsEqualTheJunctionTree) {
  for (const FactorGraph& g : models(11)) {
    const InferenceResult r = JunctionTree().run(g);
    const CalibratedTree ct(g, {}, withThreads(2));
    EXPECT_NEAR(ct.logZ(), *r.logZ, 1e-12);
    ASSERT_EQ(ct.numVariables(), g.numVariables());
    for (VarId v = 0; v < g.numVariables(); ++v) {
      const std::vector<double> m = ct.marginal(v);
      ASSERT_EQ(m.size(), r.marginals[v].size());
      for (std::size_t x = 0; x < m.size(); ++x) EXPECT_NEAR(m[x], r.marginals[v][x], 1e-12);
    }
    for (std::size_t a = 0; a < g.numFactors(); ++a) {
      ASSERT_TRUE(ct.holdsJointly(g.factor(a).vars()));
      EXPECT_TRUE(ct.joint(g.factor(a).vars()).equals(r.factorMarginals[a], 1e-12));
    }
  }
}

TEST(CalibratedTree, ConcurrentReadsAgree) {
  testing::RandomModels rm(12);
  const FactorGraph g = rm.dense(40, 55, 3);
  const CalibratedTree ct(g);
  std::vector<std::vector<double>> serial;
  for (VarId v = 0; v < g.numVariables(); ++v) serial.push_back(ct.marginal(v));
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> readers;
  for (std::size_t t = 0; t < 4; ++t)
    readers.emplace_back([&, t] {
      for (int round = 0; round < 20; ++round)
        for (VarId v = 0; v < g.numVariables(); ++v) {
          const VarId w = static_cast<VarId>((v + t * 7) % g.numVariables());  // threads read in different orders
          if (ct.marginal(w) != serial[w]) ++mismatches[t];
          ct.joint(g.factor(w % g.numFactors()).vars());
        }
    });
  for (std::thread& th : readers) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

TEST(CalibratedTree, RefusesWhatNoCliqueHolds) {
  testing::RandomModels rm(13);
  const FactorGraph g = rm.chain(6);
  const CalibratedTree ct(g);
  EXPECT_FALSE(ct.holdsJointly({0, 5}));
  EXPECT_THROW(ct.joint({0, 5}), InvalidArgument);
  EXPECT_THROW(ct.marginal(99), InvalidArgument);
  Evidence e;
  e.clamp(2, 0);
  const InferenceResult r = JunctionTree().run(g, e);
  const CalibratedTree ce(g, e);
  EXPECT_NEAR(ce.logZ(), *r.logZ, 1e-12);
  EXPECT_NEAR(ce.marginal(2)[0], 1.0, 1e-15);
}

}  // namespace
}  // namespace loci
