// Random search problems for the simulation of sec. VI-A (docs/object-search.md,
// "Simulation"): one environment drawn from the seed (rooms, landmarks, strategies,
// costs, detection probabilities), then any number of random priors over its
// configurations. Per room:
//   landmarks: 1 to 3 of table, bookcase, shelves, desk, cabinet (ON a table or desk,
//     IN the others); a room size factor s ~ U[0.7, 1.5];
//   configurations: "T IN room" (anywhere else), "T ON|IN landmark IN room" per
//     landmark, "T IN box ON|IN landmark1 IN room";
//   actions (costs before travel; c_s = c_f * U[0.4, 0.6] throughout):
//     room sweep (direct): c_f = s U[500, 900], detects "IN room" U[0.6, 0.8], each
//       landmark configuration U[0.2, 0.4] and the box U[0.1, 0.2];
//     per landmark, direct (the chain's density, landmark unknown): c_f = s U[200, 400],
//       detect U[0.5, 0.7]; indirect (landmark first): c_f = s U[250, 450], U[0.8, 0.95];
//     box, direct: c_f = s U[200, 400], detect U[0.4, 0.6]; box, indirect (landmark1,
//       box, target): c_f = s U[300, 500], U[0.8, 0.95], and after landmark1's indirect
//       action failed (landmark1 found) both its costs times U[0.4, 0.6] (special);
//   travel: corridor (the start) to each room U[300, 800], room i to room i+1
//     U[200, 500], travel otherwise along the cheapest path.
// A prior: absent ~ U[absentMin, absentMax], the rest split over all configurations by
// weights ~ Exp(1) (a flat Dirichlet). future_cost (Ebar of eq. 7) is the mean over rooms
// of the travel from the start plus the room sweep's failure cost.
#pragma once

#include <cstddef>
#include <cstdint>

#include "search/problem.h"

namespace loci::search {

struct RandomProblemParams {
  std::size_t rooms = 4;
  std::uint64_t seed = 1;
  double stopThreshold = 0.05;
  double absentMin = 0.1;
  double absentMax = 0.3;
};

class RandomProblem {
 public:
  using Params = RandomProblemParams;
  explicit RandomProblem(const Params& params);

  // The environment with the k-th prior (the same k gives the same problem).
  Problem draw(std::size_t k) const;
  const ProblemData& environment() const { return env_; }

 private:
  Params params_;
  ProblemData env_;  // configuration probabilities unset
};

}  // namespace loci::search
