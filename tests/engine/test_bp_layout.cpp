#include "engine/approx/bp_layout.h"

#include <gtest/gtest.h>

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
  for (VarId v = 0; v < g.numVariables(); ++v) {
    std::size_t prevFactor = 0;
    for (std::uint32_t e = L.varEdgeBegin[v]; e < L.varEdgeBegin[v + 1]; ++e) {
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

}  // namespace
}  // namespace loci
