#include "engine/io/uai_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "engine/io/positioned_format_error.h"
#include "engine/io/uai_answers.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// A temporary directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("loci-uai-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
             std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// UAI graphs name variables "0", "1", ...: rename a random model's variables that way.
FactorGraph uaiNamed(const FactorGraph& g) {
  FactorGraph out;
  for (std::size_t v = 0; v < g.numVariables(); ++v)
    out.addVariable(Variable(std::to_string(v), g.variable(static_cast<VarId>(v)).card()));
  for (const Factor& f : g.factors()) out.addFactor(f);
  return out;
}

TEST(UaiFormat, MarkovRoundTrip) {
  testing::RandomModelOptions o;
  o.maxCard = 4;
  o.zeroProbability = 0.1;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = uaiNamed(rm.dense(7, 8, 4));
    std::ostringstream os;
    UaiFormat::write(os, g);
    const UaiModel back = UaiFormat::parse(os.str());
    EXPECT_EQ(back.type, UaiNetwork::Markov);
    EXPECT_TRUE(back.graph.equals(g, 1e-15)) << os.str();
  }
}

// A random Bayes net: each variable's CPT given up to two earlier parents.
FactorGraph randomBayesNet(std::uint64_t seed, std::size_t n, std::vector<VarId>& children) {
  std::mt19937_64 rng(seed);
  FactorGraph g;
  for (std::size_t v = 0; v < n; ++v) g.addVariable(Variable(std::to_string(v), 2 + rng() % 3));
  for (VarId v = 0; v < n; ++v) {
    std::vector<VarId> scope;
    for (VarId p = 0; p < v; ++p)
      if (rng() % 3 == 0 && scope.size() < 2) scope.push_back(p);
    scope.push_back(v);
    std::vector<std::size_t> cards;
    for (VarId u : scope) cards.push_back(g.variable(u).card());
    // Values listed with the child fastest: normalise each run of card(v) entries.
    std::size_t size = 1;
    for (auto c : cards) size *= c;
    std::vector<double> values(size);
    std::uniform_real_distribution<double> u(0.05, 1.0);
    for (double& x : values) x = u(rng);
    const std::size_t cv = cards.back();
    // Reorder so the child is first (fastest) in the constructor's listing.
    std::vector<VarId> order{v};
    std::vector<std::size_t> oc{cv};
    for (std::size_t i = 0; i + 1 < scope.size(); ++i) {
      order.push_back(scope[i]);
      oc.push_back(cards[i]);
    }
    for (std::size_t r = 0; r < size / cv; ++r) {
      double t = 0;
      for (std::size_t k = 0; k < cv; ++k) t += values[r * cv + k];
      for (std::size_t k = 0; k < cv; ++k) values[r * cv + k] /= t;
    }
    g.addFactor(Factor(order, oc, values));
    children.push_back(v);
  }
  return g;
}

TEST(UaiFormat, BayesRoundTripAndNormalisation) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::vector<VarId> children;
    const FactorGraph g = randomBayesNet(seed, 7, children);
    // Z of a Bayes net is 1: an independent check that the tables are CPTs.
    EXPECT_NEAR(*BruteForce().run(g).logZ, 0.0, 1e-12);
    for (const bool giveChildren : {true, false}) {
      std::ostringstream os;
      UaiFormat::write(os, g, UaiNetwork::Bayes, giveChildren ? children : std::vector<VarId>{});
      const UaiModel back = UaiFormat::parse(os.str());
      EXPECT_EQ(back.type, UaiNetwork::Bayes);
      EXPECT_TRUE(back.graph.equals(g, 1e-15));
      EXPECT_EQ(back.cptChild, children);
    }
  }
}

TEST(UaiFormat, LastVariableChangesFastest) {
  // P(b | a) with a = 0 -> (0.9, 0.1), a = 1 -> (0.3, 0.7): rows of the file are a.
  const UaiModel m = UaiFormat::parse("BAYES\n2\n2 2\n2\n1 0\n2 0 1\n\n2\n0.4 0.6\n\n4\n0.9 0.1\n0.3 0.7\n");
  const Factor& f = m.graph.factor(1);
  const std::vector<std::size_t> a1b0{1, 0}, a0b1{0, 1};
  EXPECT_DOUBLE_EQ(f.valueAt(a1b0), 0.3);
  EXPECT_DOUBLE_EQ(f.valueAt(a0b1), 0.1);
  EXPECT_EQ(m.graph.variable(1).name(), "1");
}

