// Robustness of inference on seeded random models with hard zeros, for every method:
// the junction tree, loopy BP (sum- and max-product, every schedule, both domains),
// brute force, local-search MAP and the Gibbs sampler. Brute force is the reference
// (the models are small). What must hold on every model:
//  - no NaN or infinity in any marginal, log Z or MAP score;
//  - evidence of probability zero (Z = 0) is an InconsistentEvidence from every exact
//    method and from BP on a tree; loopy BP may miss it; local search reports it as an
//    infeasible MAP, and the Gibbs sampler refuses to start;
//  - where Z > 0: the junction tree agrees with brute force (marginals, log Z, MAP
//    score), BP on a tree as well (its zeros true zeros), every MAP reported
//    feasible has a finite score no better than the optimum, and Gibbs samples have
//    positive probability;
//  - loopy BP's zeros (sum- and max-product, every schedule and domain): a zero not
//    listed in InferenceResult::underflow is a hard zero, and those are exactly the
//    states arc consistency removes (so they are true zeros); a listed one is a zero
//    marginal at a state arc consistency keeps (a positive belief that underflowed).
//    Every zero at a state of positive probability must be listed; on a few dense
//    loopy models (seeds 5095, 7019, 9663 of the first 10,000) BP's belief there
//    shrinks every pass until it underflows, and those models are counted and printed.
// The number of models is LOCI_ROBUSTNESS_MODELS (default 10,000, the count:
// about 5 s of CPU in a Release build); a longer run is
// `LOCI_ROBUSTNESS_MODELS=100000 ctest -R InferenceRobustness`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "engine/approx/gibbs_sampler.h"
#include "engine/approx/local_search_map.h"
#include "engine/approx/loopy_bp.h"
#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "engine/exact/junction_tree.h"
#include "engine/graph/arc_consistency.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

std::size_t modelCount() {
  const char* n = std::getenv("LOCI_ROBUSTNESS_MODELS");
  return n != nullptr ? std::strtoull(n, nullptr, 10) : 10000;
}

struct Case {
  FactorGraph graph;
  Evidence evidence;
  bool tree = false;  // chains and trees: BP is exact
  std::string name;
};

// Model `seed`: a chain, tree, grid or dense graph of a few variables with about a
// third of the pairwise entries zero, and up to two clamps (often contradicting the
// zeros) or a likelihood with a zero.
Case randomCase(std::uint64_t seed) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.3 + 0.1 * static_cast<double>(seed % 4);
  testing::RandomModels rm(seed, o);
  Case c;
  const std::size_t shape = seed % 4;
  if (shape == 0) c.graph = rm.chain(rm.uniform(2, 7));
  if (shape == 1) c.graph = rm.tree(rm.uniform(3, 7));
  if (shape == 2) c.graph = rm.grid(2, rm.uniform(2, 3));
  if (shape == 3) c.graph = rm.dense(rm.uniform(3, 6), rm.uniform(3, 7), 3);
  c.tree = shape <= 1;
  const std::size_t n = c.graph.numVariables();
  for (std::size_t k = rm.uniform(0, 2); k > 0; --k) {
    const auto v = static_cast<VarId>(rm.uniform(0, n - 1));
    c.evidence.clamp(v, rm.uniform(0, c.graph.variable(v).card() - 1));
  }
  if (rm.uniform(0, 3) == 0) {
    const auto v = static_cast<VarId>(rm.uniform(0, n - 1));
    std::vector<double> w(c.graph.variable(v).card(), 1.0);
    w[rm.uniform(0, w.size() - 1)] = 0.0;
    c.evidence.likelihood(v, w);
  }
  c.name = "seed " + std::to_string(seed) + " (" + std::to_string(n) + " variables, evidence " +
           c.evidence.describe(c.graph) + ")";
  return c;
}

void expectFinite(const InferenceResult& r, const std::string& what) {
  for (const auto& m : r.marginals) {
    double sum = 0.0;
    for (double p : m) {
      ASSERT_TRUE(std::isfinite(p) && p >= 0.0) << what;
      sum += p;
    }
    ASSERT_NEAR(sum, 1.0, 1e-9) << what;
  }
  if (r.logZ) {
    ASSERT_TRUE(std::isfinite(*r.logZ)) << what;
  }
  if (r.map && r.map->feasible) {
    ASSERT_TRUE(std::isfinite(r.map->logScore)) << what;
  }
}

