// The probability of each cell of a search grid (the cells c_1 .. c_n of the reference's
// eq. (1)): p(c_i) = P(the object's reference point lies in cell i), summing to the
// probability mass the step's configuration gives the object, not necessarily 1.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "perception/relation_density.h"

namespace loci {

// Cells [lo, hi) along each axis of a grid (flat indices via DensityGrid::index).
struct CellBox {
  std::array<std::size_t, 3> lo{0, 0, 0};
  std::array<std::size_t, 3> hi{0, 0, 0};
  bool empty() const { return lo[0] >= hi[0] || lo[1] >= hi[1] || lo[2] >= hi[2]; }
};

class CellDensity {
 public:
  // Throws InvalidArgument when the value count differs from the grid's cell count or a
  // value is negative or not finite.
  CellDensity(DensityGrid grid, std::vector<double> values);
  CellDensity();  // no cells
  static CellDensity zeros(DensityGrid grid);

  const DensityGrid& grid() const { return grid_; }
  const std::vector<double>& values() const { return values_; }
  std::size_t size() const { return values_.size(); }
  double mass() const { return mass_; }

  // The same shape scaled to sum `mass` (>= 0); throws ZeroMass when this sums to 0.
  CellDensity normalisedTo(double mass) const;
  // The smallest box holding every cell with p > 0 (empty when the mass is 0).
  CellBox support() const;
  // The cell holding p (closed at the grid's upper faces), or none outside the grid.
  std::optional<std::size_t> cellOf(const Eigen::Vector3d& p) const;
  // Probability-weighted mean of the cell centres; throws ZeroMass when the mass is 0.
  Eigen::Vector3d mean() const;

  void print(std::ostream& os) const;
  bool equals(const CellDensity& other, double tol = 1e-9) const;

 private:
  DensityGrid grid_;
  std::vector<double> values_;
  double mass_ = 0.0;
};

}  // namespace loci
