// K-fold cross-validation of the learned relation models (the reference's Sec. IV-V,
// K = 10): the folds split the data by scene, never by pair, so the pairs of one scene
// (which share bodies, poses and physics) are never in training and test at once.
//
// Split: the scenes are shuffled with the seed, then dealt in that order, those with
// the most positive pairs first, each to the fold with the fewest positives so far (then
// the fewest pairs, then the lowest index), so the positives spread evenly over the
// folds, as the reference's. For each fold k the model is trained (RelationLearner) on
// the other folds' scenes and scored on fold k's pairs: ROC curve and AUC. The folds
// train in parallel with Params::threads, each into its own slot: the same result at
// any thread count.
//
// Generalisation test (the reference's Fig. 3a): with trainWithout set, training drops
// every scene holding an object of those types (a depleted training set) while testing
// keeps all of fold k.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "physics/relation_learner.h"
#include "physics/roc_curve.h"

namespace loci {

struct RelationCrossValidationParams {
  std::size_t folds = 10;
  std::uint64_t seed = 1;
  std::vector<BodyType> trainWithout;  // object types whose scenes training leaves out
  RelationLearnerParams learner;
  std::size_t threads = 1;  // folds trained at once (0: the machine's hardware threads)
};

struct CrossValidationFold {
  std::vector<std::uint32_t> testScenes;
  std::size_t trainPairs = 0, testPairs = 0, testPositives = 0;
  LearnedRelationModel model;
  Eigen::VectorXd weights;  // 94 standardised weights (bias first; 0: not selected)
  std::optional<RocCurve> roc;
  double auc = 0.0;
  // The training fit: why it stopped, after how many iterations and restarts.
  std::size_t fitIterations = 0, fitRestarts = 0;
  SparseBayesStop fitStop = SparseBayesStop::Failed;
};

struct CrossValidationResult {
  FunctionalRelation relation = FunctionalRelation::FOR;
  std::vector<CrossValidationFold> folds;
  double meanAuc = 0.0, stddevAuc = 0.0, minAuc = 0.0, maxAuc = 0.0;  // stddev: over folds (n - 1)
  Eigen::VectorXd meanWeights, stddevWeights;  // per weight over folds

  void print(std::ostream& os) const;
};

class RelationCrossValidation {
 public:
  using Params = RelationCrossValidationParams;
  using Progress = std::function<void(std::size_t foldsDone, std::size_t folds)>;

  // Throws InvalidArgument unless folds >= 2.
  explicit RelationCrossValidation(Params p = {});

  // The test scenes of each fold. Throws InvalidArgument when there are fewer scenes with
  // pairs than folds.
  std::vector<std::vector<std::uint32_t>> split(const RelationDataset& data, FunctionalRelation r) const;

  // Throws InvalidArgument when a fold's test pairs hold a single class or its training
  // pairs do (too few scenes for the folds), or r was not measured.
  CrossValidationResult run(const RelationDataset& data, FunctionalRelation r, const Progress& progress = {}) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
