#include "engine/exact/fused_product.h"

namespace loci {

FusedProduct::FusedProduct(const std::vector<std::size_t>& cards, const std::vector<std::vector<std::size_t>>& strides) {
  FusedProduct& f = *this;
  std::size_t d = 0;
  while (d < cards.size() && (d == 0 || f.block_ * cards[d] <= 256)) f.block_ *= cards[d++];
  for (std::size_t e = d; e < cards.size(); ++e) f.outerCards_.push_back(cards[e]);
  for (const auto& st : strides) {
    std::vector<std::uint32_t> off(f.block_, 0);
    std::vector<std::size_t> ctr(d, 0);
    std::size_t j = 0;
    for (std::size_t k = 0; k < f.block_; ++k) {
      off[k] = static_cast<std::uint32_t>(j);
      for (std::size_t l = 0; l < d; ++l) {
        if (++ctr[l] < cards[l]) {
          j += st[l];
          break;
        }
        ctr[l] = 0;
        j -= (cards[l] - 1) * st[l];
      }
    }
    f.offsets_.push_back(std::move(off));
    f.outerStrides_.emplace_back(st.begin() + static_cast<std::ptrdiff_t>(d), st.end());
  }
}

double FusedProduct::run(const std::vector<const double*>& src, double* out) const {
  const FusedProduct& f = *this;
  const std::size_t nt = src.size(), no = f.outerCards_.size(), len = f.block_;
  std::vector<std::size_t> base(nt, 0), ctr(no, 0);
  double mx = 0.0;
  std::size_t i = 0;
  while (true) {
    double* o = out + i;
    {
      const double* s0 = src[0] + base[0];
      const std::uint32_t* f0 = f.offsets_[0].data();
      for (std::size_t k = 0; k < len; ++k) o[k] = s0[f0[k]];
    }
    for (std::size_t t = 1; t < nt; ++t) {
      const double* st = src[t] + base[t];
      const std::uint32_t* ft = f.offsets_[t].data();
      for (std::size_t k = 0; k < len; ++k) o[k] *= st[ft[k]];
    }
    for (std::size_t k = 0; k < len; ++k) mx = o[k] > mx ? o[k] : mx;
    i += len;
    std::size_t l = 0;
    for (; l < no; ++l) {
      if (++ctr[l] < f.outerCards_[l]) {
        for (std::size_t t = 0; t < nt; ++t) base[t] += f.outerStrides_[t][l];
        break;
      }
      ctr[l] = 0;
      for (std::size_t t = 0; t < nt; ++t) base[t] -= (f.outerCards_[l] - 1) * f.outerStrides_[t][l];
    }
    if (l == no) return mx;
  }
}

}  // namespace loci
