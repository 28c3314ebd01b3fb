#include "search/view_tour.h"

#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {

ViewTour ViewTour::plan(const Eigen::Vector2d& start, const std::vector<ViewCone>& views, const Params& params) {
  LOCI_REQUIRE(std::isfinite(params.perViewCost) && params.perViewCost >= 0, "ViewTour: perViewCost must be >= 0");
  LOCI_REQUIRE(start.allFinite(), "ViewTour: the start must be finite");
  for (const auto& v : views) LOCI_REQUIRE(v.position.allFinite(), "ViewTour: view positions must be finite");
  ViewTour t;
  t.end_ = start;
  std::vector<bool> done(views.size(), false);
  for (std::size_t step = 0; step < views.size(); ++step) {
    std::size_t best = views.size();
    double bestD = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < views.size(); ++v) {
      if (done[v]) continue;
      const double d = (views[v].position.head<2>() - t.end_).norm();
      if (d < bestD) {
        bestD = d;
        best = v;
      }
    }
    done[best] = true;
    t.order_.push_back(best);
    t.legs_.push_back(bestD);
    t.travel_ += bestD;
    t.prefix_.push_back(t.travel_ + static_cast<double>(step + 1) * params.perViewCost);
    t.end_ = views[best].position.head<2>();
  }
  return t;
}

void ViewTour::print(std::ostream& os) const {
  os << "ViewTour(" << order_.size() << " views, travel " << travel_ << ", cost " << cost() << ")";
}

}  // namespace loci
