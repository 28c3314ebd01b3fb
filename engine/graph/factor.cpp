#include "engine/graph/factor.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Strides of `scope`'s variables inside a factor with scope `vars` (0 when absent).
std::vector<std::size_t> stridesIn(const std::vector<VarId>& scope, const Factor& f) {
  std::vector<std::size_t> out(scope.size(), 0);
  std::size_t stride = 1, j = 0;
  for (std::size_t i = 0; i < f.vars().size(); ++i) {
    while (j < scope.size() && scope[j] < f.vars()[i]) ++j;
    if (j < scope.size() && scope[j] == f.vars()[i]) out[j] = stride;
    stride *= f.cards()[i];
  }
  return out;
}

}  // namespace

std::size_t tableSize(std::span<const std::size_t> cards) {
  std::size_t n = 1;
  for (std::size_t c : cards) {
    if (c != 0 && n > std::numeric_limits<std::size_t>::max() / c)
      throw ModelTooLarge("factor table size overflows");
    n *= c;
  }
  return n;
}

double logAdd(double a, double b) {
  if (a < b) std::swap(a, b);
  if (a == kNegInf) return kNegInf;
  return a + std::log1p(std::exp(b - a));
}

Factor::Factor(std::vector<VarId> vars, std::vector<std::size_t> cards, std::vector<double> values,
               Space space)
    : values_(), space_(space) {  // not the default {1.0}: that would allocate a table only to drop it
  LOCI_REQUIRE(vars.size() == cards.size(), "factor: " + std::to_string(vars.size()) +
                                                " variables but " + std::to_string(cards.size()) +
                                                " cardinalities");
  for (std::size_t c : cards) LOCI_REQUIRE(c > 0, "factor: a variable has no states");
  const std::size_t n = tableSize(cards);
  LOCI_REQUIRE(values.size() == n, "factor: table has " + std::to_string(values.size()) +
                                       " entries, expected " + std::to_string(n));
  for (double v : values) {
    LOCI_REQUIRE(!std::isnan(v), "factor: table entry is NaN");
    LOCI_REQUIRE(space == Space::Log ? v != std::numeric_limits<double>::infinity() : v >= 0.0 && std::isfinite(v),
                 space == Space::Log ? "factor: log entry is +inf" : "factor: entry is negative or infinite");
  }
  // Already strictly increasing (the common case): taken as given, no copies.
  bool increasing = true;
  for (std::size_t i = 1; i < vars.size() && increasing; ++i) increasing = vars[i - 1] < vars[i];
  if (increasing) {
    vars_ = std::move(vars);
    cards_ = std::move(cards);
    values_ = std::move(values);
    return;
  }
  std::vector<std::size_t> order(vars.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return vars[a] < vars[b]; });
  for (std::size_t i = 1; i < order.size(); ++i)
    LOCI_REQUIRE(vars[order[i]] != vars[order[i - 1]],
                 "factor: variable " + std::to_string(vars[order[i]]) + " appears twice in the scope");
  const bool sorted = std::is_sorted(vars.begin(), vars.end());
  vars_.resize(vars.size());
  cards_.resize(vars.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    vars_[i] = vars[order[i]];
    cards_[i] = cards[order[i]];
  }
  if (sorted) {
    values_ = std::move(values);
    return;
  }
  // Permute: walk the given layout and scatter into the sorted one.
  std::vector<std::size_t> strideSorted(vars.size());  // given order's strides in the sorted layout
  {
    std::size_t s = 1;
    std::vector<std::size_t> sortedStride(vars_.size());
    for (std::size_t i = 0; i < vars_.size(); ++i) {
      sortedStride[i] = s;
      s *= cards_[i];
    }
    for (std::size_t i = 0; i < order.size(); ++i) strideSorted[order[i]] = sortedStride[i];
  }
  values_.assign(n, 0.0);
  std::vector<std::size_t> st(vars.size(), 0);
  std::size_t target = 0;
  for (std::size_t i = 0; i < n; ++i) {
    values_[target] = values[i];
    for (std::size_t l = 0; l < st.size(); ++l) {
      if (++st[l] < cards[l]) {
        target += strideSorted[l];
        break;
      }
      st[l] = 0;
      target -= (cards[l] - 1) * strideSorted[l];
    }
  }
}

Factor Factor::constant(std::vector<VarId> vars, std::vector<std::size_t> cards, double value, Space space) {
  const std::size_t n = tableSize(cards);
  return Factor(std::move(vars), std::move(cards), std::vector<double>(n, value), space);
}

Factor Factor::scalar(double value, Space space) { return Factor({}, {}, {value}, space); }

bool Factor::contains(VarId v) const { return std::binary_search(vars_.begin(), vars_.end(), v); }

std::size_t Factor::position(VarId v) const {
  auto it = std::lower_bound(vars_.begin(), vars_.end(), v);
  LOCI_REQUIRE(it != vars_.end() && *it == v, "factor: variable " + std::to_string(v) + " is not in the scope");
  return static_cast<std::size_t>(it - vars_.begin());
}

