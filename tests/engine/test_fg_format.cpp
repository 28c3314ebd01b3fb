#include "engine/io/fg_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <random>
#include <sstream>

#include "engine/base/error.h"
#include "engine/io/reference_marginals.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

FactorGraph parse(const std::string& text) {
  std::istringstream in(text);
  return readFg(in, "test.fg");
}

// The line a FormatError names, or 0 when parsing succeeded or threw something else.
std::size_t errorLine(const std::string& text) {
  try {
    parse(text);
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("test.fg:" + std::to_string(e.line()) + ":"), std::string::npos)
        << e.what();
    return e.line();
  }
  return 0;
}

TEST(FgFormat, ReadsLabelsSortedAndFirstVariableFastest) {
  const FactorGraph g = parse(
      "# a comment\n"
      "# another\n"
      "2\n"
      "\n"
      "2\n"
      "10 3\n"
      "2 3\n"
      "4\n"
      "0 1.5\n"
      "1 2\n"
      "3 0.25\n"
      "5 7\n"
      "\n"
      "1\n"
      "3\n"
      "3\n"
      "1\n"
      "2 4\n");
  ASSERT_EQ(g.numVariables(), 2u);
  EXPECT_EQ(g.variable(0).name(), "3");  // sorted by label: 3 before 10
  EXPECT_EQ(g.variable(1).name(), "10");
  EXPECT_EQ(g.variable(0).card(), 3u);
  EXPECT_EQ(g.variable(1).card(), 2u);
  ASSERT_EQ(g.numFactors(), 2u);
  // File index i means x10 = i % 2, x3 = i / 2 (label 10 listed first, fastest).
  const std::vector<double> file{1.5, 2, 0, 0.25, 0, 7};
  std::vector<std::size_t> x(2);
  for (std::size_t i = 0; i < 6; ++i) {
    x[1] = i % 2;
    x[0] = i / 2;
    EXPECT_DOUBLE_EQ(g.factor(0).valueAt(x), file[i]) << i;
  }
  const Factor& u = g.factor(1);
  EXPECT_EQ(u.vars(), std::vector<VarId>{0});
  EXPECT_EQ(u.values(), (std::vector<double>{0, 0, 4}));
}

TEST(FgFormat, RoundTripsRandomGraphs) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.3;
  o.maxCard = 4;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(8, 10, 4);
    std::ostringstream out;
    writeFg(out, g);
    const FactorGraph h = parse(out.str());
    // Names are not integers, so the labels are the VarIds.
    ASSERT_EQ(h.numVariables(), g.numVariables());
    ASSERT_EQ(h.numFactors(), g.numFactors());
    for (VarId v = 0; v < g.numVariables(); ++v) {
      EXPECT_EQ(h.variable(v).name(), std::to_string(v));
      EXPECT_EQ(h.variable(v).card(), g.variable(v).card());
    }
    for (std::size_t a = 0; a < g.numFactors(); ++a) EXPECT_TRUE(h.factor(a).equals(g.factor(a), 0.0)) << a;
    // A graph read from .fg round-trips exactly, names included.
    std::ostringstream again;
    writeFg(again, h);
    EXPECT_TRUE(parse(again.str()).equals(h, 0.0));
    EXPECT_EQ(again.str(), out.str());
  }
}

TEST(FgFormat, WritesLogFactorsAsPotentialsAndRejectsIsolatedVariables) {
  FactorGraph g;
  g.addVariable(Variable("4", 2));
  g.addVariable(Variable("9", 2));
  g.addFactor(Factor({0, 1}, {2, 2}, {0.0, -1.0, -std::numeric_limits<double>::infinity(), 2.0}, Space::Log));
  std::ostringstream out;
  writeFg(out, g);
  const FactorGraph h = parse(out.str());
  EXPECT_EQ(h.variable(1).name(), "9");
  EXPECT_TRUE(h.factor(0).equals(g.factor(0).toLinear(), 1e-15));
  g.addVariable(Variable("12", 3));
  std::ostringstream bad;
  EXPECT_THROW(writeFg(bad, g), InvalidArgument);
}

TEST(FgFormat, ErrorsNameTheLine) {
  const std::string head = "1\n\n";
  EXPECT_EQ(errorLine(""), 1u);                                     // empty file
  EXPECT_EQ(errorLine("x\n"), 1u);                                  // bad factor count
  EXPECT_EQ(errorLine("# c\n1\n\n2\n0 1\n2 2\n1\n0 1\n# late\n"), 9u);  // comment after header
  EXPECT_EQ(errorLine(head + "2\n0 1\n2 0\n"), 5u);                 // zero cardinality
  EXPECT_EQ(errorLine(head + "2\n0 0\n"), 4u);                      // label twice
  EXPECT_EQ(errorLine(head + "1\n-3\n"), 4u);                       // negative label
  EXPECT_EQ(errorLine(head + "1\n0\n2\n3\n0 1\n"), 6u);             // more entries than the table
  EXPECT_EQ(errorLine(head + "1\n0\n2\n1\n2 1\n"), 7u);             // index out of range
  EXPECT_EQ(errorLine(head + "1\n0\n2\n2\n0 1\n0 2\n"), 8u);        // index twice
  EXPECT_EQ(errorLine(head + "1\n0\n2\n1\n0 -1\n"), 7u);            // negative value
  EXPECT_EQ(errorLine(head + "1\n0\n2\n1\n0 abc\n"), 7u);           // not a number
  EXPECT_EQ(errorLine(head + "1\n0\n2\n2\n0 1\n"), 7u);             // truncated
  EXPECT_EQ(errorLine(head + "1\n0\n2\n1\n0 1\n\n7\n"), 9u);        // trailing text
  // Cardinality of one label disagreeing across factors: the second one's line.
  EXPECT_EQ(errorLine("2\n\n1\n5\n2\n1\n0 1\n\n1\n5\n3\n1\n0 1\n"), 11u);
  try {
    readFgFile("/nonexistent/dir/model.fg");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/model.fg"), std::string::npos);
  }
}

