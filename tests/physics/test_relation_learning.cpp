// RelationLearner, RocCurve and RelationCrossValidation: the AUC against a direct
// Mann-Whitney count, the ROC curve of hand-made scores, a known sparse rule recovered
// through standardisation, predictions against a direct logistic computation, folds
// split by scene, the same folds at any thread count, and the generalisation test's
// depleted training set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "engine/base/error.h"
#include "physics/relation_cross_validation.h"
#include "tests/physics/learning_fixtures.h"
#include "tests/support/temp_dir.h"

namespace {

using namespace loci;
using loci::testing::syntheticFor;

// P(positive scores above negative) + P(tie) / 2, by counting every pair.
double mannWhitney(const Eigen::VectorXd& s, const Eigen::VectorXd& y) {
  double wins = 0.0, pairs = 0.0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    for (Eigen::Index j = 0; j < s.size(); ++j)
      if (y(i) == 1.0 && y(j) == 0.0) {
        pairs += 1.0;
        wins += s(i) > s(j) ? 1.0 : s(i) == s(j) ? 0.5 : 0.0;
      }
  return wins / pairs;
}

TEST(RocCurve, HandMadeScores) {
  Eigen::VectorXd s(5), y(5);
  s << 0.9, 0.8, 0.7, 0.6, 0.4;
  y << 1, 1, 0, 1, 0;
  const RocCurve roc(s, y);
  const std::vector<std::pair<double, double>> want = {{0, 0}, {0, 1.0 / 3}, {0, 2.0 / 3}, {0.5, 2.0 / 3}, {0.5, 1}, {1, 1}};
  ASSERT_EQ(roc.points().size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_DOUBLE_EQ(roc.points()[i].falsePositiveRate, want[i].first) << i;
    EXPECT_DOUBLE_EQ(roc.points()[i].truePositiveRate, want[i].second) << i;
  }
  EXPECT_DOUBLE_EQ(roc.points()[3].threshold, 0.7);
  EXPECT_DOUBLE_EQ(roc.auc(), 5.0 / 6.0);
  // Ties make one diagonal step and count a half.
  Eigen::VectorXd ts(4), ty(4);
  ts << 0.5, 0.5, 0.5, 0.1;
  ty << 1, 0, 1, 0;
  const RocCurve tied(ts, ty);
  EXPECT_EQ(tied.points().size(), 3u);
  EXPECT_DOUBLE_EQ(tied.auc(), mannWhitney(ts, ty));
  EXPECT_DOUBLE_EQ(tied.auc(), 0.75);
}

TEST(RocCurve, AucIsTheMannWhitneyStatistic) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> level(0, 20);  // coarse scores: many ties
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd s(60), y(60);
    for (Eigen::Index i = 0; i < 60; ++i) {
      y(i) = i % 3 == 0 ? 1.0 : 0.0;
      s(i) = 0.05 * level(rng) + 0.2 * y(i) * (trial % 2);
    }
    EXPECT_NEAR(RocCurve(s, y).auc(), mannWhitney(s, y), 1e-12) << trial;
  }
}

TEST(RocCurve, BadInputThrows) {
  Eigen::VectorXd s(3), y(3);
  s << 0.1, 0.2, 0.3;
  y << 1, 1, 1;
  EXPECT_THROW(RocCurve(s, y), InvalidArgument);  // one class
  y << 1, 0, 2;
  EXPECT_THROW(RocCurve(s, y), InvalidArgument);
  y << 1, 0, 1;
  s(1) = std::nan("");
  EXPECT_THROW(RocCurve(s, y), InvalidArgument);
  EXPECT_THROW(RocCurve(Eigen::VectorXd(2), y), InvalidArgument);
}

