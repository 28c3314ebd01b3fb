#include "search/lookahead.h"

#include <cstdio>

#include "engine/base/error.h"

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

void requireLookaheadSize(double sequences, double limit, const std::string& what) {
  if (!(sequences > limit)) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, " means up to %.3g sequences (limit %.3g)", sequences, limit);
  throw ModelTooLarge(what + buf + "; use a smaller depth");
}

}  // namespace loci::search
