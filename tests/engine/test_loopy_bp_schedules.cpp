// Loopy BP's schedules beyond their fixed points: damped runs against exact inference,
// the same damped iterates in both domains, the oscillation fallback and its report,
// the update counts, threads (the same answer at any thread count; concurrent reads of
// a solved model) and the ThreadPool under them.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/approx/loopy_bp.h"
#include "engine/base/error.h"
#include "engine/base/thread_pool.h"
#include "engine/exact/brute_force.h"
#include "tests/engine/bp_fixtures.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

using namespace bp_test;

// Damping changes the path, not the fixed point: on trees every damped schedule still
// reaches the exact marginals and log Z.
TEST(LoopyBPDamping, DampedSchedulesAreExactOnTrees) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    testing::RandomModels rm(900 + seed);
    const FactorGraph g = rm.tree(12);
    const InferenceResult ex = BruteForce().run(g);
    for (BPSchedule s : kSchedules)
      for (bool log : {false, true}) {
        LoopyBPParams p = params(s, log);
        p.damping = 0.5;
        p.tolerance = 1e-13;
        p.maxIterations = 5000;
        expectExact(g, LoopyBP(g, p).run(), ex, 1e-9, describe(s, log) + " seed " + std::to_string(seed));
      }
  }
}

// The damped update is the same mixture (1 - d) m_new + d m_old in both domains, so a
// fixed number of passes gives the same messages (up to rounding) in either.
TEST(LoopyBPDamping, LinearAndLogDomainFollowTheSameDampedIterates) {
  testing::RandomModels rm(910);
  const FactorGraph g = rm.grid(6, 6);
  for (BPSchedule s : {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random}) {
    LoopyBPParams p;
    p.schedule = s;
    p.damping = 0.4;
    p.tolerance = 0.0;
    p.maxIterations = 15;
    const InferenceResult lin = LoopyBP(g, p).run();
    p.logDomain = true;
    const InferenceResult log = LoopyBP(g, p).run();
    ASSERT_EQ(lin.iterations, 15u) << toString(s);
    ASSERT_EQ(log.iterations, 15u) << toString(s);
    EXPECT_LE(maxMarginalDiff(lin.marginals, log.marginals), 1e-10) << toString(s);
    EXPECT_NEAR(lin.maxDiff, log.maxDiff, 1e-10) << toString(s);
  }
}

TEST(LoopyBPSchedules, UpdatesAreCountedAndBoundedByTheLimit) {
  testing::RandomModels rm(920);
  const FactorGraph g = rm.grid(5, 7);
  for (BPSchedule s : kSchedules)
    for (std::size_t limit : {std::size_t{3}, std::size_t{1000}}) {
      LoopyBPParams p;
      p.schedule = s;
      p.tolerance = 1e-12;
      p.maxIterations = limit;
      LoopyBP bp(g, p);
      const std::size_t ne = bp.layout().numEdges();
      const InferenceResult r = bp.run();
      EXPECT_LE(r.iterations, limit) << toString(s);
      EXPECT_LE(r.updates, limit * ne) << toString(s);
      EXPECT_GT(r.updates, 0u) << toString(s);
      if (s == BPSchedule::Residual) {
        EXPECT_EQ(r.iterations, (r.updates + ne - 1) / ne);
      } else {
        EXPECT_EQ(r.updates, r.iterations * ne) << toString(s);
      }
      if (limit == 1000) {
        EXPECT_EQ(r.stop, StopReason::Converged) << toString(s);
      }
    }
}

// One undamped pass from the result's messages changes them by at most `tol`: the
// messages are a fixed point of BP itself.
void expectUndampedFixedPoint(LoopyBP& bp, double tol, const std::string& what) {
  LoopyBPParams p = bp.params();
  p.damping = 0.0;
  p.fallback = BPFallback::None;
  p.schedule = BPSchedule::Parallel;
  p.maxIterations = 1;
  p.tolerance = 0.0;
  bp.setParams(p);
  EXPECT_LE(bp.run().maxDiff, tol) << what;
}

