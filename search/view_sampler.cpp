#include "search/view_sampler.h"

#include <cmath>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"

namespace loci {

ViewSampler::ViewSampler(Params params) : params_(std::move(params)) {
  params_.camera.check();
  LOCI_REQUIRE(std::isfinite(params_.tiltMin) && std::isfinite(params_.tiltMax) && params_.tiltMin <= params_.tiltMax,
               "ViewSampler: tilt range needs tiltMin <= tiltMax");
  LOCI_REQUIRE(std::isfinite(params_.robotRadius) && params_.robotRadius >= 0, "ViewSampler: robot radius must be >= 0");
  LOCI_REQUIRE(std::isfinite(params_.cameraHeight), "ViewSampler: camera height must be finite");
  LOCI_REQUIRE(params_.attemptsPerView >= 1, "ViewSampler: attemptsPerView must be >= 1");
}

std::vector<ViewCone> ViewSampler::sample(const SearchRegion& region) const {
  SeededRandom rng(params_.seed);
  std::vector<ViewCone> out;
  out.reserve(params_.count);
  const Eigen::Vector3d lo = region.lower(), hi = region.upper();
  for (std::size_t v = 0; v < params_.count; ++v) {
    std::size_t attempt = 0;
    Eigen::Vector2d xy;
    do {
      LOCI_REQUIRE(attempt++ < params_.attemptsPerView,
                   "ViewSampler: no reachable floor position found in room '" + region.id() + "'");
      xy = {lo.x() + rng.uniform() * (hi.x() - lo.x()), lo.y() + rng.uniform() * (hi.y() - lo.y())};
    } while (!region.reachable(xy, params_.robotRadius));
    ViewCone c = params_.camera;
    c.position = {xy.x(), xy.y(), region.floorZ() + params_.cameraHeight};
    c.pan = 2 * M_PI * rng.uniform();
    c.tilt = params_.tiltMin + rng.uniform() * (params_.tiltMax - params_.tiltMin);
    out.push_back(c);
  }
  return out;
}

}  // namespace loci
