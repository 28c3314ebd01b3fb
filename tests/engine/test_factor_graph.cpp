// FactorGraph's whole-model constructor: the graph addVariable and addFactor build,
// with the same checks.
#include "engine/graph/factor_graph.h"

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

FactorGraph rebuilt(const FactorGraph& g) {
  return FactorGraph(g.variables(), g.factors());
}

TEST(FactorGraph, WholeModelConstructorEqualsOneByOne) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    testing::RandomModels rm(seed);
    const FactorGraph g = seed % 2 ? rm.dense(7, 12, 3) : rm.grid(3, 4);
    const FactorGraph h = rebuilt(g);
    EXPECT_TRUE(h.equals(g, 0.0)) << "seed " << seed;
    for (VarId v = 0; v < g.numVariables(); ++v) {
      EXPECT_EQ(h.factorsOf(v), g.factorsOf(v)) << "seed " << seed << " variable " << v;
      EXPECT_EQ(h.id(g.variable(v).name()), v);
    }
  }
  const FactorGraph empty({}, {});
  EXPECT_EQ(empty.numVariables(), 0u);
  EXPECT_EQ(empty.numFactors(), 0u);
}

TEST(FactorGraph, WholeModelConstructorChecksWhatAddChecks) {
  const std::vector<Variable> ab{Variable("a", 2), Variable("b", 3)};
  EXPECT_THROW(FactorGraph({Variable("a", 2), Variable("a", 2)}, {}), InvalidArgument);
  EXPECT_THROW(FactorGraph(ab, {Factor({0, 2}, {2, 2}, {1, 1, 1, 1})}), InvalidArgument);  // no variable 2
  EXPECT_THROW(FactorGraph(ab, {Factor({1}, {2}, {1, 1})}), InvalidArgument);              // b has 3 states
  const FactorGraph g(ab, {Factor({0, 1}, {2, 3}, {1, 2, 3, 4, 5, 6}), Factor({1}, {3}, {1, 1, 1})});
  EXPECT_EQ(g.factorsOf(0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(g.factorsOf(1), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace loci
