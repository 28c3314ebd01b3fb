// Contact patches: the pieces of one shape's surface that touch another shape. A facet
// triangle of a part of A, with outward normal n, contributes the piece of it that lies
// within `tolerance` of a part of B: the triangle clipped (Sutherland-Hodgman) by B's
// facet planes, those facing it (normal m with n . m <= -minOpposition) moved out by
// the tolerance, the others as they are -- so the piece bridges the gap but does not
// reach past B's sides, and a book's footprint on a table is the book's bottom face on
// both. A piece is kept when the facet of B nearest its centroid faces it too (so the
// side faces of the book, which come within the tolerance of the table along their
// lower edge, are not counted).
//
// The patches on B are contactPatches(B, A). Parts are the convex parts of a compound;
// faces shared by two parts of A are not told apart from outer ones.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/world_shape.h"

namespace loci {

struct ContactPatchParams {
  double tolerance = 0.005;    // metres (perception noise and simulation margins)
  double minOpposition = 0.5;  // cos 60 degrees
};

struct ContactPatch {
  std::vector<Eigen::Vector3d> polygon;  // convex, in the facet's plane, in order
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();    // outward normal of A's facet
  Eigen::Vector3d opposing = -Eigen::Vector3d::UnitZ(); // outward normal of B's facet
  double area = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

std::vector<ContactPatch> contactPatches(const WorldShape& a, const WorldShape& b, const ContactPatchParams& params = {});

// The convex polygon clipped to the half-spaces (each keeps n . x <= offset); empty
// when nothing is left. Exposed for the tests.
std::vector<Eigen::Vector3d> clipPolygon(std::vector<Eigen::Vector3d> polygon, const std::vector<Plane>& planes);

// Area and centroid of a planar convex polygon (fan of triangles).
double polygonArea(const std::vector<Eigen::Vector3d>& polygon);
Eigen::Vector3d polygonCentroid(const std::vector<Eigen::Vector3d>& polygon);

}  // namespace loci
