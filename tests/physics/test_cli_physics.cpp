// `loci physics simulate` and `loci physics features`: output files, JSON summary,
// progress on stderr, the same file on 1 and 2 threads, --resume, and option errors.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

using loci::testing::runCommand;

std::string cli() { return LOCI_CLI; }

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliPhysics, SimulateWritesTheSameDataOnOneAndTwoThreads) {
  const loci::testing::TempDir dir("loci-cli-physics");
  const std::string base = cli() + " physics simulate --scenes 2 --seed 5 --min-objects 2 --max-objects 2 --relations FOR,SUP";
  const std::string one = (dir.path() / "one.jsonl").string(), two = (dir.path() / "two.jsonl").string();
  const std::string csv = (dir.path() / "two.csv").string();
  const auto r1 = runCommand(base + " --threads 1 --out " + one);
  ASSERT_EQ(r1.exitCode, 0) << r1.err;
  EXPECT_NE(r1.out.find("simulated 2 scenes"), std::string::npos) << r1.out;
  EXPECT_NE(r1.err.find("simulate ["), std::string::npos) << r1.err;  // the progress bar
  const auto r2 = runCommand(base + " --threads 2 --json --out " + two + " --csv " + csv);
  ASSERT_EQ(r2.exitCode, 0) << r2.err;
  const auto j = nlohmann::json::parse(r2.out);
  EXPECT_EQ(j["scenes"], 2);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["pairs"].get<int>(), 2 * 4 - 4 * j["unsettled"].get<int>());  // 2 objects: 4 pairs per scene
  EXPECT_GT(j["pairs_per_second"].get<double>(), 0.0);
  EXPECT_EQ(slurp(one), slurp(two));
  std::istringstream lines(slurp(two));
  std::string line;
  std::size_t n = 0;
  while (std::getline(lines, line)) ++n;
  EXPECT_EQ(n, 3u);  // the header and one line per scene
  EXPECT_EQ(slurp(csv).rfind("scene,o,o2,type_o,type_o2,FOR,", 0), 0u);
}

TEST(CliPhysics, ResumeContinuesAnInterruptedRunToTheSameFile) {
  const loci::testing::TempDir dir("loci-cli-physics-resume");
  const std::string base = cli() + " physics simulate --seed 3 --min-objects 2 --max-objects 3 --relations FOR,SUP";
  const std::string full = (dir.path() / "full.jsonl").string(), part = (dir.path() / "part.jsonl").string();
  ASSERT_EQ(runCommand(base + " --scenes 6 --quiet --out " + full).exitCode, 0);
  ASSERT_EQ(runCommand(base + " --scenes 3 --quiet --out " + part).exitCode, 0);
  const auto r = runCommand(base + " --scenes 6 --resume --out " + part);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("resumed at scene 3 of 6: simulated 3 scenes"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("simulate: resumed at 3/6 scenes"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(part), slurp(full));
  // Stopped while writing scene 5: its cut line is dropped and written again.
  const std::string whole = slurp(full);
  std::ofstream(part, std::ios::trunc) << whole.substr(0, whole.size() - 40);
  const auto j = runCommand(base + " --scenes 6 --resume --json --out " + part);
  ASSERT_EQ(j.exitCode, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["first_scene"], 5);
  EXPECT_EQ(slurp(part), whole);
  // Another seed: a data error naming it; the file is left as it was.
  const auto other = runCommand(cli() + " physics simulate --seed 4 --min-objects 2 --max-objects 3 --relations FOR,SUP"
                                        " --scenes 6 --resume --out " + part);
  EXPECT_EQ(other.exitCode, 1);
  EXPECT_NE(other.err.find("seed: 3 in the file, 4 here"), std::string::npos) << other.err;
  EXPECT_EQ(slurp(part), whole);
}

TEST(CliPhysics, OptionErrorsAreNamed) {
  const loci::testing::TempDir dir("loci-cli-physics-errors");
  const std::string out = " --out " + (dir.path() / "x.jsonl").string();
  const auto bad = runCommand(cli() + " physics simulate --scenes 1 --relations FOO" + out);
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE((bad.out + bad.err).find("unknown relation 'FOO'"), std::string::npos) << bad.err;
  const auto badType = runCommand(cli() + " physics simulate --scenes 1 --exclude-type teapot" + out);
  EXPECT_NE(badType.exitCode, 0);
  EXPECT_NE((badType.out + badType.err).find("unknown object type 'teapot'"), std::string::npos) << badType.err;
  const auto all = runCommand(cli() +
                              " physics simulate --scenes 1 --exclude-type box,cylinder,sphere,polyhedron,hollow-box,"
                              "hollow-polyhedron" + out);
  EXPECT_NE(all.exitCode, 0);
  const auto noDir = runCommand(cli() + " physics simulate --scenes 1 --quiet --out /nonexistent-dir/x.jsonl");
  EXPECT_EQ(noDir.exitCode, 1);
  EXPECT_NE(noDir.err.find("cannot write the relation data file"), std::string::npos) << noDir.err;
}

TEST(CliPhysics, FeaturesListsAll93) {
  const auto r = runCommand(cli() + " physics features --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 93u);
  EXPECT_EQ(j[80]["index"], 81);
  EXPECT_EQ(j[80]["name"], "containment");
  const auto md = runCommand(cli() + " physics features --markdown");
  EXPECT_NE(md.out.find("| 40 | `sep` |"), std::string::npos);
}

}  // namespace