TEST(LoopyBPFallback, DampingFallbackConvergesWhereSequentialOscillates) {
  const FactorGraph g = spinGlass(2);
  for (BPSchedule s : {BPSchedule::Sequential, BPSchedule::Parallel}) {
    LoopyBPParams p;
    p.schedule = s;
    p.maxIterations = 4000;
    p.fallback = BPFallback::Damping;
    LoopyBP bp(g, p);
    const InferenceResult r = bp.run();
    ASSERT_EQ(r.stop, StopReason::Converged) << toString(s);
    ASSERT_GE(r.stages.size(), 2u) << toString(s);
    EXPECT_EQ(r.stages.front().what, toString(s));
    EXPECT_EQ(r.stages.front().stop, StopReason::Oscillation);
    EXPECT_EQ(r.stages.back().stop, StopReason::Converged);
    EXPECT_EQ(r.stages[1].what, toString(s) + ", damping 0.5");
    std::size_t passes = 0;
    for (const RunStage& st : r.stages) passes += st.iterations;
    EXPECT_EQ(passes, r.iterations);
    // The user's parameters are back after the run.
    EXPECT_EQ(bp.params().damping, 0.0);
    EXPECT_EQ(bp.params().schedule, s);
    EXPECT_EQ(bp.params().maxIterations, 4000u);
    expectUndampedFixedPoint(bp, 1e-8, toString(s));
  }
}

TEST(LoopyBPFallback, ResidualFallbackIsReported) {
  const FactorGraph g = spinGlass(2);
  LoopyBPParams p;
  p.maxIterations = 3000;
  p.fallback = BPFallback::Residual;
  LoopyBP bp(g, p);
  const InferenceResult r = bp.run();
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[0].what, "sequential");
  EXPECT_EQ(r.stages[0].stop, StopReason::Oscillation);
  EXPECT_EQ(r.stages[1].what, "residual");
  EXPECT_EQ(r.stop, r.stages[1].stop);
  EXPECT_NE(r.stop, StopReason::Oscillation);
  EXPECT_LE(r.iterations, 3000u);
  EXPECT_EQ(r.iterations, r.stages[0].iterations + r.stages[1].iterations);
  EXPECT_EQ(bp.params().schedule, BPSchedule::Sequential);
}

TEST(LoopyBPFallback, NoStagesWhenTheRunNeverChangesCourse) {
  testing::RandomModelOptions o;
  o.logScale = 0.3;
  testing::RandomModels rm(930, o);
  const FactorGraph g = rm.grid(6, 6);
  for (BPFallback f : {BPFallback::None, BPFallback::Damping, BPFallback::Residual}) {
    LoopyBPParams p;
    p.fallback = f;
    const InferenceResult r = LoopyBP(g, p).run();
    EXPECT_EQ(r.stop, StopReason::Converged) << toString(f);
    EXPECT_TRUE(r.stages.empty()) << toString(f);
  }
  EXPECT_EQ(parseBPFallback("damping"), BPFallback::Damping);
  EXPECT_FALSE(parseBPFallback("sometimes").has_value());
  LoopyBPParams bad;
  bad.fallbackDamping = 1.0;
  EXPECT_THROW(LoopyBP(g, bad), InvalidArgument);
  bad = {};
  bad.oscillationWindow = 0;
  EXPECT_THROW(LoopyBP(g, bad), InvalidArgument);
}

