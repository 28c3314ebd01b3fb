// The one CLI convention (docs/cli.md), walked over every subcommand that `loci --help`
// lists, recursively: --help exits 0, an unknown flag is a usage error (exit 2,
// "loci: error: ..."), and a missing input file named on the command line is a usage
// error too. The table of how each command is given a missing file must name exactly
// the commands the help lists, so a new command cannot skip the walk.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_expect.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

using testing::cli;
using testing::expectUsageError;
using testing::runCommand;

const std::string kSrc = LOCI_SOURCE_DIR;
const std::string kAxioms = kSrc + "/models/spatial_axioms.loci";
const std::string kScene = kSrc + "/examples/scenes/mug_on_table.json";
const std::string kMissing = "/nonexistent/loci-missing-input.json";

// The subcommands a --help text lists (CLI11: a "Subcommands:" section, one per line).
std::vector<std::string> listedSubcommands(const std::string& help) {
  std::vector<std::string> out;
  std::istringstream in(help);
  std::string line;
  bool inSection = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
      inSection = true;
      continue;
    }
    if (!inSection) continue;
    if (line.empty() || line[0] != ' ') break;
    std::istringstream words(line);
    std::string name;
    words >> name;
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

// Every leaf command ("check", "search plan", ...), from the help texts.
std::vector<std::string> leafCommands(const std::string& prefix = "") {
  const auto help = runCommand(cli() + " " + prefix + " --help");
  EXPECT_EQ(help.exitCode, 0) << prefix << ": " << help.err;
  const auto subs = listedSubcommands(help.out);
  if (subs.empty()) return {prefix};
  std::vector<std::string> out;
  for (const auto& s : subs)
    for (const auto& leaf : leafCommands(prefix.empty() ? s : prefix + " " + s)) out.push_back(leaf);
  return out;
}

// How each command is given a missing input file (with its other required arguments
// valid); "" for the commands that read no input file named on the command line.
const std::map<std::string, std::string>& missingInputArgs() {
  static const std::map<std::string, std::string> args{
      {"check", kMissing},
      {"ground", kAxioms + " --instances " + kMissing},
      {"query", kAxioms + " --instances " + kMissing},
      {"infer", kMissing},
      {"convert", kMissing + " /tmp/loci-never-written.uai"},
      {"learn", kAxioms + " --data " + kMissing + " --out /tmp/loci-never-written.yaml"},
      {"sample", kAxioms + " --instances " + kMissing + " --out /tmp/loci-never-written.json"},
      {"density", kMissing + " --trajector mug --landmark table"},
      {"kb", "--kb " + kMissing},
      {"map demo", ""},
      {"map run", "--kb " + kMissing + " --instances " + kSrc + "/examples/map/instances-example.json"},
      {"perceive", kMissing},
      {"scene", kMissing},
      {"physics compare", kMissing + " --model " + kMissing},
      {"physics describe", kMissing + " --model " + kMissing},
      {"physics evaluate", kMissing + " --relation FOR"},
      {"physics features", ""},
      {"physics learn", kMissing + " --relation FOR --out /tmp/loci-never-written.yaml"},
      {"physics simulate", ""},
      {"plans", "--floorplan " + kMissing + " --data /tmp/loci-never-1.json --instances /tmp/loci-never-2.json"},
      {"search plan", kMissing},
      {"search simulate", ""},
      {"search problem", "--map " + kMissing + " --target mug"},
      {"search run", "--plan " + kMissing + " --target mug"},
  };
  return args;
}

TEST(CliConvention, TheWalkCoversEveryListedCommand) {
  const auto leaves = leafCommands();
  EXPECT_GE(leaves.size(), 20u);
  std::set<std::string> listed(leaves.begin(), leaves.end()), tabled;
  for (const auto& [command, args] : missingInputArgs()) tabled.insert(command);
  EXPECT_EQ(listed, tabled) << "a command is missing from missingInputArgs(), or it lists one no longer there";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, from.size(), to);
  return s;
}

TEST(CliConvention, EveryCommandHasHelpAndRefusesAnUnknownFlag) {
  for (const auto& command : leafCommands()) {
    SCOPED_TRACE(command);
    const auto help = runCommand(cli() + " " + command + " --help");
    EXPECT_EQ(help.exitCode, 0) << help.err;
    EXPECT_NE(help.out.find("Usage:"), std::string::npos) << help.out;
    // Alone, CLI11 may name a missing required argument first: still a usage error.
    expectUsageError(command + " --no-such-flag", "");
    // With its required arguments (any existing file passes the parse), the flag is named.
    const auto it = missingInputArgs().find(command);
    const std::string args = command == "physics simulate" ? "--scenes 1 --out /tmp/loci-never-written.jsonl"
                             : it == missingInputArgs().end() ? ""
                                                              : replaced(it->second, kMissing, kAxioms);
    expectUsageError(command + " " + args + " --no-such-flag", "--no-such-flag");
  }
}

TEST(CliConvention, AMissingInputFileIsAUsageError) {
  for (const auto& [command, args] : missingInputArgs())
    if (!args.empty()) expectUsageError(command + " " + args, kMissing);
}

TEST(CliConvention, ADirectoryGivenAsAnInputFileIsAUsageError) {
  expectUsageError("check " + kSrc + "/models", "is a directory");
  expectUsageError("search plan " + kSrc + "/examples", "is a directory");
}

TEST(CliConvention, ARoomAndFileValueIsCheckedLikeAFile) {
  const std::string map = kSrc + "/examples/search/office_map.json";
  expectUsageError("search problem --map " + map + " --target mug --scene area0=" + kMissing, kMissing);
  expectUsageError("search problem --map " + map + " --target mug --scene nowhere", "expected ROOM=PERCEPTION.json");
  const std::string run = "map run --kb " + kSrc + "/kb/default/conceptual-map.yaml --instances " + map;
  expectUsageError(run + " --scene area0=" + kMissing, kMissing);
  expectUsageError(run + " --scene nowhere", "expected ROOM=PERCEPTION.json");
}

TEST(CliConvention, AMissingFileNamedInsideAnInputIsAModelOrDataError) {
  // The file on the command line exists; the one it includes does not: that is the
  // input's content, so exit 1 with the include's position.
  const testing::TempDir dir("loci-cli-convention");
  const std::string model = dir.write("m.loci", "include \"nowhere.loci\";\n");
  const auto r = runCommand(cli() + " check " + model);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(model + ":1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nowhere.loci"), std::string::npos) << r.err;
}

TEST(CliConvention, MethodNamesAreTheSameEverywhere) {
  // brute is accepted wherever the engine's enumeration is; bf is refused with a hint.
  const auto q = runCommand(cli() + " query " + kAxioms + " --instances " + kScene + " --method bf");
  EXPECT_EQ(q.exitCode, 2) << q.err;
  EXPECT_NE(q.err.find("'bf' is now called 'brute'"), std::string::npos) << q.err;
  expectUsageError("learn " + kAxioms + " --data " + kScene + " --out /tmp/x.yaml --inference brute",
                   "cannot run 'brute' (expected jt, bp)");
  expectUsageError("learn " + kAxioms + " --data " + kScene + " --out /tmp/x.yaml --inference nosuch",
                   "unknown method 'nosuch'");
}

}  // namespace
}  // namespace loci
