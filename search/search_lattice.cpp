#include "search/search_lattice.h"

#include <cmath>

#include "engine/base/error.h"

namespace loci {

SearchLattice::SearchLattice(DensityGrid grid, std::array<std::size_t, 3> subdivision)
    : grid_(std::move(grid)), subdivision_(subdivision) {
  LOCI_REQUIRE(grid_.size() > 0, "SearchLattice: empty grid");
  for (std::size_t s : subdivision_) LOCI_REQUIRE(s >= 1, "SearchLattice: the subdivision must be >= 1");
  spacing_ = grid_.cellSize().cwiseQuotient(Eigen::Vector3d(static_cast<double>(subdivision_[0]),
                                                            static_cast<double>(subdivision_[1]),
                                                            static_cast<double>(subdivision_[2])));
}

Eigen::Vector3d SearchLattice::centre(const LatticeIndex& x) const {
  return grid_.lower + Eigen::Vector3d((static_cast<double>(x[0]) + 0.5) * spacing_.x(),
                                       (static_cast<double>(x[1]) + 0.5) * spacing_.y(),
                                       (static_cast<double>(x[2]) + 0.5) * spacing_.z());
}

LatticeBox SearchLattice::centresIn(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  constexpr double slack = 1e-9;
  LatticeBox box;
  for (int d = 0; d < 3; ++d) {
    const double lo = std::ceil((a[d] - grid_.lower[d]) / spacing_[d] - 0.5 - slack);
    const double hi = std::floor((b[d] - grid_.lower[d]) / spacing_[d] - 0.5 + slack);
    box.lo[d] = static_cast<std::int64_t>(lo);
    box.dims[d] = hi >= lo ? static_cast<std::size_t>(hi - lo) + 1 : 0;
  }
  return box;
}

DensityGrid SearchLattice::densityGrid(const LatticeBox& box) const {
  LOCI_REQUIRE(!box.empty(), "SearchLattice::densityGrid: empty box");
  DensityGrid g;
  for (int d = 0; d < 3; ++d) {
    g.lower[d] = grid_.lower[d] + static_cast<double>(box.lo[d]) * spacing_[d];
    g.upper[d] = g.lower[d] + static_cast<double>(box.dims[d]) * spacing_[d];
    g.resolution[d] = box.dims[d];
  }
  return g;
}

LatticeBox SearchLattice::roomBox() const {
  LatticeBox box;
  for (int d = 0; d < 3; ++d) box.dims[d] = grid_.resolution[d] * subdivision_[d];
  return box;
}

CellDensity SearchLattice::accumulate(const LatticeDensity& d, double mass) const {
  std::vector<double> cells(grid_.size(), 0.0);
  const LatticeBox& b = d.box();
  const LatticeIndex s{static_cast<std::int64_t>(subdivision_[0]), static_cast<std::int64_t>(subdivision_[1]),
                       static_cast<std::int64_t>(subdivision_[2])};
  const auto inside = [&](std::int64_t x, int axis) {
    return x >= 0 && x < static_cast<std::int64_t>(grid_.resolution[axis]) * s[axis];
  };
  for (std::size_t k = 0; k < b.dims[2]; ++k) {
    const std::int64_t z = b.lo[2] + static_cast<std::int64_t>(k);
    if (!inside(z, 2)) continue;
    for (std::size_t j = 0; j < b.dims[1]; ++j) {
      const std::int64_t y = b.lo[1] + static_cast<std::int64_t>(j);
      if (!inside(y, 1)) continue;
      for (std::size_t i = 0; i < b.dims[0]; ++i) {
        const std::int64_t x = b.lo[0] + static_cast<std::int64_t>(i);
        if (!inside(x, 0)) continue;
        cells[grid_.index(static_cast<std::size_t>(x / s[0]), static_cast<std::size_t>(y / s[1]),
                          static_cast<std::size_t>(z / s[2]))] += d.values()[b.flat(i, j, k)];
      }
    }
  }
  CellDensity out(grid_, std::move(cells));
  if (!(out.mass() > 0)) throw ZeroMass("SearchLattice::accumulate: no part of the density lies under the grid");
  return out.normalisedTo(mass);
}

Eigen::Vector3d SearchLattice::mean(const LatticeDensity& d) const {
  const double total = d.sum();
  if (!(total > 0)) throw ZeroMass("SearchLattice::mean: the density has no mass");
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (std::size_t f = 0; f < d.values().size(); ++f)
    if (d.values()[f] > 0) m += d.values()[f] * centre(d.box().indexOf(f));
  return m / total;
}

}  // namespace loci
