// --evidence VAR=STATE and evidence files on loci infer and loci query (docs/cli.md):
// clamps by name or id and state by name or index agree with brute-force enumeration on
// small random models; the command line overrides the file; unknown names and
// conflicting states are usage errors that list what is valid.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "engine/exact/brute_force.h"
#include "engine/io/uai_format.h"
#include "tests/support/random_models.h"
#include "tests/support/cli_expect.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

using testing::cli;
using testing::runCommand;

const std::string kSrc = LOCI_SOURCE_DIR;
const std::string kAxioms = kSrc + "/models/spatial_axioms.loci";
const std::string kScene3 = kSrc + "/tests/dsl/data/scene3.json";

void expectUsageError(const std::string& args, const std::string& mention) {
  testing::expectUsageError(args, mention, "loci: error: --evidence: ");
}

nlohmann::json inferJson(const std::string& args) {
  const auto r = runCommand(cli() + " infer " + args + " --json");
  EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
  return r.exitCode == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

void expectMarginals(const nlohmann::json& j, const InferenceResult& want, const FactorGraph& g) {
  ASSERT_TRUE(j.contains("marginals"));
  for (VarId v = 0; v < g.numVariables(); ++v) {
    const auto& m = j["marginals"][g.variable(v).name()];
    ASSERT_EQ(m.size(), g.variable(v).card()) << v;
    for (std::size_t s = 0; s < m.size(); ++s) EXPECT_NEAR(m[s].get<double>(), want.marginals[v][s], 1e-9) << v;
  }
  EXPECT_NEAR(j["log_z"].get<double>(), *want.logZ, 1e-9);
}

class EvidenceOption : public ::testing::Test {
 protected:
  testing::TempDir tmp_{"loci-cli-evidence"};
};

TEST_F(EvidenceOption, ClampsAgreeWithBruteForceOnRandomModels) {
  for (unsigned seed : {1u, 2u, 3u}) {
    testing::RandomModels rm(seed);
    const FactorGraph g0 = rm.dense(6, 8, 3);
    const std::string uai = (tmp_.path() / ("m" + std::to_string(seed) + ".uai")).string();
    UaiFormat::writeFile(uai, g0);
    const FactorGraph g = UaiFormat::read(uai).graph;  // names "0", "1", ...
    Evidence e;
    const VarId a = rm.uniform(0, 2), b = rm.uniform(3, 5);
    const std::size_t sa = rm.uniform(0, g.variable(a).card() - 1), sb = rm.uniform(0, g.variable(b).card() - 1);
    e.clamp(a, sa);
    e.clamp(b, sb);
    const InferenceResult want = BruteForce().run(g, e);
    const std::string ev = " --evidence " + std::to_string(a) + "=" + std::to_string(sa) + " --evidence " +
                           std::to_string(b) + "=" + std::to_string(sb);
    for (const std::string method : {"jt", "brute"}) {
      SCOPED_TRACE(method + " seed " + std::to_string(seed));
      expectMarginals(inferJson(uai + ev + " --method " + method), want, g);
    }
    // A value given twice with the same state is no conflict.
    expectMarginals(inferJson(uai + ev + ev), want, g);
  }
}

TEST_F(EvidenceOption, TheCommandLineOverridesTheFile) {
  testing::RandomModels rm(7);
  const std::string uai = (tmp_.path() / "m.uai").string();
  UaiFormat::writeFile(uai, rm.chain(5));
  const FactorGraph g = UaiFormat::read(uai).graph;
  const std::string evid = tmp_.write("m.uai.evid", "2 0 1 3 1\n");  // 0=1, 3=1
  Evidence e;
  e.clamp(0, 1);
  e.clamp(3, 0);  // the command line's 3=0 replaces the file's 3=1
  const InferenceResult want = BruteForce().run(g, e);
  expectMarginals(inferJson(uai + " --evidence " + evid + " --evidence 3=0"), want, g);
  // The order on the command line does not matter: the file is read first.
  expectMarginals(inferJson(uai + " --evidence 3=0 --evidence " + evid), want, g);
  // Without the override the file's clamps hold.
  Evidence fileOnly;
  fileOnly.clamp(0, 1);
  fileOnly.clamp(3, 1);
  expectMarginals(inferJson(uai + " --evidence " + evid), BruteForce().run(g, fileOnly), g);
}

TEST_F(EvidenceOption, NamesComeBeforeIdsAndStateNamesBeforeIndices) {
  // A libDAI file whose labels are 5 and 7: "7" is the label, "0" (no such label) the id.
  const std::string fg = tmp_.write("two.fg", "1\n\n2\n5 7\n2 3\n6\n0 1\n1 2\n2 3\n3 4\n4 5\n5 6\n");
  const auto byLabel = inferJson(fg + " --evidence 7=2");
  const auto byId = inferJson(fg + " --evidence 1=2");  // id 1 is label 7
  ASSERT_TRUE(byLabel.contains("marginals"));
  EXPECT_EQ(byLabel["marginals"], byId["marginals"]);
  EXPECT_DOUBLE_EQ(byLabel["marginals"]["7"][2].get<double>(), 1.0);
  expectUsageError("infer " + fg + " --evidence 9=0", "no variable named '9'");
}

TEST_F(EvidenceOption, UnknownVariablesStatesAndConflictsAreUsageErrors) {
  const std::string uai = kSrc + "/examples/engine/sprinkler.uai";
  expectUsageError("infer " + uai + " --evidence rain=1", "the model has no variable named 'rain'");
  expectUsageError("infer " + uai + " --evidence 1=maybe", "variable '1' has no state 'maybe'; its states: 0, 1");
  expectUsageError("infer " + uai + " --evidence 1=0 --evidence 1=1", "variable '1' given two states, '0' and '1'");
  expectUsageError("infer " + uai + " --evidence =1", "expected VAR=STATE");
  expectUsageError("infer " + uai + " --evidence " + uai + ".evid --evidence " + uai + ".evid", "at most one evidence file");
  expectUsageError("query " + kAxioms + " --instances " + kScene3 + " --evidence 'On(A,B)=maybe'",
                   "variable 'On(A,B)' has no state 'maybe'; its states: false, true");
}

TEST_F(EvidenceOption, QueryTakesStateNamesAndFilesAlike) {
  const std::string base = "query " + kAxioms + " --instances " + kScene3 + " --query 'On(B,C)' --json";
  const auto byName = runCommand(cli() + " " + base + " --evidence 'On(A,B)=false'");
  ASSERT_EQ(byName.exitCode, 0) << byName.err;
  const auto byIndex = runCommand(cli() + " " + base + " --evidence 'On(A,B)=0' --method brute");
  ASSERT_EQ(byIndex.exitCode, 0) << byIndex.err;
  const std::string file = tmp_.write("ev.json", R"J({"On(A,B)": "false"})J");
  const auto byFile = runCommand(cli() + " " + base + " --evidence " + file);
  ASSERT_EQ(byFile.exitCode, 0) << byFile.err;
  const auto none = runCommand(cli() + " " + base);
  ASSERT_EQ(none.exitCode, 0) << none.err;
  const auto m = [](const testing::CommandResult& r) { return nlohmann::json::parse(r.out)["marginals"]["On(B,C)"]; };
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_NEAR(m(byName)[s].get<double>(), m(byIndex)[s].get<double>(), 1e-9);  // jt against enumeration
    EXPECT_DOUBLE_EQ(m(byName)[s].get<double>(), m(byFile)[s].get<double>());
  }
  // The clamp reaches the queried variable through the axioms.
  EXPECT_GT(std::abs(m(byName)[1].get<double>() - m(none)[1].get<double>()), 1e-6);
}

}  // namespace
}  // namespace loci