TEST(RelationLearner, RecoversTheSparseRuleThroughStandardisation) {
  const RelationDataset d = syntheticFor(200, 20, 11);
  SparseBayesFit fit;
  const auto rows = RelationLearner::allRows(d);
  const LearnedRelationModel m = RelationLearner().train(d, FunctionalRelation::FOR, rows, "synthetic.jsonl", &fit);
  EXPECT_EQ(m.relation, "FOR");
  EXPECT_EQ(m.provenance.scenes, 200u);
  EXPECT_EQ(m.provenance.pairs, 4000u);
  EXPECT_EQ(m.provenance.data, "synthetic.jsonl");
  EXPECT_EQ(m.provenance.positives, static_cast<std::size_t>(d.targets(FunctionalRelation::FOR).sum()));
  std::set<std::size_t> chosen;
  for (const auto& t : m.terms) chosen.insert(t.index);
  ASSERT_TRUE(chosen.count(40) && chosen.count(81)) << ::testing::PrintToString(chosen);
  for (const auto& t : m.terms) {
    // Noise features the learner keeps carry small weights next to the rule's.
    if (t.index != 40 && t.index != 81) {
      EXPECT_LT(std::abs(t.weight), 0.3) << t.name;
    }
    EXPECT_EQ(t.name, RelationFeatures::names()[t.index - 1]);
    if (t.index == 40) {
      EXPECT_NEAR(t.weight, loci::testing::kTrueSep, 0.5);
      // The stored scaling is the training rows' standard deviation.
      EXPECT_NEAR(t.scale, loci::testing::featureScale(40), 0.05 * loci::testing::featureScale(40));
    }
    if (t.index == 81) {
      EXPECT_NEAR(t.weight, loci::testing::kTrueContainment, 0.4);
    }
  }
  EXPECT_NEAR(m.bias, loci::testing::kTrueBias, 0.3);

  // Predictions: the model's, the learner's fit on its design and a direct computation.
  const FeatureScaling sc = RelationLearner::scaling(d, rows);
  const Eigen::VectorXd viaFit = SparseBayesLogistic::predict(sc.design(d, rows), fit.weights);
  const Eigen::VectorXd viaModel = RelationLearner::predict(m, d, rows);
  for (std::size_t i = 0; i < 50; ++i) {
    double a = m.bias;
    for (const auto& t : m.terms) a += t.weight * (d.features(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(t.index - 1)) - t.mean) / t.scale;
    const auto e = static_cast<Eigen::Index>(i);
    EXPECT_NEAR(viaModel(e), 1.0 / (1.0 + std::exp(-a)), 1e-12);
    EXPECT_NEAR(viaModel(e), viaFit(e), 1e-9);
  }

  // The YAML keeps the model.
  const loci::testing::TempDir dir("loci-learner");
  const std::string path = (dir.path() / "for.yaml").string();
  m.save(path);
  const LearnedRelationModel back = LearnedRelationModel::load(path);
  EXPECT_TRUE(back.equals(m, 1e-12));
  EXPECT_EQ(back.provenance.scenes, 200u);
  EXPECT_EQ(back.provenance.stop, m.provenance.stop);
}

TEST(RelationLearner, ASingleClassOrAnUnmeasuredRelationThrows) {
  RelationDataset d = syntheticFor(5, 4, 2);
  EXPECT_THROW(RelationLearner().train(d, FunctionalRelation::SUP, RelationLearner::allRows(d), ""), InvalidArgument);
  d.truths.col(0).setZero();
  EXPECT_THROW(RelationLearner().train(d, FunctionalRelation::FOR, RelationLearner::allRows(d), ""), InvalidArgument);
}

TEST(RelationCrossValidation, FoldsSplitByScene) {
  const RelationDataset d = syntheticFor(60, 10, 5);
  RelationCrossValidationParams p;
  p.folds = 10;
  p.seed = 9;
  const auto folds = RelationCrossValidation(p).split(d, FunctionalRelation::FOR);
  ASSERT_EQ(folds.size(), 10u);
  std::set<std::uint32_t> seen;
  std::vector<double> positives;
  const Eigen::VectorXd t = d.targets(FunctionalRelation::FOR);
  double mostInOneScene = 0.0;
  for (std::uint32_t s = 0; s < 60; ++s) mostInOneScene = std::max(mostInOneScene, t.segment(10 * s, 10).sum());
  for (const auto& f : folds) {
    double pos = 0.0;
    for (std::uint32_t s : f) {
      EXPECT_TRUE(seen.insert(s).second) << "scene " << s << " in two folds";
      pos += t.segment(10 * s, 10).sum();
    }
    positives.push_back(pos);
  }
  EXPECT_EQ(seen.size(), 60u);
  const auto [lo, hi] = std::minmax_element(positives.begin(), positives.end());
  EXPECT_LE(*hi - *lo, mostInOneScene);  // positives spread evenly
  EXPECT_EQ(RelationCrossValidation(p).split(d, FunctionalRelation::FOR), folds);  // seeded
  p.seed = 10;
  EXPECT_NE(RelationCrossValidation(p).split(d, FunctionalRelation::FOR), folds);
  p.folds = 61;
  EXPECT_THROW(RelationCrossValidation(p).split(d, FunctionalRelation::FOR), InvalidArgument);
}

