// Shared helpers of the loopy BP tests: the schedules, parameter sets, a random factor
// tree with factors of arity 1..3 and a frustrated Ising spin glass.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

// A 5x5 Ising spin glass, f(s, t) = exp(J s t) with J ~ N(0, 1) and fields exp(h s),
// h ~ N(0, 0.3^2); s in {-1, +1}. Seed 2 is a frustrated instance on which undamped BP
// keeps cycling (found by trying seeds 1..6).
inline FactorGraph spinGlass(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 5;
  FactorGraph g;
  for (int i = 0; i < n * n; ++i) g.addVariable(Variable("s" + std::to_string(i), 2));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const auto v = static_cast<VarId>(r * n + c);
      auto pair = [&](VarId a, VarId b) {
        const double j = normal(rng);
        g.addFactor(Factor({a, b}, {2, 2}, {std::exp(j), std::exp(-j), std::exp(-j), std::exp(j)}));
      };
      if (c + 1 < n) pair(v, v + 1);
      if (r + 1 < n) pair(v, static_cast<VarId>(v + n));
      const double h = 0.3 * normal(rng);
      g.addFactor(Factor({v}, {2}, {std::exp(-h), std::exp(h)}));
    }
  return g;
}

}  // namespace loci::bp_test
