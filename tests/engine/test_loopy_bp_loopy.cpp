// Loopy BP on graphs with cycles: fixed points, damping, hard zeros, limits, progress
// and warm starts.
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

// Weak couplings (entries exp(N(0, 0.2^2)), so |log f| ~ 0.2): the BP error comes from
// loops, each loop of length l contributing O(tanh(0.2)^l); on 3x3 grids (4-cycles) and
// small dense graphs that is well below 0.02.
TEST(LoopyBP, WeakLoopyGraphsConvergeNearExact) {
  testing::RandomModelOptions o;
  o.logScale = 0.2;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    testing::RandomModels rm(400 + seed, o);
    const FactorGraph g = seed % 2 ? rm.grid(3, 3) : rm.dense(7, 8, 3);
    const InferenceResult ex = BruteForce().run(g);
    LoopyBPParams p;
    p.tolerance = 1e-12;
    LoopyBP bp(g, p);
    const InferenceResult r = bp.run();
    ASSERT_EQ(r.stop, StopReason::Converged) << seed;
    EXPECT_LE(maxMarginalDiff(r.marginals, ex.marginals), 0.02) << seed;
    EXPECT_NEAR(*r.logZ, *ex.logZ, 0.05) << seed;
    // A fixed point: one more pass from the converged messages changes nothing.
    p.maxIterations = 1;
    p.tolerance = 0.0;
    bp.setParams(p);
    const InferenceResult again = bp.run();
    EXPECT_LE(again.maxDiff, 1e-11) << seed;
    EXPECT_LE(maxMarginalDiff(again.marginals, r.marginals), 1e-11) << seed;
  }
}

TEST(LoopyBP, AllSchedulesAndDomainsReachTheSameFixedPoint) {
  testing::RandomModelOptions o;
  o.logScale = 0.5;
  testing::RandomModels rm(500, o);
  const FactorGraph g = rm.grid(6, 6);
  LoopyBPParams p;
  p.tolerance = 1e-13;
  const InferenceResult ref = LoopyBP(g, p).run();
  ASSERT_EQ(ref.stop, StopReason::Converged);
  for (BPSchedule s : kSchedules)
    for (bool log : {false, true}) {
      p.schedule = s;
      p.logDomain = log;
      const InferenceResult r = LoopyBP(g, p).run();
      ASSERT_EQ(r.stop, StopReason::Converged) << describe(s, log);
      EXPECT_LE(maxMarginalDiff(r.marginals, ref.marginals), 1e-10) << describe(s, log);
      EXPECT_NEAR(*r.logZ, *ref.logZ, 1e-9) << describe(s, log);
    }
}

TEST(LoopyBP, DampingConvergesWhereUndampedBPCycles) {
  const FactorGraph g = spinGlass(2);
  LoopyBPParams p;
  p.maxIterations = 2000;
  for (BPSchedule s : {BPSchedule::Parallel, BPSchedule::Sequential}) {
    p.schedule = s;
    EXPECT_EQ(LoopyBP(g, p).run().stop, StopReason::IterationLimit) << toString(s);
  }
  p.schedule = BPSchedule::Parallel;
  p.damping = 0.5;
  LoopyBP bp(g, p);
  const InferenceResult damped = bp.run();
  ASSERT_EQ(damped.stop, StopReason::Converged);
  // A fixed point of the damped map is one of the undamped map: one undamped pass from
  // it changes the messages by about the tolerance only.
  p.damping = 0.0;
  p.maxIterations = 1;
  p.tolerance = 0.0;
  bp.setParams(p);
  EXPECT_LE(bp.run().maxDiff, 1e-8);
}

TEST(LoopyBP, HardZerosNeverGiveNaNAndZeroDetectionIsSound) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.35;
  o.minCard = 2;
  o.maxCard = 3;
  int thrown = 0, ran = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    testing::RandomModels rm(600 + seed, o);
    const FactorGraph g = seed % 2 ? rm.grid(3, 3) : rm.dense(7, 9, 3);
    for (bool log : {false, true}) {
      LoopyBPParams p;
      p.logDomain = log;
      p.maxIterations = 200;
      p.schedule = seed % 4 < 2 ? BPSchedule::Sequential : BPSchedule::Residual;
      try {
        const InferenceResult r = LoopyBP(g, p).run();
        ++ran;
        for (const auto& m : r.marginals) {
          double sum = 0.0;
          for (double x : m) {
            EXPECT_TRUE(std::isfinite(x)) << seed;
            sum += x;
          }
          EXPECT_NEAR(sum, 1.0, 1e-12) << seed;
        }
        EXPECT_TRUE(std::isfinite(*r.logZ)) << seed;
      } catch (const InconsistentEvidence&) {
        // BP only removes states that are in no solution, so Z must really be 0.
        ++thrown;
        EXPECT_THROW(BruteForce().run(g), InconsistentEvidence) << seed;
      }
    }
  }
  EXPECT_GT(ran, 0);
  EXPECT_GT(thrown, 0);  // both outcomes are exercised by these seeds
}

