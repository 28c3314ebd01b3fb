#include "engine/approx/bp_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/support/random_models.h"

namespace loci {
namespace {

TEST(BPLayout, EdgesAreVariableMajorAndIndexTablesAgree) {
  testing::RandomModelOptions o;
  o.maxCard = 4;
  testing::RandomModels rm(11, o);
  FactorGraph g = rm.dense(7, 9, 3);
  g.addFactor(Factor::scalar(2.0));
  const BPLayout L(g);
  ASSERT_EQ(L.numVariables(), g.numVariables());
  std::size_t expectedEdges = 0;
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const std::size_t k = g.factor(a).arity();
    EXPECT_EQ(L.role[a], k == 0 ? FactorRole::Constant : k == 1 ? FactorRole::Unary : FactorRole::Message);
    if (k >= 2) expectedEdges += k;
  }
  ASSERT_EQ(L.numEdges(), expectedEdges);
  ASSERT_EQ(L.numSlots(), expectedEdges);  // built from a graph: no free slot
  ASSERT_EQ(L.numHoles(), 0u);
  for (VarId v = 0; v < g.numVariables(); ++v) {
    std::size_t prevFactor = 0;
    for (std::uint32_t e = L.varEdgeBegin[v]; e < L.varEdgeEnd[v]; ++e) {
      EXPECT_EQ(L.edgeVar[e], v);
      const std::uint32_t a = L.edgeFactor[e];
      EXPECT_TRUE(e == L.varEdgeBegin[v] || a > prevFactor);
      prevFactor = a;
      EXPECT_EQ(g.factor(a).vars()[L.edgePos[e]], v);
      EXPECT_EQ(L.factorEdges[L.factorEdgeBegin[a] + L.edgePos[e]], e);
      EXPECT_EQ(L.msgOff[e + 1] - L.msgOff[e], g.variable(v).card());
    }
    for (std::uint32_t k = L.unaryBegin[v]; k < L.unaryBegin[v + 1]; ++k)
      EXPECT_EQ(g.factor(L.unaryFactors[k]).vars(), std::vector<VarId>{v});
    EXPECT_EQ(L.psiOff[v + 1] - L.psiOff[v], g.variable(v).card());
  }
}

// Appending, factor by factor and in batches, gives the layout a fresh build gives, up to
// where the slots lie: each variable's edges in factor order, the same offsets of psi
// and tables, the same unary lists; the index tables agree and free slots are free.
TEST(BPLayout, AppendingEqualsAFreshBuildUpToSlotPositions) {
  testing::RandomModelOptions o;
  o.maxCard = 4;
  testing::RandomModels rm(12, o);
  const FactorGraph full = rm.dense(12, 40, 3);
  FactorGraph g;
  for (VarId v = 0; v < 4; ++v) g.addVariable(full.variable(v));
  BPLayout L(g);
  std::size_t nextVar = 4, nextFactor = 0, moves = 0;
  std::mt19937_64 rng(3);
  while (nextFactor < full.numFactors()) {
    // A batch: some variables, then the factors whose scope they complete.
    for (std::size_t k = rng() % 3; k > 0 && nextVar < full.numVariables(); --k) g.addVariable(full.variable(nextVar++));
    for (std::size_t k = 1 + rng() % 4; k > 0 && nextFactor < full.numFactors(); --k) {
      const Factor& f = full.factor(nextFactor);
      if (std::any_of(f.vars().begin(), f.vars().end(), [&](VarId v) { return v >= g.numVariables(); })) break;
      g.addFactor(f);
      ++nextFactor;
    }
    moves += L.append(g).size();
    const BPLayout fresh(g);
    ASSERT_EQ(L.numVariables(), fresh.numVariables());
    ASSERT_EQ(L.numFactors(), fresh.numFactors());
    ASSERT_EQ(L.numEdges(), fresh.numEdges());
    EXPECT_EQ(L.psiOff, fresh.psiOff);
    EXPECT_EQ(L.unaryBegin, fresh.unaryBegin);
    EXPECT_EQ(L.unaryFactors, fresh.unaryFactors);
    EXPECT_EQ(L.tableOff, fresh.tableOff);
    EXPECT_EQ(L.factorEdgeBegin, fresh.factorEdgeBegin);
    EXPECT_EQ(L.role, fresh.role);
    std::size_t live = 0;
    for (VarId v = 0; v < g.numVariables(); ++v) {
      ASSERT_EQ(L.degree(v), fresh.degree(v)) << "variable " << v;
      ASSERT_LE(L.varEdgeEnd[v], L.varEdgeCap[v]);
      for (std::uint32_t k = 0; k < L.degree(v); ++k) {
        const std::uint32_t e = L.varEdgeBegin[v] + k, fe = fresh.varEdgeBegin[v] + k;
        ASSERT_TRUE(L.live(e));
        EXPECT_EQ(L.edgeVar[e], v);
        EXPECT_EQ(L.edgeFactor[e], fresh.edgeFactor[fe]);
        EXPECT_EQ(L.edgePos[e], fresh.edgePos[fe]);
        EXPECT_EQ(L.factorEdges[L.factorEdgeBegin[L.edgeFactor[e]] + L.edgePos[e]], e);
        EXPECT_EQ(L.msgOff[e + 1] - L.msgOff[e], L.card[v]);
      }
      for (std::uint32_t e = L.varEdgeEnd[v]; e < L.varEdgeCap[v]; ++e) EXPECT_FALSE(L.live(e));
    }
    for (std::uint32_t e = 0; e < L.numSlots(); ++e) live += L.live(e);
    EXPECT_EQ(live, L.numEdges());
  }
  EXPECT_EQ(nextFactor, full.numFactors());
  EXPECT_GT(moves, 0u);
  EXPECT_GT(L.numHoles(), 0u);
}

}  // namespace
}  // namespace loci
