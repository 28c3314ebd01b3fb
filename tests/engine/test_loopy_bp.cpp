// Loopy BP where it is exact: chains, trees and factor trees, with evidence, and
// max-product on trees.
#include "engine/approx/loopy_bp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "tests/engine/bp_fixtures.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

using namespace bp_test;

TEST(LoopyBP, ChainsAndTreesAreExactForEverySchedule) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.15;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = seed % 3 == 0 ? rm.chain(9) : rm.tree(10);
    InferenceResult ex;
    try {
      ex = BruteForce().run(g);
    } catch (const InconsistentEvidence&) {
      for (BPSchedule s : kSchedules) EXPECT_THROW(LoopyBP(g, params(s)).run(), InconsistentEvidence);
      continue;
    }
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true}) {
        const InferenceResult r = LoopyBP(g, params(s, log)).run();
        expectExact(g, r, ex, 1e-12, "seed " + std::to_string(seed) + " " + describe(s, log));
        EXPECT_EQ(r.method, "bp");
      }
  }
}

TEST(LoopyBP, FactorTreesWithHigherArityAreExact) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    testing::RandomModels rm(100 + seed);
    const FactorGraph g = hyperTree(rm, 5, 0.1);
    const InferenceResult ex = BruteForce().run(g);
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true})
        expectExact(g, LoopyBP(g, params(s, log)).run(), ex, 1e-12,
                    "seed " + std::to_string(seed) + " " + describe(s, log));
  }
}

TEST(LoopyBP, LogSpaceFactorsConstantsAndLoneVariablesAreExact) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    testing::RandomModels rm(150 + seed);
    FactorGraph t = rm.tree(7);
    FactorGraph g;
    for (const Variable& v : t.variables()) g.addVariable(v);
    for (std::size_t a = 0; a < t.numFactors(); ++a) {
      // Every other factor in log space, with large log-potentials (exp would overflow).
      Factor f = a % 2 ? t.factor(a).toLog() : t.factor(a);
      if (a % 4 == 1)
        for (double& x : f.values()) x += 800.0;
      g.addFactor(f);
    }
    g.addFactor(Factor::scalar(2.5));
    g.addVariable(Variable("alone", 3));  // in no factor: uniform, log Z gains log 3
    const InferenceResult ex = BruteForce().run(g);
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true})
        expectExact(g, LoopyBP(g, params(s, log)).run(), ex, 1e-12, describe(s, log));
  }
  // No factor of arity >= 2: nothing to pass, beliefs are the normalised unaries.
  FactorGraph u;
  u.addVariable(Variable("a", 2));
  u.addFactor(Factor({0}, {2}, {1.0, 3.0}));
  const InferenceResult r = LoopyBP(u).run();
  EXPECT_EQ(r.stop, StopReason::Converged);
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_DOUBLE_EQ(r.marginals[0][1], 0.75);
  EXPECT_NEAR(*r.logZ, std::log(4.0), 1e-15);
}

TEST(LoopyBP, EvidenceOnTreesMatchesConditionedBruteForce) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    testing::RandomModels rm(200 + seed);
    const FactorGraph g = rm.tree(9);
    Evidence e;
    e.clamp(static_cast<VarId>(rm.uniform(0, 8)), 0);
    const auto sv = static_cast<VarId>(rm.uniform(0, 8));
    std::vector<double> w(g.variable(sv).card(), 0.3);
    w[0] = 2.0;
    e.likelihood(sv, w);
    const InferenceResult ex = BruteForce().run(g, e);
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true}) {
        const InferenceResult r = LoopyBP(g, e, params(s, log)).run();
        EXPECT_LE(maxMarginalDiff(r.marginals, ex.marginals), 1e-12) << describe(s, log);
        EXPECT_NEAR(*r.logZ, *ex.logZ, 1e-12 * std::max(1.0, std::abs(*ex.logZ))) << describe(s, log);
      }
  }
}

TEST(LoopyBP, EvidenceEqualsBPOnTheConditionedGraph) {
  // LoopyBP folds evidence into local potentials; on a loopy graph that must give the
  // fixed point of BP on condition(g, e), where clamped variables leave the factors.
  testing::RandomModelOptions o;
  o.logScale = 0.5;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    testing::RandomModels rm(250 + seed, o);
    const FactorGraph g = rm.grid(4, 4);
    Evidence e;
    e.clamp(5, 1);
    e.clamp(10, 0);
    std::vector<double> w(g.variable(3).card(), 0.5);
    w[0] = 3.0;
    e.likelihood(3, w);
    LoopyBPParams p;
    p.tolerance = 1e-13;
    const InferenceResult a = LoopyBP(g, e, p).run();
    const InferenceResult b = LoopyBP(condition(g, e), p).run();
    ASSERT_EQ(a.stop, StopReason::Converged);
    ASSERT_EQ(b.stop, StopReason::Converged);
    EXPECT_LE(maxMarginalDiff(a.marginals, b.marginals), 1e-10) << seed;
    EXPECT_NEAR(*a.logZ, *b.logZ, 1e-9) << seed;
  }
}

