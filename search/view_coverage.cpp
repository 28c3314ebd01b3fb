#include "search/view_coverage.h"

#include <algorithm>
#include <cmath>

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
  for (std::size_t k = first[2]; k < last[2]; ++k)
    for (std::size_t j = first[1]; j < last[1]; ++j) {
      const std::size_t row = g.index(0, j, k);
      for (std::size_t i = first[0]; i < last[0]; ++i) {
        if (p && !((*p)[row + i] > 0)) continue;
        if (frame.covers(g.cellCentre(i, j, k))) out.push_back(static_cast<std::uint32_t>(row + i));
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
