// `loci density`: the object-search density from the CLI, on the example scenes: a
// distribution over the grid, its mode where the relation holds (on the table top, in
// the box), the picture, and errors for bad requests.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/png_inspect.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

using loci::testing::runCommand;

std::string scene(const std::string& name) { return std::string(LOCI_SOURCE_DIR) + "/examples/scenes/" + name; }

nlohmann::json densityJson(const std::string& args) {
  const auto r = runCommand(std::string(LOCI_CLI) + " density " + args + " --json");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(CliDensity, MugOnTheTableTop) {
  // The table: a 1.2 x 0.8 x 0.05 box centred at z = 0.7; the mug 0.1 m tall.
  const auto j = densityJson(scene("mug_on_table.json") + " --trajector mug --landmark table --resolution 16");
  const auto& v = j["values"];
  ASSERT_EQ(v.size(), 16u * 16u * 16u);
  double total = 0;
  for (double x : v) {
    EXPECT_GE(x, 0.0);
    total += x;
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
  const auto c = j["most_likely"]["centre"];
  const double cell = (j["grid"]["upper"][2].get<double>() - j["grid"]["lower"][2].get<double>()) / 16;
  EXPECT_NEAR(c[2].get<double>(), 0.725 + 0.05, cell);  // resting on the top surface
  EXPECT_LT(std::abs(c[0].get<double>()), 0.6);
  EXPECT_LT(std::abs(c[1].get<double>()), 0.4);
  EXPECT_NEAR(j["mean"][2].get<double>(), 0.775, 2 * cell);
  EXPECT_GT(j["most_likely"]["p"].get<double>(), 0.0);
}

TEST(CliDensity, BookInTheBoxAndItsPicture) {
  loci::testing::TempDir dir("loci_density");
  const std::string png = (dir.path() / "in.png").string();
  const auto j = densityJson(scene("book_in_box_on_table.json") + " --relation In --trajector book --landmark box --png " + png);
  ASSERT_TRUE(loci::testing::inspectPng(png).valid);
  // The mean lies inside the box's bounding box (the grid spans it plus margins).
  const auto lo = j["grid"]["lower"], hi = j["grid"]["upper"];
  for (int a = 0; a < 3; ++a) {
    const double m = j["mean"][a].get<double>();
    EXPECT_GT(m, lo[a].get<double>() + 0.1) << a;
    EXPECT_LT(m, hi[a].get<double>() - 0.1) << a;
  }
}

TEST(CliDensity, BadRequestsAreErrors) {
  const std::string f = scene("mug_on_table.json");
  // Option values that do not fit the scene or the command are usage errors (docs/cli.md).
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {f + " --trajector cup --landmark table", "--trajector"},
           {f + " --trajector mug --landmark mug", "--landmark"},
           {f + " --trajector mug --landmark table --relation On_t", "--relation"},
           {f + " --trajector mug --landmark table --resolution 1", "--resolution"}}) {
    const auto r = runCommand(std::string(LOCI_CLI) + " density " + args);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_NE(r.err.find("loci: error: " + option + ": "), std::string::npos) << args << ": " << r.err;
  }
  // An object without geometry is the scene's content: a data error.
  const auto r = runCommand(std::string(LOCI_CLI) + " density " + scene("observations_only.json") +
                            " --trajector A --landmark B");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error: density:"), std::string::npos) << r.err;
}

}  // namespace
