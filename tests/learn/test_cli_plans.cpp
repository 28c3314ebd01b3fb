// The floor-plan use as a user runs it: `loci plans` writes labelled plans and their
// instances, `loci learn` learns phi_rc and the property models from them with the
// shipped model, and the learned layer stacks over the knowledge in the model commands.
// The learned values recover the knowledge's within 4 standard errors (log scale, as in
// test_floor_plans.cpp), and the layer's provenance says how.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci::testing {
namespace {

const std::string kSrc = LOCI_SOURCE_DIR;

TEST(LearnPlansCli, PlansThenLearnThenStack) {
  const TempDir dir("loci-learn-plans");
  const std::string data = (dir.path() / "plans.json").string(), in = (dir.path() / "plan.json").string(),
                    out = (dir.path() / "params.yaml").string(), kb = kSrc + "/kb/default/conceptual-map.yaml",
                    model = kSrc + "/models/object_properties.loci";
  const CliRun plans = runCli("plans --records 300 --seed 4 --data " + data + " --instances " + in);
  ASSERT_EQ(plans.status, 0) << plans.out;
  const CliRun learn = runCli("learn " + model + " --instances " + in + " --data " + data + " --kb " + kb +
                              " --symmetric connectivity --fix connectivity/hallway/hallway --out " + out);
  ASSERT_EQ(learn.status, 0) << learn.out;
  const YAML::Node y = YAML::LoadFile(out);
  EXPECT_EQ(y["provenance"]["source"].as<std::string>(), "learned");
  EXPECT_EQ(y["provenance"]["data"].as<std::string>(), data);
  EXPECT_EQ(y["provenance"]["records"].as<int>(), 300);
  // hallway/singleoffice is 1 in the knowledge, and the plan has many such doors.
  const double v = y["connectivity"]["hallway"]["singleoffice"].as<double>();
  const YAML::Node meta = y["provenance"]["values"]["connectivity/hallway/singleoffice"];
  EXPECT_EQ(meta["status"].as<std::string>(), "learned");
  EXPECT_EQ(meta["tied"].as<int>(), 2);
  const double se = meta["standard_error"].as<double>();
  EXPECT_LT(std::abs(std::log(v)) / (se / v), 4.0) << v << " +- " << se;
  EXPECT_EQ(y["connectivity"]["singleoffice"]["hallway"].as<double>(), v);  // one value per unordered pair
  EXPECT_EQ(y["provenance"]["values"]["connectivity/hallway/hallway"]["status"].as<std::string>(), "fixed");
  // The layer stacks over the knowledge like any parameter file.
  const CliRun check = runCli("check " + model + " --kb " + kb + " --kb " + out);
  EXPECT_EQ(check.status, 0) << check.out;
  // And in the knowledge base itself (so the map uses it): loci kb traces the value to it.
  const CliRun traced = runCli("kb --kb " + kb + " --kb " + out + " --json --key connectivity/hallway/singleoffice");
  ASSERT_EQ(traced.status, 0) << traced.out;
  const auto origin = nlohmann::json::parse(traced.out)["provenance"]["connectivity/hallway/singleoffice"];
  EXPECT_EQ(origin["file"], out);
  EXPECT_EQ(origin["layer"], 1);
  EXPECT_NEAR(std::stod(origin["value"].get<std::string>()), v, 1e-9 * v);
}

// --categories-only writes data and instances for models/room_topology.loci alone.
TEST(LearnPlansCli, CategoriesOnlyLearnsConnectivityWithTheTopologyModel) {
  const TempDir dir("loci-learn-plans-categories");
  const std::string data = (dir.path() / "plans.json").string(), in = (dir.path() / "plan.json").string(),
                    out = (dir.path() / "params.yaml").string(), kb = kSrc + "/kb/default/conceptual-map.yaml";
  const CliRun plans =
      runCli("plans --records 200 --seed 2 --categories-only --data " + data + " --instances " + in);
  ASSERT_EQ(plans.status, 0) << plans.out;
  const CliRun learn = runCli("learn " + kSrc + "/models/room_topology.loci --instances " + in + " --data " + data +
                              " --kb " + kb + " --symmetric connectivity --fix connectivity/hallway/hallway --out " + out);
  ASSERT_EQ(learn.status, 0) << learn.out;
  const YAML::Node y = YAML::LoadFile(out);
  EXPECT_EQ(y["provenance"]["records"].as<int>(), 200);
  EXPECT_GT(y["connectivity"]["hallway"]["singleoffice"].as<double>(), 0.0);
  EXPECT_FALSE(y["shape"]) << "the topology model has no property values";
}

TEST(LearnPlansCli, BadOutputPathIsAnError) {
  const CliRun r = runCli("plans --records 2 --data /nonexistent/dir/p.json --instances /nonexistent/dir/i.json");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("cannot write"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace loci::testing
