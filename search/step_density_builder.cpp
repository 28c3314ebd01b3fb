#include "search/step_density_builder.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"
#include "geometry/world_shape.h"

namespace loci {

namespace {

WorldShape placeAt(const ChainObject& o, const Eigen::Vector3d& position) {
  Pose p;
  p.position = position;
  p.orientation = o.orientation.normalized();
  return WorldShape::place(o.geometry, p);
}

Eigen::Vector3d clampInto(const Eigen::Vector3d& x, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return x.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace

StepDensityBuilder::StepDensityBuilder(SearchRegion region, DensityGrid grid, Params params)
    : region_(std::move(region)), lattice_(std::move(grid), params.subdivision), params_(std::move(params)) {
  LOCI_REQUIRE((lattice_.grid().lower - region_.lower()).norm() < 1e-9 &&
                   (lattice_.grid().upper - region_.upper()).norm() < 1e-9,
               "StepDensityBuilder: the grid must span the region's box");
  LOCI_REQUIRE(std::isfinite(params_.margin) && params_.margin >= 0, "StepDensityBuilder: margin must be >= 0");
}

StepDensity StepDensityBuilder::inRoom(const ChainObject& object, double mass) const {
  const auto [lo, hi] = object.positionsIn(region_);
  const DensityGrid& g = lattice_.grid();
  const Eigen::Vector3d half = g.cellSize() / 2;
  std::vector<double> v(g.size(), 0.0);
  for (std::size_t c = 0; c < g.size(); ++c) {
    const Eigen::Vector3d x = g.cellCentre(c);
    bool meets = true;
    for (int a = 0; a < 3 && meets; ++a)
      meets = lo[a] < x[a] + half[a] && (lo[a] == hi[a] ? x[a] - half[a] <= hi[a] : x[a] - half[a] < hi[a]);
    if (meets && region_.isFree(x)) v[c] = 1.0;
  }
  CellDensity cells(g, std::move(v));
  if (!(cells.mass() > 0))
    throw ZeroMass("StepDensityBuilder::inRoom: no free cell of room '" + region_.id() + "' can hold '" + object.id + "'");
  StepDensity out{cells.normalisedTo(mass), Eigen::Vector3d::Zero()};
  out.mean = clampInto(out.cells.mean(), lo, hi);
  return out;
}

LatticeDensity StepDensityBuilder::relationAround(SpatialRelation relation, const ChainObject& child,
                                                  const WorldShape& parent, const std::string& parentId) const {
  const WorldShape child0 = placeAt(child, Eigen::Vector3d::Zero());
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(params_.margin);
  const LatticeBox box = lattice_.centresIn(parent.lower() - child0.upper() - m, parent.upper() - child0.lower() + m);
  const std::string what = "'" + child.id + "' " + relationName(relation) + " '" + parentId + "'";
  if (box.empty()) throw ZeroMass("StepDensityBuilder: no lattice cell near the parent for " + what);
  try {
    const RelationDensity d = relationDensity(relation, child.geometry, child.orientation, parent,
                                              lattice_.densityGrid(box), params_.perception, params_.sampling);
    return LatticeDensity(box, d.values());
  } catch (const ZeroMass&) {
    throw ZeroMass("StepDensityBuilder: the relation " + what + " holds nowhere near the parent");
  }
}

LatticeDensity StepDensityBuilder::chainOnLattice(const ChainObject& object, const std::vector<ChainLink>& links) const {
  LOCI_REQUIRE(!links.empty(), "StepDensityBuilder::chainOnLattice: no relation to follow");
  std::size_t a = 0;
  while (a + 1 < links.size() && !links[a].landmark.located) ++a;
  const auto childOf = [&](std::size_t link) -> const ChainObject& { return link == 0 ? object : links[link - 1].landmark; };

  const ChainObject& anchor = links[a].landmark;
  std::array<std::size_t, 3> counts{1, 1, 1};
  WorldShape anchorShape = placeAt(anchor, Eigen::Vector3d::Zero());
  if (anchor.located) {
    LOCI_REQUIRE(anchor.pose.has_value(), "StepDensityBuilder: located landmark '" + anchor.id + "' has no pose");
    anchorShape = WorldShape::place(anchor.geometry, *anchor.pose);
  } else {
    // Uniform over the lattice positions in the allowed box; an axis with none (a
    // floor-standing height) keeps the box's middle.
    const auto [lo, hi] = anchor.positionsIn(region_);
    const LatticeBox on = lattice_.centresIn(lo, hi);
    Eigen::Vector3d p0 = (lo + hi) / 2;
    const Eigen::Vector3d first = lattice_.centre(on.lo);
    for (int d = 0; d < 3; ++d)
      if (on.dims[d] > 0) {
        p0[d] = first[d];
        counts[d] = on.dims[d];
      }
    anchorShape = placeAt(anchor, p0);
  }
  LatticeDensity d = relationAround(links[a].relation, childOf(a), anchorShape, anchor.id);
  // Inner parents sit at lattice index 0, so each kernel's box is its offset range.
  for (std::size_t j = a; j-- > 0;) {
    const ChainObject& parent = links[j].landmark;
    const WorldShape parentShape = placeAt(parent, lattice_.centre({0, 0, 0}));
    d = d.convolve(relationAround(links[j].relation, childOf(j), parentShape, parent.id));
  }
  return d.averageOverShifts(counts);
}

StepDensity StepDensityBuilder::chain(const ChainObject& object, const std::vector<ChainLink>& links,
                                      double mass) const {
  if (links.empty()) return inRoom(object, mass);
  const LatticeDensity d = chainOnLattice(object, links);
  StepDensity out{lattice_.accumulate(d, mass), Eigen::Vector3d::Zero()};
  out.mean = clampInto(lattice_.mean(d), region_.lower(), region_.upper());
  return out;
}

}  // namespace loci
