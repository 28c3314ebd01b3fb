// Structural growth of residual BP (LoopyBP::extend, pairwise setFactor; loopy_bp.h,
// "Structural growth"): after every random edit of a loopy grid (variables and links
// appended, links replaced or taken out by a table of ones) the warm run equals a cold
// run on the same graph, beliefs and log Z, with binary (fast path) and ternary
// variables; and a table of ones is the same as no factor, log Z included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/approx/loopy_bp.h"
#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

std::vector<double> randomTable(std::size_t size, std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> t(size);
  for (double& x : t) x = u(rng);
  return t;
}

// An n x n grid of weakly coupled variables of one cardinality (the links are its
// first factors, the unaries follow).
FactorGraph grid(std::size_t n, std::size_t card, std::uint64_t seed) {
  testing::RandomModelOptions o;
  o.minCard = o.maxCard = card;
  o.logScale = 0.3;
  return testing::RandomModels(seed, o).grid(n, n);
}

void expectSameRun(const InferenceResult& warm, const InferenceResult& cold, const std::string& where) {
  ASSERT_TRUE(warm.converged()) << where;
  ASSERT_TRUE(cold.converged()) << where;
  ASSERT_EQ(warm.marginals.size(), cold.marginals.size()) << where;
  for (std::size_t v = 0; v < cold.marginals.size(); ++v)
    for (std::size_t s = 0; s < cold.marginals[v].size(); ++s)
      ASSERT_NEAR(warm.marginals[v][s], cold.marginals[v][s], 1e-9) << where << " variable " << v;
  ASSERT_NEAR(*warm.logZ, *cold.logZ, 1e-8) << where;
}

TEST(LoopyBPGrowth, EqualsAColdRunAfterEveryStructuralEdit) {
  for (std::size_t card : {2u, 3u}) {
    std::mt19937_64 rng(5 + card);
    LoopyBPParams p;
    p.schedule = BPSchedule::Residual;
    p.tolerance = 1e-12;
    p.factorBeliefs = false;
    LoopyBP bp(grid(6, card, 5 + card), p);
    bp.run();
    std::vector<std::size_t> links;
    for (std::size_t a = 0; a < bp.graph().numFactors(); ++a)
      if (bp.graph().factor(a).arity() == 2) links.push_back(a);
    std::size_t warmUpdates = 0, coldUpdates = 0;
    for (int step = 0; step < 30; ++step) {
      const std::size_t n = bp.graph().numVariables();
      const std::size_t kind = static_cast<std::size_t>(step) % 3;
      if (kind == 0) {
        // A new variable with its unary, linked to one or two existing ones.
        const VarId v = static_cast<VarId>(n);
        std::vector<Factor> fs{Factor({v}, {card}, randomTable(card, rng, 0.2, 1.0))};
        for (int k = 0; k <= step % 2; ++k)
          fs.emplace_back(std::vector<VarId>{static_cast<VarId>(rng() % n), v}, std::vector<std::size_t>{card, card},
                          randomTable(card * card, rng, 0.5, 1.5));
        const std::size_t first = bp.graph().numFactors();
        bp.extend({Variable("new" + std::to_string(step), card)}, fs);
        for (std::size_t a = first + 1; a < bp.graph().numFactors(); ++a) links.push_back(a);
      } else {
        // A link replaced by a new table, or taken out by a table of ones.
        const std::size_t a = links[rng() % links.size()];
        const Factor& f = bp.graph().factor(a);
        bp.setFactor(a, Factor(f.vars(), f.cards(),
                               kind == 1 ? randomTable(card * card, rng, 0.5, 1.5)
                                         : std::vector<double>(card * card, 1.0)));
      }
      const InferenceResult warm = bp.run();
      const InferenceResult cold = LoopyBP(bp.graph(), p).run();
      expectSameRun(warm, cold, "card " + std::to_string(card) + " step " + std::to_string(step));
      warmUpdates += warm.updates;
      coldUpdates += cold.updates;
    }
    EXPECT_LT(warmUpdates, coldUpdates) << "card " << card;
  }
}

