#include "search/next_best_view.h"

#include <cmath>
#include <queue>

#include "engine/base/error.h"

namespace loci {

const char* nbvStopName(NbvStop s) {
  switch (s) {
    case NbvStop::RemainingBelowThreshold: return "remaining below threshold";
    case NbvStop::NoGain: return "no gain";
    case NbvStop::ViewLimit: return "view limit";
  }
  return "?";
}

void NbvResult::print(std::ostream& os) const {
  os << "NbvResult(" << views.size() << " views, covered " << coveredMass << " of " << initialMass << ", stop: "
     << nbvStopName(stop) << ")";
}

NextBestView::NextBestView(Params params) : params_(params) {
  LOCI_REQUIRE(std::isfinite(params_.remainingFraction) && params_.remainingFraction >= 0 &&
                   params_.remainingFraction <= 1,
               "NextBestView: remainingFraction must be in [0, 1]");
}

NbvResult NextBestView::run(const ViewCoverage& coverage) const {
  NbvResult r;
  r.initialMass = coverage.density().mass();
  r.covered.assign(coverage.density().size(), 0);
  // Max-heap on (bound, -index): larger gain first, then the lower index.
  struct Entry {
    double bound;
    std::size_t view;
    bool operator<(const Entry& o) const { return bound < o.bound || (bound == o.bound && view > o.view); }
  };
  std::priority_queue<Entry> heap;
  for (std::size_t j = 0; j < coverage.numViews(); ++j) heap.push({coverage.mass(j), j});
  std::vector<std::size_t> freshAt(coverage.numViews(), 0);  // pick count when the bound was computed
  while (true) {
    if (r.initialMass - r.coveredMass < params_.remainingFraction * r.initialMass) {
      r.stop = NbvStop::RemainingBelowThreshold;
      break;
    }
    if (params_.maxViews > 0 && r.views.size() >= params_.maxViews) {
      r.stop = NbvStop::ViewLimit;
      break;
    }
    std::size_t chosen = coverage.numViews();
    while (!heap.empty()) {
      Entry top = heap.top();
      heap.pop();
      if (freshAt[top.view] == r.views.size()) {
        chosen = top.view;
        break;
      }
      top.bound = coverage.gain(top.view, r.covered);
      freshAt[top.view] = r.views.size();
      heap.push(top);
    }
    if (chosen == coverage.numViews()) {
      r.stop = NbvStop::NoGain;
      break;
    }
    const double g = coverage.cover(chosen, r.covered);
    if (!(g > 0)) {
      r.stop = NbvStop::NoGain;
      break;
    }
    r.views.push_back(chosen);
    r.gains.push_back(g);
    r.coveredMass += g;
  }
  return r;
}

}  // namespace loci
