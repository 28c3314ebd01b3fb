#include "physics/relation_cross_validation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <random>

#include "engine/base/error.h"
#include "engine/base/thread_pool.h"

namespace loci {
namespace {

struct SceneRows {
  std::uint32_t scene = 0;
  std::vector<std::size_t> rows;
  std::size_t positives = 0;
  bool excluded = false;  // holds an object of a trainWithout type
};

std::vector<SceneRows> byScene(const RelationDataset& data, const Eigen::VectorXd& t,
                               const std::vector<BodyType>& without) {
  std::map<std::uint32_t, SceneRows> m;
  std::vector<bool> kept(data.size(), false);
  for (std::size_t i : data.rowsOfScenesWithout(without)) kept[i] = true;
  for (std::size_t i = 0; i < data.size(); ++i) {
    SceneRows& s = m[data.pairs[i].scene];
    s.scene = data.pairs[i].scene;
    s.rows.push_back(i);
    s.positives += t(static_cast<Eigen::Index>(i)) > 0.5 ? 1 : 0;
    s.excluded = !kept[i];
  }
  std::vector<SceneRows> out;
  for (auto& [k, s] : m) out.push_back(std::move(s));
  return out;
}

// The folds' scene indices into `scenes` (the header's split).
std::vector<std::vector<std::size_t>> deal(const std::vector<SceneRows>& scenes, std::size_t folds, std::uint64_t seed) {
  LOCI_REQUIRE(scenes.size() >= folds, "cross-validation: " + std::to_string(scenes.size()) +
                                           " scenes with pairs, fewer than " + std::to_string(folds) + " folds");
  std::vector<std::size_t> order(scenes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = order.size(); i > 1; --i) {  // Fisher-Yates, the same on every library
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(order[i - 1], order[j]);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scenes[a].positives > scenes[b].positives; });
  std::vector<std::vector<std::size_t>> out(folds);
  std::vector<std::size_t> positives(folds, 0), pairs(folds, 0);
  for (std::size_t s : order) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < folds; ++k)
      if (positives[k] < positives[best] || (positives[k] == positives[best] && pairs[k] < pairs[best])) best = k;
    out[best].push_back(s);
    positives[best] += scenes[s].positives;
    pairs[best] += scenes[s].rows.size();
  }
  return out;
}

void summarise(CrossValidationResult& r) {
  const auto n = static_cast<double>(r.folds.size());
  const Eigen::Index m = r.folds.front().weights.size();
  r.meanWeights = Eigen::VectorXd::Zero(m);
  r.stddevWeights = Eigen::VectorXd::Zero(m);
  r.minAuc = r.maxAuc = r.folds.front().auc;
  for (const auto& f : r.folds) {
    r.meanAuc += f.auc / n;
    r.meanWeights += f.weights / n;
    r.minAuc = std::min(r.minAuc, f.auc), r.maxAuc = std::max(r.maxAuc, f.auc);
  }
  double v = 0.0;
  for (const auto& f : r.folds) {
    v += (f.auc - r.meanAuc) * (f.auc - r.meanAuc);
    r.stddevWeights += (f.weights - r.meanWeights).cwiseAbs2();
  }
  r.stddevAuc = std::sqrt(v / (n - 1));
  r.stddevWeights = (r.stddevWeights / (n - 1)).cwiseSqrt();
}

// Fold k of `folds`: trained on the other folds' scenes (less the excluded ones), scored
// on its own.
CrossValidationFold runFold(const RelationCrossValidationParams& params, const RelationDataset& data,
                            FunctionalRelation r, const Eigen::VectorXd& t, const std::vector<SceneRows>& scenes,
                            const std::vector<std::vector<std::size_t>>& folds, std::size_t k) {
  CrossValidationFold f;
  std::vector<std::size_t> train, test;
  std::vector<bool> inTest(scenes.size(), false);
  for (std::size_t s : folds[k]) {
    inTest[s] = true;
    f.testScenes.push_back(scenes[s].scene);
    test.insert(test.end(), scenes[s].rows.begin(), scenes[s].rows.end());
  }
  std::sort(f.testScenes.begin(), f.testScenes.end());
  for (std::size_t s = 0; s < scenes.size(); ++s)
    if (!inTest[s] && !scenes[s].excluded) train.insert(train.end(), scenes[s].rows.begin(), scenes[s].rows.end());
  SparseBayesFit fit;
  try {
    f.model = RelationLearner(params.learner).train(data, r, train, "", &fit);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("cross-validation fold " + std::to_string(k + 1) + ": " + e.what());
  }
  f.weights = fit.weights;
  f.fitIterations = fit.iterations;
  f.fitRestarts = fit.restarts;
  f.fitStop = fit.stop;
  Eigen::VectorXd labels(static_cast<Eigen::Index>(test.size()));
  for (std::size_t i = 0; i < test.size(); ++i) labels(static_cast<Eigen::Index>(i)) = t(static_cast<Eigen::Index>(test[i]));
  f.trainPairs = train.size();
  f.testPairs = test.size();
  f.testPositives = static_cast<std::size_t>(labels.sum());
  LOCI_REQUIRE(f.testPositives > 0 && f.testPositives < f.testPairs,
               "cross-validation fold " + std::to_string(k + 1) + ": its " + std::to_string(f.testPairs) +
                   " test pairs hold a single class (too few scenes for the folds)");
  f.roc.emplace(RelationLearner::predict(f.model, data, test), labels);
  f.auc = f.roc->auc();
  return f;
}

}  // namespace

void CrossValidationResult::print(std::ostream& os) const {
  os << "CrossValidationResult(" << functionalRelationName(relation) << ", " << folds.size() << " folds, AUC "
     << meanAuc << " +- " << stddevAuc << " [" << minAuc << ", " << maxAuc << "])";
}

RelationCrossValidation::RelationCrossValidation(Params p) : params_(std::move(p)) {
  LOCI_REQUIRE(params_.folds >= 2, "RelationCrossValidationParams: at least 2 folds");
}

std::vector<std::vector<std::uint32_t>> RelationCrossValidation::split(const RelationDataset& data,
                                                                       FunctionalRelation r) const {
  const std::vector<SceneRows> scenes = byScene(data, data.targets(r, params_.learner.threshold), {});
  std::vector<std::vector<std::uint32_t>> out;
  for (const auto& fold : deal(scenes, params_.folds, params_.seed)) {
    out.emplace_back();
    for (std::size_t s : fold) out.back().push_back(scenes[s].scene);
    std::sort(out.back().begin(), out.back().end());
  }
  return out;
}

CrossValidationResult RelationCrossValidation::run(const RelationDataset& data, FunctionalRelation r,
                                                   const Progress& progress) const {
  const Eigen::VectorXd t = data.targets(r, params_.learner.threshold);
  const std::vector<SceneRows> scenes = byScene(data, t, params_.trainWithout);
  const auto folds = deal(scenes, params_.folds, params_.seed);
  CrossValidationResult out;
  out.relation = r;
  out.folds.resize(folds.size());
  // Each fold writes its own slot, so the result is the same at any thread count.
  ThreadPool pool(std::min(ThreadPool::resolve(params_.threads), folds.size()));
  std::mutex progressMutex;
  std::size_t done = 0;
  pool.run(folds.size(), [&](std::size_t k, std::size_t) {
    out.folds[k] = runFold(params_, data, r, t, scenes, folds, k);
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(progressMutex);
    progress(++done, folds.size());
  });
  summarise(out);
  return out;
}

}  // namespace loci
