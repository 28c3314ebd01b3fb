// An object detector's reliability in one room: true-positive rate tp and true-negative
// rate tn. Two observation forms:
//  - yes/no ("is there a <class> here?"):
//      P(yes | n >= 1) = tp,   P(no | n = 0) = tn;
//  - a count k of detected objects: each of the n objects present is detected on its own
//    with probability tp, and at most one spurious detection occurs, with probability
//    1 - tn, so k = Binomial(n, tp) + Bernoulli(1 - tn) and
//      P(k | n) = tn Bin(k; n, tp) + (1 - tn) Bin(k - 1; n, tp).
//    For n = 0 this agrees with the yes/no form: P(k = 0 | n = 0) = tn.
// Likelihood vectors are over count states n = 0..maxCount, the last state standing for
// "maxCount or more" (evaluated at n = maxCount, or for a count report k > maxCount at
// n = k, so that no report is impossible under every state).
#pragma once

#include <iosfwd>
#include <vector>

namespace loci {

struct DetectorModel {
  double truePositive = 0.8;
  double trueNegative = 0.8;

  // Throws InvalidArgument unless both rates are in [0, 1].
  void check() const;
  double countProbability(std::size_t reported, std::size_t present) const;
  std::vector<double> countLikelihood(std::size_t reported, std::size_t maxCount) const;
  std::vector<double> presenceLikelihood(bool reported, std::size_t maxCount) const;

  void print(std::ostream& os) const;
  bool equals(const DetectorModel& other, double tol = 1e-9) const;
};

}  // namespace loci