// Runs `method`; returns false when it reported Z = 0 with InconsistentEvidence (any
// other exception fails the test).
template <class Run>
bool runsOrRefuses(Run method, InferenceResult& out) {
  try {
    out = method();
    return true;
  } catch (const InconsistentEvidence&) {
    return false;
  }
}

struct Tally {
  std::size_t models = 0, inconsistent = 0, loopyMissed = 0, gibbsNoStart = 0, underflowZeros = 0;
  std::vector<std::string> underflowModels;
};

// BP's zeros against arc consistency's domains (see the top): hard zeros exactly the
// removed states, every other zero flagged as underflow, no unflagged false zero.
void checkZeros(const InferenceResult& r, const InferenceResult& exact, const ArcConsistency::Domains& domains,
                const std::string& what, const Case& c, Tally& tally) {
  for (VarId v = 0; v < r.marginals.size(); ++v)
    for (std::size_t x = 0; x < r.marginals[v].size(); ++x) {
      const bool zero = r.marginals[v][x] == 0.0;
      const bool listed = std::find(r.underflow.begin(), r.underflow.end(), std::pair{v, x}) != r.underflow.end();
      ASSERT_EQ(listed, zero && domains[v][x]) << what << ": variable " << v << " state " << x;
      if (!domains[v][x]) {
        ASSERT_TRUE(zero) << what << ": arc consistency removes variable " << v << " state " << x << ", BP does not";
      }
      if (zero && !listed) {
        ASSERT_EQ(exact.marginals[v][x], 0.0) << what << ": a hard zero of positive probability";
      }
      if (zero && exact.marginals[v][x] > 0.0) {
        ASSERT_TRUE(listed) << what << ": a false zero at variable " << v << " not flagged";
        EXPECT_FALSE(c.tree) << what << ": BP underflowed on a tree";
        ++tally.underflowZeros;
        if (tally.underflowModels.empty() || tally.underflowModels.back() != c.name) tally.underflowModels.push_back(c.name);
      }
    }
}

void checkLoopyBP(const Case& c, const InferenceResult* exact, const ArcConsistency::Domains* domains, Tally& tally) {
  for (BPSemiring sr : {BPSemiring::SumProduct, BPSemiring::MaxProduct})
    for (BPSchedule s : {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random, BPSchedule::Residual})
      for (bool log : {false, true}) {
        LoopyBPParams p;
        p.semiring = sr;
        p.schedule = s;
        p.logDomain = log;
        p.tolerance = 1e-12;
        p.maxIterations = 300;
        const std::string what = c.name + ": BP " + (sr == BPSemiring::MaxProduct ? "max " : "sum ") + toString(s) +
                                 (log ? " log" : " linear");
        InferenceResult r;
        const bool ran = runsOrRefuses([&] { return LoopyBP(c.graph, c.evidence, p).run(); }, r);
        if (!exact) {
          EXPECT_TRUE(!ran || !c.tree) << what << ": Z = 0 on a tree, not reported";
          if (ran) {
            expectFinite(r, what);
            tally.loopyMissed += sr == BPSemiring::SumProduct;
          }
          continue;
        }
        ASSERT_TRUE(ran) << what << ": InconsistentEvidence although Z > 0";
        expectFinite(r, what);
        checkZeros(r, *exact, *domains, what, c, tally);
        if (::testing::Test::HasFatalFailure()) return;
        if (sr == BPSemiring::SumProduct && c.tree && r.converged()) {
          EXPECT_LE(maxMarginalDiff(r.marginals, exact->marginals), 1e-6) << what;
          EXPECT_NEAR(*r.logZ, *exact->logZ, 1e-6) << what;
        }
        if (r.map && r.map->feasible) {
          EXPECT_LE(r.map->logScore, exact->map->logScore + 1e-9) << what;
        }
        if (sr == BPSemiring::MaxProduct && c.tree && r.converged() && r.map) {
          EXPECT_TRUE(r.map->feasible) << what;
          EXPECT_NEAR(r.map->logScore, exact->map->logScore, 1e-6) << what;
        }
      }
}