TEST(LoopyBP, InconsistentEvidenceNamesTheEvidence) {
  FactorGraph g;
  g.addVariable(Variable("door", {"open", "closed"}));
  g.addVariable(Variable("light", {"on", "off"}));
  g.addVariable(Variable("room", {"dark", "lit"}));
  g.addFactor(Factor({0, 1}, {2, 2}, {1, 0, 0, 1}));  // door = light (as indices)
  g.addFactor(Factor({1, 2}, {2, 2}, {0, 1, 1, 0}));  // light on <=> room lit
  g.addFactor(Factor({0, 2}, {2, 2}, {1, 1, 1, 1}));  // closes a loop
  Evidence e;
  e.clamp(0, 0);
  e.clamp(2, 0);
  for (BPSchedule s : kSchedules)
    for (bool log : {false, true}) {
      try {
        LoopyBP(g, e, params(s, log)).run();
        ADD_FAILURE() << "expected InconsistentEvidence, " << describe(s, log);
      } catch (const InconsistentEvidence& ex) {
        const std::string what = ex.what();
        EXPECT_NE(what.find("door=open"), std::string::npos) << what;
        EXPECT_NE(what.find("room=dark"), std::string::npos) << what;
      }
    }
  // A clamp against a zero unary is caught before any message is sent.
  FactorGraph h;
  h.addVariable(Variable("door", {"open", "closed"}));
  h.addFactor(Factor({0}, {2}, {1.0, 0.0}));
  Evidence c;
  c.clamp(0, 1);
  EXPECT_THROW(LoopyBP(h, c).run(), InconsistentEvidence);
}

TEST(LoopyBP, LinearProductsDoNotUnderflow) {
  // A star (a tree) whose 400 leaf messages each put 1e-3 on alternating states of the
  // centre: their product underflows without rescaling. Exact marginal of the centre:
  //   p(c) ∝ prod_l sum_x f(c, x) psi_l(x), computed here in the log domain.
  FactorGraph g;
  const int leaves = 400;
  g.addVariable(Variable("centre", 2));
  double l0 = 0.0, l1 = 0.0;
  for (int i = 0; i < leaves; ++i) {
    const VarId v = g.addVariable(Variable("leaf" + std::to_string(i), 2));
    const double lo = 1e-3;
    // f(c, x) = 1 when c = x, lo otherwise; the leaf is sure of its state i % 2.
    g.addFactor(Factor({0, v}, {2, 2}, {1.0, lo, lo, 1.0}));
    g.addFactor(Factor({v}, {2}, i % 2 ? std::vector<double>{1e-9, 1.0} : std::vector<double>{1.0, 1e-9}));
    const double s0 = i % 2 ? lo + 1e-9 : 1.0 + 1e-9 * lo, s1 = i % 2 ? 1.0 + 1e-9 * lo : lo + 1e-9;
    l0 += std::log(s0);
    l1 += std::log(s1);
  }
  g.addFactor(Factor({0}, {2}, {1.0, 3.0}));
  l1 += std::log(3.0);
  const double p1 = 1.0 / (1.0 + std::exp(l0 - l1));
  for (bool log : {false, true}) {
    const InferenceResult r = LoopyBP(g, params(BPSchedule::Sequential, log)).run();
    EXPECT_NEAR(r.marginals[0][1], p1, 1e-12) << (log ? "log" : "linear");
  }
}

TEST(LoopyBP, LimitsSetTheStopReason) {
  testing::RandomModels rm(700);
  const FactorGraph g = rm.grid(5, 5);
  for (BPSchedule s : kSchedules) {
    LoopyBPParams p;
    p.schedule = s;
    p.tolerance = 0.0;
    p.maxIterations = 3;
    const InferenceResult r = LoopyBP(g, p).run();
    EXPECT_EQ(r.stop, StopReason::IterationLimit) << toString(s);
    EXPECT_EQ(r.iterations, 3u) << toString(s);
    EXPECT_GT(r.maxDiff, 0.0);
    p.maxIterations = 10000;
    p.maxSeconds = 0.0;
    const InferenceResult t = LoopyBP(g, p).run();
    EXPECT_EQ(t.stop, StopReason::TimeLimit) << toString(s);
    EXPECT_FALSE(t.converged());
    for (const auto& m : t.marginals)
      for (double x : m) EXPECT_TRUE(std::isfinite(x));
  }
}

TEST(LoopyBP, ProgressIsReportedAfterEveryPass) {
  testing::RandomModels rm(701);
  const FactorGraph g = rm.grid(4, 4);
  for (BPSchedule s : kSchedules) {
    LoopyBPParams p;
    p.schedule = s;
    p.tolerance = 1e-10;
    std::vector<BPProgress> seen;
    p.progress = [&seen](const BPProgress& x) { seen.push_back(x); };
    const InferenceResult r = LoopyBP(g, p).run();
    ASSERT_TRUE(r.converged()) << toString(s);
    ASSERT_FALSE(seen.empty()) << toString(s);
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_EQ(seen[i].passes, i + 1) << toString(s);
      EXPECT_GE(seen[i].seconds, i ? seen[i - 1].seconds : 0.0);
    }
    if (s == BPSchedule::Residual) {
      // Whole passes only: the last, partial one is not reported.
      EXPECT_GE(seen.size() + 1, r.iterations);
      EXPECT_LE(seen.size(), r.iterations);
    } else {
      EXPECT_EQ(seen.size(), r.iterations) << toString(s);
      EXPECT_EQ(seen.back().maxDiff, r.maxDiff);
      EXPECT_LE(seen.back().maxDiff, p.tolerance);
    }
  }
}