TEST(LoopyBPGrowth, ATableOfOnesIsNoFactorAndADeadVariableAddsLogCard) {
  LoopyBPParams p;
  p.schedule = BPSchedule::Residual;
  p.tolerance = 1e-12;
  const std::size_t card = 3;
  const FactorGraph g = grid(4, card, 9);
  // Without the first link (factor 0) and with it set to ones.
  FactorGraph without;
  for (const Variable& v : g.variables()) without.addVariable(v);
  for (std::size_t a = 0; a < g.numFactors(); ++a)
    if (a != 0) without.addFactor(g.factor(a));
  FactorGraph ones = g;
  ones.setFactor(0, Factor(g.factor(0).vars(), g.factor(0).cards(), std::vector<double>(card * card, 1.0)));
  // And a dead variable: a unary of ones and a link of ones to variable 0.
  FactorGraph dead = ones;
  const VarId d = dead.addVariable(Variable("dead", card));
  dead.addFactor(Factor({d}, {card}, std::vector<double>(card, 1.0)));
  dead.addFactor(Factor({0, d}, {card, card}, std::vector<double>(card * card, 1.0)));
  const InferenceResult a = LoopyBP(without, p).run(), b = LoopyBP(ones, p).run(), c = LoopyBP(dead, p).run();
  for (VarId v = 0; v < without.numVariables(); ++v)
    for (std::size_t s = 0; s < card; ++s) {
      EXPECT_NEAR(a.marginals[v][s], b.marginals[v][s], 1e-9);
      EXPECT_NEAR(a.marginals[v][s], c.marginals[v][s], 1e-9);
    }
  EXPECT_NEAR(*a.logZ, *b.logZ, 1e-9);
  EXPECT_NEAR(*a.logZ + std::log(3.0), *c.logZ, 1e-9);
}

TEST(LoopyBPGrowth, ARefusedExtendLeavesTheModelAsItWas) {
  LoopyBPParams p;
  p.schedule = BPSchedule::Residual;
  LoopyBP bp(grid(3, 2, 2), p);
  const InferenceResult before = bp.run();
  EXPECT_THROW(bp.extend({Variable("v0", 2)}, {}), InvalidArgument);                        // name taken
  EXPECT_THROW(bp.extend({}, {Factor({0, 99}, {2, 2}, {1, 1, 1, 1})}), InvalidArgument);     // no variable 99
  EXPECT_THROW(bp.extend({Variable("y", 3)}, {Factor({0, 9}, {2, 2}, {1, 1, 1, 1})}), InvalidArgument);  // card
  EXPECT_EQ(bp.graph().numVariables(), 9u);
  const InferenceResult after = bp.run();
  expectSameRun(after, before, "after refused extends");
}

// The underflow check's arc-consistent domains are recomputed after extend: a hard
// zero that an appended factor puts on an old variable, or on a new one, is a hard
// zero, not an underflow.
TEST(LoopyBPGrowth, AnAppendedHardZeroIsNoUnderflow) {
  LoopyBPParams p;
  p.schedule = BPSchedule::Residual;
  FactorGraph g = grid(3, 2, 2);
  g.addFactor(Factor({0}, {2}, {1.0, 0.0}));  // a hard zero: the domains get computed
  LoopyBP bp(g, p);
  const InferenceResult before = bp.run();
  ASSERT_EQ(before.marginals[0][1], 0.0);
  EXPECT_TRUE(before.underflow.empty());
  bp.extend({Variable("z", 2)}, {Factor({1}, {2}, {1.0, 0.0}), Factor({9}, {2}, {0.0, 1.0}),
                                 Factor({0, 9}, {2, 2}, {1, 1, 1, 1})});
  const InferenceResult after = bp.run();
  ASSERT_EQ(after.marginals.size(), 10u);
  EXPECT_EQ(after.marginals[1][1], 0.0);
  EXPECT_EQ(after.marginals[9][0], 0.0);
  EXPECT_TRUE(after.underflow.empty());
}

