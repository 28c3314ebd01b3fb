// Step densities: uniform room densities, relation densities on the lattice, chains and
// marginalised landmarks against direct numerical composition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"
#include "geometry/world_shape.h"
#include "search/search_region.h"
#include "search/step_density_builder.h"
#include "search_fixtures.h"

namespace loci {
namespace {

using testing::object;
using testing::openBox;

StepDensityParams lattice(std::size_t s, std::size_t sz = 0) {
  StepDensityParams p;
  p.subdivision = {s, s, sz ? sz : s};
  return p;
}

std::size_t countPositive(const CellDensity& d) {
  return static_cast<std::size_t>(std::count_if(d.values().begin(), d.values().end(), [](double v) { return v > 0; }));
}

TEST(StepDensity, InRoomIsUniformOverTheCellsThatCanHoldTheObject) {
  const SearchRegion room = SearchRegion::room("r", 2.0, 1.5, 2.5);
  const StepDensityBuilder b(room, room.grid(0.1));
  const ChainObject book = object("book", GeometrySpec::box({0.25, 0.15, 0.04}));
  // x: positions [0.125, 1.875] meet 18 cells; y and z meet every cell.
  const StepDensity d = b.inRoom(book, 0.3);
  EXPECT_NEAR(d.cells.mass(), 0.3, 1e-12);
  EXPECT_EQ(countPositive(d.cells), 18u * 15u * 25u);
  for (double v : d.cells.values()) {
    if (v > 0) {
      EXPECT_NEAR(v, 0.3 / (18 * 15 * 25), 1e-15);
    }
  }
  EXPECT_NEAR((d.mean - Eigen::Vector3d(1.0, 0.75, 1.25)).norm(), 0, 1e-9);

  const ChainObject table = object("table", GeometrySpec::box({0.5, 0.45, 0.7}), RoomPlacement::floor());
  const StepDensity f = b.inRoom(table);
  EXPECT_EQ(countPositive(f.cells), 16u * 11u);  // one layer, z in [0.3, 0.4)
  EXPECT_GT(f.cells.values()[f.cells.grid().index(5, 5, 3)], 0);
  EXPECT_NEAR(f.mean.z(), 0.35, 1e-12);
  const StepDensity band = b.inRoom(object("cup", GeometrySpec::box({0.08, 0.08, 0.1}), RoomPlacement::band(0.55, 1.05)));
  EXPECT_EQ(countPositive(band.cells), 20u * 15u * 6u);  // z cells [0.5, 0.6) .. [1.0, 1.1)

  // Solid obstacles remove their cells; hollow ones do not.
  SearchObstacle solid{"cabinet", {0.0, 0.0, 0.0}, {0.6, 0.6, 1.0}, false};
  SearchObstacle hollow{"shelf", {1.4, 0.0, 0.0}, {2.0, 0.6, 1.0}, true};
  const SearchRegion furnished("f", room.lower(), room.upper(), {solid, hollow});
  const StepDensity o = StepDensityBuilder(furnished, furnished.grid(0.1)).inRoom(book);
  // Solid: x cells [0.1, 0.6) meet the positions (5), y [0, 0.6) (6), z [0, 1.0) (10).
  EXPECT_EQ(countPositive(o.cells), 18u * 15u * 25u - 5u * 6u * 10u);
  EXPECT_NEAR(o.cells.mass(), 1.0, 1e-12);

  EXPECT_THROW(b.inRoom(object("bus", GeometrySpec::box({3, 1, 1}))), InvalidArgument);
  SearchObstacle all{"block", room.lower(), room.upper(), false};
  const SearchRegion full("x", room.lower(), room.upper(), {all});
  EXPECT_THROW(StepDensityBuilder(full, full.grid(0.1)).inRoom(book), ZeroMass);
}

// The room grid grown by `pad` cells on every side, so relation densities can be
// evaluated (and normalised) past the walls, as the builder does, and clipped after.
struct Padded {
  DensityGrid grid;
  std::size_t pad;
  DensityGrid room;