// Local search and Gibbs sampling take the conditioned graph (they have no evidence).
void checkSearchAndSampling(const Case& c, const InferenceResult* exact, Tally& tally) {
  const FactorGraph g = condition(c.graph, c.evidence);
  LocalSearchMapParams lp;
  lp.restarts = 4;
  lp.maxFlipsPerRestart = 500;
  const MapResult m = LocalSearchMap(lp).run(g);
  if (!exact) {
    EXPECT_FALSE(m.feasible) << c.name << ": local search reports a MAP although Z = 0";
  }
  if (m.feasible) {
    ASSERT_TRUE(std::isfinite(m.logScore)) << c.name;
    if (exact) {
      EXPECT_LE(m.logScore, exact->map->logScore + 1e-9) << c.name;
    }
  }
  GibbsSamplerParams gp;
  gp.burnIn = 5;
  gp.thinning = 1;
  GibbsSampler sampler(g, gp);
  try {
    sampler.start(m.assignment);  // the local search's answer: InconsistentEvidence when infeasible
    for (int k = 0; k < 5; ++k) {
      const std::vector<std::size_t>& x = sampler.sample();
      ASSERT_TRUE(std::isfinite(g.logScore(x))) << c.name << ": a Gibbs sample of probability zero";
    }
    EXPECT_TRUE(exact) << c.name << ": Gibbs sampled although Z = 0";
  } catch (const InconsistentEvidence&) {
    tally.gibbsNoStart += exact != nullptr;  // the search found no feasible start although Z > 0
  }
}

void checkModel(const Case& c, Tally& tally) {
  InferenceResult brute, jt;
  const bool consistent = runsOrRefuses([&] { return BruteForce().run(c.graph, c.evidence); }, brute);
  JunctionTreeParams jp;
  jp.map = true;
  const bool jtRan = runsOrRefuses([&] { return JunctionTree(jp).run(c.graph, c.evidence); }, jt);
  ++tally.models;
  ASSERT_EQ(jtRan, consistent) << c.name << ": the junction tree and brute force disagree on Z = 0";
  if (consistent) {
    expectFinite(brute, c.name + ": brute force");
    expectFinite(jt, c.name + ": junction tree");
    EXPECT_LE(maxMarginalDiff(jt.marginals, brute.marginals), 1e-9) << c.name;
    EXPECT_NEAR(*jt.logZ, *brute.logZ, 1e-9) << c.name;
    ASSERT_TRUE(jt.map && brute.map && jt.map->feasible && brute.map->feasible) << c.name;
    EXPECT_NEAR(jt.map->logScore, brute.map->logScore, 1e-9) << c.name;
  } else {
    ++tally.inconsistent;
  }
  std::optional<ArcConsistency::Domains> domains;
  if (consistent) {
    domains = ArcConsistency::run(condition(c.graph, c.evidence));
    ASSERT_TRUE(domains) << c.name << ": arc consistency proves Z = 0 although Z > 0";
  }
  checkLoopyBP(c, consistent ? &brute : nullptr, domains ? &*domains : nullptr, tally);
  checkSearchAndSampling(c, consistent ? &brute : nullptr, tally);
}

TEST(InferenceRobustness, RandomModelsWithHardZerosEveryMethod) {
  Tally tally;
  const std::size_t n = modelCount();
  for (std::uint64_t seed = 1; seed <= n && !HasFatalFailure(); ++seed) checkModel(randomCase(seed), tally);
  // The sample must exercise both sides: many models with Z = 0, many without.
  EXPECT_GE(tally.inconsistent, n / 10);
  EXPECT_LE(tally.inconsistent, n - n / 10);
  RecordProperty("models", std::to_string(tally.models));
  std::cout << tally.models << " models, " << tally.inconsistent << " with Z = 0 (loopy sum-product BP missed "
            << tally.loopyMissed << " of the runs on them); Gibbs found no start on " << tally.gibbsNoStart
            << " models with Z > 0; loopy BP's beliefs underflowed to 0 at " << tally.underflowZeros
            << " states of positive probability (all flagged), on:\n";
  for (const std::string& m : tally.underflowModels) std::cout << "  " << m << "\n";
}

}  // namespace
}  // namespace loci
