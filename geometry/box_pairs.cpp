#include "geometry/box_pairs.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "engine/base/error.h"

namespace loci {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {

using Point = bg::model::point<double, 3, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Entry = std::pair<Box, std::size_t>;

Box toBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return Box(Point(lo.x(), lo.y(), lo.z()), Point(hi.x(), hi.y(), hi.z()));
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> nearBoxPairs(const std::vector<AlignedBox>& boxes, double reach) {
  LOCI_REQUIRE(reach >= 0.0, "nearBoxPairs: reach must be non-negative");
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (std::isinf(reach)) {
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) out.emplace_back(i, j);
    return out;
  }
  std::vector<Entry> entries;
  entries.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) entries.emplace_back(toBox(boxes[i].lower, boxes[i].upper), i);
  const bgi::rtree<Entry, bgi::rstar<16>> tree(entries.begin(), entries.end());  // bulk-loaded (packed)
  // Closed boxes: touching counts as intersecting, so a box grown by the reach meets
  // exactly the boxes within that gap along every axis.
  const double grow = reach * (1.0 + 1e-9) + 1e-300;
  std::vector<Entry> hits;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::Vector3d g = Eigen::Vector3d::Constant(grow);
    hits.clear();
    tree.query(bgi::intersects(toBox(boxes[i].lower - g, boxes[i].upper + g)), std::back_inserter(hits));
    for (const Entry& h : hits)
      if (h.second > i) out.emplace_back(i, h.second);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace loci
