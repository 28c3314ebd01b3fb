// The 3-D densities of strategy steps (the reference's Sec. III-B: each step is a search
// with its own density), on a room's search grid, built from the room geometry and the
// inverse ON/IN perceptual models (perception/relation_density.h). Every density is over
// the searched object's reference point and sums to the mass asked for.
//
//  - inRoom ("X somewhere in the room"): uniform over the cells that meet the object's
//    allowed positions (ChainObject::positionsIn: where its box fits, on the floor, or
//    in a height band) and whose centre is free (search/search_region.h). A cell meets
//    the positions when it overlaps them (half-open cells, so a floor-standing height
//    on a cell face picks the cell above).
//  - chain ("X ON table", "X IN box ON table", and the mixed "X ON table" with the table
//    not located): the chain is cut at its first located landmark (the anchor); when
//    none is located, the outermost landmark is the anchor and its pose is marginalised
//    over the room: uniform over its allowed positions (its placement, obstacles
//    ignored: the obstacles may be that landmark), at its own orientation. With A the
//    anchor and O_1 .. O_k the unlocated objects between it and X,
//        p(X) = sum_{o_k} ... sum_{o_1} p(o_k | A) p(o_{k-1} | o_k) ... p(X | o_1),
//    each factor the relation density of the child around the parent, with the
//    parents' reference points on the lattice (search/search_lattice.h), so every inner
//    factor is one kernel shifted along the lattice and the sums are convolutions
//    (search/lattice_density.h). A marginalised anchor is a uniform mixture over its
//    lattice positions (on an axis with none, e.g. a floor-standing height, the single
//    allowed value).
//
// Each relation density is normalised over its parent's neighbourhood: the lattice
// cells whose centre lies within the parent's bounding box grown by the child's extent
// and `margin`, evaluated with DensitySampling::CellAverage by default (the sharp ON and
// IN distance terms averaged over each lattice cell, perception/relation_density.h).
// IN is exactly 0 beyond the neighbourhood (the child cannot meet the parent's hull);
// ON's tail beyond it is about 1e-3 of the mass at the default 5 cm. The composed
// density is then summed into the grid's cells, the part outside the room dropped and
// the rest scaled to the mass: a parent position whose child density reaches past the
// walls weighs in proportion to the part inside (one normalisation for the whole
// mixture, which is what keeps it a convolution).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "perception/perception_params.h"
#include "search/cell_density.h"
#include "search/search_configuration.h"
#include "search/search_lattice.h"
#include "search/search_region.h"

namespace loci {

class WorldShape;

struct StepDensityParams {
  // Lattice sub-cells per cell edge (x, y, z); 1: the lattice is the grid.
  std::array<std::size_t, 3> subdivision{1, 1, 1};
  // Relation densities average their distance terms over each lattice cell
  // (perception/relation_density.h), so the sharp ON model survives a 10 cm lattice.
  DensitySampling sampling = DensitySampling::CellAverage;
  double margin = 0.05;         // metres around each parent's box
  PerceptionParams perception;
};

struct StepDensity {
  CellDensity cells;
  // The mean of the reference point's position, clamped into the room: where a later
  // step assumes the object is when it has no pose (search/strategy_evaluator.h).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
};

class StepDensityBuilder {
 public:
  using Params = StepDensityParams;

  // Throws InvalidArgument when the grid is not the region's box or margin < 0.
  StepDensityBuilder(SearchRegion region, DensityGrid grid, Params params = {});

  const SearchRegion& region() const { return region_; }
  const SearchLattice& lattice() const { return lattice_; }
  const Params& params() const { return params_; }

  // Throws ZeroMass when no free cell meets the object's positions.
  StepDensity inRoom(const ChainObject& object, double mass = 1.0) const;
  // inRoom when links is empty. Throws ZeroMass when a relation cannot hold anywhere
  // near its parent or the density lies outside the room.
  StepDensity chain(const ChainObject& object, const std::vector<ChainLink>& links, double mass = 1.0) const;
  // The chain's density on the lattice (sum 1), before it is summed into cells.
  LatticeDensity chainOnLattice(const ChainObject& object, const std::vector<ChainLink>& links) const;
  // The relation density of `child` around a placed parent, on the parent's lattice
  // neighbourhood (sum 1).
  LatticeDensity relationAround(SpatialRelation relation, const ChainObject& child, const WorldShape& parent,
                                const std::string& parentId) const;

 private:
  SearchRegion region_;
  SearchLattice lattice_;
  Params params_;
};

}  // namespace loci
