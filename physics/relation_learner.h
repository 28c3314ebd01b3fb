// RelationLearner: a learned perceptual model (perception/learned_relation_model.h) for
// one functional relation from the relation data set, the reference's Sec. III-D:
//   1. targets t_n = [truth_n >= threshold] (0.5, as the reference);
//   2. every feature standardised over the training rows, (f - mean) / scale with scale
//      the standard deviation (1 for a feature constant over them, which then carries
//      nothing and is never selected); the scaling is stored in the model;
//   3. the sparse Bayesian logistic regression (physics/sparse_bayes_logistic.h, with
//      its restarts) on the design [1, standardised features]: column 0 is the bias;
//   4. the model keeps the selected features with their weights, posterior standard
//      deviations and scaling, and where it came from.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "perception/learned_relation_model.h"
#include "physics/relation_dataset.h"
#include "physics/sparse_bayes_logistic.h"

namespace loci {

struct RelationLearnerParams {
  double threshold = 0.5;
  SparseBayesLogisticParams sparseBayes;
};

struct FeatureScaling {
  Eigen::VectorXd mean, scale;  // one per feature (93); scale > 0

  // Rows of the data set as the learner's design: a column of ones, then the 93
  // standardised features.
  Eigen::MatrixXd design(const RelationDataset& data, const std::vector<std::size_t>& rows) const;
};

class RelationLearner {
 public:
  using Params = RelationLearnerParams;

  explicit RelationLearner(Params p = {});

  // Mean and standard deviation of every feature over `rows` (at least one).
  static FeatureScaling scaling(const RelationDataset& data, const std::vector<std::size_t>& rows);

  // The model of relation r trained on `rows` of data (`dataFile` names the data in the
  // provenance). Throws InvalidArgument when r was not measured, or the rows hold a
  // single class. The full fit (94 weights: bias first) goes to *fit when given.
  LearnedRelationModel train(const RelationDataset& data, FunctionalRelation r, const std::vector<std::size_t>& rows,
                             const std::string& dataFile, SparseBayesFit* fit = nullptr) const;

  // The model's output for each of `rows`.
  static Eigen::VectorXd predict(const LearnedRelationModel& model, const RelationDataset& data,
                                 const std::vector<std::size_t>& rows);
  // 0 .. data.size() - 1.
  static std::vector<std::size_t> allRows(const RelationDataset& data);

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