TEST(ReferenceMarginals, ReadsHeaderAndRows) {
  std::istringstream in("# time 0.5 iters 12 maxdiff 1e-10 logZ -3.25\n1 0.25 0.75\n7 0.1 0.2 0.7\n");
  const ReferenceMarginals r = readReferenceMarginals(in, "ref");
  EXPECT_DOUBLE_EQ(r.seconds, 0.5);
  EXPECT_EQ(r.iterations, 12u);
  EXPECT_DOUBLE_EQ(r.maxDiff, 1e-10);
  EXPECT_DOUBLE_EQ(r.logZ, -3.25);
  ASSERT_NE(r.find("7"), nullptr);
  EXPECT_EQ(*r.find("7"), (std::vector<double>{0.1, 0.2, 0.7}));
  EXPECT_EQ(r.find("2"), nullptr);
  std::istringstream bad("time 1\n");
  EXPECT_THROW(readReferenceMarginals(bad, "ref"), FormatError);
  std::istringstream badRow("# time 1 iters 1 maxdiff 0 logZ 0\n1 0.5 x\n");
  try {
    readReferenceMarginals(badRow, "ref");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 2u);
  }
}

TEST(FgFormat, SizesAreCheckedBeforeAllocation) {
  auto fails = [](const std::string& text, const IoLimits& limits = {}) -> std::string {
    try {
      std::istringstream in(text);
      readFg(in, "t.fg", limits);
    } catch (const FormatError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(fails("1\n\n1\n0\n2\n1\n0  x\n"), "t.fg:7:4: expected the value of entry 0 of factor 0 (a number), got 'x'");
  EXPECT_NE(fails("1099511627776\n\n1\n0\n2\n0\n").find("t.fg:1:1: the number of factors 1099511627776 needs"),
            std::string::npos);
  // Only nonzero entries are listed, so a huge table is stopped by the budget.
  EXPECT_NE(fails("1\n\n2\n0 1\n1048576 1048576\n0\n")
                .find("t.fg:5:9: the table of factor 0 (1099511627776 entries) would take the model past"),
            std::string::npos);
  EXPECT_NE(fails("1\n\n1\n0\n1099511627776\n0\n").find("t.fg:5:1: variable 0 would take the model past"),
            std::string::npos);
  EXPECT_NE(fails("1\n\n1\n0\n2\n1099511627776\n0 1\n").find("t.fg:6:1: factor 0 lists 1099511627776 entries"),
            std::string::npos);
  IoLimits tight;
  tight.maxMemoryBytes = 1000;
  const std::string big = "1\n\n1\n0\n200\n1\n0 1\n";
  EXPECT_EQ(fails(big), "");
  EXPECT_NE(fails(big, tight).find("t.fg:5:1: variable 0 would take the model past the memory budget of 1000"),
            std::string::npos);
}

// Every way a table entry or an integer may be written reads as from_chars reads it:
// plain decimals of every length around the 15-digit fast path, exponents, leading
// zeros, a trailing or leading point, and indices with many digits.
TEST(FgFormat, NumbersReadAsFromCharsReadsThem) {
  std::mt19937_64 rng(7);
  std::vector<std::string> texts{"0", "1", "0.5", "3.13448", "007.25", "5.", ".5", "1e-3", "2.5E+2",
                                 "123456789012345", "1234567890.12345", "1234567890.123456", "0.1234567890123456789",
                                 "99999999999999999999", "4.9e-324", "1.7976931348623157e308"};
  for (int i = 0; i < 300; ++i) {
    std::string d = std::to_string(rng() % 1000000000000000000ull);
    d.resize(1 + rng() % d.size());
    const std::size_t dot = rng() % (d.size() + 1);
    if (dot > 0 && dot < d.size()) d.insert(dot, ".");
    texts.push_back(d);
  }
  std::ostringstream fg;
  fg << texts.size() << "\n";
  for (std::size_t f = 0; f < texts.size(); ++f)
    fg << "\n1\n" << f << "\n1\n1\n0 " << texts[f] << "\n";
  const FactorGraph g = parse(fg.str());
  ASSERT_EQ(g.numFactors(), texts.size());
  for (std::size_t f = 0; f < texts.size(); ++f) {
    double want = 0;
    std::from_chars(texts[f].data(), texts[f].data() + texts[f].size(), want);
    EXPECT_EQ(g.factor(f)[0], want) << texts[f];
    EXPECT_EQ(g.variable(g.factor(f).vars()[0]).name(), std::to_string(f));
  }
  EXPECT_EQ(parse("1\n\n1\n1234567890123456789\n1\n1\n0 1\n").variable(0).name(), "1234567890123456789");
  EXPECT_NE(errorLine("1\n\n1\n12345678901234567890123\n1\n1\n0 1\n"), 0u);  // past 64 bits
  EXPECT_NE(errorLine("1\n\n1\n0\n2\n1\n0 1.5.2\n"), 0u);
  EXPECT_NE(errorLine("1\n\n1\n0\n2\n1\n0 -1\n"), 0u);
}

}  // namespace
}  // namespace loci
