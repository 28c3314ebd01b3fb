// The parser's and the semantic pass's limits (DslLimits, docs/limits.md): nesting,
// range sizes with checked arithmetic, table sizes, include rules; positions from the
// line index; bytes outside ASCII; readable expectation failures.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "dsl/ground/grounder.h"
#include "dsl/parser/line_index.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/base/input_file.h"
#include "engine/exact/brute_force.h"
#include "tests/support/temp_dir.h"

namespace loci::dsl {
namespace {

const std::string kHead = "type T;\nrelation r(T);\nvar A(x: T): bool;\n";

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// The error of parsing and checking `text`, or "" when there is none.
std::string errorOf(const std::string& text, const DslLimits& limits = {}) {
  try {
    checkModel(parseModel(text, "m.loci", limits), nullptr, limits);
  } catch (const ModelError& e) {
    return e.pos().str() + ": " + e.message();
  }
  return "";
}

TEST(LineIndex, AgreesWithAScanFromTheStart) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::string text;
    for (int i = 0, n = static_cast<int>(rng() % 300); i < n; ++i) text += "ab\n \r\t"[rng() % 6];
    const LineIndex index(text);
    std::size_t line = 1, column = 1;
    for (std::size_t off = 0; off <= text.size(); ++off) {
      const auto lc = index.at(off);
      ASSERT_EQ(lc.line, line) << off;
      ASSERT_EQ(lc.column, column) << off;
      if (off < text.size() && text[off] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    EXPECT_EQ(index.at(text.size() + 10).column, index.at(text.size()).column);  // clamped
  }
}

TEST(Nesting, EachKindOfNestingStopsAtTheLimitWithAPosition) {
  // formula f hard: starts at column 17; the (limit + 1)-th opener is refused.
  const std::string head = kHead + "formula f hard: ";
  const std::string msg = "formula nested deeper than the limit of 100 levels (DslLimits::maxNesting)";
  EXPECT_EQ(errorOf(head + repeat("(", 101) + "A(x)" + repeat(")", 101) + ";"), "m.loci:4:117: " + msg);
  EXPECT_EQ(errorOf(head + repeat("!", 2000) + "A(x);"), "m.loci:4:117: " + msg);
  EXPECT_EQ(errorOf(head + repeat("forall x: T. ", 101) + "A(x);"), "m.loci:4:1317: " + msg);
  // A chain of -> nests: the 102nd arrow is the 101st level below the root.
  EXPECT_EQ(errorOf(head + "A(x)" + repeat(" -> A(x)", 4000) + ";"), "m.loci:4:830: " + msg);
  EXPECT_NE(errorOf(head + "A(x)" + repeat(" <-> A(x)", 4000) + ";").find(msg), std::string::npos);
  // & and | chains of any length are one level.
  EXPECT_EQ(errorOf(kHead + "formula f hard: forall x: T. A(x)" + repeat(" & A(x) | A(x)", 5000) + ";"), "");
}

TEST(Nesting, TheLimitIsRaisedByTheCaller) {
  DslLimits deep;
  deep.maxNesting = 5000;
  const std::string chain = kHead + "formula f hard: forall x: T. A(x)" + repeat(" -> A(x)", 4000) + ";";
  EXPECT_NE(errorOf(chain), "");
  EXPECT_EQ(errorOf(chain, deep), "");
  DslLimits shallow;
  shallow.maxNesting = 3;
  EXPECT_EQ(errorOf(kHead + "formula f hard: forall x: T. !A(x);", shallow), "");
  EXPECT_NE(errorOf(kHead + "formula f hard: forall x: T. !!!A(x);", shallow), "");
}

TEST(Nesting, TheSemanticPassChecksAProgramBuiltByHand) {
  Program p = parseModel(kHead + "formula f hard: forall x: T. A(x);", "m.loci");
  Formula& body = std::get<FormulaDecl>(p.statements.back()).body;
  for (int i = 0; i < 200; ++i) {
    Formula f;
    f.kind = Formula::Kind::Not;
    f.pos = body.pos;
    f.children.push_back(std::move(body));
    body = std::move(f);
  }
  EXPECT_THROW(checkModel(p), SemanticError);
}

// The grounder, the formula compiler and Prop evaluation recurse as deep as the
// formula: a formula at the parser's limit grounds to the right factor.
TEST(Nesting, AFormulaAtTheLimitGroundsExactly) {
  // forall, 98 negations and the atom: 100 levels; an even count of negations is A(x).
  const Model m = checkModel(parseModel(kHead + "formula f weight 1.0: forall x: T. " + repeat("!", 98) + "A(x);", "m.loci"));
  Instances in;
  in.addInstance("T", "t");
  const GroundModel g = Grounder().ground(m, in);
  const InferenceResult r = BruteForce().run(g.graph);
  EXPECT_NEAR(r.marginals[g.graph.id("A(t)")][1], std::exp(1.0) / (1.0 + std::exp(1.0)), 1e-12);
}

TEST(Ranges, TheLargestRangesAreCountedWithoutOverflow) {
  const Model m = checkModel(parseModel(
      "domain D = 9223372036854775800..9223372036854775807;\ndomain E = -9223372036854775808..-9223372036854775801;",
      "m.loci"));
  const auto& d = m.domains.at("D").states;
  ASSERT_EQ(d.size(), 8u);
  EXPECT_EQ(d.front(), "9223372036854775800");
  EXPECT_EQ(d.back(), "9223372036854775807");
  const auto& e = m.domains.at("E").states;
  ASSERT_EQ(e.size(), 8u);
  EXPECT_EQ(e.front(), "-9223372036854775808");
  EXPECT_EQ(e.back(), "-9223372036854775801");
  EXPECT_EQ(rangeSpan(-9223372036854775807L - 1, 9223372036854775807L), ~std::uint64_t{0});
}

TEST(Ranges, TooLargeAndEmptyRangesAreRefusedAtTheirDeclaration) {
  EXPECT_EQ(errorOf("domain D = -9223372036854775808..9223372036854775807;"),
            "m.loci:1:1: range -9223372036854775808..9223372036854775807 is too large: more than the limit of "
            "100000 states (DslLimits::maxRangeStates)");
  EXPECT_NE(errorOf("type T;\ndomain D = -1..99999;"), "");
  EXPECT_EQ(errorOf("type T;\ndomain D = 0..99999;"), "");
  EXPECT_EQ(errorOf("domain D = 0..9223372036854775807;").substr(0, 11), "m.loci:1:1:");
  EXPECT_EQ(errorOf("domain D = 3..2;"), "m.loci:1:1: empty range 3..2");
  DslLimits small;
  small.maxRangeStates = 4;
  EXPECT_EQ(errorOf("domain D = 0..3;", small), "");
  EXPECT_NE(errorOf("domain D = 0..4;", small), "");
}

TEST(Tables, ATableWhoseSizeOverflowsIsRefused) {
  // 100000^4 = 10^20 entries: more than 2^64.
  std::string text = "domain D = 0..99999;\ntype T;\n";
  for (const char* v : {"a", "b", "c", "d"}) text += std::string("var ") + v + "(x: T): D;\n";
  text += "potential p: a(x), b(x), c(x), d(x) for x: T {\n  [1]\n}\n";
  EXPECT_EQ(errorOf(text), "m.loci:7:1: table of potential 'p' has more than the limit of 4194304 entries "
                           "(DslLimits::maxTableEntries)");
}

TEST(Bytes, Utf8IsAcceptedInCommentsAndStrings) {
  EXPECT_EQ(errorOf("# caf\xc3\xa9 \xe2\x86\x92 ok\ntype T; // \xf0\x9f\x98\x80\nconst c = param(\"caf\xc3\xa9\", 1);"), "");
}

TEST(Bytes, AByteOutsideAsciiIsNamedWhereItStands) {
  EXPECT_EQ(errorOf("type T\xc3\xa9;"), "m.loci:1:7: expected ';', found byte 0xC3 (not ASCII: UTF-8 is allowed only "
                                        "in comments and strings)");
  EXPECT_EQ(errorOf("type T;\n\x80"), "m.loci:2:1: unexpected byte 0x80 (not ASCII: UTF-8 is allowed only in comments "
                                      "and strings)");
  for (int b = 0; b < 256; ++b) {
    const std::string text = std::string("type T") + static_cast<char>(b) + "U;";
    if (b == ' ' || b == ',' || (b >= '\t' && b <= '\r') || std::isalnum(b) || b == '_') continue;  // valid
    EXPECT_NE(errorOf(text), "") << b;
  }
}

// Every prefix of the shipped models that does not parse says what it expected in
// words: never a C++ type name.
TEST(Expectations, EveryFailureNamesARuleInWords) {
  std::size_t failures = 0;
  for (const char* model : {"spatial_axioms", "room_topology", "object_properties"}) {
    std::ifstream in(std::string(LOCI_SOURCE_DIR) + "/models/" + model + ".loci");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    for (std::size_t n = 1; n < text.size(); ++n) {
      try {
        parseModel(text.substr(0, n), "m.loci");
      } catch (const ParseError& e) {
        ++failures;
        const std::string m = e.message();
        ASSERT_EQ(m.find("boost"), std::string::npos) << n << ": " << m;
        ASSERT_EQ(m.find("spirit"), std::string::npos) << n << ": " << m;
        ASSERT_TRUE(m.rfind("expected ", 0) == 0 || m.rfind("unexpected ", 0) == 0) << n << ": " << m;
      }
    }
  }
  EXPECT_GT(failures, 1000u);
}

TEST(Includes, OnlyRegularFilesWithinTheSizeLimitAreIncluded) {
  const testing::TempDir dir("loci-includes");
  const std::string big = dir.write("big.loci", "type T;\n" + repeat("# padding\n", 100));
  const std::string main = dir.write("main.loci", "type U;\ninclude \"big.loci\";\n");
  EXPECT_NO_THROW(loadModels({main}));
  DslLimits small;
  small.maxFileBytes = 100;
  try {
    loadModels({main}, small);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.pos().line, 2u);
    EXPECT_EQ(e.message(), "cannot include 'big.loci': it has 1008 bytes, more than the limit of 100");
  }
  std::filesystem::create_directory(dir.path() / "sub.loci");
  const std::string dirInclude = dir.write("dir.loci", "include \"sub.loci\";\n");
  EXPECT_THROW(loadModels({dirInclude}), ParseError);
  EXPECT_THROW(loadModels({(dir.path() / "sub.loci").string()}), FileError);
}

TEST(Includes, TheChainOfIncludedFilesIsBounded) {
  const testing::TempDir dir("loci-include-chain");
  std::string first;
  for (int i = 0; i < 10; ++i) {
    const std::string p = dir.write("f" + std::to_string(i) + ".loci", i < 9 ? "include \"f" + std::to_string(i + 1) + ".loci\";\n" : "type T;\n");
    if (i == 0) first = p;
  }
  EXPECT_NO_THROW(loadModels({first}));
  DslLimits limits;
  limits.maxIncludeDepth = 9;
  EXPECT_THROW(loadModels({first}, limits), ParseError);
  limits.maxIncludeDepth = 10;
  EXPECT_NO_THROW(loadModels({first}, limits));
}

}  // namespace
}  // namespace loci::dsl
