#include "search/view_coverage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {

namespace {

// Cells whose centre may lie in [lo, hi] along one axis, clipped to the support; one
// cell of slack each side (the cone test decides).
void cellRange(double lo, double hi, double origin, double step, std::size_t supLo, std::size_t supHi,
               std::size_t& first, std::size_t& last) {
  const double a = std::floor((lo - origin) / step - 0.5) - 1;
  const double b = std::ceil((hi - origin) / step - 0.5) + 1;
  first = static_cast<std::size_t>(std::clamp(a, static_cast<double>(supLo), static_cast<double>(supHi)));
  last = static_cast<std::size_t>(std::clamp(b + 1, static_cast<double>(supLo), static_cast<double>(supHi)));
}

// The x-interval [t0, t1] of the line (t, y, z) a cone can cover: the pyramid's five
// linear constraints and the outer sphere, slightly widened (the per-cell test decides).
bool rowInterval(const ViewCone::Frame& f, double y, double z, double& t0, double& t1) {
  const Eigen::Vector3d a(-f.position.x(), y - f.position.y(), z - f.position.z());  // d(t) = a + t e_x
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  const double fa = f.forward.dot(a), fx = f.forward.x();
  const double la = f.left.dot(a), lx = f.left.x(), ua = f.up.dot(a), ux = f.up.x();
  // g0 + g1 t >= 0 for each constraint.
  const std::array<std::array<double, 2>, 5> g{{{fa, fx},
                                                {f.tanHalfH * fa - la, f.tanHalfH * fx - lx},
                                                {f.tanHalfH * fa + la, f.tanHalfH * fx + lx},
                                                {f.tanHalfV * fa - ua, f.tanHalfV * fx - ux},
                                                {f.tanHalfV * fa + ua, f.tanHalfV * fx + ux}}};
  constexpr double eps = 1e-9;
  for (const auto& [g0, g1] : g) {
    if (std::abs(g1) < 1e-15) {
      if (g0 < -eps) return false;
    } else if (g1 > 0) {
      t0 = std::max(t0, -g0 / g1);
    } else {
      t1 = std::min(t1, -g0 / g1);
    }
  }
  const double disc = a.x() * a.x() - (a.squaredNorm() - f.maxRange2);
  if (disc < 0) return false;
  const double r = std::sqrt(disc);
  t0 = std::max(t0, -a.x() - r);
  t1 = std::min(t1, -a.x() + r);
  return t0 <= t1 + eps;
}

}  // namespace

ViewCoverage::ViewCoverage(CellDensity density, std::vector<ViewCone> views)
    : density_(std::move(density)), views_(std::move(views)) {
  const CellBox support = density_.support();
  cells_.reserve(views_.size());
  for (const auto& v : views_) {
    v.check();
    cells_.push_back(coveredCells(v, density_.grid(), support, &density_.values()));
  }
}

std::vector<std::uint32_t> ViewCoverage::coveredCells(const ViewCone& view, const DensityGrid& g, const CellBox& support,
                                                      const std::vector<double>* p) {
  std::vector<std::uint32_t> out;
  if (support.empty()) return out;
  LOCI_REQUIRE(g.size() <= UINT32_MAX, "ViewCoverage: grid too large for 32-bit cell indices");
  Eigen::Vector3d lo, hi;
  view.bounds(lo, hi);
  const Eigen::Vector3d step = g.cellSize();
  std::array<std::size_t, 3> first{}, last{};
  for (int a = 0; a < 3; ++a) cellRange(lo[a], hi[a], g.lower[a], step[a], support.lo[a], support.hi[a], first[a], last[a]);
  const ViewCone::Frame frame = view.frame();
  for (std::size_t k = first[2]; k < last[2]; ++k) {
    const double z = g.lower.z() + (static_cast<double>(k) + 0.5) * step.z();
    for (std::size_t j = first[1]; j < last[1]; ++j) {
      const double y = g.lower.y() + (static_cast<double>(j) + 0.5) * step.y();
      double t0, t1;
      if (!rowInterval(frame, y, z, t0, t1)) continue;
      std::size_t i0, i1;
      cellRange(t0, t1, g.lower.x(), step.x(), first[0], last[0], i0, i1);
      const std::size_t row = g.index(0, j, k);
      for (std::size_t i = i0; i < i1; ++i) {
        if (p && !((*p)[row + i] > 0)) continue;
        const Eigen::Vector3d x(g.lower.x() + (static_cast<double>(i) + 0.5) * step.x(), y, z);
        if (frame.covers(x)) out.push_back(static_cast<std::uint32_t>(row + i));
      }
    }
  }
  return out;
}

std::vector<std::uint8_t> ViewCoverage::coveredMask(const std::vector<ViewCone>& views, const DensityGrid& grid) {
  CellBox all;
  all.hi = grid.resolution;
  std::vector<std::uint8_t> mask(grid.size(), 0);
  for (const auto& v : views) {
    v.check();
    for (std::uint32_t c : coveredCells(v, grid, all)) mask[c] = 1;
  }
  return mask;
}

double ViewCoverage::mass(std::size_t view) const {
  double m = 0;
  for (std::uint32_t c : cells(view)) m += density_.values()[c];
  return m;
}

double ViewCoverage::gain(std::size_t view, const std::vector<std::uint8_t>& covered) const {
  LOCI_REQUIRE(covered.size() == density_.size(), "ViewCoverage::gain: one flag per cell");
  double m = 0;
  for (std::uint32_t c : cells(view))
    if (!covered[c]) m += density_.values()[c];
  return m;
}

double ViewCoverage::cover(std::size_t view, std::vector<std::uint8_t>& covered) const {
  LOCI_REQUIRE(covered.size() == density_.size(), "ViewCoverage::cover: one flag per cell");
  double m = 0;
  for (std::uint32_t c : cells(view))
    if (!covered[c]) {
      m += density_.values()[c];
      covered[c] = 1;
    }
  return m;
}

}  // namespace loci
