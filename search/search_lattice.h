// The fine lattice under a search grid: each cell split into s_x x s_y x s_z sub-cells
// (s = subdivision, per axis), indexed by integers of any sign so that boxes may reach
// past the room. Lattice index x has its centre at
//   grid.lower + (x + 1/2) * cellSize / s   (per axis).
//
// Relation densities are evaluated on the lattice cells and summed into the grid's
// cells: a cell's probability is the integral of the density over its sub-cells.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "perception/relation_density.h"
#include "search/cell_density.h"
#include "search/lattice_density.h"

namespace loci {

class SearchLattice {
 public:
  // Throws InvalidArgument for an empty grid or a subdivision of 0.
  SearchLattice(DensityGrid grid, std::array<std::size_t, 3> subdivision);

  const DensityGrid& grid() const { return grid_; }
  const std::array<std::size_t, 3>& subdivision() const { return subdivision_; }
  Eigen::Vector3d spacing() const { return spacing_; }

  Eigen::Vector3d centre(const LatticeIndex& x) const;
  // The lattice indices whose centre lies in [a, b] on every axis (1e-9 of a spacing of
  // slack at the ends); dims 0 on an axis where none does.
  LatticeBox centresIn(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // The lattice cells of `box` as a DensityGrid (for relationDensity).
  DensityGrid densityGrid(const LatticeBox& box) const;
  // Every lattice cell under the grid.
  LatticeBox roomBox() const;

  // The part of d that lies under the grid, summed into its cells and scaled to `mass`;
  // throws ZeroMass when none does.
  CellDensity accumulate(const LatticeDensity& d, double mass) const;
  // Weighted mean of the lattice centres (the whole of d); throws ZeroMass for sum 0.
  Eigen::Vector3d mean(const LatticeDensity& d) const;

 private:
  DensityGrid grid_;
  std::array<std::size_t, 3> subdivision_;
  Eigen::Vector3d spacing_;
};

}  // namespace loci
