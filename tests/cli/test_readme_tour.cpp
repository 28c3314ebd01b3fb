// The README's tour: every `$L ...` line of its first shell block runs from the source
// tree and exits 0, so the first thing a user copies keeps working. Outputs under out/
// go to a scratch folder; lines reading ../shared are skipped when it is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

std::vector<std::string> tourLines() {
  std::ifstream in(std::string(LOCI_SOURCE_DIR) + "/README.md");
  std::vector<std::string> out;
  std::string line;
  bool inTour = false;
  while (std::getline(in, line)) {
    if (line.rfind("L=build/cli/loci", 0) == 0) inTour = true;
    else if (inTour && line.rfind("```", 0) == 0) break;
    else if (inTour && line.rfind("$L ", 0) == 0) out.push_back(line.substr(3));
  }
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

TEST(ReadmeTour, EveryCommandRuns) {
  const std::vector<std::string> lines = tourLines();
  ASSERT_GE(lines.size(), 8u) << "the README's tour block was not found";
  loci::testing::TempDir tmp("loci-readme");
  const bool shared = std::filesystem::exists(std::string(LOCI_SOURCE_DIR) + "/../shared/benchmarks");
  for (const std::string& args0 : lines) {
    if (args0.find("../shared") != std::string::npos && !shared) continue;
    const std::string args = replaceAll(args0, " out/", " " + tmp.path().string() + "/");
    const auto r = loci::testing::runCommand("cd " + std::string(LOCI_SOURCE_DIR) + " && " + LOCI_CLI + " " + args +
                                             " > /dev/null");
    EXPECT_EQ(r.exitCode, 0) << "loci " << args0 << "\n" << r.err;
  }
}

}  // namespace
