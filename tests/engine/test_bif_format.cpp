// The BIF reader and writer: the shipped asia-like network against brute force and the
// junction tree, the forms BIF writers use (pgmpy rows, JavaBayes tables, defaults),
// every refusal at its file:line:column, and write -> read round trips.
#include "engine/io/bif_format.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "engine/exact/junction_tree.h"
#include "engine/io/bayes_net_structure.h"
#include "engine/io/positioned_format_error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

std::string asiaPath() { return std::string(LOCI_SOURCE_DIR) + "/examples/engine/asia.bif"; }

// "test.bif:L:C: what" of the refusal, or "" when the text was read.
std::string refusal(const std::string& text) {
  try {
    BifFormat::parse(text, "test.bif");
  } catch (const PositionedFormatError& e) {
    return e.what();
  }
  return "";
}

std::string written(const FactorGraph& g) {
  std::ostringstream os;
  BifFormat::write(os, g);
  return os.str();
}

const std::string kTwo =
    "variable a { type discrete [ 2 ] { t, f }; }\n"
    "variable b { type discrete [ 2 ] { t, f }; }\n"
    "probability ( a ) { table 0.3, 0.7; }\n";

TEST(BifFormat, AsiaKeepsNamesAndStates) {
  const FactorGraph g = BifFormat::read(asiaPath());
  ASSERT_EQ(g.numVariables(), 8u);
  ASSERT_EQ(g.numFactors(), 8u);
  EXPECT_EQ(g.variable(0).name(), "visit_asia");
  const VarId d = g.id("dyspnoea");
  EXPECT_EQ(g.variable(d).states(), (std::vector<std::string>{"none", "mild", "severe"}));
  EXPECT_EQ(g.variable(g.id("xray")).states()[0], "abnormal");
  const BayesNetStructure bn = findBayesNet(g);
  ASSERT_TRUE(bn.isBayesNet()) << bn.refusal;
  for (std::size_t a = 0; a < g.numFactors(); ++a) EXPECT_EQ(bn.child[a], g.id(std::vector<std::string>{
      "visit_asia", "smoking", "tuberculosis", "lung_cancer", "bronchitis", "either", "xray", "dyspnoea"}[a]));
}

TEST(BifFormat, AsiaRowsAreConditionalOnTheNamedParentStates) {
  const FactorGraph g = BifFormat::read(asiaPath());
  // P(dyspnoea = severe | either = no, bronchitis = yes) = 0.3: row (no, yes).
  const Factor& f = g.factor(7);
  std::vector<std::size_t> x(g.numVariables(), 0);
  x[g.id("either")] = 1;
  x[g.id("bronchitis")] = 0;
  x[g.id("dyspnoea")] = 2;
  EXPECT_DOUBLE_EQ(f.valueAt(x), 0.3);
}

TEST(BifFormat, AsiaMarginalsAgreeWithBruteForceAndJunctionTree) {
  const FactorGraph g = BifFormat::read(asiaPath());
  Evidence e;
  e.clamp(g.id("xray"), 0);
  e.clamp(g.id("dyspnoea"), 2);
  const InferenceResult bf = BruteForce().run(g, e);
  const InferenceResult jt = JunctionTree().run(g, e);
  EXPECT_LT(maxMarginalDiff(bf.marginals, jt.marginals), 1e-12);
  // A network's prior has Z = 1.
  EXPECT_NEAR(*BruteForce().run(g).logZ, 0.0, 1e-12);
  // The evidence raises the belief in lung cancer above its prior.
  const InferenceResult prior = BruteForce().run(g);
  EXPECT_GT(bf.marginals[g.id("lung_cancer")][0], prior.marginals[g.id("lung_cancer")][0]);
}

TEST(BifFormat, RoundTripKeepsTheGraph) {
  const FactorGraph g = BifFormat::read(asiaPath());
  const FactorGraph back = BifFormat::parse(written(g), "back.bif");
  EXPECT_TRUE(back.equals(g, 0.0));
  for (VarId v = 0; v < g.numVariables(); ++v) EXPECT_TRUE(back.variable(v).equals(g.variable(v)));
}

TEST(BifFormat, RandomNetworksRoundTripExactly) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::RandomModels r(seed, {.minCard = 2, .maxCard = 4, .zeroProbability = 0.1});
    const FactorGraph g = r.bayesNet(r.uniform(1, 7), 3);
    const FactorGraph back = BifFormat::parse(written(g), "back.bif");
    EXPECT_TRUE(back.equals(g, 1e-12)) << "seed " << seed;
  }
}

