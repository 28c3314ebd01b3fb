// The CLI's exit statuses: usage errors (what CLI11 rejects, a missing input file named
// on the command line) print "loci: error: ..." and exit 2; model and data errors exit
// 1; --help and --version exit 0. tests/cli/test_cli_convention.cpp walks every command.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/cli_expect.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

using testing::cli;
using testing::expectUsageError;
using testing::runCommand;

const std::string kAxioms = std::string(LOCI_SOURCE_DIR) + "/models/spatial_axioms.loci";

TEST(ExitCodes, UsageErrorsExitTwo) {
  expectUsageError("", "subcommand");
  expectUsageError("frobnicate", "unknown subcommand 'frobnicate'");
  expectUsageError("--no-such-flag", "unknown option '--no-such-flag'");
  expectUsageError("check --no-such-flag " + kAxioms, "--no-such-flag");
  // An existing file: a missing one would be the usage error named first.
  expectUsageError("search plan " + kAxioms + " --no-such-flag", "--no-such-flag");
  expectUsageError("search plan", "required");
  expectUsageError("infer", "required");
  // The model file exists (CLI11 checks that first); the option is what is wrong.
  expectUsageError("infer " + kAxioms + " --method nosuch", "nosuch");
  expectUsageError("infer " + kAxioms + " --damping", "--damping");
  expectUsageError("search plan " + kAxioms + " --depth many", "many");
  expectUsageError("search plan /nonexistent/x.json", "no such file: '/nonexistent/x.json'");
  expectUsageError("infer /nonexistent/x.uai", "no such file: '/nonexistent/x.uai'");
}

TEST(ExitCodes, ModelAndDataErrorsExitOne) {
  const testing::TempDir dir("loci-exit-codes");
  const std::string model = dir.write("bad.loci", "var Foo(x: Thing) : bool\nfactor Foo(x) ~ ;\n");
  const auto bad = runCommand(cli() + " check " + model);
  EXPECT_EQ(bad.exitCode, 1) << bad.err;
  EXPECT_NE(bad.err.find(model + ":"), std::string::npos) << bad.err;

  const std::string uai = dir.write("bad.uai", "MARKOV\n2\n2 2\n1\n2 0 7\n");
  const auto data = runCommand(cli() + " infer " + uai);
  EXPECT_EQ(data.exitCode, 1) << data.err;
  EXPECT_EQ(data.err.rfind("loci: error: ", 0), 0u) << data.err;

  const std::string json = dir.write("bad.json", "{\"rooms\": 3}");
  const auto problem = runCommand(cli() + " search plan " + json);
  EXPECT_EQ(problem.exitCode, 1) << problem.err;
  EXPECT_EQ(problem.err.rfind("loci: error: ", 0), 0u) << problem.err;
}

TEST(ExitCodes, HelpAndVersionExitZero) {
  const auto help = runCommand(cli() + " check --help");
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_NE(help.out.find("check"), std::string::npos);
  const auto version = runCommand(cli() + " --version");
  EXPECT_EQ(version.exitCode, 0) << version.err;
  EXPECT_NE(version.out.find("loci"), std::string::npos);
}

}  // namespace
}  // namespace loci