TEST(LoopyBP, WarmStartReachesTheColdFixedPoint) {
  testing::RandomModelOptions o;
  o.logScale = 0.5;
  testing::RandomModels rm(800, o);
  FactorGraph g = rm.grid(6, 6);
  for (BPSchedule s : kSchedules) {
    LoopyBPParams p;
    p.schedule = s;
    p.tolerance = 1e-12;
    LoopyBP bp(g, p);
    const InferenceResult first = bp.run();
    ASSERT_EQ(first.stop, StopReason::Converged);
    // Re-running a converged object does at most one pass.
    EXPECT_LE(bp.run().iterations, 1u);

    // Replace a pairwise factor and a unary, then add evidence.
    FactorGraph h = g;
    const Factor& pw = g.factor(3);
    Factor pw2 = pw;
    for (double& x : pw2.values()) x = 1.0 / (x + 0.5);
    const std::size_t un = g.numFactors() - 2;
    Factor un2 = g.factor(un);
    un2.values()[0] *= 4.0;
    Evidence e;
    e.clamp(10, 1);
    std::vector<double> w(g.variable(20).card(), 0.2);
    w[1] = 1.0;
    e.likelihood(20, w);
    h.setFactor(3, pw2);
    h.setFactor(un, un2);
    bp.setFactor(3, pw2);
    bp.setFactor(un, un2);
    bp.setEvidence(e);
    const InferenceResult warm = bp.run();
    const InferenceResult cold = LoopyBP(h, e, p).run();
    ASSERT_EQ(warm.stop, StopReason::Converged) << toString(s);
    EXPECT_LE(maxMarginalDiff(warm.marginals, cold.marginals), 1e-10) << toString(s);
    EXPECT_NEAR(*warm.logZ, *cold.logZ, 1e-9) << toString(s);
    // Switching domain keeps the messages and the fixed point.
    p.logDomain = true;
    bp.setParams(p);
    const InferenceResult logRun = bp.run();
    EXPECT_LE(logRun.iterations, 2u);
    EXPECT_LE(maxMarginalDiff(logRun.marginals, cold.marginals), 1e-10);
    bp.reset();
    EXPECT_LE(maxMarginalDiff(bp.run().marginals, cold.marginals), 1e-10);
  }
}

TEST(LoopyBP, WarmStartForgetsZerosOfTheOldModel) {
  // With x0 = x1 forced to 0 by a zero, messages carry zeros; after lifting the
  // constraint the warm run must agree with a cold run (zeros are not kept).
  testing::RandomModels rm(900);
  FactorGraph g = rm.grid(3, 3);
  Factor f = g.factor(0);
  for (std::size_t i = 1; i < f.size(); ++i) f[i] = 0.0;
  f[0] = 1.0;
  FactorGraph z = g;
  z.setFactor(0, f);
  LoopyBPParams p;
  p.tolerance = 1e-12;
  LoopyBP bp(z, p);
  bp.run();
  bp.setFactor(0, g.factor(0));
  const InferenceResult warm = bp.run();
  const InferenceResult cold = LoopyBP(g, p).run();
  EXPECT_LE(maxMarginalDiff(warm.marginals, cold.marginals), 1e-10);
}

TEST(LoopyBP, RejectsBadParametersAndPrints) {
  testing::RandomModels rm(1000);
  const FactorGraph g = rm.chain(3);
  LoopyBPParams p;
  p.damping = 1.0;
  EXPECT_THROW(LoopyBP(g, p), InvalidArgument);
  p.damping = 0.0;
  p.tolerance = -1.0;
  EXPECT_THROW(LoopyBP(g, p), InvalidArgument);
  LoopyBP bp(g);
  EXPECT_THROW(bp.setFactor(0, Factor({0}, {g.variable(0).card()}, std::vector<double>(g.variable(0).card(), 1.0))),
               InvalidArgument);
  std::ostringstream os;
  bp.print(os);
  EXPECT_NE(os.str().find("sequential"), std::string::npos);
  EXPECT_EQ(parseBPSchedule("residual"), BPSchedule::Residual);
  EXPECT_FALSE(parseBPSchedule("flooding").has_value());
  // message() of a fresh object is uniform; after a run it is normalised.
  const auto m = bp.message(0, 1);
  EXPECT_NEAR(m[0], 1.0 / static_cast<double>(m.size()), 1e-15);
  bp.run();
  double sum = 0.0;
  for (double x : bp.message(0, 1)) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_THROW(bp.message(0, 2), InvalidArgument);
}

}  // namespace
}  // namespace loci
