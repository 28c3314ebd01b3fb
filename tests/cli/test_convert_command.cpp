// `loci convert` end to end: the asia-like BIF through every format and back (names
// kept, marginals equal), `loci ground --out x.uai` then `loci infer x.uai` with names
// from the sidecar, DOT output (structure checked; rendered by Graphviz when
// installed), and the refusals with their exit codes.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "engine/exact/brute_force.h"
#include "engine/io/bif_format.h"
#include "engine/io/model_file.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"
#include "viz/graphviz_renderer.h"

namespace loci {
namespace {

using testing::runCli;

const std::string kSrc = LOCI_SOURCE_DIR;
const std::string kAsia = kSrc + "/examples/engine/asia.bif";

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ConvertCommand, AsiaThroughEveryFormatKeepsNamesAndMarginals) {
  testing::TempDir dir("loci-convert");
  const FactorGraph asia = BifFormat::read(kAsia);
  const InferenceResult want = BruteForce().run(asia);
  std::string in = kAsia;
  for (const char* ext : {".xmlbif", ".uai", ".fg", ".xml", ".bif"}) {
    const std::string out = (dir.path() / (std::string("asia") + ext)).string();
    const auto r = runCli("convert " + in + " " + out + " --json");
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["variables"], 8);
    EXPECT_EQ(j["output"], out);
    const FactorGraph g = readModelFile(out);
    EXPECT_TRUE(g.equals(asia, 1e-12)) << out;
    EXPECT_LT(maxMarginalDiff(BruteForce().run(g).marginals, want.marginals), 1e-12);
    in = out;
  }
  // --to overrides the extension.
  const std::string named = (dir.path() / "asia.model").string();
  ASSERT_EQ(runCli("convert " + kAsia + " " + named + " --to xmlbif").status, 0);
  EXPECT_TRUE(readModelFile(named, ModelFormat::XmlBif).equals(asia, 0.0));
  const auto text = runCli("convert " + named + " " + (dir.path() / "b.bif").string() + " --from xmlbif");
  EXPECT_EQ(text.status, 0) << text.out;
  EXPECT_NE(text.out.find("(bif): 8 variables, 8 factors"), std::string::npos) << text.out;
}

TEST(ConvertCommand, GroundThenInferByNames) {
  testing::TempDir dir("loci-convert-ground");
  const std::string uai = (dir.path() / "scene.uai").string();
  const std::string dotPath = (dir.path() / "scene.dot").string();
  const auto g = runCli("ground " + kSrc + "/models/spatial_axioms.loci --instances " + kSrc +
                        "/tests/dsl/data/scene3.json --out " + uai + " --dot " + dotPath);
  ASSERT_EQ(g.status, 0) << g.out;
  const std::string evidence = dir.write("e.json", R"j({"On(A,B)": 1})j");
  const auto r = runCli("infer " + uai + " --evidence " + evidence + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(double(j["marginals"]["On(A,B)"][1]), 1.0);
  EXPECT_TRUE(j["marginals"].contains("In(A,C)")) << r.out;
  // Each factor is labelled with its axiom, bindings and source line.
  const std::string dot = readText(dotPath);
  EXPECT_TRUE(std::regex_search(dot, std::regex(R"(f0 \[shape=box.*label="ax\w+\(x=\w, y=\w\)\\nspatial_axioms\.loci:\d+"\])")))
      << dot.substr(0, 600);
}

TEST(ConvertCommand, DotIsABipartiteGraphThatGraphvizRenders) {
  testing::TempDir dir("loci-convert-dot");
  const std::string dotPath = (dir.path() / "asia.dot").string();
  ASSERT_EQ(runCli("convert " + kAsia + " " + dotPath).status, 0);
  const std::string dot = readText(dotPath);
  EXPECT_EQ(dot.rfind("graph \"asia\" {", 0), 0u) << dot;
  const FactorGraph asia = BifFormat::read(kAsia);
  // One node per variable and factor, one edge per (factor, scope variable).
  std::size_t edges = 0;
  for (const Factor& f : asia.factors()) edges += f.arity();
  const auto count = [&](const std::regex& re) {
    return static_cast<std::size_t>(std::distance(std::sregex_iterator(dot.begin(), dot.end(), re), std::sregex_iterator()));
  };
  EXPECT_EQ(count(std::regex(R"(\n  v\d+ \[shape=ellipse)")), asia.numVariables());
  EXPECT_EQ(count(std::regex(R"(\n  f\d+ \[shape=box)")), asia.numFactors());
  EXPECT_EQ(count(std::regex(R"(\n  f\d+ -- v\d+;)")), edges);
  EXPECT_NE(dot.find("label=\"dyspnoea (3)\""), std::string::npos);
  if (viz::GraphvizRenderer::find("dot").empty()) GTEST_SKIP() << "Graphviz is not installed";
  const std::string svg = (dir.path() / "asia.svg").string();
  EXPECT_EQ(testing::runCommand("dot -Tsvg " + dotPath + " -o " + svg).exitCode, 0);
  EXPECT_NE(readText(svg).find("<svg"), std::string::npos);
}

TEST(ConvertCommand, RefusalsHaveTheirExitCodes) {
  testing::TempDir dir("loci-convert-bad");
  const std::string out = (dir.path() / "x.bif").string();
  // A Markov network cannot be a BIF: a model error, exit 1, saying why.
  const auto markov = runCli("convert " + kSrc + "/tests/fuzz/seeds/fg/chain.fg " + out);
  EXPECT_EQ(markov.status, 1) << markov.out;
  EXPECT_NE(markov.out.find("loci: error: BIF: the factor graph is not a Bayesian network"), std::string::npos)
      << markov.out;
  // A malformed input names file:line:column.
  const std::string bad = dir.write("bad.bif", "variable a { type discrete [ 2 ] { x, y }; }\nprobability ( a ) { table 0.5 0.6; }\n");
  const auto malformed = runCli("convert " + bad + " " + out);
  EXPECT_EQ(malformed.status, 1);
  EXPECT_NE(malformed.out.find(bad + ":2:21: the probability of 'a': its table sums to 1.1"), std::string::npos)
      << malformed.out;
  // Usage errors: exit 2.
  EXPECT_EQ(runCli("convert " + kAsia + " " + (dir.path() / "x.txt").string()).status, 2);
  EXPECT_EQ(runCli("convert " + kAsia + " " + out + " --to png").status, 2);
  EXPECT_EQ(runCli("convert " + kAsia + " " + out + " --from dot").status, 2);
  EXPECT_EQ(runCli("convert " + (dir.path() / "missing.bif").string() + " " + out).status, 2);
  EXPECT_EQ(runCli("convert").status, 2);
  const auto help = runCli("convert --help");
  EXPECT_EQ(help.status, 0);
  for (const char* opt : {"--to", "--from", "--json", "--max-model-memory"}) EXPECT_NE(help.out.find(opt), std::string::npos);
}

}  // namespace
}  // namespace loci
