#include <gtest/gtest.h>

#include "tests/support/run_command.h"
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>

namespace loci {
namespace {

using loci::testing::CliRun;
using loci::testing::runCli;

const std::string kDefault = std::string(LOCI_SOURCE_DIR) + "/kb/default/conceptual-map.yaml";
const std::string kSite = std::string(LOCI_SOURCE_DIR) + "/examples/map/site-example.yaml";

TEST(CliKb, JsonTracesValuesToTheirFiles) {
  const CliRun r = runCli("kb --kb " + kDefault + " " + kSite +
                    " --key connectivity/hallway/kitchen --key objects/classes/computer/given/doubleoffice"
                    " --key connectivity/bathroom/kitchen --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["categories"].size(), 11u);
  EXPECT_EQ(j["properties"]["appearance"].size(), 7u);
  EXPECT_EQ(j["object_classes"].size(), 6u);
  EXPECT_EQ(j["provenance"]["connectivity/hallway/kitchen"]["file"], kDefault);
  EXPECT_EQ(j["provenance"]["connectivity/hallway/kitchen"]["value"], "0.5");
  EXPECT_EQ(j["provenance"]["objects/classes/computer/given/doubleoffice"]["file"], kSite);
  EXPECT_EQ(j["provenance"]["connectivity/bathroom/kitchen"]["via_default"], true);
  // The site's expected count of 2 computers: P(at least one) = 1 - e^-2.
  EXPECT_NEAR(j["presence_given_category"]["computer"]["doubleoffice"].get<double>(), 1 - std::exp(-2.0), 1e-12);
  EXPECT_EQ(j["presence_given_category"].size(), 6u);
  EXPECT_EQ(j["presence_given_category"]["book"].size(), 11u);
}

TEST(CliKb, BadFileIsALociErrorWithThePath) {
  const std::string bad = ::testing::TempDir() + "/loci_bad_kb.yaml";
  FILE* f = std::fopen(bad.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("connectivity:\n  hallway: {garage: 1}\n", f);
  std::fclose(f);
  const CliRun r = runCli("kb --kb " + kDefault + " " + bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("loci: error: " + bad + ":2: connectivity/hallway/garage: unknown room category"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(runCli("kb --help").status, 0);
}

}  // namespace
}  // namespace loci
