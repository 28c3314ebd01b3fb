// Candidate views for next-best-view selection (the reference: "the set of candidate
// view points is determined by randomly sampling the reachable space"), seeded.
//
// Each candidate is drawn independently: its floor position uniformly over the room's
// floor rectangle, rejected until it is reachable (SearchRegion::reachable with the
// robot's radius as clearance: clear of the walls and of every obstacle's footprint);
// the camera at cameraHeight above the floor; pan uniform in [0, 2 pi); tilt uniform in
// [tiltMin, tiltMax]. Fields of view and ranges are those of `camera`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "search/search_region.h"
#include "search/view_cone.h"

namespace loci {

struct ViewSamplerParams {
  std::size_t count = 500;
  std::uint64_t seed = 1;
  double cameraHeight = 1.4;  // metres above the floor, the reference robot's camera
  double robotRadius = 0.3;   // metres
  double tiltMin = -0.7;      // radians
  double tiltMax = 0.2;
  ViewCone camera;  // only its fields of view and ranges are used
  std::size_t attemptsPerView = 10000;
};

class ViewSampler {
 public:
  using Params = ViewSamplerParams;

  // Throws InvalidArgument for a bad camera, tiltMin > tiltMax or a negative radius.
  explicit ViewSampler(Params params = {});

  // Throws InvalidArgument when a candidate finds no reachable position in
  // attemptsPerView draws (the free floor is empty or a sliver).
  std::vector<ViewCone> sample(const SearchRegion& region) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