TEST(BifFormat, JavaBayesTablesQuotesAndCommentsRead) {
  // JavaBayes: quoted names, no '|' (the first variable is the child), no commas, and
  // `table` with the child slowest.
  const FactorGraph g = BifFormat::parse(
      "network \"Dog Problem\" { // 2 variables\n property \"credal = no\" ;\n}\n"
      "variable \"family-out\" { type discrete[2] { \"true\" \"false\" }; property \"position = (1, 2)\" ; }\n"
      "variable \"light on\" { type discrete[2] { \"true\" \"false\" }; }\n"
      "probability ( \"family-out\" ) { table 0.15 0.85 ; }\n"
      "/* two rows */ probability ( \"light on\" \"family-out\" ) { table 0.6 0.05 0.4 0.95 ; }\n",
      "dog.bif");
  const VarId light = g.id("light on"), out = g.id("family-out");
  std::vector<std::size_t> x(2, 0);
  x[out] = 1;  // family-out = false
  x[light] = 0;
  EXPECT_DOUBLE_EQ(g.factor(1).valueAt(x), 0.05);
  // Written back with the space quoted, and read again.
  EXPECT_NE(written(g).find("\"light on\""), std::string::npos);
  EXPECT_TRUE(BifFormat::parse(written(g)).equals(g, 0.0));
}

TEST(BifFormat, AByteOrderMarkTakesNoColumn) {
  EXPECT_EQ(BifFormat::parse("\xEF\xBB\xBF" + kTwo + "probability ( b ) { table 0.5, 0.5; }\n").numFactors(), 2u);
  EXPECT_EQ(refusal("\xEF\xBB\xBFgraph"), "test.bif:1:1: expected 'network', 'variable' or 'probability', found 'graph'");
}

TEST(BifFormat, DefaultRowFillsTheRowsNotListed) {
  const FactorGraph g = BifFormat::parse(kTwo + "probability ( b | a ) { default 0.5, 0.5; (f) 0.1, 0.9; }\n");
  std::vector<std::size_t> x{0, 0};
  EXPECT_DOUBLE_EQ(g.factor(1).valueAt(x), 0.5);
  x = {1, 1};
  EXPECT_DOUBLE_EQ(g.factor(1).valueAt(x), 0.9);
}

TEST(BifFormat, RefusalsNameTheirPosition) {
  EXPECT_EQ(refusal(kTwo + "probability ( b | a ) {\n  (t) 0.5, 0.6;\n  (f) 0.5, 0.5; }\n"),
            "test.bif:5:3: the probability of 'b': the row (a=t) sums to 1.1, not 1 (tolerance 1e-06)");
  EXPECT_EQ(refusal(kTwo + "probability ( b | c ) { }\n"), "test.bif:4:19: the parent 'c' is not a declared variable");
  EXPECT_EQ(refusal(kTwo + "probability ( b | a ) { (t) 0.5, 0.5; }\n"),
            "test.bif:4:1: the probability of 'b': the row (a=f) is missing (and there is no default row)");
  EXPECT_EQ(refusal(kTwo + "probability ( b | a ) { (t) 0.5, 0.5; (t) 0.5, 0.5; (f) 1, 0; }\n"),
            "test.bif:4:39: the probability of 'b': the row (a=t) is given twice");
  EXPECT_EQ(refusal(kTwo + "variable a { type discrete [ 2 ] { x, y }; }\n"),
            "test.bif:4:10: variable 'a' is declared twice (first on line 1)");
  EXPECT_EQ(refusal(kTwo + "probability ( a ) { table 0.5, 0.5; }\n"),
            "test.bif:4:1: variable 'a' has a second probability table (the first is on line 3)");
  EXPECT_EQ(refusal(kTwo), "test.bif:2:10: variable 'b' has no probability table");
  EXPECT_EQ(refusal(kTwo + "probability ( b | a ) { (x) 0.5, 0.5; }\n"), "test.bif:4:26: 'x' is not a state of variable 'a'");
  EXPECT_EQ(refusal(kTwo + "probability ( b | a ) { (t) 0.5, 0.5, 0; }\n"),
            "test.bif:4:39: more than 2 probabilities before ';'");
  EXPECT_EQ(refusal(kTwo + "probability ( b | a ) { (t) -0.5, 1.5; }\n"), "test.bif:4:29: a probability is negative");
  EXPECT_EQ(refusal("variable a { type discrete [ 3 ] { x, y }; }\n"),
            "test.bif:1:30: variable 'a' declares 3 states but lists 2");
  EXPECT_EQ(refusal("variable a { type discrete [ 2 ] { x, x }; }\n"), "test.bif:1:10: variable 'a' lists state 'x' twice");
  EXPECT_EQ(refusal("variable a { type discrete [ 2 ] { x, y }; }\nprobability ( a ) { table 0.5 0.5 }\n"),
            "test.bif:2:35: expected a probability or ';', found '}'");
  EXPECT_EQ(refusal("variable a { type discrete [ 2 ] { x, y }; }\nprobability ( a ) { table 0.5, 0.5;"),
            "test.bif:2:35: unexpected end of file: expected a row, 'table', 'default' or '}'");
  EXPECT_EQ(refusal("/* open"), "test.bif:1:1: unterminated comment ('/*' without '*/')");
  EXPECT_EQ(refusal("variable \"a { }"), "test.bif:1:10: unterminated quoted name (a '\"' without its closing '\"' on the line)");
  EXPECT_EQ(refusal("graph g { }"), "test.bif:1:1: expected 'network', 'variable' or 'probability', found 'graph'");
  EXPECT_EQ(refusal(""), "test.bif:1:1: the network declares no variable");
  EXPECT_EQ(refusal("variable a { type discrete [ 1099511627776 ] { x }; }"),
            "test.bif:1:30: the number of states 1099511627776 needs at least 1099511627776 more numbers, but only "
            "10 bytes remain in the file");
}

