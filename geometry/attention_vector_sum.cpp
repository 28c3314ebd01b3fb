#include "geometry/attention_vector_sum.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {
namespace {

struct Accumulator {
  Eigen::Vector3d target, focus;
  double width = 0.0;
  const AttentionParams* params = nullptr;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;

  // Bisects the simplex at its longest edge while it is coarse for its place in the
  // beam; each piece adds its measure times the attention at its centroid.
  template <std::size_t N>
  void add(const std::array<Eigen::Vector3d, N>& v, int depth = 0) {
    std::size_t bi = 0, bj = 1;
    double longest = 0.0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < N; ++i) {
      c += v[i];
      for (std::size_t j = i + 1; j < N; ++j)
        if (const double e = (v[i] - v[j]).squaredNorm(); e > longest) longest = e, bi = i, bj = j;
    }
    c /= static_cast<double>(N);
    longest = std::sqrt(longest);
    const double reach = (c - focus).norm();
    // depth < 40 bounds needle-shaped pieces; it is never reached otherwise.
    if (longest > params->minPiece && longest > params->refinement * (width + reach) && depth < 40) {
      const Eigen::Vector3d mid = 0.5 * (v[bi] + v[bj]);
      std::array<Eigen::Vector3d, N> a = v, b = v;
      a[bi] = mid;
      b[bj] = mid;
      add(a, depth + 1);
      add(b, depth + 1);
      return;
    }
    double measure = 0.0;
    if constexpr (N == 3) measure = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
    else measure = std::abs((v[1] - v[0]).dot((v[2] - v[0]).cross(v[3] - v[0]))) / 6.0;
    const double a = measure * std::exp(-reach / width);
    sum += a * (target - c);
    total += a;
  }

  Eigen::Vector3d result() const { return total > 0.0 ? Eigen::Vector3d(sum / total) : Eigen::Vector3d(target - focus); }
};

Accumulator start(const Eigen::Vector3d& target, const Eigen::Vector3d& focus, const AttentionParams& p) {
  LOCI_REQUIRE(p.lambda > 0 && p.minWidth > 0 && p.refinement > 0 && p.minPiece > 0,
               "AttentionParams: every parameter must be positive");
  Accumulator acc;
  acc.target = target;
  acc.focus = focus;
  acc.width = p.lambda * std::max((target - focus).norm(), p.minWidth);
  acc.params = &p;
  return acc;
}

}  // namespace

Eigen::Vector3d attentionVectorSum(const WorldShape& landmark, const Eigen::Vector3d& target,
                                   const AttentionParams& params) {
  // The nearest point of the body: the target itself when inside a part.
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d focus = target;
  for (const auto& part : landmark.parts()) {
    const PointQuery q = part.query(target);
    const double d = std::max(q.signedDistance, 0.0);
    if (d < best) best = d, focus = target - d * q.direction;
  }
  Accumulator acc = start(target, focus, params);
  for (const auto& part : landmark.parts())
    for (const auto& t : part.triangles()) acc.add<4>({part.centroid(), t[0], t[1], t[2]});
  return acc.result();
}

Eigen::Vector3d attentionVectorSum(const std::vector<std::vector<Eigen::Vector3d>>& polygons,
                                   const Eigen::Vector3d& target, const AttentionParams& params) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d focus = target;
  for (const auto& poly : polygons)
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      const Eigen::Vector3d c = closestPointOnTriangle(target, poly[0], poly[i], poly[i + 1]);
      if (const double d = (c - target).squaredNorm(); d < best) best = d, focus = c;
    }
  if (!std::isfinite(best)) return Eigen::Vector3d::Zero();
  Accumulator acc = start(target, focus, params);
  for (const auto& poly : polygons)
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) acc.add<3>({poly[0], poly[i], poly[i + 1]});
  return acc.result();
}

}  // namespace loci
