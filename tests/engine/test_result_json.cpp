// The streamed JSON writer prints what resultToJson(...).dump(2) prints, for results
// with and without MAP, stages, infinities, underflowed zeros and a variable subset.
#include "engine/io/result_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "engine/exact/brute_force.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

std::string streamed(const InferenceResult& r, const FactorGraph& g, const std::vector<VarId>* only = nullptr,
                     const std::function<nlohmann::ordered_json()>& tail = {}) {
  std::ostringstream os;
  writeResultJson(os, r, g, only, tail);
  return os.str();
}

TEST(ResultJson, StreamedTextEqualsTheDocument) {
  testing::RandomModels rm(3);
  const FactorGraph g = rm.grid(3, 4);
  InferenceResult r = BruteForce().run(g);
  EXPECT_EQ(streamed(r, g), resultToJson(r, g).dump(2) + "\n");
  // MAP, stages, a non-finite number, an integral marginal and a subset in a given order.
  r.map = MapResult{std::vector<std::size_t>(g.numVariables(), 1), -1.5, std::nullopt, true, true, std::nullopt};
  r.stages.push_back({"sequential", 7, 0.25, StopReason::Oscillation});
  r.maxDiff = std::numeric_limits<double>::infinity();
  r.marginals[2] = {1.0, 0.0};
  r.updates = 42;
  const std::vector<VarId> only{5, 0, 2};
  EXPECT_EQ(streamed(r, g), resultToJson(r, g).dump(2) + "\n");
  EXPECT_EQ(streamed(r, g, &only), resultToJson(r, g, &only).dump(2) + "\n");
  const std::vector<VarId> none;
  EXPECT_EQ(streamed(r, g, &none), resultToJson(r, g, &none).dump(2) + "\n");
  // Members from `tail` come last.
  const auto j = nlohmann::ordered_json::parse(streamed(r, g, &only, [] {
    nlohmann::ordered_json t;
    t["timings"] = {{"read", 0.5}};
    return t;
  }));
  EXPECT_EQ(j.back(), (nlohmann::ordered_json{{"read", 0.5}}));
  EXPECT_EQ(j["marginals"].begin().key(), g.variable(5).name());
  EXPECT_FALSE(j.contains("underflow"));
  // Underflowed zeros, by variable name, with their states.
  r.marginals[3] = {0.0, 1.0};
  r.underflow = {{2, 1}, {3, 0}};
  EXPECT_EQ(streamed(r, g), resultToJson(r, g).dump(2) + "\n");
  const auto u = nlohmann::ordered_json::parse(streamed(r, g))["underflow"];
  EXPECT_EQ(u, (nlohmann::ordered_json{{g.variable(2).name(), {1}}, {g.variable(3).name(), {0}}}));
}

// 200,000 variables, both ways (quadratic before: the ordered object scanned its keys
// on every insert). Speed itself is measured in bench/bench_infer_process.
TEST(ResultJson, ManyVariables) {
  FactorGraph g;
  InferenceResult r;
  for (std::size_t v = 0; v < 200000; ++v) {
    g.addVariable(Variable("v" + std::to_string(v), 2));
    r.marginals.push_back({0.25, 0.75});
  }
  const auto j = nlohmann::json::parse(streamed(r, g));
  ASSERT_EQ(j["marginals"].size(), 200000u);
  EXPECT_EQ(j["marginals"]["v199999"][1], 0.75);
  EXPECT_EQ(resultToJson(r, g)["marginals"].size(), 200000u);
}

// Names that JSON must escape (quotes, backslashes, control characters, non-ASCII) are
// printed as nlohmann prints them; plain ones are copied.
TEST(ResultJson, NamesNeedingEscapesMatchTheDocument) {
  FactorGraph g;
  InferenceResult r;
  for (const char* name : {"plain", "say \"hi\"", "back\\slash", "tab\there", "caf\xc3\xa9", "7"}) {
    g.addVariable(Variable(name, 2));
    r.marginals.push_back({0.5, 0.5});
  }
  EXPECT_EQ(streamed(r, g), resultToJson(r, g).dump(2) + "\n");
  EXPECT_EQ(nlohmann::json::parse(streamed(r, g))["marginals"].count("say \"hi\""), 1u);
}

}  // namespace
}  // namespace loci
