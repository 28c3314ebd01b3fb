// The lattice compositions against their definitions, summed term by term.
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"
#include "search/lattice_density.h"
#include "search/search_lattice.h"

namespace loci {
namespace {

LatticeDensity randomLattice(const LatticeIndex& lo, const std::array<std::size_t, 3>& dims, std::uint64_t seed) {
  SeededRandom rng(seed);
  LatticeBox b;
  b.lo = lo;
  b.dims = dims;
  std::vector<double> v(b.size());
  for (double& x : v) x = rng.uniform() < 0.3 ? 0.0 : rng.uniform();
  return LatticeDensity(b, std::move(v));
}

TEST(LatticeDensity, ConvolutionIsTheSumOverParentPositions) {
  const LatticeDensity p = randomLattice({-1, 2, 0}, {3, 2, 4}, 1);
  const LatticeDensity k = randomLattice({1, -1, -2}, {2, 3, 2}, 2);
  const LatticeDensity c = p.convolve(k);
  EXPECT_EQ(c.box().lo, (LatticeIndex{0, 1, -2}));
  EXPECT_EQ(c.box().dims, (std::array<std::size_t, 3>{4, 4, 5}));
  for (std::size_t f = 0; f < c.values().size(); ++f) {
    const LatticeIndex x = c.box().indexOf(f);
    double direct = 0;
    for (std::size_t g = 0; g < p.values().size(); ++g) {
      const LatticeIndex y = p.box().indexOf(g);
      direct += p.values()[g] * k.at({x[0] - y[0], x[1] - y[1], x[2] - y[2]});
    }
    EXPECT_NEAR(c.values()[f], direct, 1e-12);
  }
  EXPECT_NEAR(c.sum(), p.sum() * k.sum(), 1e-12);
}

TEST(LatticeDensity, AverageOverShiftsIsTheMeanOfShiftedCopies) {
  const LatticeDensity d = randomLattice({2, -3, 1}, {4, 3, 2}, 3);
  const std::array<std::size_t, 3> n{3, 1, 5};
  const LatticeDensity a = d.averageOverShifts(n);
  EXPECT_EQ(a.box().lo, d.box().lo);
  EXPECT_EQ(a.box().dims, (std::array<std::size_t, 3>{6, 3, 6}));
  for (std::size_t f = 0; f < a.values().size(); ++f) {
    const LatticeIndex x = a.box().indexOf(f);
    double direct = 0;
    for (std::int64_t s0 = 0; s0 < 3; ++s0)
      for (std::int64_t s2 = 0; s2 < 5; ++s2) direct += d.at({x[0] - s0, x[1], x[2] - s2});
    EXPECT_NEAR(a.values()[f], direct / 15, 1e-12);
  }
  // Averaging commutes with convolution (what lets a chain compose kernels first).
  const LatticeDensity k = randomLattice({-1, 0, 0}, {2, 2, 3}, 4);
  EXPECT_TRUE(a.convolve(k).equals(d.convolve(k).averageOverShifts(n), 1e-12));
  EXPECT_THROW(d.averageOverShifts({0, 1, 1}), InvalidArgument);
}

TEST(LatticeDensity, RejectsBadValues) {
  LatticeBox b;
  b.dims = {1, 1, 2};
  EXPECT_THROW(LatticeDensity(b, {1.0}), InvalidArgument);
  EXPECT_THROW(LatticeDensity(b, {1.0, -0.5}), InvalidArgument);
  EXPECT_THROW(LatticeDensity(b, {1.0, NAN}), InvalidArgument);
}

TEST(SearchLattice, CentresBoxesAndAccumulation) {
  DensityGrid g;
  g.lower = {0, 0, 0};
  g.upper = {1.0, 0.5, 0.3};
  g.resolution = {10, 5, 3};
  const SearchLattice l(g, {2, 2, 2});
  EXPECT_NEAR((l.spacing() - Eigen::Vector3d(0.05, 0.05, 0.05)).norm(), 0, 1e-12);
  EXPECT_NEAR((l.centre({0, 0, 0}) - Eigen::Vector3d(0.025, 0.025, 0.025)).norm(), 0, 1e-12);
  EXPECT_NEAR((l.centre({-1, 3, 2}) - Eigen::Vector3d(-0.025, 0.175, 0.125)).norm(), 0, 1e-12);
  const LatticeBox b = l.centresIn({0.025, 0.0, 0.1}, {0.125, 0.049, 0.1});
  EXPECT_EQ(b.lo[0], 0);
  EXPECT_EQ(b.lo[1], 0);
  EXPECT_EQ(b.dims[0], 3u);  // 0.025, 0.075, 0.125 (ends included)
  EXPECT_EQ(b.dims[1], 1u);  // 0.025
  EXPECT_EQ(b.dims[2], 0u);  // no centre at 0.1
  const DensityGrid sub = l.densityGrid(l.centresIn({0.025, 0.025, 0.025}, {0.125, 0.075, 0.025}));
  EXPECT_NEAR((sub.cellCentre(0) - l.centre({0, 0, 0})).norm(), 0, 1e-12);
  EXPECT_NEAR((sub.cellCentre(2, 1, 0) - l.centre({2, 1, 0})).norm(), 0, 1e-12);

  // Sub-cells sum into their cell; the part outside the grid is dropped.
  LatticeBox box;
  box.lo = {-1, 0, 0};
  box.dims = {3, 1, 1};  // lattice x = -1 (outside), 0 and 1 (cell 0)
  const CellDensity c = l.accumulate(LatticeDensity(box, {5.0, 1.0, 3.0}), 2.0);
  EXPECT_NEAR(c.mass(), 2.0, 1e-12);
  EXPECT_NEAR(c.values()[g.index(0, 0, 0)], 2.0, 1e-12);
  LatticeBox outside;
  outside.lo = {40, 0, 0};
  outside.dims = {1, 1, 1};
  EXPECT_THROW(l.accumulate(LatticeDensity(outside, {1.0}), 1.0), ZeroMass);
}

}  // namespace
}  // namespace loci
