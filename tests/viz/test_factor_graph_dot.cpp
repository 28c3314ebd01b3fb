// factorGraphDot: one ellipse per variable, one box per factor with its label, one edge
// per scope entry, names quoted safely; a label count that does not match is refused.
#include "viz/factor_graph_dot.h"

#include <gtest/gtest.h>

#include "engine/base/error.h"

namespace loci::viz {
namespace {

FactorGraph twoVariables() {
  FactorGraph g;
  g.addVariable(Variable("a \"quoted\"", 2));
  g.addVariable(Variable("b\\c", 3));
  g.addFactor(Factor({0, 1}, {2, 3}, std::vector<double>(6, 1.0)));
  g.addFactor(Factor({1}, {3}, {1.0, 2.0, 3.0}));
  return g;
}

TEST(FactorGraphDot, BipartiteWithLabels) {
  FactorGraphDotParams p;
  p.factorLabels = {"pair(x=A)\nmodel.loci:3", "unary"};
  const std::string dot = factorGraphDot(twoVariables(), p);
  EXPECT_EQ(dot,
            "graph \"factor_graph\" {\n  node [fontname=\"Helvetica\"];\n"
            "  v0 [shape=ellipse, label=\"a \\\"quoted\\\" (2)\"];\n"
            "  v1 [shape=ellipse, label=\"b\\\\c (3)\"];\n"
            "  f0 [shape=box, style=filled, fillcolor=\"#e8e8e8\", label=\"pair(x=A)\\nmodel.loci:3\"];\n"
            "  f1 [shape=box, style=filled, fillcolor=\"#e8e8e8\", label=\"unary\"];\n"
            "  f0 -- v0;\n  f0 -- v1;\n  f1 -- v1;\n}\n");
}

TEST(FactorGraphDot, DefaultLabelsAndRefusal) {
  FactorGraphDotParams p;
  p.showCards = false;
  const std::string dot = factorGraphDot(twoVariables(), p);
  EXPECT_NE(dot.find("label=\"f1\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"b\\\\c\""), std::string::npos);
  p.factorLabels = {"only one"};
  EXPECT_THROW(factorGraphDot(twoVariables(), p), InvalidArgument);
}

}  // namespace
}  // namespace loci::viz
