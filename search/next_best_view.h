// Greedy next-best-view selection for one strategy step (the reference's eq. (1) and
// Sec. III-B). With p(c_i) the step's density and U the cells not yet covered, each
// pick is
//     j* = argmax_j  sum_{i in U} p(c_i) S(c_i, j),                                (1)
// and its cells leave U. Picks go on while the remaining probability is at least
// remainingFraction of the step's initial mass (the reference's 30%: views are added
// until more than 70% is covered). Ties go to the lower view index.
//
// Lazy evaluation: coverage is submodular, so a view's gain can only shrink as views are
// picked; its last computed gain is an upper bound, and the view on top of the bound
// heap is recomputed until one stays on top. This picks exactly what the plain argmax
// of (1) picks, ties included.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

#include "search/view_coverage.h"

namespace loci {

struct NextBestViewParams {
  double remainingFraction = 0.3;  // in [0, 1]
  std::size_t maxViews = 0;        // 0: no limit
};

enum class NbvStop {
  RemainingBelowThreshold,  // the step's views are complete
  NoGain,                   // no candidate covers any remaining probability
  ViewLimit,                // maxViews picked
};

const char* nbvStopName(NbvStop s);

struct NbvResult {
  std::vector<std::size_t> views;  // candidate indices, in pick order
  std::vector<double> gains;       // mass each pick added
  double initialMass = 0.0;
  double coveredMass = 0.0;
  NbvStop stop = NbvStop::NoGain;
  std::vector<std::uint8_t> covered;  // one flag per grid cell

  double coveredFraction() const { return initialMass > 0 ? coveredMass / initialMass : 0.0; }
  void print(std::ostream& os) const;
};

class NextBestView {
 public:
  using Params = NextBestViewParams;

  // Throws InvalidArgument when remainingFraction is outside [0, 1].
  explicit NextBestView(Params params = {});

  NbvResult run(const ViewCoverage& coverage) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