TEST(UaiFormat, SprinklerExampleHasTheTextbookPosterior) {
  // Russell & Norvig's / Wikipedia's rain-sprinkler-grass network: P(rain | wet) = 0.3577.
  const std::string dir = std::string(LOCI_SOURCE_DIR) + "/examples/engine/";
  const UaiModel m = UaiFormat::read(dir + "sprinkler.uai");
  ASSERT_EQ(m.graph.numVariables(), 3u);
  const Evidence e = UaiFormat::readEvidence(dir + "sprinkler.uai.evid", m.graph);
  ASSERT_EQ(e.hard().size(), 1u);
  const InferenceResult r = BruteForce().run(m.graph, e);
  EXPECT_NEAR(r.marginals[0][1], 0.3577, 5e-5);
  EXPECT_NEAR(std::exp(*r.logZ), 0.44838, 1e-5);  // P(wet)
}

TEST(UaiFormat, EvidenceForms) {
  FactorGraph g;
  for (int i = 0; i < 4; ++i) g.addVariable(Variable(std::to_string(i), 3));
  const Evidence a = UaiFormat::parseEvidence("2 1 2 3 0\n", g);
  EXPECT_EQ(a.hard().size(), 2u);
  EXPECT_EQ(a.hard().at(1), 2u);
  EXPECT_EQ(a.hard().at(3), 0u);
  const Evidence b = UaiFormat::parseEvidence("1\n2 1 2 3 0\n", g);  // older multi-sample form
  EXPECT_TRUE(b.equals(a));
  EXPECT_TRUE(UaiFormat::parseEvidence("0\n", g).empty());
  EXPECT_TRUE(UaiFormat::parseEvidence("", g).empty());
  std::ostringstream os;
  UaiFormat::writeEvidence(os, a);
  EXPECT_TRUE(UaiFormat::parseEvidence(os.str(), g).equals(a));
}

// The line number a FormatError reports for `text`, or 0 when it does not throw.
std::size_t errorLine(const TempDir& dir, const std::string& text, std::string* message = nullptr) {
  const std::string path = dir.write("bad.uai", text);
  try {
    UaiFormat::read(path);
  } catch (const FormatError& e) {
    if (message) *message = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(e.line()) + ":"), std::string::npos);
    return e.line();
  }
  return 0;
}

