#include "engine/exact/marginal_server.h"

#include <algorithm>

#include "engine/exact/huge_buffer.h"
#include "engine/exact/table_walk.h"

namespace loci {

namespace {

bool holds(const std::vector<VarId>& vars, VarId v) { return std::find(vars.begin(), vars.end(), v) != vars.end(); }

// Sums a table (vars/cards, first fastest) onto `keep` (a subset, in the table's order).
void sumOnto(const double* values, const std::vector<VarId>& vars, const std::vector<std::size_t>& cards,
             const std::vector<VarId>& keep, std::vector<std::size_t>& keepCards, double* out) {
  keepCards.clear();
  for (VarId v : keep) keepCards.push_back(cards[static_cast<std::size_t>(std::find(vars.begin(), vars.end(), v) - vars.begin())]);
  std::size_t n = 1;
  for (std::size_t c : keepCards) n *= c;
  std::fill(out, out + n, 0.0);
  gather(TableWalk(cards, stridesIn(vars, keep, keepCards)), values, out,
         [](double acc, double x) { return acc + x; });
}

std::size_t entriesOf(const std::vector<VarId>& keep, const std::vector<VarId>& vars,
                      const std::vector<std::size_t>& cards) {
  std::size_t n = 1;
  for (VarId v : keep) n *= cards[static_cast<std::size_t>(std::find(vars.begin(), vars.end(), v) - vars.begin())];
  return n;
}

}  // namespace

// A block of scratch memory, released in LIFO order by its destructor.
class MarginalServer::Block {
 public:
  Block(MarginalServer& s, std::size_t n) : s_(s), n_(n) {
    if (s.top_ + n <= s.capacity_) {
      data_ = s.base_ + s.top_;
      s.top_ += n;
    } else {
      own_ = HugeBuffer(n);
      data_ = own_.data();
    }
  }
  ~Block() {
    if (!own_.data()) s_.top_ -= n_;
  }
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;
  double* data() const { return data_; }

 private:
  MarginalServer& s_;
  std::size_t n_;
  HugeBuffer own_;
  double* data_ = nullptr;
};

void MarginalServer::serve(const double* values, const std::vector<VarId>& vars,
                           const std::vector<std::size_t>& cards, std::vector<MarginalTarget*> targets) {
  if (targets.empty()) return;
  std::vector<VarId> used;
  for (VarId v : vars)
    if (std::any_of(targets.begin(), targets.end(), [&](const MarginalTarget* t) { return holds(t->scope, v); }))
      used.push_back(v);
  if (used.size() < vars.size()) {
    std::vector<std::size_t> uc;
    const Block m(*this, entriesOf(used, vars, cards));
    sumOnto(values, vars, cards, used, uc, m.data());
    serve(m.data(), used, uc, std::move(targets));
    return;
  }
  // Many targets: split them in two by their last variable; when both halves need only
  // part of the table, two passes serve them all.
  if (targets.size() >= 4) {
    auto posOf = [&](VarId v) { return std::find(vars.begin(), vars.end(), v) - vars.begin(); };
    auto last = [&](const MarginalTarget* t) {
      std::ptrdiff_t m = 0;
      for (VarId v : t->scope) m = std::max(m, posOf(v));
      return m;
    };
    std::stable_sort(targets.begin(), targets.end(), [&](const MarginalTarget* a, const MarginalTarget* b) { return last(a) < last(b); });
    const auto mid = targets.begin() + static_cast<std::ptrdiff_t>(targets.size() / 2);
    std::vector<MarginalTarget*> lo(targets.begin(), mid), hi(mid, targets.end());
    auto unionOf = [&](const std::vector<MarginalTarget*>& ts) {
      std::vector<VarId> u;
      for (VarId v : vars)
        if (std::any_of(ts.begin(), ts.end(), [&](const MarginalTarget* t) { return holds(t->scope, v); })) u.push_back(v);
      return u;
    };
    const std::vector<VarId> ulo = unionOf(lo), uhi = unionOf(hi);
    if (ulo.size() < vars.size() && uhi.size() < vars.size()) {
      std::vector<std::size_t> c1, c2;
      {
        const Block m1(*this, entriesOf(ulo, vars, cards));
        sumOnto(values, vars, cards, ulo, c1, m1.data());
        serve(m1.data(), ulo, c1, std::move(lo));
      }
      const Block m2(*this, entriesOf(uhi, vars, cards));
      sumOnto(values, vars, cards, uhi, c2, m2.data());
      serve(m2.data(), uhi, c2, std::move(hi));
      return;
    }
  }
  // Pick the variable held by the fewest targets (but not all of them).
  std::size_t pick = vars.size(), fewest = targets.size();
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const auto count = static_cast<std::size_t>(
        std::count_if(targets.begin(), targets.end(), [&](const MarginalTarget* t) { return holds(t->scope, vars[i]); }));
    if (count < fewest || (count == fewest && pick < vars.size() && cards[i] > cards[pick] && count < targets.size())) {
      fewest = count;
      pick = i;
    }
  }
  if (pick == vars.size()) {  // every target is over exactly these variables
    std::size_t n = 1;
    for (std::size_t c : cards) n *= c;
    std::vector<double> v(values, values + n);
    double t = 0.0;
    for (double x : v) t += x;
    if (t > 0.0)
      for (double& x : v) x /= t;
    const Factor f(vars, cards, std::move(v));
    for (MarginalTarget* tg : targets) *tg->out = f;
    return;
  }
  std::vector<MarginalTarget*> with, without;
  for (MarginalTarget* t : targets) (holds(t->scope, vars[pick]) ? with : without).push_back(t);
  std::vector<VarId> rest;
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (i != pick) rest.push_back(vars[i]);
  std::vector<std::size_t> rc;
  {
    const Block m(*this, entriesOf(rest, vars, cards));
    sumOnto(values, vars, cards, rest, rc, m.data());
    serve(m.data(), rest, rc, std::move(without));
  }
  serve(values, vars, cards, std::move(with));
}


}  // namespace loci
