// The ROC curve of scores against binary labels and the area under it (AUC), as the
// reference evaluates its learned relation models (Sec. IV-V, Fig. 2).
//
// The curve runs through (false positive rate, true positive rate) at every distinct
// score used as a threshold (score >= threshold is positive), from (0, 0) to (1, 1);
// tied scores make one diagonal step. AUC is the trapezoidal area under it, which equals
// the Mann-Whitney statistic P(score of a positive > score of a negative) + P(tie) / 2.
#pragma once

#include <cstddef>
#include <ostream>
#include <vector>

#include <Eigen/Core>

namespace loci {

struct RocPoint {
  double falsePositiveRate = 0.0, truePositiveRate = 0.0;
  double threshold = 0.0;  // scores >= this are positive (+infinity at (0, 0))
};

class RocCurve {
 public:
  // labels in {0, 1}, one per score. Throws InvalidArgument for different sizes, a
  // non-finite score, a label other than 0 and 1, or a single class.
  RocCurve(const Eigen::VectorXd& scores, const Eigen::VectorXd& labels);

  const std::vector<RocPoint>& points() const { return points_; }
  double auc() const { return auc_; }
  std::size_t positives() const { return positives_; }
  std::size_t negatives() const { return negatives_; }

  void print(std::ostream& os) const;

 private:
  std::vector<RocPoint> points_;
  double auc_ = 0.0;
  std::size_t positives_ = 0, negatives_ = 0;
};

}  // namespace loci
