#include "engine/exact/constrained_enumeration.h"
#include "engine/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <sstream>
#include <tuple>

#include "engine/base/error.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

bool hasZero(const Factor& f) {
  for (double v : f.values())
    if (f.space() == Space::Linear ? v == 0.0 : v == kNegInf) return true;
  return false;
}

// One search over a fixed order; the state of the recursion lives here.
class Search {
 public:
  Search(const FactorGraph& g, const std::vector<VarId>& order, const ConstrainedEnumerationParams& p)
      : g_(g), p_(p), order_(order), n_(g.numVariables()) {
    pos_.assign(n_, 0);
    for (std::size_t k = 0; k < n_; ++k) pos_[order_[k]] = k;
    offset_.assign(n_ + 1, 0);
    for (VarId v = 0; v < n_; ++v) offset_[v + 1] = offset_[v] + g.variable(v).card();
    banCount_.assign(offset_[n_], 0);
    allowed_.resize(n_);
    for (VarId v = 0; v < n_; ++v) allowed_[v] = g.variable(v).card();
    logMarg_.assign(offset_[n_], kNegInf);
    x_.assign(n_, 0);
    best_.assign(n_, 0);
    completedAt_.resize(n_);
    checkAt_.resize(n_);

    const auto& fs = g.factors();
    tables_.resize(fs.size());
    strides_.resize(fs.size());
    lastVar_.resize(fs.size());
    for (std::size_t a = 0; a < fs.size(); ++a) {
      const Factor& f = fs[a];
      auto& t = tables_[a];
      t.resize(f.size());
      for (std::size_t i = 0; i < f.size(); ++i)
        t[i] = f.space() == Space::Log ? f[i] : (f[i] > 0.0 ? std::log(f[i]) : kNegInf);
      std::size_t s = 1;
      for (std::size_t i = 0; i < f.arity(); ++i) {
        strides_[a].push_back(s);
        s *= f.cards()[i];
      }
      if (f.arity() == 0) {
        base_ += t[0];
        continue;
      }
      // Positions of the scope in the order: completed at the last, checked forward at
      // the second last.
      std::vector<std::size_t> ps;
      for (VarId v : f.vars()) ps.push_back(pos_[v]);
      std::vector<std::size_t> sorted = ps;
      std::sort(sorted.begin(), sorted.end());
      completedAt_[sorted.back()].push_back(a);
      const std::size_t lastIdx = static_cast<std::size_t>(std::max_element(ps.begin(), ps.end()) - ps.begin());
      lastVar_[a] = lastIdx;
      const bool zeros = hasZero(f);
      if (!zeros) continue;
      if (f.arity() == 1) {
        for (std::size_t st = 0; st < f.size(); ++st)  // permanent bans
          if (t[st] == kNegInf) ban(f.vars()[0], st);
      } else if (p_.forwardChecking) {
        checkAt_[sorted[sorted.size() - 2]].push_back(a);
      }
    }
  }

  bool rootWiped() const {
    for (VarId v = 0; v < n_; ++v)
      if (allowed_[v] == 0) return true;
    return base_ == kNegInf;
  }

  // log sum over the completions of positions k.. of exp(W(full) - w).
  double dfs(std::size_t k, double w) {
    if (k == n_) {
      stats.solutions += 1;
      if (w > bestW_) {
        bestW_ = w;
        best_ = x_;
      }
      return 0.0;
    }
    const VarId v = order_[k];
    const std::size_t card = g_.variable(v).card();
    double acc = kNegInf;
    for (std::size_t s = 0; s < card; ++s) {
      if (banCount_[offset_[v] + s] > 0) continue;
      x_[v] = s;
      stats.nodes += 1;
      if (p_.maxNodes > 0 && stats.nodes > p_.maxNodes) {
        std::ostringstream os;
        os << "constrained enumeration: more than " << p_.maxNodes << " search nodes (" << n_ << " variables)";
        throw ModelTooLarge(os.str());
      }
      double wc = w;
      bool ok = true;
      for (std::size_t a : completedAt_[k]) {
        const double val = tables_[a][index(a)];
        if (val == kNegInf) {
          ok = false;
          break;
        }
        wc += val;
      }
      if (!ok) continue;
      const std::size_t mark = trail_.size();
      for (std::size_t a : checkAt_[k]) {
        if (!forwardCheck(a)) {
          ok = false;
          break;
        }
      }
      if (ok) {
        const double sub = dfs(k + 1, wc);
        if (sub != kNegInf) {
          const double total = wc + sub;
          if (p_.marginals) logMarg_[offset_[v] + s] = logAdd(logMarg_[offset_[v] + s], total);
          acc = logAdd(acc, (wc - w) + sub);
        }
      }
      undo(mark);
    }
    return acc;
  }

  double base() const { return base_; }
  double bestW() const { return bestW_; }
  const std::vector<std::size_t>& best() const { return best_; }
  double logMarg(VarId v, std::size_t s) const { return logMarg_[offset_[v] + s]; }

  ConstrainedEnumeration::Stats stats;

 private:
  std::size_t index(std::size_t a) const {
    const auto& vars = g_.factor(a).vars();
    std::size_t idx = 0;
    for (std::size_t i = 0; i < vars.size(); ++i) idx += x_[vars[i]] * strides_[a][i];
    return idx;
  }

