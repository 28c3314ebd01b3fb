// The ON/IN perceptual-model falloffs learned from labelled scenes recover the
// annotator's: a statistical test with a fixed seed, each value within 4 standard
// errors (two-sided 6e-5 per value).
#include <gtest/gtest.h>

#include <cmath>

#include "learn/perceptual_model_fit.h"
#include "sim/labelled_scenes.h"

namespace loci {
namespace {

struct Tally {
  std::size_t checked = 0, within2 = 0;
  void check(double value, double truth, double se, const std::string& what) {
    EXPECT_LT(std::abs(value - truth), 4.0 * se) << what << " = " << value << " +- " << se << ", truth " << truth;
    ++checked;
    within2 += std::abs(value - truth) < 2.0 * se;
  }
};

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