TEST(BifFormat, ACycleIsRefused) {
  EXPECT_EQ(refusal("variable a { type discrete [ 2 ] { t, f }; }\nvariable b { type discrete [ 2 ] { t, f }; }\n"
                    "probability ( a | b ) { (t) 1, 0; (f) 0, 1; }\nprobability ( b | a ) { (t) 1, 0; (f) 0, 1; }\n"),
            "test.bif:3:1: the parents form a directed cycle through 'a' (a Bayesian network is acyclic)");
}

TEST(BifFormat, MemoryBudgetIsCheckedBeforeTheTable) {
  std::string vars;
  for (int i = 0; i < 6; ++i) vars += "variable v" + std::to_string(i) + " { type discrete [ 100 ] { " + [] {
    std::string s;
    for (int k = 0; k < 100; ++k) s += (k ? ", s" : "s") + std::to_string(k);
    return s;
  }() + " }; }\n";
  try {
    BifFormat::parse(vars + "probability ( v0 | v1, v2, v3, v4, v5 ) { }\n", "big.bif", IoLimits{1 << 20, 1 << 20});
    FAIL() << "expected a refusal";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("big.bif:7:1: the table of 'v0' (1000000000000 entries) would take the "
                                         "model past the memory budget"),
              std::string::npos)
        << e.what();
  }
}

TEST(BifFormat, WriterRefusesWhatIsNoBayesianNetwork) {
  testing::RandomModels r(3);
  const FactorGraph markov = r.chain(3);  // 3 pairwise factors plus 3 unaries
  try {
    written(markov);
    FAIL() << "expected a refusal";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("not a Bayesian network: 5 factors for 3 variables"), std::string::npos)
        << e.what();
  }
  // One unnormalised factor per variable.
  FactorGraph g;
  g.addVariable(Variable("x", 2));
  g.addFactor(Factor({0}, {2}, {1.0, 2.0}));
  EXPECT_THROW(written(g), InvalidArgument);
  FactorGraph q;
  q.addVariable(Variable("x", std::vector<std::string>{"a\"b", "c"}));
  q.addFactor(Factor({0}, {2}, {0.5, 0.5}));
  EXPECT_THROW(written(q), InvalidArgument);
}

TEST(BifFormat, SharedBenchmarksReadWhenPresent) {
  const std::filesystem::path dir = std::filesystem::path(LOCI_SHARED_DIR) / "benchmarks";
  std::size_t read = 0;
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec))
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec))
      if (e.path().extension() == ".bif") {
        const FactorGraph g = BifFormat::read(e.path().string());
        EXPECT_TRUE(BifFormat::parse(written(g)).equals(g, 1e-12)) << e.path();
        ++read;
      }
  if (read == 0) GTEST_SKIP() << "no .bif under " << dir;
}

}  // namespace
}  // namespace loci
