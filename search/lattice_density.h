// A density over a box of the fine lattice under a search grid (search/search_lattice.h),
// indexed by integers of any sign, and the two compositions that build relation chains:
//
//   convolve:           (P * K)(x) = sum_y P(y) K(x - y)
//     the density of a child when its parent's lattice position y is distributed as P
//     and the child's offset from its parent as K (a kernel: the child's relation
//     density around a parent whose reference point sits at lattice index 0);
//   averageOverShifts:  A(x) = (1 / |N|) sum_{n in N} D(x - n),  N = [0, n0) x [0, n1) x [0, n2)
//     the mixture of D over an unlocated landmark's positions, uniform on a lattice
//     block (separable running sums, so O(size) whatever |N| is).
//
// Both are exact on the lattice; they commute, so a chain can compose its small kernels
// first and spread the result over the room last.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

namespace loci {

using LatticeIndex = std::array<std::int64_t, 3>;

struct LatticeBox {
  LatticeIndex lo{0, 0, 0};
  std::array<std::size_t, 3> dims{0, 0, 0};

  std::size_t size() const { return dims[0] * dims[1] * dims[2]; }
  bool empty() const { return size() == 0; }
  // i fastest, as DensityGrid::index.
  std::size_t flat(std::size_t i, std::size_t j, std::size_t k) const { return i + dims[0] * (j + dims[1] * k); }
  LatticeIndex indexOf(std::size_t flat) const;
  bool contains(const LatticeIndex& x) const;
  bool equals(const LatticeBox& other) const { return lo == other.lo && dims == other.dims; }
};

class LatticeDensity {
 public:
  // Throws InvalidArgument when the value count differs from the box size or a value is
  // negative or not finite.
  LatticeDensity(LatticeBox box, std::vector<double> values);

  const LatticeBox& box() const { return box_; }
  const std::vector<double>& values() const { return values_; }
  double sum() const;
  double at(const LatticeIndex& x) const;  // 0 outside the box

  LatticeDensity convolve(const LatticeDensity& kernel) const;
  // counts: |N| along each axis, each >= 1.
  LatticeDensity averageOverShifts(const std::array<std::size_t, 3>& counts) const;

  void print(std::ostream& os) const;
  bool equals(const LatticeDensity& other, double tol = 1e-9) const;

 private:
  LatticeBox box_;
  std::vector<double> values_;
};

}  // namespace loci
