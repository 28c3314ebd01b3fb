// RelationDensity over a DensityGrid: the inverse use of the perceptual models, for
// object search (where could the trajector be, given a relation to a landmark).
//
// Given a relation, a landmark and the trajector's geometry and orientation, the value
// of the model with the trajector's reference point placed at each cell centre of a
// regular 3-D grid, normalised to sum 1:
//   density(c) = f(T + x_c, L) / sum_c' f(T + x_c', L),   f = ON or IN.
// x_c = lower + (i + 1/2, j + 1/2, k + 1/2) * (upper - lower) / resolution.
// The trajector only translates, so the signed distance of each part pair comes from one
// Minkowski difference per pair (geometry/signed_distance.h), and cells whose boxes
// cannot meet the landmark skip the volume computations.
#pragma once

#include <array>
#include <cstddef>
#include <ostream>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/geometry_spec.h"
#include "perception/perception_params.h"
#include "perception/spatial_relation.h"

namespace loci {

class WorldShape;

struct DensityGrid {
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper = Eigen::Vector3d::Ones();
  std::array<std::size_t, 3> resolution{10, 10, 10};

  std::size_t size() const { return resolution[0] * resolution[1] * resolution[2]; }
  // Flat index: i changes fastest.
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return i + resolution[0] * (j + resolution[1] * k);
  }
  Eigen::Vector3d cellSize() const;  // (upper - lower) / resolution, per axis
  Eigen::Vector3d cellCentre(std::size_t i, std::size_t j, std::size_t k) const;
  Eigen::Vector3d cellCentre(std::size_t flat) const;
  bool equals(const DensityGrid& other, double tol = 1e-9) const;
};

class RelationDensity {
 public:
  RelationDensity(DensityGrid grid, std::vector<double> values);

  const DensityGrid& grid() const { return grid_; }
  const std::vector<double>& values() const { return values_; }  // sum 1
  double at(std::size_t i, std::size_t j, std::size_t k) const { return values_[grid_.index(i, j, k)]; }
  std::size_t argmax() const;

  void print(std::ostream& os) const;
  bool equals(const RelationDensity& other, double tol = 1e-9) const;

 private:
  DensityGrid grid_;
  std::vector<double> values_;
};

// How a cell's value is taken. CellCentre: the model at the centre, as above.
// CellAverage: the distance terms (ON's D, IN's IN_pen), whose 5 mm falloffs are far
// sharper than a search grid's cells, are averaged over the cell, the signed distance
// taken as linear across it along the contact normal n:
//   d in [d_c - w, d_c + w],  w = (|n_x| h_x + |n_y| h_y + |n_z| h_z) / 2,
// h the cell size (closed forms: OnModel::averagedDistanceTerm,
// InModel::averagedPenetrationTerm); the other terms stay at the centre. Without it a
// cell whose centre lies 5 cm above a table top scores e^-10 while the cell does hold
// resting positions, and side contacts (penalised only by verticality) can outweigh
// the top. ON's `negligible` gate applies to the averaged D times V.
enum class DensitySampling { CellCentre, CellAverage };

// relation: On or In. Throws InvalidArgument for On_t or an empty grid, and ZeroMass when
// the model is 0 at every cell (the relation cannot hold anywhere in the grid).
RelationDensity relationDensity(SpatialRelation relation, const GeometrySpec& trajectorGeometry,
                                const Eigen::Quaterniond& trajectorOrientation, const WorldShape& landmark,
                                const DensityGrid& grid, const PerceptionParams& params = {},
                                DensitySampling sampling = DensitySampling::CellCentre);

}  // namespace loci
