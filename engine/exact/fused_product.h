// Several small tables multiplied into one large table in a single pass (large cliques
// are memory bound, so writing the clique once beats once per table).
//
// The leading dimensions form a block (<= 256 entries) whose index offsets into each
// small table are precomputed; the remaining dimensions are stepped by an odometer
// that moves one base index per table:
//   out[i] = prod_t src_t[index_t(i)].
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace loci {

class FusedProduct {
 public:
  FusedProduct() = default;
  // cards: the large table's dimensions; strides[t][d]: dimension d's stride in small
  // table t (0 when absent).
  FusedProduct(const std::vector<std::size_t>& cards, const std::vector<std::vector<std::size_t>>& strides);

  bool empty() const { return offsets_.empty(); }
  std::size_t tables() const { return offsets_.size(); }
  // Writes every entry of out; returns the largest entry written.
  double run(const std::vector<const double*>& src, double* out) const;

 private:
  std::size_t block_ = 1;
  std::vector<std::size_t> outerCards_;
  std::vector<std::vector<std::uint32_t>> offsets_;     // per table, per block entry
  std::vector<std::vector<std::size_t>> outerStrides_;  // per table, per outer dimension
};

}  // namespace loci
