// The XMLBIF 0.3 reader and writer: the dog-problem layout (the FOR variable fastest in
// TABLE), round trips of the asia-like network and of random networks, and the
// refusals at file:line:column.
#include "engine/io/xmlbif_format.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/base/error.h"
#include "engine/io/bif_format.h"
#include "engine/io/positioned_format_error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

std::string refusal(const std::string& text) {
  try {
    XmlBifFormat::parse(text, "t.xml");
  } catch (const PositionedFormatError& e) {
    return e.what();
  }
  return "";
}

std::string written(const FactorGraph& g) {
  std::ostringstream os;
  XmlBifFormat::write(os, g);
  return os.str();
}

std::string network(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<BIF VERSION=\"0.3\">\n<NETWORK>\n<NAME>n</NAME>\n" + body + "</NETWORK>\n</BIF>\n";
}

const std::string kVars =
    "<VARIABLE TYPE=\"nature\"><NAME>bowel</NAME><OUTCOME>true</OUTCOME><OUTCOME>false</OUTCOME>"
    "<PROPERTY>position = (1, 2)</PROPERTY></VARIABLE>\n"
    "<VARIABLE TYPE=\"nature\"><NAME> dog out </NAME><OUTCOME>true</OUTCOME><OUTCOME>false</OUTCOME></VARIABLE>\n";

TEST(XmlBifFormat, TableListsTheForVariableFastest) {
  const FactorGraph g = XmlBifFormat::parse(network(kVars +
                                                    "<DEFINITION><FOR>bowel</FOR><TABLE>0.01 0.99</TABLE></DEFINITION>\n"
                                                    "<DEFINITION><FOR>dog out</FOR><GIVEN>bowel</GIVEN>\n"
                                                    "<TABLE>0.97 0.03\n 0.3 0.7</TABLE></DEFINITION>\n"));
  ASSERT_EQ(g.numVariables(), 2u);
  EXPECT_EQ(g.variable(1).name(), "dog out");  // trimmed
  std::vector<std::size_t> x{1, 0};             // bowel = false, dog out = true
  EXPECT_DOUBLE_EQ(g.factor(1).valueAt(x), 0.3);
}

TEST(XmlBifFormat, RoundTripsAgreeWithBif) {
  const FactorGraph asia = BifFormat::read(std::string(LOCI_SOURCE_DIR) + "/examples/engine/asia.bif");
  EXPECT_TRUE(XmlBifFormat::parse(written(asia)).equals(asia, 0.0));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::RandomModels r(seed, {.minCard = 2, .maxCard = 4, .zeroProbability = 0.1});
    const FactorGraph g = r.bayesNet(r.uniform(1, 7), 3);
    EXPECT_TRUE(XmlBifFormat::parse(written(g)).equals(g, 1e-12)) << "seed " << seed;
  }
}

TEST(XmlBifFormat, NamesWithMarkupAreEscaped) {
  FactorGraph g;
  g.addVariable(Variable("a<b>&\"c'", std::vector<std::string>{"x&y", "<z>"}));
  g.addFactor(Factor({0}, {2}, {0.25, 0.75}));
  const std::string text = written(g);
  EXPECT_NE(text.find("<NAME>a&lt;b&gt;&amp;&quot;c&apos;</NAME>"), std::string::npos) << text;
  EXPECT_TRUE(XmlBifFormat::parse(text).equals(g, 0.0));
}

TEST(XmlBifFormat, RefusalsNameTheirPosition) {
  EXPECT_EQ(refusal(network(kVars + "<DEFINITION><FOR>bowel</FOR><TABLE>0.01 0.98</TABLE></DEFINITION>\n")),
            "t.xml:7:29: the probability of 'bowel': its table sums to 0.99, not 1 (tolerance 1e-06)");
  EXPECT_EQ(refusal(network(kVars + "<DEFINITION><FOR>bowel</FOR><TABLE>0.5 x</TABLE></DEFINITION>\n")),
            "t.xml:7:40: expected a probability (a finite number), found 'x'");
  EXPECT_EQ(refusal(network(kVars + "<DEFINITION><FOR>cat</FOR><TABLE>1</TABLE></DEFINITION>\n")),
            "t.xml:7:18: the FOR variable 'cat' is not a declared variable");
  EXPECT_EQ(refusal(network(kVars + "<DEFINITION><FOR>bowel</FOR><TABLE>0.5 0.5 0</TABLE></DEFINITION>\n")),
            "t.xml:7:44: <TABLE> of 'bowel' has more than the 2 values its variables need");
  EXPECT_EQ(refusal(network(kVars + "<DEFINITION><FOR>bowel</FOR></DEFINITION>\n")), "t.xml:7:1: <DEFINITION> has no <TABLE>");
  EXPECT_EQ(refusal(network(kVars)), "t.xml:5:31: variable 'bowel' has no probability table");
  EXPECT_EQ(refusal(network("<VARIABLE TYPE=\"decision\"><NAME>d</NAME><OUTCOME>a</OUTCOME></VARIABLE>\n")),
            "t.xml:5:1: variable of TYPE 'decision': only chance variables (TYPE=\"nature\") are supported");
  EXPECT_EQ(refusal("<BIF VERSION=\"0.5\"><NETWORK/></BIF>"), "t.xml:1:1: XMLBIF version '0.5' is not supported (only 0.3)");
  EXPECT_EQ(refusal("<NET/>"), "t.xml:1:1: the root element is <NET>, expected <BIF>");
  EXPECT_EQ(refusal(network("<EDGE/>")), "t.xml:5:1: unexpected <EDGE> in <NETWORK>");
}

TEST(XmlBifFormat, WriterRefusesWhatIsNoBayesianNetwork) {
  testing::RandomModels r(5);
  EXPECT_THROW(written(r.grid(2, 2)), InvalidArgument);
}

}  // namespace
}  // namespace loci