std::size_t Factor::stride(VarId v) const {
  const std::size_t p = position(v);
  std::size_t s = 1;
  for (std::size_t i = 0; i < p; ++i) s *= cards_[i];
  return s;
}

std::size_t Factor::index(std::span<const std::size_t> states) const {
  LOCI_REQUIRE(states.size() == vars_.size(), "factor: wrong number of states for index");
  std::size_t idx = 0, s = 1;
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    LOCI_REQUIRE(states[i] < cards_[i], "factor: state out of range");
    idx += states[i] * s;
    s *= cards_[i];
  }
  return idx;
}

double Factor::valueAt(std::span<const std::size_t> assignment) const {
  std::size_t idx = 0, s = 1;
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    LOCI_REQUIRE(vars_[i] < assignment.size() && assignment[vars_[i]] < cards_[i],
                 "factor: assignment does not cover the scope");
    idx += assignment[vars_[i]] * s;
    s *= cards_[i];
  }
  return values_[idx];
}

Factor Factor::operator*(const Factor& other) const {
  LOCI_REQUIRE(space_ == other.space_, "factor product: operands in different spaces");
  Factor out;
  out.space_ = space_;
  std::set_union(vars_.begin(), vars_.end(), other.vars_.begin(), other.vars_.end(),
                 std::back_inserter(out.vars_));
  out.cards_.resize(out.vars_.size());
  for (std::size_t i = 0; i < out.vars_.size(); ++i) {
    const VarId v = out.vars_[i];
    const bool inA = contains(v), inB = other.contains(v);
    out.cards_[i] = inA ? cards_[position(v)] : other.cards_[other.position(v)];
    if (inA && inB)
      LOCI_REQUIRE(cards_[position(v)] == other.cards_[other.position(v)],
                   "factor product: variable " + std::to_string(v) + " has two cardinalities");
  }
  const std::size_t n = tableSize(out.cards_);
  out.values_.resize(n);
  const auto sa = stridesIn(out.vars_, *this);
  const auto sb = stridesIn(out.vars_, other);
  std::vector<std::size_t> st(out.vars_.size(), 0);
  std::size_t j = 0, k = 0;
  const bool log = space_ == Space::Log;
  for (std::size_t i = 0; i < n; ++i) {
    out.values_[i] = log ? values_[j] + other.values_[k] : values_[j] * other.values_[k];
    for (std::size_t l = 0; l < st.size(); ++l) {
      if (++st[l] < out.cards_[l]) {
        j += sa[l];
        k += sb[l];
        break;
      }
      st[l] = 0;
      j -= (out.cards_[l] - 1) * sa[l];
      k -= (out.cards_[l] - 1) * sb[l];
    }
  }
  return out;
}

Factor& Factor::operator*=(const Factor& other) { return *this = *this * other; }

Factor Factor::operator/(const Factor& other) const {
  LOCI_REQUIRE(space_ == other.space_, "factor quotient: operands in different spaces");
  LOCI_REQUIRE(std::includes(vars_.begin(), vars_.end(), other.vars_.begin(), other.vars_.end()),
               "factor quotient: divisor scope is not a subset");
  Factor out = *this;
  const auto sb = stridesIn(vars_, other);
  std::vector<std::size_t> st(vars_.size(), 0);
  std::size_t k = 0;
  const bool log = space_ == Space::Log;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const double d = other.values_[k];
    if (log)
      out.values_[i] = d == kNegInf ? kNegInf : values_[i] - d;
    else
      out.values_[i] = d == 0.0 ? 0.0 : values_[i] / d;
    for (std::size_t l = 0; l < st.size(); ++l) {
      if (++st[l] < cards_[l]) {
        k += sb[l];
        break;
      }
      st[l] = 0;
      k -= (cards_[l] - 1) * sb[l];
    }
  }
  return out;
}

Factor Factor::marginalize(const std::vector<VarId>& keepIn, bool useMax) const {
  std::vector<VarId> keep = keepIn;
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  Factor out;
  out.space_ = space_;
  out.vars_ = keep;
  out.cards_.resize(keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i) out.cards_[i] = cards_[position(keep[i])];
  const std::size_t n = tableSize(out.cards_);
  // Stride of each of this factor's variables in the output (0 when summed out).
  std::vector<std::size_t> so(vars_.size(), 0);
  {
    std::size_t s = 1, j = 0;
    for (std::size_t i = 0; i < vars_.size(); ++i) {
      if (j < keep.size() && keep[j] == vars_[i]) {
        so[i] = s;
        s *= cards_[i];
        ++j;
      }
    }
  }
  const bool log = space_ == Space::Log;
  const bool maxLike = useMax || log;  // log-sum-exp needs the max first
  out.values_.assign(n, maxLike ? (log ? kNegInf : 0.0) : 0.0);
  auto walk = [&](auto&& visit) {
    std::vector<std::size_t> st(vars_.size(), 0);
    std::size_t o = 0;
    for (std::size_t i = 0; i < values_.size(); ++i) {
      visit(o, values_[i]);
      for (std::size_t l = 0; l < st.size(); ++l) {
        if (++st[l] < cards_[l]) {
          o += so[l];
          break;
        }
        st[l] = 0;
        o -= (cards_[l] - 1) * so[l];
      }
    }
  };
  if (useMax) {
    walk([&](std::size_t o, double v) { out.values_[o] = std::max(out.values_[o], v); });
  } else if (!log) {
    walk([&](std::size_t o, double v) { out.values_[o] += v; });
  } else {
    walk([&](std::size_t o, double v) { out.values_[o] = std::max(out.values_[o], v); });
    std::vector<double> maxes = out.values_;
    std::vector<double> acc(n, 0.0);
    walk([&](std::size_t o, double v) {
      if (maxes[o] != kNegInf) acc[o] += std::exp(v - maxes[o]);
    });
    for (std::size_t o = 0; o < n; ++o)
      out.values_[o] = maxes[o] == kNegInf ? kNegInf : maxes[o] + std::log(acc[o]);
  }
  return out;
}

