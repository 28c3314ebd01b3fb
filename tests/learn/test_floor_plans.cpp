// The room connectivity phi_rc and the property models learned from labelled floor plans
// of the demo simulator (sim/labelled_floor_plans.h) recover the generating values (the
// knowledge's). Statistical tests with fixed seeds, on the log scale (the optimiser's
// coordinates for potentials and rates, where the likelihood is nearly quadratic even
// for rare entries): |log v - log truth| < 4 SE(v)/v for every value with a standard
// error (two-sided 6e-5 per value, about 0.5% for the ~80 values of a run), and at least
// 80% within 2 (95% expected), so standard errors inflated to pass would fail.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "kb/default/knowledge_base.h"
#include "learn/learner.h"
#include "map/conceptual_map_grounding.h"
#include "sim/labelled_floor_plans.h"
#include "tests/support/map_demo_inputs.h"

namespace loci {
namespace {


const testing::MapDemoInputs& demo() { return testing::mapDemo(); }

struct Tally {
  std::size_t checked = 0, within2 = 0;
  void check(const learn::LearnedValue& v, double truth) {
    ASSERT_TRUE(std::isfinite(v.value)) << v.paths.front();
    ASSERT_TRUE(v.standardError) << v.paths.front();
    const double z = std::abs(std::log(v.value) - std::log(truth)) / (*v.standardError / v.value);
    EXPECT_LT(z, 4.0) << v.paths.front() << " = " << v.value << " +- " << *v.standardError << ", truth " << truth;
    ++checked;
    within2 += z < 2.0;
  }
};

struct Learned {
  learn::LearningData data;
  dsl::ParameterSet truth;
  learn::LearnResult result;
};

// Learns from `plans` labelled plans, starting flat (connectivity 0.1, the property
// models from placeholders), the scale of phi (not identifiable: the categories are one
// undirected component) fixed by hallway/hallway at its truth.
Learned learnFromPlans(std::size_t plans, bool properties) {
  const testing::MapDemoInputs& d = demo();
  LabelledFloorPlansParams lp;
  lp.plans = plans;
  lp.properties = properties;
  lp.seed = 5;
  Learned out;
  out.data = LabelledFloorPlans::generate(d.plan, d.kb.knowledge(), d.sensors, lp);
  out.truth = ConceptualMapGrounding::parameters(d.kb.knowledge());
  const dsl::Model model = ConceptualMapGrounding::loadModel(d.kb.knowledge());
  const dsl::Instances in = LabelledFloorPlans::instances(d.plan, d.kb.knowledge());
  dsl::ParameterSet start;
  start.set("connectivity/hallway/hallway", *out.truth.lookup("connectivity/hallway/hallway"));
  learn::LearnerParams p;
  p.grounding.placeholderParameters = true;
  p.parameters.symmetric = {"connectivity"};
  p.parameters.fixed = {"connectivity/hallway/hallway"};
  out.result = learn::Learner(p).learn(model, &in, &start, out.data);
  return out;
}

// "A/B" (A <= B) for every pair of categories some record has on two linked rooms.
std::set<std::string> pairsSeenAdjacent(const learn::LearningData& data) {
  const FloorPlan& plan = demo().plan;
  std::set<std::string> seen;
  for (const learn::DataRecord& r : data.records())
    for (const auto& [a, b] : plan.roomLinks()) {
      std::string ca = r.assignment.at("category(" + plan.rooms()[a].id + ")");
      std::string cb = r.assignment.at("category(" + plan.rooms()[b].id + ")");
      if (cb < ca) std::swap(ca, cb);
      seen.insert(ca + "/" + cb);
    }
  return seen;
}

bool isConnectivity(const learn::LearnedValue& v) { return v.paths.front().rfind("connectivity/", 0) == 0; }

TEST(LearnFromFloorPlans, ConnectivityRecoversTheKnowledge) {
  const Learned l = learnFromPlans(1000, false);
  const std::set<std::string> seen = pairsSeenAdjacent(l.data);
  const std::size_t n = demo().kb.knowledge().categories().size();
  Tally t;
  std::size_t values = 0, unseen = 0;
  for (const learn::LearnedValue& v : l.result.values) {
    ASSERT_TRUE(std::isfinite(v.value)) << v.paths.front();
    if (!isConnectivity(v)) continue;
    ++values;
    // One value per unordered pair: connectivity/A/B and connectivity/B/A together.
    const std::string& first = v.paths.front();
    const auto slash = first.rfind('/');
    const std::string a = first.substr(13, slash - 13), b = first.substr(slash + 1);
    ASSERT_EQ(v.paths.size(), a == b ? 1u : 2u) << first;
    if (a != b) {
      EXPECT_EQ(v.paths.back(), "connectivity/" + b + "/" + a);
      EXPECT_EQ(l.result.find("connectivity/" + b + "/" + a), l.result.find(first));
    }
    if (v.status == learn::ValueStatus::Fixed) continue;
    if (!seen.count(a < b ? a + "/" + b : b + "/" + a)) {
      // Never adjacent in the data: the maximum is at 0, the value sits on its bound.
      ++unseen;
      EXPECT_TRUE(v.atBound) << first;
      EXPECT_LT(v.value, 1e-8) << first;
      EXPECT_FALSE(v.standardError) << first;
      continue;
    }
    EXPECT_FALSE(v.atBound) << first;
    t.check(v, *l.truth.lookup(first));
  }
  EXPECT_EQ(values, n * (n + 1) / 2);
  EXPECT_GT(unseen, 0u);  // the bound is exercised
  EXPECT_GE(t.checked, 30u);
  EXPECT_GE(t.within2, t.checked * 8 / 10);
}

TEST(LearnFromFloorPlans, PropertyModelsRecoverTheKnowledge) {
  const Learned l = learnFromPlans(300, true);
  Tally t;
  for (const learn::LearnedValue& v : l.result.values) {
    ASSERT_TRUE(std::isfinite(v.value)) << v.paths.front();
    if (isConnectivity(v) || !v.standardError) continue;
    t.check(v, *l.truth.lookup(v.paths.front()));
  }
  EXPECT_GE(t.checked, 30u);
  EXPECT_GE(t.within2, t.checked * 8 / 10);
}


// A plan whose labels contradict a hard constraint (two bathrooms side by side where
// a value fixed at 0 makes that pair impossible) is a DataError naming its record,
// also when the record leaves the barren property variables out.
TEST(LearnFromFloorPlans, ImpossibleLabelsNameTheRecord) {
  const testing::MapDemoInputs& d = demo();
  LabelledFloorPlansParams lp;
  lp.plans = 5;
  lp.properties = false;
  const learn::LearningData generated = LabelledFloorPlans::generate(d.plan, d.kb.knowledge(), d.sensors, lp);
  learn::LearningData data;
  const auto [a, b] = d.plan.roomLinks().front();
  for (std::size_t i = 0; i < generated.records().size(); ++i) {
    learn::DataRecord r = generated.records()[i];
    if (i == 3)
      for (std::size_t room : {a, b}) r.assignment["category(" + d.plan.rooms()[room].id + ")"] = "bathroom";
    data.add(std::move(r));
  }
  dsl::ParameterSet start = ConceptualMapGrounding::parameters(d.kb.knowledge());
  start.set("connectivity/bathroom/bathroom", 0.0);
  const dsl::Model model = ConceptualMapGrounding::loadModel(d.kb.knowledge());
  const dsl::Instances in = LabelledFloorPlans::instances(d.plan, d.kb.knowledge());
  learn::LearnerParams p;
  p.parameters.symmetric = {"connectivity"};
  p.parameters.fixed = {"connectivity/bathroom/bathroom"};  // a learned 0 would just rise
  try {
    learn::Learner(p).learn(model, &in, &start, data);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(e.path(), "/records/3") << e.what();
    EXPECT_NE(std::string(e.what()).find("connectivity"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace loci
