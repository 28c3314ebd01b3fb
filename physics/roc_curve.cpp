#include "physics/roc_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "engine/base/error.h"

namespace loci {

RocCurve::RocCurve(const Eigen::VectorXd& scores, const Eigen::VectorXd& labels) {
  LOCI_REQUIRE(scores.size() == labels.size(), "RocCurve: one label per score");
  LOCI_REQUIRE(scores.allFinite(), "RocCurve: a score is not finite");
  LOCI_REQUIRE((labels.array() == 0.0 || labels.array() == 1.0).all(), "RocCurve: labels must be 0 or 1");
  positives_ = static_cast<std::size_t>(labels.sum());
  negatives_ = static_cast<std::size_t>(labels.size()) - positives_;
  LOCI_REQUIRE(positives_ > 0 && negatives_ > 0, "RocCurve: both classes are needed");
  std::vector<Eigen::Index> order(static_cast<std::size_t>(scores.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return scores(a) > scores(b); });
  const double np = static_cast<double>(positives_), nn = static_cast<double>(negatives_);
  points_.push_back({0.0, 0.0, std::numeric_limits<double>::infinity()});
  std::size_t tp = 0, fp = 0;
  for (std::size_t i = 0; i < order.size();) {
    const double s = scores(order[i]);
    for (; i < order.size() && scores(order[i]) == s; ++i) (labels(order[i]) > 0.5 ? tp : fp)++;
    const RocPoint& last = points_.back();
    const RocPoint next{static_cast<double>(fp) / nn, static_cast<double>(tp) / np, s};
    auc_ += (next.falsePositiveRate - last.falsePositiveRate) * 0.5 * (next.truePositiveRate + last.truePositiveRate);
    points_.push_back(next);
  }
}

void RocCurve::print(std::ostream& os) const {
  os << "RocCurve(AUC " << auc_ << ", " << positives_ << " positives, " << negatives_ << " negatives, "
     << points_.size() << " points)";
}

}  // namespace loci
