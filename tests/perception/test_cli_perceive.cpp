// `loci perceive`: JSON output on an example and the error message for bad input.
#include <gtest/gtest.h>

#include "tests/support/run_command.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

using loci::testing::CliRun;
using loci::testing::runCli;

TEST(CliPerceive, JsonForTheBookInTheBox) {
  const std::string file = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/book_in_box_on_table.json";
  const CliRun r = runCli("perceive " + file + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["relations"].size(), 8u);
  bool found = false;
  for (const auto& rel : j["relations"]) {
    if (rel["relation"] == "In" && rel["args"][0] == "book" && rel["args"][1] == "box") {
      found = true;
      EXPECT_GT(rel["perceived"].get<double>(), 0.95);
      EXPECT_EQ(rel["source"], "geometry");
    }
  }
  EXPECT_TRUE(found);
}

TEST(CliPerceive, BadInputNamesTheJsonPath) {
  const auto path = std::filesystem::temp_directory_path() / "loci_cli_bad_scene.json";
  {
    std::ofstream out(path);
    out << R"({"objects": [{"id": "A", "geometry": {"type": "box", "size": [1, 0, 1]}, "pose": {"position": [0, 0, 0]}}]})";
  }
  const CliRun r = runCli("perceive " + path.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("loci: error: /objects/0/geometry/size/1:"), std::string::npos) << r.out;
  std::filesystem::remove(path);
}

}  // namespace
