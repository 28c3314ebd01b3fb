// readModelFile / writeModelFile across every format: random Bayesian networks written
// and read back in uai, fg, bif and xmlbif equal within 1e-12 (names kept, by the names
// sidecar for uai and fg), the sidecar's own refusals, and findBayesNet's answers.
#include "engine/io/model_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/base/error.h"
#include "engine/io/bayes_net_structure.h"
#include "engine/io/model_names.h"
#include "tests/support/random_models.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

namespace fs = std::filesystem;

TEST(ModelFileFormats, RandomNetworksRoundTripInEveryFormat) {
  testing::TempDir dir("loci-formats");
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    testing::RandomModels r(seed, {.minCard = 2, .maxCard = 3, .zeroProbability = 0.1});
    const FactorGraph g = r.bayesNet(r.uniform(1, 6), 2);
    for (const char* ext : {".uai", ".fg", ".bif", ".xmlbif", ".xml"}) {
      const std::string path = (dir.path() / ("m" + std::to_string(seed) + ext)).string();
      writeModelFile(path, g);
      EXPECT_TRUE(readModelFile(path).equals(g, 1e-12)) << path;
    }
  }
}

TEST(ModelFileFormats, NamesSidecarIsWrittenOnlyForNamedGraphs) {
  testing::TempDir dir("loci-sidecar");
  const std::string path = (dir.path() / "m.uai").string();
  testing::RandomModels r(7);
  const FactorGraph named = r.bayesNet(4, 2);
  writeModelFile(path, named);
  ASSERT_TRUE(fs::exists(ModelNames::sidecarPath(path)));
  EXPECT_TRUE(readModelFile(path).equals(named, 1e-12));
  EXPECT_EQ(readModelFile(path).variable(0).name(), "b0");
  // Positional names: no sidecar, and the stale one is removed.
  FactorGraph plain;
  plain.addVariable(Variable("0", 2));
  plain.addFactor(Factor({0}, {2}, {1.0, 3.0}));
  writeModelFile(path, plain);
  EXPECT_FALSE(fs::exists(ModelNames::sidecarPath(path)));
  EXPECT_TRUE(readModelFile(path).equals(plain, 1e-12));
}

TEST(ModelFileFormats, SidecarThatDoesNotFitIsADataError) {
  testing::TempDir dir("loci-sidecar-bad");
  const std::string path = (dir.path() / "m.fg").string();
  FactorGraph g;
  g.addVariable(Variable("0", 2));
  g.addVariable(Variable("1", 3));
  g.addFactor(Factor({0, 1}, {2, 3}, {1, 2, 3, 4, 5, 6}));
  writeModelFile(path, g);
  auto refusal = [&](const std::string& sidecar) {
    dir.write("m.fg.names.json", sidecar);
    try {
      readModelFile(path);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string at = ModelNames::sidecarPath(path) + ": ";
  EXPECT_EQ(refusal(R"({"format": "loci-names/1", "variables": [{"name": "a", "states": ["x", "y"]}]})"),
            at + "/variables: expected 2 values, got 1");
  EXPECT_EQ(refusal(R"({"format": "loci-names/1", "variables": [{"name": "a", "states": ["x", "y"]},
                        {"name": "a", "states": ["p", "q", "r"]}]})"),
            at + "/variables/1/name: variable name 'a' is given twice");
  EXPECT_EQ(refusal(R"({"format": "loci-names/1", "variables": [{"name": "a", "states": ["x", "x"]},
                        {"name": "b", "states": ["p", "q", "r"]}]})"),
            at + "/variables/0/states/1: state 'x' is given twice");
  EXPECT_EQ(refusal(R"({"format": "loci-names/2", "variables": []})"), at + "/format: expected \"loci-names/1\"");
  EXPECT_EQ(refusal(R"({"format": "loci-names/1", "variables": [{"name": "a", "states": ["x", "y"]},
                        {"name": "b", "states": ["p", "q", "r"]}]})"),
            "");
  EXPECT_EQ(readModelFile(path).variable(1).states()[2], "r");
}

TEST(ModelFileFormats, FindBayesNetPeelsFromTheSinks) {
  // x -> y, with y's CPT listed first and x the higher VarId.
  FactorGraph g;
  g.addVariable(Variable("y", 2));
  g.addVariable(Variable("x", 2));
  g.addFactor(Factor({0, 1}, {2, 2}, {0.9, 0.1, 0.2, 0.8}));  // P(y | x), y fastest
  g.addFactor(Factor({1}, {2}, {0.3, 0.7}));
  const BayesNetStructure bn = findBayesNet(g);
  ASSERT_TRUE(bn.isBayesNet()) << bn.refusal;
  EXPECT_EQ(bn.child, (std::vector<VarId>{0, 1}));
  // Unnormalised over y: refused, naming the factor.
  g.setFactor(0, Factor({0, 1}, {2, 2}, {0.9, 0.2, 0.2, 0.8}));
  const BayesNetStructure no = findBayesNet(g);
  EXPECT_FALSE(no.isBayesNet());
  EXPECT_NE(no.refusal.find("factor 0 (over y, x)"), std::string::npos) << no.refusal;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    testing::RandomModels r(seed);
    EXPECT_TRUE(findBayesNet(r.bayesNet(r.uniform(1, 8), 3)).isBayesNet()) << seed;
  }
}

TEST(ModelFileFormats, FormatsByNameAndExtension) {
  EXPECT_EQ(modelFormatOf("a/b.xml"), ModelFormat::XmlBif);
  EXPECT_EQ(modelFormatNamed("bif"), ModelFormat::Bif);
  EXPECT_EQ(modelFormatName(ModelFormat::Fg), "fg");
  EXPECT_THROW(modelFormatNamed("dot"), InvalidArgument);
  EXPECT_THROW(modelFormatOf("x.net"), FormatError);
}

}  // namespace
}  // namespace loci
