// `loci physics evaluate DATA --relation R[,R...] [--folds 10] [--png-dir DIR] [--json]`:
// K-fold cross-validation of the learned relation models, folds split by scene
// (physics/relation_cross_validation.h): the AUC of every fold, their mean and spread,
// and with --png-dir the reference's pictures: ROC curves with the folds overlaid
// (Fig. 2, roc-R.png) and the standardised feature weights with their standard
// deviation across folds (Fig. 3, weights-R.png). --exclude-type trains without the
// scenes holding those object types and tests on all (the generalisation test).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/physics_command.h"
#include "cli/progress_bar.h"
#include "cli/readable_file.h"
#include "physics/relation_cross_validation.h"
#include "viz/line_plot.h"

namespace loci::cli {
namespace {

struct EvaluateOptions {
  std::string data, pngDir;
  std::vector<std::string> relations, excludeTypes;
  std::size_t folds = 10, threads = 1;
  std::uint64_t seed = 1;
  double threshold = 0.5;
  bool json = false, quiet = false;
};

void writePictures(const CrossValidationResult& cv, const std::string& dir, const std::string& suffix) {
  const std::string r = functionalRelationName(cv.relation);
  std::vector<viz::LineSeries> roc;
  for (std::size_t k = 0; k < cv.folds.size(); ++k) {
    viz::LineSeries s{"fold " + std::to_string(k + 1), {}, {}, {}};
    for (const RocPoint& p : cv.folds[k].roc->points()) s.x.push_back(p.falsePositiveRate), s.y.push_back(p.truePositiveRate);
    roc.push_back(std::move(s));
  }
  roc.push_back({"chance", {0.0, 1.0}, {0.0, 1.0}, {}});
  viz::LinePlotParams rp;
  rp.title = r + ": ROC curves of " + std::to_string(cv.folds.size()) + " folds, AUC " +
             std::to_string(cv.meanAuc).substr(0, 5) + suffix;
  rp.xLabel = "false positive rate";
  rp.yLabel = "true positive rate";
  rp.markers = false;
  rp.width = 640;
  viz::LinePlot::writePng(dir + "/roc-" + r + ".png", roc, rp);
  viz::LineSeries w{"mean +- sd over folds", {}, {}, {}};
  for (Eigen::Index j = 0; j < cv.meanWeights.size(); ++j) {
    w.x.push_back(static_cast<double>(j));
    w.y.push_back(cv.meanWeights(j));
    w.spread.push_back(cv.stddevWeights(j));
  }
  viz::LinePlotParams wp;
  wp.title = r + ": weights of the standardised features (0: bias)" + suffix;
  wp.xLabel = "feature index";
  wp.yLabel = "weight";
  wp.lines = false;
  wp.width = 1000;
  wp.legendWidth = 180;
  viz::LinePlot::writePng(dir + "/weights-" + r + ".png", {w}, wp);
}

nlohmann::ordered_json toJson(const CrossValidationResult& cv) {
  nlohmann::ordered_json j;
  j["relation"] = functionalRelationName(cv.relation);
  j["mean_auc"] = cv.meanAuc;
  j["stddev_auc"] = cv.stddevAuc;
  j["min_auc"] = cv.minAuc;
  j["max_auc"] = cv.maxAuc;
  j["folds"] = nlohmann::ordered_json::array();
  for (const auto& f : cv.folds) {
    nlohmann::ordered_json fj;
    fj["auc"] = f.auc;
    fj["test_scenes"] = f.testScenes.size();
    fj["test_pairs"] = f.testPairs;
    fj["test_positives"] = f.testPositives;
    fj["train_pairs"] = f.trainPairs;
    fj["features"] = f.model.terms.size();
    fj["fit"] = {{"stop", sparseBayesStopName(f.fitStop)}, {"iterations", f.fitIterations}, {"restarts", f.fitRestarts}};
    j["folds"].push_back(fj);
  }
  return j;
}

void printTable(const CrossValidationResult& cv) {
  std::cout << functionalRelationName(cv.relation) << ": " << cv.folds.size() << "-fold cross-validation by scene\n"
            << "  fold  scenes  train pairs  test pairs  positives  features     AUC  fit\n";
  for (std::size_t k = 0; k < cv.folds.size(); ++k) {
    const auto& f = cv.folds[k];
    std::cout << "  " << std::setw(4) << k + 1 << std::setw(8) << f.testScenes.size() << std::setw(13) << f.trainPairs
              << std::setw(12) << f.testPairs << std::setw(11) << f.testPositives << std::setw(10)
              << f.model.terms.size() << std::setw(8) << std::fixed << std::setprecision(4) << f.auc << "  "
              << sparseBayesStopName(f.fitStop) << ", " << f.fitIterations << " iterations, " << f.fitRestarts
              << " restart(s)\n";
  }
  std::cout << "  AUC mean " << cv.meanAuc << ", sd over folds " << cv.stddevAuc << ", range [" << cv.minAuc << ", "
            << cv.maxAuc << "]\n";
}

void runEvaluate(const EvaluateOptions& o) {
  std::vector<FunctionalRelation> relations;
  for (const auto& r : o.relations) relations.push_back(relationOption(r, "--relation"));
  RelationCrossValidationParams p;
  p.folds = o.folds;
  p.seed = o.seed;
  p.threads = o.threads;
  p.learner.threshold = o.threshold;
  std::string suffix;
  for (const auto& t : o.excludeTypes) {
    p.trainWithout.push_back(typeOption(t, "--exclude-type"));
    suffix += (suffix.empty() ? " (trained without " : ", ") + t;
  }
  if (!suffix.empty()) suffix += ")";
  const RelationDataset data = RelationDataset::load(o.data);
  if (!o.pngDir.empty()) std::filesystem::create_directories(o.pngDir);
  const RelationCrossValidation cv(p);
  ProgressBar bar("evaluate", relations.size() * o.folds, "folds");
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < relations.size(); ++i) {
    const CrossValidationResult res = cv.run(data, relations[i], [&](std::size_t done, std::size_t) {
      if (!o.quiet) bar.update(i * o.folds + done);
    });
    if (!o.pngDir.empty()) writePictures(res, o.pngDir, suffix);
    if (o.json) out.push_back(toJson(res));
    else printTable(res);
  }
  if (o.json) std::cout << out.dump(2) << "\n";
  else if (!o.pngDir.empty()) std::cout << "wrote roc-R.png and weights-R.png per relation to " << o.pngDir << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = physicsCommand(app)->add_subcommand(
      "evaluate", "Cross-validate relation models by scene: AUC per fold, ROC curves and feature weights as PNG");
  cmd->add_option("data", opts->data, "relation data file (loci physics simulate --out)")->required()->check(kReadableFile);
  cmd->add_option("--relation", opts->relations, "relations to evaluate: FOR SUP LOC PRO CON")->required()->delimiter(',');
  cmd->add_option("--folds", opts->folds, "number of folds")->default_val(10)->check(CLI::Range(2, 1000));
  cmd->add_option("--seed", opts->seed, "seed of the split of the scenes into folds")->default_val(1);
  cmd->add_option("--threshold", opts->threshold, "ground truth >= this is a positive target")
      ->default_val(0.5)
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--exclude-type", opts->excludeTypes,
                  "train without the scenes holding these object types, test on all (the generalisation test)")
      ->delimiter(',');
  cmd->add_option("--png-dir", opts->pngDir, "write roc-R.png (Fig. 2) and weights-R.png (Fig. 3) here");
  cmd->add_option("--threads", opts->threads, "folds trained at once (0: one per hardware thread)")
      ->default_val(1)
      ->check(CLI::Range(0, 256));
  cmd->add_flag("--json", opts->json, "print JSON instead of tables");
  cmd->add_flag("--quiet", opts->quiet, "no progress bar");
  cmd->callback([opts]() { runEvaluate(*opts); });
});

}  // namespace
}  // namespace loci::cli
