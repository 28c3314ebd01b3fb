// The uses issue 16 ships: the room connectivity phi_rc and the property models learned
// from labelled floor plans of the demo simulator recover the generating values (the
// knowledge's) within their standard errors; the ON/IN perceptual-model falloffs
// learned from labelled scenes recover the annotator's. Statistical tests with fixed
// seeds: each value within 4 standard errors (two-sided 6e-5 per value), and at least
// 80% within 2 (95% expected).
#include <gtest/gtest.h>

#include <cmath>

#include "kb/default/knowledge_base.h"
#include "learn/learner.h"
#include "map/conceptual_map_grounding.h"
#include "sim/labelled_floor_plans.h"
#include "sim/labelled_scenes.h"

namespace loci {
namespace {

const std::string kDir = std::string(LOCI_SOURCE_DIR) + "/examples/map";

struct Demo {
  KnowledgeBase kb = KnowledgeBase::load({KnowledgeBase::defaultFile()});
  FloorPlan plan = FloorPlan::fromFile(kDir + "/floorplan.json", &kb.knowledge());
  SensorModel sensors = SensorModel::fromFile(kDir + "/sensors.json", &kb.knowledge());
};

const Demo& demo() {
  static const Demo d;
  return d;
}

struct Tally {
  std::size_t checked = 0, within2 = 0;
  void check(double value, double truth, double se, const std::string& what) {
    EXPECT_LT(std::abs(value - truth), 4.0 * se) << what << " = " << value << " +- " << se << ", truth " << truth;
    ++checked;
    within2 += std::abs(value - truth) < 2.0 * se;
  }
};

// Learns from `plans` labelled plans, starting flat (connectivity 0.1, the property
// models from placeholders), the scale of phi fixed by hallway/hallway at its truth.
learn::LearnResult learnFromPlans(std::size_t plans, bool properties, dsl::ParameterSet& truth) {
  const Demo& d = demo();
  LabelledFloorPlansParams lp;
  lp.plans = plans;
  lp.properties = properties;
  lp.seed = 5;
  const learn::LearningData data = LabelledFloorPlans::generate(d.plan, d.kb.knowledge(), d.sensors, lp);
  truth = ConceptualMapGrounding::parameters(d.kb.knowledge());
  const dsl::Model model = ConceptualMapGrounding::loadModel(d.kb.knowledge());
  const dsl::Instances in = LabelledFloorPlans::instances(d.plan, d.kb.knowledge());
  dsl::ParameterSet start;
  start.set("connectivity/hallway/hallway", *truth.lookup("connectivity/hallway/hallway"));
  learn::LearnerParams p;
  p.grounding.placeholderParameters = true;
  p.parameters.symmetric = {"connectivity"};
  p.parameters.fixed = {"connectivity/hallway/hallway"};
  return learn::Learner(p).learn(model, &in, &start, data);
}

TEST(LearnFromFloorPlans, ConnectivityRecoversTheKnowledge) {
  dsl::ParameterSet truth;
  const learn::LearnResult r = learnFromPlans(1000, false, truth);
  Tally t;
  for (const learn::LearnedValue& v : r.values) {
    ASSERT_TRUE(std::isfinite(v.value));
    if (v.paths.front().rfind("connectivity/", 0) != 0 || !v.standardError) continue;
    t.check(v.value, *truth.lookup(v.paths.front()), *v.standardError, v.paths.front());
  }
  EXPECT_GE(t.checked, 20u);
  EXPECT_GE(t.within2, t.checked * 8 / 10);
}

TEST(LearnFromFloorPlans, PropertyModelsRecoverTheKnowledge) {
  dsl::ParameterSet truth;
  const learn::LearnResult r = learnFromPlans(300, true, truth);
  Tally t;
  for (const learn::LearnedValue& v : r.values) {
    ASSERT_TRUE(std::isfinite(v.value));
    if (v.paths.front().rfind("connectivity/", 0) == 0 || !v.standardError) continue;
    t.check(v.value, *truth.lookup(v.paths.front()), *v.standardError, v.paths.front());
  }
  EXPECT_GE(t.checked, 30u);
  EXPECT_GE(t.within2, t.checked * 8 / 10);
}

TEST(LearnFromScenes, OnAndInFalloffsRecoverTheAnnotators) {
  LabelledScenesParams p;
  p.pairs = 2000;
  p.seed = 3;
  const learn::OnModelFit on = learn::fitOnModel(labelledOnPairs(p));
  const learn::InModelFit in = learn::fitInModel(labelledInPairs(p));
  Tally t;
  const auto check = [&](const learn::FittedConstant& c, double truth, const std::string& what) {
    ASSERT_TRUE(c.standardError) << what;
    t.check(c.value, truth, *c.standardError, what);
  };
  check(on.separationFalloff, p.truth.on.separationFalloff, "ON separation");
  check(on.penetrationFalloff, p.truth.on.penetrationFalloff, "ON penetration");
  check(on.stabilityFalloff, p.truth.on.stabilityFalloff, "ON stability");
  check(on.verticalityFalloff, p.truth.on.verticalityFalloff, "ON verticality");
  check(in.penetrationFalloff, p.truth.in.penetrationFalloff, "IN penetration");
  EXPECT_EQ(on.params.separationFalloff, on.separationFalloff.value);
}

}  // namespace
}  // namespace loci
