#include "engine/graph/arc_consistency.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// Soundness against enumeration: every state with positive marginal stays in its
// domain, so a feasible model never loses a domain; conditioning on the forced
// states leaves the marginals unchanged.
TEST(ArcConsistency, KeepsEveryStateOfASolutionAndForcesOnlyTrueStates) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.6;
  int forcedSome = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(8, 12, 3);
    const auto d = ArcConsistency::run(g);
    InferenceResult bf;
    try {
      bf = BruteForce().run(g);
    } catch (const InconsistentEvidence&) {
      continue;  // Z = 0: arc consistency may or may not notice (it is not complete)
    }
    ASSERT_TRUE(d.has_value()) << "seed " << seed << ": a feasible model lost a domain";
    for (VarId v = 0; v < g.numVariables(); ++v)
      for (std::size_t s = 0; s < g.variable(v).card(); ++s)
        if (bf.marginals[v][s] > 0.0) {
          EXPECT_TRUE((*d)[v][s]) << "seed " << seed;
        }
    const auto e = ArcConsistency::forcedStates(g);
    ASSERT_TRUE(e.has_value());
    if (!e->empty()) ++forcedSome;
    const InferenceResult c = BruteForce().run(condition(g, *e));
    EXPECT_LT(maxMarginalDiff(c.marginals, bf.marginals), 1e-9) << "seed " << seed;
    EXPECT_NEAR(*c.logZ, *bf.logZ, 1e-9);
  }
  EXPECT_GT(forcedSome, 0);
}

// The fixpoint written directly from the definition (every factor, variable and state
// rechecked until nothing changes), independent of the queue and of the bit-pattern
// path for binary scopes: run() gives exactly these domains.
std::optional<ArcConsistency::Domains> naiveFixpoint(const FactorGraph& g) {
  ArcConsistency::Domains d(g.numVariables());
  for (VarId v = 0; v < g.numVariables(); ++v) d[v].assign(g.variable(v).card(), true);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Factor& f : g.factors()) {
      std::vector<std::size_t> x(g.numVariables(), 0);
      for (std::size_t p = 0; p < f.arity(); ++p)
        for (std::size_t s = 0; s < f.cards()[p]; ++s) {
          if (!d[f.vars()[p]][s]) continue;
          bool supported = false;
          for (std::size_t idx = 0; idx < f.size() && !supported; ++idx) {
            std::size_t rest = idx;
            bool ok = f[idx] > 0.0;
            for (std::size_t q = 0; q < f.arity(); ++q) {
              const std::size_t sq = rest % f.cards()[q];
              rest /= f.cards()[q];
              ok = ok && d[f.vars()[q]][sq] && (q != p || sq == s);
            }
            supported = ok;
          }
          if (!supported) {
            d[f.vars()[p]][s] = false;
            changed = true;
          }
        }
    }
    for (const auto& dv : d)
      if (std::find(dv.begin(), dv.end(), true) == dv.end()) return std::nullopt;
  }
  return d;
}

TEST(ArcConsistency, EqualsTheDirectFixpoint) {
  int emptied = 0, pruned = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    testing::RandomModelOptions o;
    o.zeroProbability = 0.3 + 0.1 * static_cast<double>(seed % 4);
    o.maxCard = seed % 2 == 0 ? 2 : 3;  // all-binary scopes take the bit-pattern path
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(10, 14, 4);
    const auto expected = naiveFixpoint(g);
    const auto d = ArcConsistency::run(g);
    ASSERT_EQ(d.has_value(), expected.has_value()) << "seed " << seed;
    if (!d) {
      ++emptied;
      continue;
    }
    EXPECT_EQ(*d, *expected) << "seed " << seed;
    for (const auto& dv : *d) pruned += std::find(dv.begin(), dv.end(), false) != dv.end() ? 1 : 0;
  }
  EXPECT_GT(emptied, 0);
  EXPECT_GT(pruned, 0);
}

TEST(ArcConsistency, PropagatesAlongAChain) {
  // x0 = 1 and "equal" links: every variable is forced to 1.
  FactorGraph g;
  for (int i = 0; i < 6; ++i) g.addVariable(Variable("b" + std::to_string(i), 2));
  g.addFactor(Factor({0}, {2}, {0.0, 1.0}));
  for (VarId i = 0; i + 1 < 6; ++i) g.addFactor(Factor({i, i + 1}, {2, 2}, {1, 0, 0, 1}));
  const auto e = ArcConsistency::forcedStates(g);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->hard().size(), 6u);
  for (const auto& [v, s] : e->hard()) EXPECT_EQ(s, 1u) << v;
  g.addFactor(Factor({5}, {2}, {1.0, 0.0}));  // now contradictory
  EXPECT_FALSE(ArcConsistency::run(g).has_value());
}

}  // namespace
}  // namespace loci
