#include "search/lattice_density.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/base/error.h"

namespace loci {

LatticeIndex LatticeBox::indexOf(std::size_t flat) const {
  const std::size_t i = flat % dims[0];
  const std::size_t j = (flat / dims[0]) % dims[1];
  const std::size_t k = flat / (dims[0] * dims[1]);
  return {lo[0] + static_cast<std::int64_t>(i), lo[1] + static_cast<std::int64_t>(j),
          lo[2] + static_cast<std::int64_t>(k)};
}

bool LatticeBox::contains(const LatticeIndex& x) const {
  for (int a = 0; a < 3; ++a)
    if (x[a] < lo[a] || x[a] >= lo[a] + static_cast<std::int64_t>(dims[a])) return false;
  return true;
}

LatticeDensity::LatticeDensity(LatticeBox box, std::vector<double> values) : box_(box), values_(std::move(values)) {
  LOCI_REQUIRE(values_.size() == box_.size(), "LatticeDensity: value count does not match the box");
  for (double v : values_) LOCI_REQUIRE(std::isfinite(v) && v >= 0, "LatticeDensity: values must be finite and >= 0");
}

double LatticeDensity::sum() const { return std::accumulate(values_.begin(), values_.end(), 0.0); }

double LatticeDensity::at(const LatticeIndex& x) const {
  if (!box_.contains(x)) return 0.0;
  return values_[box_.flat(static_cast<std::size_t>(x[0] - box_.lo[0]), static_cast<std::size_t>(x[1] - box_.lo[1]),
                           static_cast<std::size_t>(x[2] - box_.lo[2]))];
}

LatticeDensity LatticeDensity::convolve(const LatticeDensity& kernel) const {
  const LatticeBox& a = box_;
  const LatticeBox& b = kernel.box_;
  LOCI_REQUIRE(!a.empty() && !b.empty(), "LatticeDensity::convolve: empty box");
  LatticeBox out;
  for (int d = 0; d < 3; ++d) {
    out.lo[d] = a.lo[d] + b.lo[d];
    out.dims[d] = a.dims[d] + b.dims[d] - 1;
  }
  // The kernel's rows (along i) trimmed to their non-zero span, so sparse kernels cost
  // only their support.
  struct Row {
    std::size_t j, k, first, last;
  };
  std::vector<Row> rows;
  for (std::size_t k = 0; k < b.dims[2]; ++k)
    for (std::size_t j = 0; j < b.dims[1]; ++j) {
      const double* r = &kernel.values_[b.flat(0, j, k)];
      std::size_t first = b.dims[0], last = 0;
      for (std::size_t i = 0; i < b.dims[0]; ++i)
        if (r[i] > 0) {
          first = std::min(first, i);
          last = i;
        }
      if (first < b.dims[0]) rows.push_back({j, k, first, last});
    }
  std::vector<double> v(out.size(), 0.0);
  for (std::size_t f = 0; f < values_.size(); ++f) {
    const double w = values_[f];
    if (!(w > 0)) continue;
    const std::size_t ia = f % a.dims[0], ja = (f / a.dims[0]) % a.dims[1], ka = f / (a.dims[0] * a.dims[1]);
    for (const Row& r : rows) {
      const double* src = &kernel.values_[b.flat(0, r.j, r.k)];
      double* dst = &v[out.flat(ia, ja + r.j, ka + r.k)];
      for (std::size_t i = r.first; i <= r.last; ++i) dst[i] += w * src[i];
    }
  }
  return LatticeDensity(out, std::move(v));
}

namespace {

// Running mean over a window of n along one axis; long double keeps the running sum's
// cancellation far below the values' own rounding, and the result is clamped at 0.
std::vector<double> boxFilterAxis(const std::vector<double>& in, const std::array<std::size_t, 3>& dims, int axis,
                                  std::size_t n, std::array<std::size_t, 3>& outDims) {
  outDims = dims;
  outDims[axis] = dims[axis] + n - 1;
  std::vector<double> out(outDims[0] * outDims[1] * outDims[2], 0.0);
  const std::array<std::size_t, 3> inStride{1, dims[0], dims[0] * dims[1]};
  const std::array<std::size_t, 3> outStride{1, outDims[0], outDims[0] * outDims[1]};
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  const long double scale = 1.0L / static_cast<long double>(n);
  for (std::size_t p = 0; p < dims[u]; ++p)
    for (std::size_t q = 0; q < dims[w]; ++q) {
      const std::size_t inBase = p * inStride[u] + q * inStride[w];
      const std::size_t outBase = p * outStride[u] + q * outStride[w];
      long double run = 0.0L;
      for (std::size_t x = 0; x < outDims[axis]; ++x) {
        if (x < dims[axis]) run += in[inBase + x * inStride[axis]];
        if (x >= n) run -= in[inBase + (x - n) * inStride[axis]];
        out[outBase + x * outStride[axis]] = std::max(0.0, static_cast<double>(run * scale));
      }
    }
  return out;
}

}  // namespace

LatticeDensity LatticeDensity::averageOverShifts(const std::array<std::size_t, 3>& counts) const {
  for (std::size_t c : counts) LOCI_REQUIRE(c >= 1, "LatticeDensity::averageOverShifts: counts must be >= 1");
  std::vector<double> v = values_;
  std::array<std::size_t, 3> dims = box_.dims;
  for (int axis = 0; axis < 3; ++axis) {
    if (counts[axis] == 1) continue;
    std::array<std::size_t, 3> next{};
    v = boxFilterAxis(v, dims, axis, counts[axis], next);
    dims = next;
  }
  LatticeBox out;
  out.lo = box_.lo;
  out.dims = dims;
  return LatticeDensity(out, std::move(v));
}

void LatticeDensity::print(std::ostream& os) const {
  os << "LatticeDensity([" << box_.lo[0] << ", " << box_.lo[1] << ", " << box_.lo[2] << "] + " << box_.dims[0] << "x"
     << box_.dims[1] << "x" << box_.dims[2] << ", sum " << sum() << ")";
}

bool LatticeDensity::equals(const LatticeDensity& other, double tol) const {
  if (!box_.equals(other.box_)) return false;
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (std::abs(values_[i] - other.values_[i]) > tol) return false;
  return true;
}

}  // namespace loci