// A 40x40 grid has enough variables for the Parallel schedule to split among 4
// threads. Every message is computed from the same inputs however they are split, so
// the results agree to the last bit; 1e-12 is the promise.
TEST(LoopyBPThreads, ParallelScheduleGivesTheSameAnswerAtAnyThreadCount) {
  for (std::size_t maxCard : {std::size_t{2}, std::size_t{3}}) {  // the binary fast path, and the generic one
    testing::RandomModelOptions o;
    o.maxCard = maxCard;
    o.logScale = 0.5;
    testing::RandomModels rm(940 + maxCard, o);
    const FactorGraph g = rm.grid(40, 40);
    for (bool log : {false, true})
      for (double damping : {0.0, 0.3}) {
        LoopyBPParams p;
        p.schedule = BPSchedule::Parallel;
        p.logDomain = log;
        p.damping = damping;
        p.tolerance = 1e-11;
        const std::string what = describe(p.schedule, log) + " damping " + std::to_string(damping) + " card " +
                                 std::to_string(maxCard);
        const InferenceResult one = LoopyBP(g, p).run();
        ASSERT_EQ(one.stop, StopReason::Converged) << what;
        for (std::size_t t : {std::size_t{2}, std::size_t{4}}) {
          p.threads = t;
          const InferenceResult r = LoopyBP(g, p).run();
          EXPECT_EQ(r.iterations, one.iterations) << what << " threads " << t;
          EXPECT_LE(maxMarginalDiff(r.marginals, one.marginals), 1e-12) << what << " threads " << t;
          EXPECT_NEAR(*r.logZ, *one.logZ, 1e-12 * std::abs(*one.logZ)) << what << " threads " << t;
          EXPECT_NEAR(r.maxDiff, one.maxDiff, 1e-15) << what << " threads " << t;
        }
      }
  }
}

// The const reads of a solved LoopyBP (message(), graph(), layout()) and of its
// InferenceResult may run from several threads at once.
TEST(LoopyBPThreads, ConcurrentReadsOfASolvedModel) {
  testing::RandomModels rm(950);
  const FactorGraph g = rm.grid(8, 8);
  LoopyBP bp(g);
  const InferenceResult r = bp.run();
  ASSERT_EQ(r.stop, StopReason::Converged);
  std::vector<std::vector<double>> expected;
  for (std::size_t a = 0; a < g.numFactors(); ++a)
    if (g.factor(a).arity() == 2) expected.push_back(bp.message(a, g.factor(a).vars()[1]));
  std::atomic<int> mismatches{0};
  std::vector<std::thread> readers;
  for (int t = 0; t < 4; ++t)
    readers.emplace_back([&] {
      for (int round = 0; round < 20; ++round) {
        std::size_t k = 0;
        for (std::size_t a = 0; a < bp.graph().numFactors(); ++a)
          if (bp.graph().factor(a).arity() == 2 && bp.message(a, bp.graph().factor(a).vars()[1]) != expected[k++])
            ++mismatches;
        double total = 0.0;
        for (const auto& m : r.marginals)
          for (double x : m) total += x;
        if (std::abs(total - static_cast<double>(g.numVariables())) > 1e-9) ++mismatches;
      }
    });
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(ThreadPool, RunsEveryTaskOnceAndRethrowsTheLowestFailure) {
  for (std::size_t threads : {std::size_t{1}, std::size_t{2}, std::size_t{4}}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int round = 0; round < 3; ++round) {  // a pool is reused run after run
      std::vector<std::atomic<int>> count(100);
      std::atomic<bool> badWorker{false};
      pool.run(count.size(), [&](std::size_t task, std::size_t worker) {
        ++count[task];
        if (worker >= threads) badWorker = true;
      });
      for (const auto& c : count) EXPECT_EQ(c.load(), 1);
      EXPECT_FALSE(badWorker.load());
    }
    std::atomic<int> ran{0};
    try {
      pool.run(10, [&](std::size_t task, std::size_t) {
        ++ran;
        if (task == 7 || task == 3) throw std::runtime_error("task " + std::to_string(task));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "task 3");
    }
    EXPECT_EQ(ran.load(), 10);  // the other tasks still ran
  }
  EXPECT_GE(ThreadPool::resolve(0), 1u);
  EXPECT_EQ(ThreadPool::resolve(3), 3u);
}

}  // namespace
}  // namespace loci
