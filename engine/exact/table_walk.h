// Walks a large table (first variable fastest) and gives, block by block, the matching
// index into a smaller table over a subset of its variables. The junction tree's inner
// loops (products, marginalisations, message updates) run on flat arrays through it
// instead of generic Factor operations.
//
// The leading dimensions whose small-table strides continue one another (all absent, or
// contiguous) are fused into one block, so for a block starting at big index i with
// small index j the entries are big[i + k] <-> small[j + k * step()], k < block(). The
// remaining dimensions are stepped with an odometer. scatter() and gather() below run
// the usual loops (product into, sum onto) over a walk.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/graph/variable.h"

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

// Stride, in a small table over smallVars (first fastest), of each of bigVars (0 if absent).
inline std::vector<std::size_t> stridesIn(const std::vector<VarId>& bigVars, const std::vector<VarId>& smallVars,
                                   const std::vector<std::size_t>& smallCards) {
  std::vector<std::size_t> out(bigVars.size(), 0);
  std::size_t s = 1;
  for (std::size_t i = 0; i < smallVars.size(); ++i) {
    const auto it = std::find(bigVars.begin(), bigVars.end(), smallVars[i]);
    LOCI_REQUIRE(it != bigVars.end(), "table walk: a small table's variable is missing from the big table");
    out[static_cast<std::size_t>(it - bigVars.begin())] = s;
    s *= smallCards[i];
  }
  return out;
}

// big[i] op= small[index(i)] for every entry of the big table.
template <class Op>
void scatter(const TableWalk& w, double* big, const double* small, Op op) {
  const std::size_t len = w.block(), st = w.step();
  if (st == 0) {
    w.forEach([&](std::size_t i, std::size_t j) {
      const double s = small[j];
      double* b = big + i;
      for (std::size_t k = 0; k < len; ++k) op(b[k], s);
    });
  } else if (st == 1) {
    w.forEach([&](std::size_t i, std::size_t j) {
      double* b = big + i;
      const double* s = small + j;
      for (std::size_t k = 0; k < len; ++k) op(b[k], s[k]);
    });
  } else {
    w.forEach([&](std::size_t i, std::size_t j) {
      for (std::size_t k = 0; k < len; ++k) op(big[i + k], small[j + k * st]);
    });
  }
}

// small[index(i)] = combine(small[index(i)], big[i]) for every entry of the big table.
template <class Combine>
void gather(const TableWalk& w, const double* big, double* small, Combine combine) {
  const std::size_t len = w.block(), st = w.step();
  if (st == 0) {
    w.forEach([&](std::size_t i, std::size_t j) {
      double acc = small[j];
      const double* b = big + i;
      for (std::size_t k = 0; k < len; ++k) acc = combine(acc, b[k]);
      small[j] = acc;
    });
  } else {
    w.forEach([&](std::size_t i, std::size_t j) {
      for (std::size_t k = 0; k < len; ++k) small[j + k * st] = combine(small[j + k * st], big[i + k]);
    });
  }
}

}  // namespace loci