TEST(LoopyBP, MaxProductOnTreesFindsAnExactMap) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.2;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    testing::RandomModels rm(300 + seed, o);
    const FactorGraph g = seed % 2 ? rm.tree(10) : hyperTree(rm, 5, 0.2);
    InferenceResult ex;
    try {
      ex = BruteForce().run(g);
    } catch (const InconsistentEvidence&) {
      continue;
    }
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true}) {
        const InferenceResult r = LoopyBP(g, params(s, log, BPSemiring::MaxProduct)).run();
        ASSERT_TRUE(r.map.has_value());
        EXPECT_TRUE(r.map->feasible);
        EXPECT_FALSE(r.logZ.has_value());
        EXPECT_NEAR(r.map->logScore, ex.map->logScore, 1e-9) << "seed " << seed << " " << describe(s, log);
        EXPECT_DOUBLE_EQ(r.map->logScore, g.logScore(r.map->assignment));
      }
  }
}

TEST(LoopyBP, MaxProductBreaksTiesConsistently) {
  // Every all-equal assignment of this chain is a MAP; independent per-variable
  // decoding could mix them, sequential decoding must not.
  FactorGraph g;
  for (int i = 0; i < 6; ++i) g.addVariable(Variable("x" + std::to_string(i), 3));
  for (VarId i = 0; i + 1 < 6; ++i) g.addFactor(Factor({i, i + 1}, {3, 3}, {2, 1, 1, 1, 2, 1, 1, 1, 2}));
  const InferenceResult ex = BruteForce().run(g);
  for (BPSchedule s : kSchedules) {
    const InferenceResult r = LoopyBP(g, params(s, false, BPSemiring::MaxProduct)).run();
    EXPECT_NEAR(r.map->logScore, ex.map->logScore, 1e-12) << toString(s);
    for (std::size_t v = 0; v < 6; ++v) EXPECT_EQ(r.map->assignment[v], 0u) << "lowest index wins the tie";
  }
}

TEST(LoopyBP, MaxProductReportsAnInfeasibleDecodeOnALoop) {
  // A frustrated 3-cycle of "not equal" constraints on binary variables has no
  // solution, but BP's local reasoning cannot see it: the decode must say so.
  FactorGraph g;
  for (int i = 0; i < 3; ++i) g.addVariable(Variable("y" + std::to_string(i), 2));
  const std::vector<double> neq{0.0, 1.0, 1.0, 0.0};
  g.addFactor(Factor({0, 1}, {2, 2}, neq));
  g.addFactor(Factor({1, 2}, {2, 2}, neq));
  g.addFactor(Factor({0, 2}, {2, 2}, neq));
  LoopyBPParams p = params(BPSchedule::Sequential, false, BPSemiring::MaxProduct);
  p.maxIterations = 50;
  const InferenceResult r = LoopyBP(g, p).run();
  ASSERT_TRUE(r.map.has_value());
  EXPECT_FALSE(r.map->feasible);
  EXPECT_EQ(r.map->logScore, -std::numeric_limits<double>::infinity());
  std::ostringstream os;
  r.print(os, &g);
  EXPECT_NE(os.str().find("INFEASIBLE"), std::string::npos);
}

// solve() runs on the caller's graph without a copy and returns what run() returns,
// bit for bit, for every schedule, both domains, both semirings and with evidence.
TEST(LoopyBP, SolveEqualsAnObjectsRun) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    testing::RandomModels rm(seed);
    const FactorGraph g = seed % 2 ? rm.grid(3, 4) : rm.dense(8, 10, 3);
    Evidence e;
    if (seed > 2) e.clamp(0, 1);
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true})
        for (BPSemiring sr : {BPSemiring::SumProduct, BPSemiring::MaxProduct}) {
          const LoopyBPParams p = params(s, log, sr);
          const InferenceResult a = LoopyBP::solve(g, e, p), b = LoopyBP(g, e, p).run();
          const std::string what = "seed " + std::to_string(seed) + " " + describe(s, log);
          EXPECT_EQ(a.marginals, b.marginals) << what;
          EXPECT_EQ(a.logZ, b.logZ) << what;
          EXPECT_EQ(a.iterations, b.iterations) << what;
          ASSERT_EQ(a.factorMarginals.size(), b.factorMarginals.size()) << what;
          for (std::size_t f = 0; f < a.factorMarginals.size(); ++f)
            EXPECT_EQ(a.factorMarginals[f].values(), b.factorMarginals[f].values()) << what;
          ASSERT_EQ(a.map.has_value(), b.map.has_value()) << what;
          if (a.map) {
            EXPECT_EQ(a.map->assignment, b.map->assignment) << what;
          }
        }
  }
}

}  // namespace
}  // namespace loci