TEST(RelationCrossValidation, FoldAucsAreTheTestPairsMannWhitney) {
  const RelationDataset d = syntheticFor(60, 12, 6);
  RelationCrossValidationParams p;
  p.folds = 5;
  std::size_t calls = 0;
  const CrossValidationResult r = RelationCrossValidation(p).run(d, FunctionalRelation::FOR, [&](std::size_t done, std::size_t n) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(n, 5u);
  });
  ASSERT_EQ(r.folds.size(), 5u);
  double mean = 0.0;
  for (const auto& f : r.folds) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (std::binary_search(f.testScenes.begin(), f.testScenes.end(), d.pairs[i].scene)) rows.push_back(i);
    ASSERT_EQ(rows.size(), f.testPairs);
    EXPECT_EQ(f.trainPairs + f.testPairs, d.size());
    Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) y(static_cast<Eigen::Index>(i)) = d.truths(static_cast<Eigen::Index>(rows[i]), 0);
    EXPECT_NEAR(f.auc, mannWhitney(RelationLearner::predict(f.model, d, rows), y), 1e-12);
    EXPECT_EQ(f.weights.size(), 94);
    mean += f.auc / 5.0;
  }
  EXPECT_NEAR(r.meanAuc, mean, 1e-12);
  EXPECT_GT(r.meanAuc, 0.8);  // the rule is learnable (its own AUC is about 0.87)
  EXPECT_GE(r.stddevAuc, 0.0);
  EXPECT_LE(r.minAuc, r.meanAuc);
  EXPECT_GE(r.maxAuc, r.meanAuc);
  EXPECT_GT(r.meanWeights(40), 0.0 - 10.0);
  EXPECT_LT(r.meanWeights(40), -2.0);  // sep, index 40 of the 94 weights (bias first)
  EXPECT_GT(r.meanWeights(81), 1.2);
}

TEST(RelationCrossValidation, TrainingWithoutATypeDropsItsScenes) {
  const RelationDataset d = syntheticFor(30, 8, 7);
  RelationCrossValidationParams p;
  p.folds = 3;
  p.trainWithout = {BodyType::Sphere};
  const CrossValidationResult r = RelationCrossValidation(p).run(d, FunctionalRelation::FOR);
  const std::vector<std::size_t> kept = d.rowsOfScenesWithout({BodyType::Sphere});
  EXPECT_EQ(kept.size(), 20u * 8u);  // every third scene holds a sphere
  for (const auto& f : r.folds) {
    std::size_t expected = 0;
    for (std::size_t i : kept)
      expected += std::binary_search(f.testScenes.begin(), f.testScenes.end(), d.pairs[i].scene) ? 0 : 1;
    EXPECT_EQ(f.trainPairs, expected);
    EXPECT_EQ(f.testPairs, 8u * f.testScenes.size());  // tested on all
  }
}

TEST(RelationCrossValidation, AFoldOfOneClassIsNamed) {
  RelationDataset d = syntheticFor(6, 5, 8);
  d.truths.col(0).setZero();
  d.truths(0, 0) = 1.0;  // one positive pair in all
  RelationCrossValidationParams p;
  p.folds = 3;
  try {
    RelationCrossValidation(p).run(d, FunctionalRelation::FOR);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("single class"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fold"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(RelationCrossValidation, TheSameResultAtAnyThreadCount) {
  const RelationDataset d = syntheticFor(60, 12, 9);
  RelationCrossValidationParams p;
  p.folds = 5;
  const CrossValidationResult one = RelationCrossValidation(p).run(d, FunctionalRelation::FOR);
  p.threads = 3;
  std::size_t calls = 0;
  const CrossValidationResult three = RelationCrossValidation(p).run(d, FunctionalRelation::FOR, [&](std::size_t done, std::size_t) {
    EXPECT_EQ(done, ++calls);  // counted in order, whatever fold finished
  });
  EXPECT_EQ(calls, 5u);
  ASSERT_EQ(three.folds.size(), one.folds.size());
  for (std::size_t k = 0; k < one.folds.size(); ++k) {
    EXPECT_EQ(three.folds[k].testScenes, one.folds[k].testScenes) << k;
    EXPECT_EQ(three.folds[k].auc, one.folds[k].auc) << k;
    EXPECT_EQ(three.folds[k].weights, one.folds[k].weights) << k;
    EXPECT_EQ(three.folds[k].fitIterations, one.folds[k].fitIterations) << k;
    EXPECT_EQ(three.folds[k].fitStop, SparseBayesStop::Converged) << k;
  }
  EXPECT_EQ(three.meanAuc, one.meanAuc);
}

TEST(RelationCrossValidation, AFailingFoldIsNamedAlsoInParallel) {
  RelationDataset d = syntheticFor(6, 5, 8);
  d.truths.col(0).setZero();
  d.truths(0, 0) = 1.0;
  RelationCrossValidationParams p;
  p.folds = 3;
  p.threads = 2;
  EXPECT_THROW(RelationCrossValidation(p).run(d, FunctionalRelation::FOR), InvalidArgument);
}