TEST(UaiFormat, MalformedFilesNameTheLine) {
  TempDir dir;
  std::string msg;
  EXPECT_EQ(errorLine(dir, "MARKOW\n1\n2\n0\n", &msg), 1u);
  EXPECT_NE(msg.find("MARKOV or BAYES"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 -3\n0\n", &msg), 3u);
  EXPECT_NE(msg.find("negative"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 x\n0\n", &msg), 3u);
  EXPECT_NE(msg.find("'x'"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 2\n1\n2 0 5\n4\n1 1 1 1\n", &msg), 5u);
  EXPECT_NE(msg.find("variable 5"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 2\n1\n2 0 1\n\n3\n1 1 1\n", &msg), 7u);
  EXPECT_NE(msg.find("needs 4"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 2\n1\n2 0 1\n\n4\n1 1\n1 -1\n", &msg), 9u);
  EXPECT_NE(msg.find("negative"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 2\n1\n2 0 1\n\n4\n1 1\n1\n", &msg), 9u);
  EXPECT_NE(msg.find("end of file"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n2\n2 2\n1\n2 0 0\n", &msg), 5u);
  EXPECT_NE(msg.find("twice"), std::string::npos) << msg;
  EXPECT_EQ(errorLine(dir, "MARKOV\n1\n0\n0\n", &msg), 3u);
  EXPECT_EQ(errorLine(dir, "MARKOV\n1\n2\n1\n1 0\n2\n0.5 nan\n", &msg), 7u);
  EXPECT_EQ(errorLine(dir, "MARKOV\n1\n2\n1\n1 0\n2\n0.5 0.5\n7\n", &msg), 8u);
  EXPECT_NE(msg.find("after the last factor"), std::string::npos) << msg;
  // A BAYES table whose rows do not sum to 1.
  EXPECT_EQ(errorLine(dir, "BAYES\n1\n2\n1\n1 0\n\n2\n0.5 0.6\n", &msg), 7u);
  EXPECT_NE(msg.find("conditional table"), std::string::npos) << msg;
  // Well-formed files read.
  EXPECT_EQ(errorLine(dir, "MARKOV\n1\n2\n1\n1 0\n2\n0.5 1e-400\n"), 0u);
  // A missing file.
  EXPECT_THROW(UaiFormat::read("/nonexistent/x.uai"), FormatError);
}

TEST(UaiFormat, MalformedEvidence) {
  FactorGraph g;
  for (int i = 0; i < 3; ++i) g.addVariable(Variable(std::to_string(i), 2));
  auto line = [&](const std::string& text) -> std::size_t {
    try {
      UaiFormat::parseEvidence(text, g, "e.evid");
    } catch (const FormatError& e) {
      return e.line();
    }
    return 0;
  };
  EXPECT_EQ(line("2\n0 1\n7 0\n"), 3u);    // variable out of range
  EXPECT_EQ(line("1\n0 2\n"), 2u);         // state out of range
  EXPECT_EQ(line("3 0 1 1 1\n"), 1u);      // count does not match
  EXPECT_EQ(line("2\n2 0 1 1 1\n"), 1u);   // multi-sample form with 2 samples
  EXPECT_EQ(line("2 0 1 0 0\n"), 1u);      // observed twice, different states
}

TEST(UaiAnswers, RoundTripsAndErrors) {
  const std::vector<std::vector<double>> mar{{0.25, 0.75}, {0.1, 0.2, 0.7}};
  std::ostringstream m;
  UaiAnswers::writeMar(m, mar);
  EXPECT_EQ(UaiAnswers::parseMar(m.str()), mar);
  std::ostringstream p;
  UaiAnswers::writePr(p, std::log(1000.0));
  EXPECT_NEAR(UaiAnswers::parsePrLog10(p.str()), 3.0, 1e-14);
  std::ostringstream a;
  UaiAnswers::writeMap(a, {2, 0, 1});
  EXPECT_EQ(UaiAnswers::parseMap(a.str()), (std::vector<std::size_t>{2, 0, 1}));
  auto line = [](auto&& f) -> std::size_t {
    try {
      f();
    } catch (const FormatError& e) {
      return e.line();
    }
    return 0;
  };
  EXPECT_EQ(line([] { UaiAnswers::parseMar("MAR\n2\n2 0.5 0.5\n2 0.5\n"); }), 4u);
  EXPECT_EQ(line([] { UaiAnswers::parseMar("MAR\n1\n2 0.5 1.5\n"); }), 3u);
  EXPECT_EQ(line([] { UaiAnswers::parsePrLog10("PR\nabc\n"); }), 2u);
  EXPECT_EQ(line([] { UaiAnswers::parseMap("MAP\n2 0\n"); }), 2u);
  EXPECT_EQ(line([] { UaiAnswers::parseMap("MAR\n2 0 1\n"); }), 1u);
  EXPECT_EQ(UaiAnswers::parsePrLog10("PR\n-inf\n"), -std::numeric_limits<double>::infinity());
}

// Errors name the column too; sizes are checked against the bytes left and the memory
// budget (IoLimits) before they are allocated.
TEST(UaiFormat, SizesAreCheckedBeforeAllocation) {
  auto fails = [](const std::string& text, const IoLimits& limits = {}) -> std::string {
    try {
      UaiFormat::parse(text, "m.uai", limits);
    } catch (const FormatError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(fails("MARKOV\n2\n2  x\n0\n"), "m.uai:3:4: expected a cardinality (a non-negative integer), found 'x'");
  EXPECT_NE(fails("MARKOV\n1000000000\n2 2\n").find("m.uai:2:1: the number of variables 1000000000 needs at least"),
            std::string::npos);
  EXPECT_NE(fails("MARKOV\n1\n2\n1099511627776\n").find("m.uai:4:1: the number of factors"), std::string::npos);
  EXPECT_NE(fails("MARKOV\n1\n1099511627776\n0\n").find("m.uai:3:1: variable 0 of cardinality 1099511627776 would "
                                                     "take the model past the memory budget"),
            std::string::npos);
  EXPECT_NE(fails("MARKOV\n2\n1048576 1048576\n1\n2 0 1\n1099511627776\n1\n")
                .find("m.uai:6:1: factor 0: a table entry count 1099511627776 needs at least"),
            std::string::npos);
  // The budget is configurable: two binary variables (64 + 2 * 32 bytes each) and a
  // four-entry table (32 bytes) take 288.
  const std::string ok = "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 3 4\n";
  IoLimits tight;
  tight.maxMemoryBytes = 288;
  EXPECT_EQ(fails(ok, tight), "");
  tight.maxMemoryBytes = 287;
  EXPECT_NE(fails(ok, tight).find("m.uai:6:1: the table of factor 0 would take the model past the memory budget of 287"),
            std::string::npos);
  FactorGraph g;
  for (int i = 0; i < 3; ++i) g.addVariable(Variable(std::to_string(i), 2));
  try {
    UaiFormat::parseEvidence("2\n0 1\n 7 0\n", g, "e.evid");
    FAIL();
  } catch (const PositionedFormatError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.column(), 2u);
    EXPECT_EQ(std::string(e.what()).rfind("e.evid:3:2: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace loci
