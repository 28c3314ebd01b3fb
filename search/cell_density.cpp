#include "search/cell_density.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/base/error.h"

namespace loci {

CellDensity::CellDensity(DensityGrid grid, std::vector<double> values)
    : grid_(std::move(grid)), values_(std::move(values)) {
  LOCI_REQUIRE(values_.size() == grid_.size(), "CellDensity: value count does not match the grid");
  for (double v : values_) LOCI_REQUIRE(std::isfinite(v) && v >= 0, "CellDensity: values must be finite and >= 0");
  mass_ = std::accumulate(values_.begin(), values_.end(), 0.0);
}

CellDensity::CellDensity() { grid_.resolution = {0, 0, 0}; }

CellDensity CellDensity::zeros(DensityGrid grid) {
  const std::size_t n = grid.size();
  return CellDensity(std::move(grid), std::vector<double>(n, 0.0));
}

CellDensity CellDensity::normalisedTo(double mass) const {
  LOCI_REQUIRE(std::isfinite(mass) && mass >= 0, "CellDensity::normalisedTo: the mass must be finite and >= 0");
  if (!(mass_ > 0)) throw ZeroMass("CellDensity::normalisedTo: the density has no mass");
  std::vector<double> v = values_;
  for (double& x : v) x *= mass / mass_;
  return CellDensity(grid_, std::move(v));
}

CellBox CellDensity::support() const {
  CellBox b;
  b.lo = grid_.resolution;
  const auto& r = grid_.resolution;
  for (std::size_t k = 0; k < r[2]; ++k)
    for (std::size_t j = 0; j < r[1]; ++j)
      for (std::size_t i = 0; i < r[0]; ++i) {
        if (!(values_[grid_.index(i, j, k)] > 0)) continue;
        const std::array<std::size_t, 3> c{i, j, k};
        for (int a = 0; a < 3; ++a) {
          b.lo[a] = std::min(b.lo[a], c[a]);
          b.hi[a] = std::max(b.hi[a], c[a] + 1);
        }
      }
  if (b.empty()) return CellBox{};
  return b;
}

std::optional<std::size_t> CellDensity::cellOf(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d step = grid_.cellSize();
  std::array<std::size_t, 3> c{};
  for (int a = 0; a < 3; ++a) {
    if (!(p[a] >= grid_.lower[a] && p[a] <= grid_.upper[a])) return std::nullopt;
    const auto n = grid_.resolution[a];
    c[a] = std::min(n - 1, static_cast<std::size_t>((p[a] - grid_.lower[a]) / step[a]));
  }
  return grid_.index(c[0], c[1], c[2]);
}

Eigen::Vector3d CellDensity::mean() const {
  if (!(mass_ > 0)) throw ZeroMass("CellDensity::mean: the density has no mass");
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < values_.size(); ++c)
    if (values_[c] > 0) m += values_[c] * grid_.cellCentre(c);
  return m / mass_;
}

void CellDensity::print(std::ostream& os) const {
  const auto& r = grid_.resolution;
  os << "CellDensity(" << r[0] << "x" << r[1] << "x" << r[2] << " cells over [" << grid_.lower.transpose() << "] .. ["
     << grid_.upper.transpose() << "], mass " << mass_ << ")";
}

bool CellDensity::equals(const CellDensity& other, double tol) const {
  if (!grid_.equals(other.grid_, tol)) return false;
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (std::abs(values_[i] - other.values_[i]) > tol) return false;
  return true;
}

}  // namespace loci
