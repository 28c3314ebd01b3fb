#include "physics/relation_learner.h"

#include <cmath>
#include <numeric>
#include <set>

#include "engine/base/error.h"

namespace loci {

Eigen::MatrixXd FeatureScaling::design(const RelationDataset& data, const std::vector<std::size_t>& rows) const {
  Eigen::MatrixXd phi(static_cast<Eigen::Index>(rows.size()), data.features.cols() + 1);
  const Eigen::RowVectorXd m = mean.transpose(), inv = scale.cwiseInverse().transpose();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto n = static_cast<Eigen::Index>(i);
    phi(n, 0) = 1.0;
    phi.row(n).tail(data.features.cols()) =
        (data.features.row(static_cast<Eigen::Index>(rows[i])) - m).cwiseProduct(inv);
  }
  return phi;
}

RelationLearner::RelationLearner(Params p) : params_(std::move(p)) {
  LOCI_REQUIRE(params_.threshold > 0.0 && params_.threshold <= 1.0, "RelationLearnerParams: threshold must be in (0, 1]");
}

FeatureScaling RelationLearner::scaling(const RelationDataset& data, const std::vector<std::size_t>& rows) {
  LOCI_REQUIRE(!rows.empty(), "RelationLearner: no rows to standardise over");
  const Eigen::Index m = data.features.cols();
  FeatureScaling s{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(m)};
  for (std::size_t r : rows) s.mean += data.features.row(static_cast<Eigen::Index>(r)).transpose();
  s.mean /= static_cast<double>(rows.size());
  for (std::size_t r : rows) s.scale += (data.features.row(static_cast<Eigen::Index>(r)).transpose() - s.mean).cwiseAbs2();
  s.scale = (s.scale / static_cast<double>(rows.size())).cwiseSqrt();
  // A feature (all but) constant over the rows: scale 1, so that it stays 0 after centring.
  for (Eigen::Index j = 0; j < m; ++j)
    if (!(s.scale(j) > 1e-12 * std::max(1.0, std::abs(s.mean(j))))) s.scale(j) = 1.0;
  return s;
}

LearnedRelationModel RelationLearner::train(const RelationDataset& data, FunctionalRelation r,
                                            const std::vector<std::size_t>& rows, const std::string& dataFile,
                                            SparseBayesFit* fitOut) const {
  const Eigen::VectorXd all = data.targets(r, params_.threshold);
  Eigen::VectorXd t(static_cast<Eigen::Index>(rows.size()));
  std::set<std::uint32_t> scenes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    LOCI_REQUIRE(rows[i] < data.size(), "RelationLearner: row out of range");
    t(static_cast<Eigen::Index>(i)) = all(static_cast<Eigen::Index>(rows[i]));
    scenes.insert(data.pairs[rows[i]].scene);
  }
  const std::size_t positives = static_cast<std::size_t>(t.sum());
  LOCI_REQUIRE(positives > 0 && positives < rows.size(),
               "RelationLearner: the training pairs of " + functionalRelationName(r) + " hold a single class (" +
                   std::to_string(positives) + " of " + std::to_string(rows.size()) + " positive)");
  const FeatureScaling s = scaling(data, rows);
  const SparseBayesFit fit = SparseBayesLogistic(params_.sparseBayes).fit(s.design(data, rows), t);
  LOCI_REQUIRE(fit.stop != SparseBayesStop::Failed,
               "RelationLearner: the sparse Bayesian fit of " + functionalRelationName(r) + " failed after " +
                   std::to_string(fit.restarts) + " restarts");
  LearnedRelationModel m;
  m.relation = functionalRelationName(r);
  m.threshold = params_.threshold;
  m.bias = fit.weights(0);
  m.biasStddev = fit.stddev(0);
  for (std::size_t j = 1; j < static_cast<std::size_t>(fit.weights.size()); ++j) {
    const auto e = static_cast<Eigen::Index>(j);
    if (fit.weights(e) == 0.0) continue;
    m.terms.push_back({j, RelationFeatures::names()[j - 1], s.mean(e - 1), s.scale(e - 1), fit.weights(e), fit.stddev(e)});
  }
  m.provenance.data = dataFile;
  m.provenance.scenes = scenes.size();
  m.provenance.pairs = rows.size();
  m.provenance.positives = positives;
  m.provenance.stop = sparseBayesStopName(fit.stop);
  m.provenance.iterations = fit.iterations;
  m.provenance.restarts = fit.restarts;
  if (fitOut) *fitOut = fit;
  return m;
}

Eigen::VectorXd RelationLearner::predict(const LearnedRelationModel& model, const RelationDataset& data,
                                         const std::vector<std::size_t>& rows) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    LOCI_REQUIRE(rows[i] < data.size(), "RelationLearner::predict: row out of range");
    out(static_cast<Eigen::Index>(i)) = model.value(data.features.row(static_cast<Eigen::Index>(rows[i])).transpose());
  }
  return out;
}

std::vector<std::size_t> RelationLearner::allRows(const RelationDataset& data) {
  std::vector<std::size_t> rows(data.size());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  return rows;
}

}  // namespace loci
