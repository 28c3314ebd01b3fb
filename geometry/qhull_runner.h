// One call of Qhull (reentrant C library qhull_r) and its result copied into plain
// Eigen types. The C interface is used because the qhullcpp headers of Debian 12
// (Qhull 2020.2) do not compile as C++20. Qhull's errors (it returns an exit code from
// its own setjmp) become ok = false; nothing of Qhull's state outlives the call.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace loci {

struct QhullFacet {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, outward
  double offset = 0.0;                                // normal . x + offset = 0 on the facet
  std::vector<Eigen::Vector3d> vertices;
};

struct QhullResult {
  bool ok = false;
  std::vector<Eigen::Vector3d> vertices;  // hull vertices
  std::vector<QhullFacet> facets;
};

// 3-D convex hull of points (x, y, z, x, y, z, ...) with extra Qhull options, e.g. "Qt".
QhullResult qhullHull(const std::vector<double>& coords, const std::string& options);

// Half-space intersection (Qhull option H): halfspaces as (nx, ny, nz, offset) rows with
// n . x + offset <= 0, about a strictly interior point. The result's facets are those of
// the dual hull; its vertices are empty (see halfspace_intersection.h).
QhullResult qhullHalfspaces(const std::vector<double>& halfspaces, const Eigen::Vector3d& interior);

}  // namespace loci