// Many successive extends (new variables with unaries, links to old and new variables,
// ternary factors, unaries on old variables) on a random grid, with runs in between:
// the edge slots move and get compacted (BPLayout::append), and at every checkpoint a
// fresh build of the same graph, seeded with the extended model's messages, iterates
// exactly as the extended model does, on every schedule and on the binary fast path.
TEST(LoopyBPGrowth, ManyExtendsIterateAsAFreshBuild) {
  for (const BPSchedule schedule : {BPSchedule::Sequential, BPSchedule::Parallel, BPSchedule::Random,
                                    BPSchedule::Residual}) {
    for (std::size_t card : {2u, 3u}) {
      const std::string where = toString(schedule) + ", card " + std::to_string(card);
      std::mt19937_64 rng(17 + card);
      LoopyBPParams p;
      p.schedule = schedule;
      p.tolerance = 0.0;  // a fixed number of passes
      p.maxIterations = 3;
      p.factorBeliefs = false;
      LoopyBP bp(grid(4, card, 17 + card), p);
      bp.run();
      bool moved = false, compacted = false;
      std::size_t holes = 0;
      for (int step = 1; step <= 80; ++step) {
        const std::size_t n = bp.graph().numVariables();
        std::vector<Variable> vars;
        std::vector<Factor> fs;
        for (std::size_t k = 0; k < static_cast<std::size_t>(step) % 3; ++k) {
          const VarId v = static_cast<VarId>(n + k);
          vars.emplace_back("s" + std::to_string(step) + "_" + std::to_string(k), card);
          fs.emplace_back(std::vector<VarId>{v}, std::vector<std::size_t>{card}, randomTable(card, rng, 0.2, 1.0));
        }
        const std::size_t total = n + vars.size();
        auto pick = [&] { return static_cast<VarId>(rng() % total); };
        for (int k = 0; k < 1 + step % 3; ++k) {
          const VarId a = pick(), b = pick();
          if (a == b) continue;
          fs.emplace_back(std::vector<VarId>{a, b}, std::vector<std::size_t>{card, card},
                          randomTable(card * card, rng, 0.5, 1.5));
        }
        if (step % 5 == 0) {
          const VarId a = pick(), b = pick(), c = pick();
          if (a != b && b != c && a != c)
            fs.emplace_back(std::vector<VarId>{a, b, c}, std::vector<std::size_t>{card, card, card},
                            randomTable(card * card * card, rng, 0.5, 1.5));
        }
        if (step % 7 == 0)  // a unary on an old variable
          fs.emplace_back(std::vector<VarId>{static_cast<VarId>(rng() % n)}, std::vector<std::size_t>{card},
                          randomTable(card, rng, 0.5, 1.0));
        bp.extend(vars, fs);
        const BPLayout& L = bp.layout();
        moved = moved || L.numSlots() > L.numEdges();
        compacted = compacted || L.numHoles() < holes;
        holes = L.numHoles();
        if (step % 10 != 0) {
          bp.run();
          continue;
        }
        LoopyBP fresh(bp.graph(), p);
        for (std::size_t a = 0; a < bp.graph().numFactors(); ++a)
          if (bp.graph().factor(a).arity() >= 2)
            for (VarId v : bp.graph().factor(a).vars()) fresh.setMessage(a, v, bp.message(a, v));
        bp.setParams(p);  // the same start: the Random schedule's seed, no kept residuals
        const InferenceResult got = bp.run(), want = fresh.run();
        ASSERT_EQ(got.marginals.size(), want.marginals.size()) << where;
        for (std::size_t v = 0; v < want.marginals.size(); ++v)
          for (std::size_t s = 0; s < card; ++s)
            ASSERT_NEAR(got.marginals[v][s], want.marginals[v][s], 1e-12) << where << ", step " << step << ", var " << v;
        ASSERT_NEAR(*got.logZ, *want.logZ, 1e-12 * std::max(1.0, std::abs(*want.logZ))) << where << ", step " << step;
        ASSERT_EQ(got.updates, want.updates) << where << ", step " << step;
      }
      EXPECT_TRUE(moved) << where;
      EXPECT_TRUE(compacted) << where;
    }
  }
}

}  // namespace
}  // namespace loci
