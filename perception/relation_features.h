// The 93 features of an ordered pair (o, o') of objects in a static scene, the
// reference's feature table (functional relations paper, Sec. III-C), from geometry and
// pose only. Indices 1..93 as in the reference (0 is the constant term a model adds).
// Every feature is listed by index, with its meaning, in docs/physics.md and by
// `loci physics features`.
//
// Vectors come in up to three coordinate systems, in this order, truncated to the
// group's width: Cartesian (x, y, z), spherical (r, azimuth phi = atan2(y, x), polar
// angle theta from +z in [0, pi]), cylindrical (rho = horizontal length, phi, z). A zero
// vector has phi = 0 and theta = pi / 2. Unit vectors drop r (5 values).
//
//   1-12  pose of o: centroid r_o (3), rotation matrix row by row (9)
//   13-24 pose of o' (the same)
//   25-32 r_o - r_o' (Cartesian, spherical, rho, phi)     33 |r_o - r_o'|
//   34-39 AVS from the body of o' to r_o (Cartesian, spherical)
//   40    closest separation: the signed distance of o to o' (negative: overlap)
//   41-45 contact normal of the closest contact, from o' towards o (unit)
//   46/47 total contact patch area on o / on o'
//   48/49 area-weighted mean z component of the patch normals on o / on o'
//   50-55 AVS from the contact patches on o to r_o; 56-61 from those on o'
//   62    area-weighted mean over o's patches of n . m (m: the facing normal of o')
//   63-71 r_o - c, c the closest contact point (all three systems); 72-80 r_o' - c
//   81    containment: the share of o's volume inside the convex hull of o'
//   82-87 vector sum over o's patches of area * (r_o - patch point); 88-93 over o''s
//
// The closest contact point c is the area-weighted centroid of o's contact patches; with
// no patch (apart), the midpoint of the closest vertex-to-part pair of the nearest parts.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/attention_vector_sum.h"
#include "geometry/contact_patch.h"
#include "geometry/geometry_spec.h"
#include "geometry/halfspace_intersection.h"
#include "geometry/pose.h"
#include "geometry/world_shape.h"

namespace loci {

struct RelationFeatureParams {
  ContactPatchParams patches;
  AttentionParams attention;
  IntersectionParams intersection;
};

// An object placed once for all its pairs.
struct FeatureBody {
  WorldShape shape;
  Pose pose;
};

class RelationFeatures {
 public:
  using Params = RelationFeatureParams;
  static constexpr std::size_t kCount = 93;
  using Vector = Eigen::Matrix<double, 93, 1>;  // entry i - 1 is feature i

  explicit RelationFeatures(Params p = {}) : params_(std::move(p)) {}

  FeatureBody prepare(const GeometrySpec& geometry, const Pose& pose) const;
  // The features of (o, o'): o the trajector, landmark o'.
  Vector compute(const FeatureBody& o, const FeatureBody& landmark) const;

  // Short names by index 1..93 (names()[i - 1]), e.g. "o.r.x", "avs_body.theta".
  static const std::array<std::string, kCount>& names();
  // One line per feature group: the indices and what they hold.
  struct Group {
    std::size_t first = 1, count = 1;
    std::string name, meaning;
  };
  static const std::vector<Group>& groups();

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
