// Shared helpers of the loopy BP tests: the schedules, parameter sets and a random
// factor tree with factors of arity 1..3.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/approx/loopy_bp.h"
#include "engine/exact/brute_force.h"
#include "tests/support/random_models.h"

namespace loci::bp_test {

inline constexpr BPSchedule kSchedules[] = {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random,
                                     BPSchedule::Residual};

inline LoopyBPParams params(BPSchedule s, bool log = false, BPSemiring sr = BPSemiring::SumProduct) {
  LoopyBPParams p;
  p.schedule = s;
  p.logDomain = log;
  p.semiring = sr;
  p.tolerance = 1e-14;  // trees converge exactly; a tight tolerance makes that visible
  p.maxIterations = 500;
  return p;
}

inline std::string describe(BPSchedule s, bool log) { return toString(s) + (log ? " log" : " linear"); }

// A factor tree with factors of arity 1..3: each factor joins one earlier variable
// with up to two new ones, so the factor graph has no cycle.
inline FactorGraph hyperTree(testing::RandomModels& rm, std::size_t factors, double zeroProbability) {
  FactorGraph g;
  auto addVar = [&]() {
    const auto id = static_cast<VarId>(g.numVariables());
    return g.addVariable(Variable("h" + std::to_string(id), rm.uniform(2, 3)));
  };
  addVar();
  std::normal_distribution<double> normal(0.0, 1.0);
  std::bernoulli_distribution zero(zeroProbability);
  for (std::size_t k = 0; k < factors; ++k) {
    std::vector<VarId> vars{static_cast<VarId>(rm.uniform(0, g.numVariables() - 1))};
    const std::size_t fresh = rm.uniform(1, 2);
    for (std::size_t i = 0; i < fresh; ++i) vars.push_back(addVar());
    std::vector<std::size_t> cards;
    std::size_t n = 1;
    for (VarId v : vars) n *= cards.emplace_back(g.variable(v).card());
    std::vector<double> values(n);
    for (double& x : values) x = zero(rm.rng()) ? 0.0 : std::exp(normal(rm.rng()));
    values[0] = 1.0;
    g.addFactor(Factor(vars, cards, values));
  }
  for (VarId v = 0; v < g.numVariables(); ++v)
    g.addFactor(Factor({v}, {g.variable(v).card()}, std::vector<double>(g.variable(v).card(), 0.5 + v % 3)));
  return g;
}

inline void expectExact(const FactorGraph& g, const InferenceResult& bp, const InferenceResult& ex, double tol,
                 const std::string& what) {
  ASSERT_EQ(bp.stop, StopReason::Converged) << what;
  EXPECT_LE(maxMarginalDiff(bp.marginals, ex.marginals), tol) << what;
  ASSERT_TRUE(bp.logZ.has_value()) << what;
  EXPECT_NEAR(*bp.logZ, *ex.logZ, tol * std::max(1.0, std::abs(*ex.logZ))) << what;
  ASSERT_EQ(bp.factorMarginals.size(), g.numFactors()) << what;
  for (std::size_t a = 0; a < g.numFactors(); ++a)
    EXPECT_TRUE(bp.factorMarginals[a].equals(ex.factorMarginals[a], tol)) << what << " factor " << a;
}
}  // namespace loci::bp_test