Factor Factor::sumMarginal(const std::vector<VarId>& keep) const { return marginalize(keep, false); }
Factor Factor::maxMarginal(const std::vector<VarId>& keep) const { return marginalize(keep, true); }

Factor Factor::sumOut(VarId v) const {
  position(v);
  std::vector<VarId> keep;
  for (VarId u : vars_)
    if (u != v) keep.push_back(u);
  return sumMarginal(keep);
}

Factor Factor::maxOut(VarId v) const {
  position(v);
  std::vector<VarId> keep;
  for (VarId u : vars_)
    if (u != v) keep.push_back(u);
  return maxMarginal(keep);
}

Factor Factor::reduce(VarId v, std::size_t state) const {
  const std::size_t p = position(v);
  LOCI_REQUIRE(state < cards_[p], "factor reduce: state " + std::to_string(state) + " out of range for variable " +
                                      std::to_string(v));
  const std::size_t s = stride(v);
  Factor out;
  out.space_ = space_;
  for (std::size_t i = 0; i < vars_.size(); ++i)
    if (i != p) {
      out.vars_.push_back(vars_[i]);
      out.cards_.push_back(cards_[i]);
    }
  const std::size_t inner = s, outer = values_.size() / (s * cards_[p]);
  out.values_.resize(inner * outer);
  for (std::size_t o = 0; o < outer; ++o)
    for (std::size_t i = 0; i < inner; ++i)
      out.values_[o * inner + i] = values_[o * inner * cards_[p] + state * inner + i];
  return out;
}

double Factor::total() const {
  if (space_ == Space::Linear) return std::accumulate(values_.begin(), values_.end(), 0.0);
  const double m = maxValue();
  if (m == kNegInf) return kNegInf;
  double acc = 0.0;
  for (double v : values_) acc += std::exp(v - m);
  return m + std::log(acc);
}

double Factor::maxValue() const { return *std::max_element(values_.begin(), values_.end()); }

Factor Factor::normalized() const {
  Factor out = *this;
  const double t = total();
  if (space_ == Space::Linear) {
    if (!(t > 0.0)) throw ZeroMass("normalising a factor whose entries are all zero");
    for (double& v : out.values_) v /= t;
  } else {
    if (t == kNegInf) throw ZeroMass("normalising a factor whose entries are all zero");
    for (double& v : out.values_) v -= t;
  }
  return out;
}

Factor Factor::toLog() const {
  if (space_ == Space::Log) return *this;
  Factor out = *this;
  out.space_ = Space::Log;
  for (double& v : out.values_) v = v > 0.0 ? std::log(v) : kNegInf;
  return out;
}

Factor Factor::toLinear() const {
  if (space_ == Space::Linear) return *this;
  Factor out = *this;
  out.space_ = Space::Linear;
  for (double& v : out.values_) v = std::exp(v);
  return out;
}

void Factor::print(std::ostream& os, const std::string& label) const {
  if (!label.empty()) os << label << ": ";
  os << "Factor(" << (space_ == Space::Log ? "log" : "linear") << ") over {";
  for (std::size_t i = 0; i < vars_.size(); ++i) os << (i ? ", " : "") << vars_[i] << ":" << cards_[i];
  os << "}\n";
  std::vector<std::size_t> st(vars_.size(), 0);
  const auto flags = os.flags();
  const auto prec = os.precision();
  os << std::setprecision(12);
  for (std::size_t i = 0; i < values_.size(); ++i) {
    os << "  (";
    for (std::size_t l = 0; l < st.size(); ++l) os << (l ? "," : "") << st[l];
    os << ") " << values_[i] << "\n";
    for (std::size_t l = 0; l < st.size(); ++l) {
      if (++st[l] < cards_[l]) break;
      st[l] = 0;
    }
  }
  os.flags(flags);
  os.precision(prec);
}

bool Factor::equals(const Factor& other, double tol) const {
  if (space_ != other.space_ || vars_ != other.vars_ || cards_ != other.cards_) return false;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const double a = values_[i], b = other.values_[i];
    if (a == b) continue;  // covers equal infinities
    if (!(std::abs(a - b) <= tol)) return false;
  }
  return true;
}

std::ostream& operator<<(std::ostream& os, const Factor& f) {
  f.print(os);
  return os;
}

}  // namespace loci
