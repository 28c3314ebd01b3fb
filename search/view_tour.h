// The order in which the robot visits a step's views and what it costs (the reference's
// step cost: "the total distance travelled to visit all the view points in the set").
//
// Order: nearest neighbour from the start, by Euclidean distance in the floor plane
// (x, y of the camera positions; straight lines, obstacles not detoured), ties to the
// lower index; the tour ends at the last view (no return). Cost of the first m views:
//     T(m) = sum_{l <= m} leg_l + m * perViewCost.
// perViewCost (metres of travel worth) stands for turning the pan-tilt unit, taking the
// image and running the recogniser: without it, views clustered around the robot would
// make a step nearly free however many of them it needs, and a step of two views would
// cost the same as one of thirty taken from the same spot.
#pragma once

#include <cstddef>
#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "search/view_cone.h"

namespace loci {

struct ViewTourParams {
  double perViewCost = 0.5;  // >= 0
};

class ViewTour {
 public:
  using Params = ViewTourParams;

  // Throws InvalidArgument for a negative or non-finite perViewCost.
  static ViewTour plan(const Eigen::Vector2d& start, const std::vector<ViewCone>& views, const Params& params = {});

  const std::vector<std::size_t>& order() const { return order_; }  // indices into the views given
  const std::vector<double>& legs() const { return legs_; }         // travel of each leg, in visiting order
  // T(m) for m = 1 .. n, in visiting order.
  const std::vector<double>& prefixCosts() const { return prefix_; }
  double travel() const { return travel_; }
  double cost() const { return prefix_.empty() ? 0.0 : prefix_.back(); }  // T(n)
  const Eigen::Vector2d& end() const { return end_; }  // the start when there are no views

  void print(std::ostream& os) const;

 private:
  std::vector<std::size_t> order_;
  std::vector<double> legs_;
  std::vector<double> prefix_;
  double travel_ = 0.0;
  Eigen::Vector2d end_ = Eigen::Vector2d::Zero();
};

}  // namespace loci