  Padded(const DensityGrid& r, std::size_t p) : pad(p), room(r) {
    grid = r;
    const Eigen::Vector3d h = r.cellSize();
    grid.lower -= static_cast<double>(p) * h;
    grid.upper += static_cast<double>(p) * h;
    for (auto& n : grid.resolution) n += 2 * p;
  }
  // Adds w times the relation density of `child` around `parent`, evaluated on the
  // padded cells within the parent's box grown by `margin`.
  void add(std::vector<double>& acc, SpatialRelation r, const ChainObject& child, const WorldShape& parent,
           double w, double margin) const {
    const Eigen::Vector3d h = grid.cellSize();
    const WorldShape c0 = WorldShape::place(child.geometry, Pose{});
    std::array<std::size_t, 3> lo{}, n{};
    for (int a = 0; a < 3; ++a) {
      const double from = parent.lower()[a] - c0.upper()[a] - margin - grid.lower[a];
      const double to = parent.upper()[a] - c0.lower()[a] + margin - grid.lower[a];
      lo[a] = static_cast<std::size_t>(std::max(0.0, std::floor(from / h[a])));
      n[a] = std::min(grid.resolution[a], static_cast<std::size_t>(std::ceil(to / h[a]))) - lo[a];
    }
    DensityGrid sub;
    sub.lower = grid.lower + Eigen::Vector3d(lo[0] * h[0], lo[1] * h[1], lo[2] * h[2]);
    sub.upper = sub.lower + Eigen::Vector3d(n[0] * h[0], n[1] * h[1], n[2] * h[2]);
    sub.resolution = n;
    const RelationDensity d =
        relationDensity(r, child.geometry, child.orientation, parent, sub, {}, DensitySampling::CellAverage);
    for (std::size_t k = 0; k < n[2]; ++k)
      for (std::size_t j = 0; j < n[1]; ++j)
        for (std::size_t i = 0; i < n[0]; ++i)
          acc[grid.index(lo[0] + i, lo[1] + j, lo[2] + k)] += w * d.values()[sub.index(i, j, k)];
  }
  // The part under the room, normalised to 1.
  std::vector<double> clip(const std::vector<double>& acc) const {
    std::vector<double> out(room.size(), 0.0);
    double total = 0;
    for (std::size_t k = 0; k < room.resolution[2]; ++k)
      for (std::size_t j = 0; j < room.resolution[1]; ++j)
        for (std::size_t i = 0; i < room.resolution[0]; ++i)
          total += out[room.index(i, j, k)] = acc[grid.index(i + pad, j + pad, k + pad)];
    for (double& v : out) v /= total;
    return out;
  }
};

double totalVariation(const std::vector<double>& a, const CellDensity& b) {
  double tv = 0;
  for (std::size_t c = 0; c < a.size(); ++c) tv += std::abs(a[c] - b.values()[c] / b.mass());
  return tv;
}

// A located landmark: the chain's cells are the relation density integrated over each
// cell (its lattice sub-cells summed), here against relationDensity evaluated at the
// lattice resolution around the table with a wider margin. With cell-averaged distance
// terms nearly all of it lies in the layer the book rests in; with centre samples on a
// 10 cm lattice it does not.
TEST(StepDensity, OnLocatedTableIntegratesTheRelationDensityOverEachCell) {
  const SearchRegion room = SearchRegion::room("r", 1.0, 0.8, 1.0);
  const DensityGrid g = room.grid(0.1);
  const ChainObject table = testing::located(object("table", GeometrySpec::box({0.5, 0.4, 0.7})), {0.5, 0.4, 0.35});
  const ChainObject book = object("book", GeometrySpec::box({0.2, 0.15, 0.04}));
  const WorldShape tableShape = WorldShape::place(table.geometry, *table.pose);
  StepDensityParams wide = lattice(2);
  wide.margin = 0.15;
  const StepDensity d = StepDensityBuilder(room, g, wide).chain(book, {{SpatialRelation::On, table}}, 0.4);
  EXPECT_NEAR(d.cells.mass(), 0.4, 1e-12);
  DensityGrid fine = g;
  for (auto& n : fine.resolution) n *= 2;
  const Padded padded(fine, 4);
  std::vector<double> acc(padded.grid.size(), 0.0);
  padded.add(acc, SpatialRelation::On, book, tableShape, 1.0, 0.15);
  const std::vector<double> sub = padded.clip(acc);
  std::vector<double> cells(g.size(), 0.0);
  for (std::size_t f = 0; f < fine.size(); ++f) {
    const std::size_t i = f % fine.resolution[0], j = (f / fine.resolution[0]) % fine.resolution[1],
                      k = f / (fine.resolution[0] * fine.resolution[1]);
    cells[g.index(i / 2, j / 2, k / 2)] += sub[f];
  }
  EXPECT_LT(totalVariation(cells, d.cells), 1e-6);
  // The default 5 cm margin truncates the tails by about 1e-3 of the mass.
  const StepDensity narrow = StepDensityBuilder(room, g, lattice(2)).chain(book, {{SpatialRelation::On, table}}, 0.4);
  EXPECT_LT(totalVariation(cells, narrow.cells), 2e-3);

  // The book's centre rests at 0.72, in the cells [0.7, 0.8).
  StepDensityParams centres;
  centres.subdivision = {1, 1, 1};
  centres.sampling = DensitySampling::CellCentre;
  const StepDensity coarse = StepDensityBuilder(room, g, centres).chain(book, {{SpatialRelation::On, table}});
  double layer = 0, coarseLayer = 0;
  for (std::size_t c = 0; c < g.size(); ++c)
    if (std::abs(g.cellCentre(c).z() - 0.75) < 1e-9) {
      layer += d.cells.values()[c] / 0.4;
      coarseLayer += coarse.cells.values()[c];
    }
  EXPECT_GT(layer, 0.99);
  EXPECT_LT(coarseLayer, 0.97);
}

// book IN box ON table (table located): against the mixture over the box's lattice
// positions of book-IN-box densities computed for each position directly.
TEST(StepDensity, ChainMatchesDirectCompositionOverTheIntermediatePositions) {
  const SearchRegion room = SearchRegion::room("r", 1.0, 0.9, 1.0);
  const DensityGrid g = room.grid(0.1);
  const StepDensityBuilder b(room, g, lattice(1));
  const ChainObject table = testing::located(object("table", GeometrySpec::box({0.4, 0.3, 0.7})), {0.5, 0.45, 0.35});
  const ChainObject box = object("box", openBox(0.3, 0.15));
  const ChainObject book = object("book", GeometrySpec::box({0.1, 0.08, 0.04}));
  const StepDensity chained = b.chain(book, {{SpatialRelation::In, box}, {SpatialRelation::On, table}});

  const Padded padded(g, 5);
  std::vector<double> boxOn(padded.grid.size(), 0.0), direct(padded.grid.size(), 0.0);
  padded.add(boxOn, SpatialRelation::On, box, WorldShape::place(table.geometry, *table.pose), 1.0, 0.15);
  const double top = *std::max_element(boxOn.begin(), boxOn.end());
  double skipped = 0;
  for (std::size_t y = 0; y < boxOn.size(); ++y) {
    if (boxOn[y] < 1e-4 * top) {
      skipped += boxOn[y];
      continue;
    }
    const WorldShape boxShape = WorldShape::place(box.geometry, testing::poseAt(padded.grid.cellCentre(y)));
    padded.add(direct, SpatialRelation::In, book, boxShape, boxOn[y], 0.1);
  }
  EXPECT_LT(skipped, 1e-3);
  EXPECT_LT(totalVariation(padded.clip(direct), chained.cells), 2 * skipped + 1e-6);
}

// "The box at a height compatible with being on the table" without locating the table:
// against the mean over the table's floor positions of box-ON-table densities.
TEST(StepDensity, UnlocatedLandmarkIsMarginalisedOverTheRoom) {
  // Sizes off the lattice, so no cell centre sits where two contact normals tie.
  const SearchRegion room = SearchRegion::room("r", 0.8, 0.7, 1.0);
  const DensityGrid g = room.grid(0.1);
  StepDensityParams p = lattice(1);
  p.margin = 0.15;
  const StepDensityBuilder b(room, g, p);
  const ChainObject table = object("table", GeometrySpec::box({0.42, 0.33, 0.71}), RoomPlacement::floor());
  const ChainObject box = object("box", openBox(0.2, 0.1));
  const StepDensity mixed = b.chain(box, {{SpatialRelation::On, table}}, 0.5);
  EXPECT_NEAR(mixed.cells.mass(), 0.5, 1e-12);

  // The table stands at z = 0.355 with its centre on the lattice centres x in [0.21,
  // 0.59], y in [0.165, 0.535].
  const Padded padded(g, 4);
  std::vector<double> direct(padded.grid.size(), 0.0);
  std::size_t positions = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 7; ++j) {
      const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
      if (x < 0.21 || x > 0.59 || y < 0.165 || y > 0.535) continue;
      ++positions;
      const WorldShape t = WorldShape::place(table.geometry, testing::poseAt({x, y, 0.355}));
      padded.add(direct, SpatialRelation::On, box, t, 1.0, 0.15);
    }
  EXPECT_EQ(positions, 4u * 3u);
  EXPECT_LT(totalVariation(padded.clip(direct), mixed.cells), 1e-6);
  EXPECT_NEAR(mixed.mean.x(), 0.4, 1e-4);
  EXPECT_NEAR(mixed.mean.y(), 0.35, 1e-4);
  // Nearly everything at the height of the table top (the box's reference point, its
  // bottom face, within a cell of 0.71), spread over the room.
  double nearTop = 0;
  for (std::size_t c = 0; c < g.size(); ++c)
    if (std::abs(g.cellCentre(c).z() - 0.7) < 0.1) nearTop += mixed.cells.values()[c] / 0.5;
  EXPECT_GT(nearTop, 0.99);
  EXPECT_GT(mixed.cells.values()[g.index(1, 1, 7)], 0.0);
  EXPECT_GT(mixed.cells.values()[g.index(6, 5, 7)], 0.0);
}

TEST(StepDensity, RejectsDensitiesOutsideTheRoomAndBadRelations) {
  const SearchRegion room = SearchRegion::room("r", 1.0, 0.8, 1.0);
  const StepDensityBuilder b(room, room.grid(0.1));
  const ChainObject book = object("book", GeometrySpec::box({0.2, 0.15, 0.04}));
  const ChainObject outside = testing::located(object("table", GeometrySpec::box({0.5, 0.4, 0.7})), {5, 5, 0.35});
  EXPECT_THROW(b.chain(book, {{SpatialRelation::On, outside}}), ZeroMass);
  EXPECT_THROW(b.chain(book, {{SpatialRelation::OnT, outside}}), InvalidArgument);
  EXPECT_THROW((void)StepDensityBuilder(room, SearchRegion::room("s", 2, 2, 2).grid(0.1)), InvalidArgument);
}

}  // namespace
}  // namespace loci
