#include "search/lookahead.h"

namespace loci::search {

double FutureCostModel::estimate(double cn, double qn) const {
  double denominator = 1;
  switch (kind) {
    case FutureCost::Constant:
      return cn + qn * futureCost;
    case FutureCost::SelfConsistent:
      denominator = 1 - qn;
      break;
    case FutureCost::Proportional:
      // absent = 1 leaves nothing to find; the planners never get here then.
      denominator = absent < 1 ? 1 - qn * (qn - absent) / (1 - absent) : 1 - qn;
      break;
  }
  // Q_n = 1 (nothing can be found): the estimate is unbounded, never NaN.
  if (!(denominator > 0)) return cn > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return cn / denominator;
}

}  // namespace loci::search
