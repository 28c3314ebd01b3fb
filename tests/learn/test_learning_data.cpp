// Bad data: malformed records, unknown variables and states, and records that
// contradict a hard constraint are DataErrors naming the JSON path; learning never
// returns a NaN, also when a value runs to its bound.
#include <gtest/gtest.h>

#include <cmath>

#include "learn/learner.h"
#include "learn/training_set.h"
#include "tests/learn/learn_fixtures.h"

namespace loci::testing {
namespace {

const char* kHardModel = R"J(
type T;
relation link(T, T);
var y(t: T): bool;
var z(t: T): bool;
var u(t: T): bool;
potential py: y(t) for t: T { default: param("py/{$1}", 1.0) }
potential pu: u(t) for t: T { default: param("pu/{$1}", 1.0) }
formula h hard: forall t: T. y(t) -> z(t);
)J";

// The DataError path that reading and binding `text` gives (empty: none).
std::string errorPath(const std::string& text, const char* model = kLearnModel) {
  const dsl::Model m = learnModel(model);
  const dsl::Instances in = learnInstances(2);
  try {
    const learn::LearningData data = learn::LearningData::fromJson(nlohmann::json::parse(text));
    learn::LearnerParams p;
    p.grounding.placeholderParameters = true;
    p.standardErrors = false;
    learn::Learner(p).learn(m, &in, nullptr, data);
  } catch (const DataError& e) {
    return e.path();
  }
  return "";
}

TEST(LearningData, MalformedRecordsNameTheirPath) {
  EXPECT_EQ(errorPath(R"J({"record": []})J"), "/record");  // an unknown key names itself
  EXPECT_EQ(errorPath(R"J({"records": {}})J"), "/records");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"x(t0)": "a"}}, {"assignment": []}]})J"), "/records/1/assignment");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"x(t0)": "a"}, "weight": 2}]})J"), "/records/0/weight");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"x(t0)": 1.5}}]})J"), "/records/0/assignment/x(t0)");
}

TEST(LearningData, UnknownVariablesAndStatesNameTheirPath) {
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"x(t0)": "a"}}, {"assignment": {"x(t9)": "a"}}]})J"),
            "/records/1/assignment/x(t9)");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"x(t0)": "d"}}]})J"), "/records/0/assignment/x(t0)");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"n(t1)": 7}}]})J"), "/records/0/assignment/n(t1)");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"n(t1)": 3, "y(t0)": true}}]})J"), "");
}

TEST(LearningData, RecordsContradictingAHardConstraintAreErrors) {
  // Complete: y -> z violated at t1.
  EXPECT_EQ(errorPath(R"J({"records": [
      {"assignment": {"y(t0)": false, "z(t0)": false, "u(t0)": true, "y(t1)": false, "z(t1)": true, "u(t1)": true}},
      {"assignment": {"y(t0)": true, "z(t0)": true, "u(t0)": true, "y(t1)": true, "z(t1)": false, "u(t1)": true}}]})J",
                      kHardModel),
            "/records/1");
  // Incomplete (u hidden): the observed y, z are still impossible.
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"y(t0)": true, "z(t0)": false}}]})J", kHardModel), "/records/0");
  EXPECT_EQ(errorPath(R"J({"records": [{"assignment": {"y(t0)": true, "z(t0)": true}}]})J", kHardModel), "");
}

TEST(LearningData, RoundTripsThroughJson) {
  learn::LearningData d;
  d.add({{{"x(t0)", "a"}, {"n(t0)", "2"}}, std::nullopt});
  d.add({{{"y(t1)", "true"}}, nlohmann::json{{"instances", {{"T", {"t1"}}}}}});
  const learn::LearningData back = learn::LearningData::fromJson(d.toJson());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.records()[0].assignment, d.records()[0].assignment);
  EXPECT_EQ(back.records()[1].assignment, d.records()[1].assignment);
  EXPECT_EQ(*back.records()[1].instances, *d.records()[1].instances);
}

// Every record has y = true at x = a: py/a/1 runs to its bound. The values stay
// finite, and so are the standard errors claimed.
TEST(Learner, ValuesAtTheirBoundStayFinite) {
  const dsl::Model m = learnModel();
  const dsl::Instances in = learnInstances(1);
  learn::LearningData data;
  for (int i = 0; i < 20; ++i)
    data.add({{{"x(t0)", i % 2 ? "a" : "b"}, {"y(t0)", i % 2 ? "true" : (i % 4 ? "true" : "false")}}, std::nullopt});
  for (const learn::LearnMethod method : {learn::LearnMethod::MaximumLikelihood, learn::LearnMethod::EM}) {
    learn::LearnerParams p;
    p.method = method;
    p.grounding.placeholderParameters = true;
    const learn::LearnResult r = learn::Learner(p).learn(m, &in, nullptr, data);
    for (const learn::LearnedValue& v : r.values) {
      EXPECT_TRUE(std::isfinite(v.value)) << v.paths.front();
      if (v.standardError) {
        EXPECT_TRUE(std::isfinite(*v.standardError)) << v.paths.front();
      }
    }
    EXPECT_TRUE(std::isfinite(r.logLikelihood));
    const learn::LearnedValue* a1 = r.find("py/a/1");
    ASSERT_TRUE(a1);
    EXPECT_GT(a1->value, 0.999);
  }
}

}  // namespace
}  // namespace loci::testing