  // All but the last variable u of factor a are assigned: ban u's states where a is 0.
  bool forwardCheck(std::size_t a) {
    const auto& vars = g_.factor(a).vars();
    const std::size_t li = lastVar_[a];
    const VarId u = vars[li];
    std::size_t idx = 0;
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (i != li) idx += x_[vars[i]] * strides_[a][i];
    const std::size_t card = g_.variable(u).card();
    for (std::size_t t = 0; t < card; ++t) {
      if (banCount_[offset_[u] + t] > 0) continue;
      if (tables_[a][idx + t * strides_[a][li]] == kNegInf) {
        ban(u, t);
        trail_.push_back(offset_[u] + t);
        trailVar_.push_back(u);
      }
    }
    return allowed_[u] > 0;
  }

  void ban(VarId u, std::size_t t) {
    if (banCount_[offset_[u] + t]++ == 0) --allowed_[u];
  }
  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      const std::size_t slot = trail_.back();
      const VarId u = trailVar_.back();
      trail_.pop_back();
      trailVar_.pop_back();
      if (--banCount_[slot] == 0) ++allowed_[u];
    }
  }

  const FactorGraph& g_;
  const ConstrainedEnumerationParams& p_;
  const std::vector<VarId>& order_;
  std::size_t n_;
  std::vector<std::size_t> pos_, offset_;
  std::vector<std::uint32_t> banCount_;
  std::vector<std::size_t> allowed_;
  std::vector<double> logMarg_;
  std::vector<std::size_t> x_, best_;
  std::vector<std::vector<std::size_t>> completedAt_, checkAt_;
  std::vector<std::vector<double>> tables_;
  std::vector<std::vector<std::size_t>> strides_;
  std::vector<std::size_t> lastVar_;
  std::vector<std::size_t> trail_;
  std::vector<VarId> trailVar_;
  double base_ = 0.0;
  double bestW_ = kNegInf;
};

}  // namespace

void ConstrainedEnumeration::Stats::print(std::ostream& os) const {
  os << "nodes " << nodes << ", solutions " << solutions;
}

std::vector<VarId> ConstrainedEnumeration::order(const FactorGraph& g) {
  const std::size_t n = g.numVariables();
  const auto& fs = g.factors();
  std::vector<std::size_t> remaining(fs.size());
  std::vector<bool> zeros(fs.size());
  for (std::size_t a = 0; a < fs.size(); ++a) {
    remaining[a] = fs[a].arity();
    zeros[a] = fs[a].arity() >= 2 && hasZero(fs[a]);
  }
  std::vector<std::size_t> hardDegree(n, 0);
  for (VarId v = 0; v < n; ++v)
    for (std::size_t a : g.factorsOf(v)) hardDegree[v] += zeros[a] ? 1 : 0;
  std::vector<bool> placed(n, false);
  std::vector<VarId> out;
  out.reserve(n);
  // Score per variable, kept up to date as neighbours are placed: constraints this
  // variable would complete, constraints it shares with placed ones, all factors shared.
  std::vector<std::size_t> completes(n, 0), touchesHard(n, 0), touches(n, 0);
  for (std::size_t step = 0; step < n; ++step) {
    VarId pick = 0;
    bool found = false;
    std::tuple<std::size_t, std::size_t, std::size_t, std::size_t> bestKey{};
    for (VarId v = 0; v < n; ++v) {
      if (placed[v]) continue;
      const auto key = std::make_tuple(completes[v], touchesHard[v], touches[v], hardDegree[v]);
      if (!found || key > bestKey) {
        bestKey = key;
        pick = v;
        found = true;
      }
    }
    placed[pick] = true;
    out.push_back(pick);
    for (std::size_t a : g.factorsOf(pick)) {
      const bool firstTouch = remaining[a] == fs[a].arity();
      --remaining[a];
      for (VarId u : fs[a].vars()) {
        if (placed[u]) continue;
        if (firstTouch) {
          ++touches[u];
          if (zeros[a]) ++touchesHard[u];
        }
        if (remaining[a] == 1 && zeros[a]) ++completes[u];
      }
    }
  }
  return out;
}

InferenceResult ConstrainedEnumeration::run(const FactorGraph& g0, const Evidence& e, Stats* stats) const {
  const Stopwatch clock;
  const FactorGraph g = e.empty() ? g0 : condition(g0, e);
  const std::vector<VarId> ord = order(g);
  Search search(g, ord, params_);
  const double logZ = search.rootWiped() ? kNegInf : search.base() + search.dfs(0, search.base());
  if (stats) *stats = search.stats;
  if (logZ == kNegInf)
    throw InconsistentEvidence("constrained enumeration: no assignment has nonzero probability (Z = 0) given " +
                               e.describe(g0));
  const std::size_t n = g.numVariables();
  InferenceResult r;
  r.method = "constrained-enumeration";
  if (params_.marginals) {
    r.marginals.resize(n);
    for (VarId v = 0; v < n; ++v) {
      const std::size_t card = g.variable(v).card();
      r.marginals[v].resize(card);
      for (std::size_t s = 0; s < card; ++s) {
        const double lm = search.logMarg(v, s);
        r.marginals[v][s] = lm == kNegInf ? 0.0 : std::exp(lm - logZ);
      }
    }
  }
  r.logZ = logZ;
  MapResult map;
  map.assignment = search.best();
  map.logScore = search.bestW();
  map.logProbability = map.logScore - logZ;
  map.feasible = true;
  map.exact = true;
  r.map = map;
  r.stop = StopReason::Exact;
  r.iterations = static_cast<std::size_t>(search.stats.nodes);
  r.seconds = clock.seconds();
  return r;
}

}  // namespace loci
