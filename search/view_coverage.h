// Which cells of a step's density each candidate view covers: S(c_i, j) of the
// reference's eq. (1), as one sorted list of cell indices per view, holding only cells
// with p > 0. A cell is covered when its centre is (ViewCone::covers); only the cells in
// the intersection of the view's bounding box and the density's support are tested.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "search/cell_density.h"
#include "search/view_cone.h"

namespace loci {

class ViewCoverage {
 public:
  // Throws InvalidArgument for a view that fails ViewCone::check.
  ViewCoverage(CellDensity density, std::vector<ViewCone> views);

  const CellDensity& density() const { return density_; }
  const std::vector<ViewCone>& views() const { return views_; }
  std::size_t numViews() const { return views_.size(); }
  const std::vector<std::uint32_t>& cells(std::size_t view) const { return cells_.at(view); }
  // sum_i p(c_i) S(c_i, view): what the view covers on its own.
  double mass(std::size_t view) const;
  // The part of mass(view) on cells not yet marked in `covered` (one flag per cell).
  double gain(std::size_t view, const std::vector<std::uint8_t>& covered) const;
  // Marks the view's cells and returns the mass they add.
  double cover(std::size_t view, std::vector<std::uint8_t>& covered) const;

  // The cells of `box` one view covers, in increasing index order; with `p`, only those
  // with p > 0.
  static std::vector<std::uint32_t> coveredCells(const ViewCone& view, const DensityGrid& grid, const CellBox& box,
                                                 const std::vector<double>* p = nullptr);
  // One flag per grid cell: covered by any of the views (whatever the density there).
  static std::vector<std::uint8_t> coveredMask(const std::vector<ViewCone>& views, const DensityGrid& grid);

 private:
  CellDensity density_;
  std::vector<ViewCone> views_;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace loci
