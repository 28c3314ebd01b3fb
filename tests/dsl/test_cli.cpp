// The model commands of the loci binary: check, ground --report/--json, query --json,
// and model errors printed as diagnostics with exit status 1.
#include <gtest/gtest.h>

#include "tests/support/run_command.h"

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/exact/brute_force.h"
#include "engine/io/model_file.h"
#include "engine/io/uai_format.h"

namespace {

using loci::testing::CliRun;
using loci::testing::runCli;

const std::string kSrc = LOCI_SOURCE_DIR;
const std::string kAxioms = kSrc + "/models/spatial_axioms.loci";
const std::string kScene = kSrc + "/tests/dsl/data/scene3.json";

TEST(Cli, CheckAcceptsShippedModelsAndReportsErrors) {
  EXPECT_EQ(runCli("check " + kAxioms).status, 0);
  EXPECT_EQ(runCli("check " + kSrc + "/models/object_properties.loci --kb " + kSrc + "/kb/default/conceptual-map.yaml").status, 0);
  CliRun bad = runCli("check " + kSrc + "/tests/dsl/golden/unknown_state.loci");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("unknown_state.loci:4:39: error: unknown state 'kitchen'"), std::string::npos) << bad.out;
  EXPECT_EQ(runCli("check --help").status, 0);
}

TEST(Cli, GroundReportsCountsAsJson) {
  CliRun r = runCli("ground " + kAxioms + " --instances " + kScene + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  // n = 3 objects, one base: 3 * m(n-1) = 12 variables.
  EXPECT_EQ(j["variables"], 12);
  // A malformed option value is a usage error (docs/cli.md).
  EXPECT_EQ(runCli("ground " + kAxioms + " --instances " + kScene + " --out /tmp/x.txt").status, 2);
}

// A grounded model written as UAI reads back as the same tables (variables by position),
// and gives the same marginals and log Z as the in-memory grounding.
TEST(Cli, GroundedModelRoundTripsThroughUai) {
  const std::string uai = "/tmp/loci-ground-roundtrip-" + std::to_string(::getpid()) + ".uai";
  CliRun r = runCli("ground " + kAxioms + " --instances " + kScene + " --out " + uai);
  ASSERT_EQ(r.status, 0) << r.out;
  const loci::FactorGraph back = loci::UaiFormat::read(uai).graph;
  const auto model = loci::dsl::checkModel(loci::dsl::loadModels({kAxioms}));
  const auto instances = loci::dsl::Instances::fromFile(kScene);
  const loci::dsl::GroundModel g = loci::dsl::Grounder().ground(model, instances);
  ASSERT_EQ(back.numVariables(), g.graph.numVariables());
  ASSERT_EQ(back.numFactors(), g.graph.numFactors());
  for (std::size_t a = 0; a < back.numFactors(); ++a)
    EXPECT_TRUE(back.factor(a).equals(g.graph.factor(a).toLinear(), 1e-12)) << "factor " << a;
  const auto x = loci::BruteForce().run(g.graph), y = loci::BruteForce().run(back);
  EXPECT_LT(loci::maxMarginalDiff(x.marginals, y.marginals), 1e-12);
  EXPECT_NEAR(*x.logZ, *y.logZ, 1e-12);
  // readModelFile takes the ground names back from the sidecar.
  const loci::FactorGraph named = loci::readModelFile(uai);
  for (loci::VarId v = 0; v < named.numVariables(); ++v) EXPECT_TRUE(named.variable(v).equals(g.graph.variable(v)));
  std::remove(uai.c_str());
  std::remove((uai + ".names.json").c_str());
}

TEST(Cli, QueryGivesMarginalsOfQueriedVariables) {
  CliRun r = runCli("query " + kAxioms + " --instances " + kScene + " --query 'On(A,B)' --query 'In(A,C)' --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["marginals"].size(), 2u);
  const double p = j["marginals"]["On(A,B)"][1];
  EXPECT_GT(p, 0.5);  // perceived 0.925 and consistent with B on C
  EXPECT_NEAR(double(j["marginals"]["On(A,B)"][0]) + p, 1.0, 1e-9);
  // A --query naming no ground variable is a usage error (docs/cli.md).
  EXPECT_EQ(runCli("query " + kAxioms + " --instances " + kScene + " --query 'On(C,A)'").status, 2);
}

}  // namespace
