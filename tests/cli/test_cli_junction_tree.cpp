// The junction tree on the command line (docs/cli.md): a refused tree's message ends
// with what to do, and --progress draws a bar on stderr, never on stdout, without
// changing the answer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "engine/io/uai_format.h"
#include "tests/support/random_models.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

using testing::cli;
using testing::runCommand;

const std::string kSrc = LOCI_SOURCE_DIR;

class JunctionTreeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::RandomModels rm(11);
    UaiFormat::writeFile(grid_, rm.grid(4, 4));
  }
  testing::TempDir tmp_{"loci-cli-jt"};
  const std::string grid_ = (tmp_.path() / "grid.uai").string();
};

TEST_F(JunctionTreeCli, ARefusedCliqueSuggestsBpOrARaisedLimit) {
  const auto r = runCommand(cli() + " infer " + grid_ + " --max-clique 4");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("loci: error: junction tree: the largest clique table would have"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(try --method bp, or raise --max-clique)\n"), std::string::npos) << r.err;
  // The hint's advice works: bp runs, and so does a raised limit.
  EXPECT_EQ(runCommand(cli() + " infer " + grid_ + " --max-clique 4 --method bp").exitCode, 0);
  EXPECT_EQ(runCommand(cli() + " infer " + grid_ + " --max-clique 1e6").exitCode, 0);

  const auto q = runCommand(cli() + " query " + kSrc + "/models/spatial_axioms.loci --instances " + kSrc +
                            "/tests/dsl/data/scene3.json --max-clique 2 --json");
  EXPECT_EQ(q.exitCode, 1) << q.err;
  const auto e = nlohmann::json::parse(q.err)["error"];
  EXPECT_EQ(e["kind"], "model");
  const std::string message = e["message"], hint = "(try --method bp, or raise --max-clique)";
  ASSERT_GE(message.size(), hint.size());
  EXPECT_EQ(message.substr(message.size() - hint.size()), hint) << message;
}

TEST_F(JunctionTreeCli, ProgressGoesToStderrAndLeavesTheAnswerAlone) {
  const auto plain = runCommand(cli() + " infer " + grid_ + " --json --map");
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(plain.err.find("junction tree ["), std::string::npos) << "a small tree shows no progress: " << plain.err;
  const auto shown = runCommand(cli() + " infer " + grid_ + " --json --map --progress always");
  ASSERT_EQ(shown.exitCode, 0) << shown.err;
  EXPECT_NE(shown.err.find("loci: junction tree ["), std::string::npos) << shown.err;
  const auto last = shown.err.rfind("loci: junction tree [");
  const std::string tail = shown.err.substr(last);
  const auto slash = tail.find('/');
  ASSERT_NE(slash, std::string::npos) << tail;
  // The last line is the whole: done equals total.
  const std::string counts = tail.substr(tail.find("] ") + 2, tail.find(" table entries") - tail.find("] ") - 2);
  EXPECT_EQ(counts.substr(0, counts.find('/')), counts.substr(counts.find('/') + 1)) << tail;
  const auto a = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(shown.out);
  EXPECT_EQ(a["marginals"], b["marginals"]);
  EXPECT_EQ(a["map"], b["map"]);
  const auto never = runCommand(cli() + " infer " + grid_ + " --progress never");
  EXPECT_EQ(never.exitCode, 0);
  EXPECT_EQ(never.err.find("junction tree ["), std::string::npos) << never.err;
  EXPECT_NE(runCommand(cli() + " infer " + grid_ + " --progress sometimes").exitCode, 0);
  const auto query = runCommand(cli() + " query " + kSrc + "/models/spatial_axioms.loci --instances " + kSrc +
                                "/tests/dsl/data/scene3.json --progress always");
  EXPECT_EQ(query.exitCode, 0) << query.err;
  EXPECT_NE(query.err.find("loci: junction tree ["), std::string::npos) << query.err;
}

}  // namespace
}  // namespace loci
