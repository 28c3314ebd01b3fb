// Walks a large table (first variable fastest) and gives, block by block, the matching
// index into a smaller table over a subset of its variables. The junction tree's inner
// loops (products, marginalisations, message updates) run on flat arrays through it
// instead of generic Factor operations.
//
// The leading dimensions whose small-table strides continue one another (all absent, or
// contiguous) are fused into one block, so for a block starting at big index i with
// small index j the entries are big[i + k] <-> small[j + k * step()], k < block(). The
// remaining dimensions are stepped with an odometer.
#pragma once

#include <cstddef>
#include <vector>

namespace loci {

class TableWalk {
 public:
  TableWalk() = default;
  // cards: the big table's dimensions; smallStrides: each dimension's stride in the
  // small table (0 when the small table does not hold that variable).
  TableWalk(const std::vector<std::size_t>& cards, const std::vector<std::size_t>& smallStrides) {
    std::size_t d = 0;
    block_ = 1;
    step_ = cards.empty() ? 0 : smallStrides[0];
    // A dimension joins the block while small index = j + k * step_ stays true.
    while (d < cards.size() && smallStrides[d] == step_ * block_) {
      block_ *= cards[d];
      ++d;
    }
    for (; d < cards.size(); ++d) {
      if (cards[d] == 1) continue;
      outerCards_.push_back(cards[d]);
      outerStrides_.push_back(smallStrides[d]);
    }
    size_ = block_;
    for (std::size_t c : outerCards_) size_ *= c;
  }

  std::size_t block() const { return block_; }
  std::size_t step() const { return step_; }
  std::size_t size() const { return size_; }

  // Calls visit(bigStart, smallStart) once per block, in big-table order.
  template <class Visit>
  void forEach(Visit&& visit) const {
    const std::size_t nOuter = outerCards_.size();
    std::size_t counter[kMaxDims];
    std::vector<std::size_t> heap;
    std::size_t* ctr = counter;
    if (nOuter > kMaxDims) {
      heap.assign(nOuter, 0);
      ctr = heap.data();
    } else {
      for (std::size_t l = 0; l < nOuter; ++l) ctr[l] = 0;
    }
    std::size_t i = 0, j = 0;
    while (true) {
      visit(i, j);
      i += block_;
      std::size_t l = 0;
      for (; l < nOuter; ++l) {
        if (++ctr[l] < outerCards_[l]) {
          j += outerStrides_[l];
          break;
        }
        ctr[l] = 0;
        j -= (outerCards_[l] - 1) * outerStrides_[l];
      }
      if (l == nOuter) return;
    }
  }

 private:
  static constexpr std::size_t kMaxDims = 64;
  std::size_t block_ = 1;
  std::size_t step_ = 0;
  std::size_t size_ = 1;
  std::vector<std::size_t> outerCards_;
  std::vector<std::size_t> outerStrides_;
};

}  // namespace loci
