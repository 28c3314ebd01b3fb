// nearBoxPairs: the broad phase of pairwise geometry, every pair of axis-aligned boxes
// that come within a given gap of each other (a Boost.Geometry R-tree over the boxes).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace loci {

struct AlignedBox {
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
};

// Every unordered pair (i, j), i < j, of boxes whose gap along each axis is at most
// `reach` (boxes that touch or overlap have gap 0), sorted. A superset, by a relative
// 1e-9 of reach, so that no pair whose Euclidean gap is at most reach is missed to
// rounding: the caller decides each pair exactly. reach must be >= 0 (InvalidArgument);
// reach = infinity gives every pair. Time O(n log n + pairs).
std::vector<std::pair<std::size_t, std::size_t>> nearBoxPairs(const std::vector<AlignedBox>& boxes, double reach);

}  // namespace loci
