#include "engine/approx/local_search_map.h"
#include "engine/base/stopwatch.h"

#include <cmath>
#include <limits>
#include <random>

#include "engine/base/error.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Incremental state: current assignment, each factor's table index, violation flags.
class SearchState {
 public:
  explicit SearchState(const FactorGraph& g) : g_(g) {
    logTables_.reserve(g.numFactors());
    for (const Factor& f : g.factors()) logTables_.push_back(f.toLog().values());
    incidence_.resize(g.numVariables());
    for (std::size_t a = 0; a < g.numFactors(); ++a) {
      const Factor& f = g.factor(a);
      std::size_t s = 1;
      for (std::size_t k = 0; k < f.arity(); ++k) {
        incidence_[f.vars()[k]].push_back({a, s});
        s *= f.cards()[k];
      }
    }
  }

  void reset(const std::vector<std::size_t>& x) {
    x_ = x;
    index_.assign(g_.numFactors(), 0);
    for (VarId v = 0; v < x_.size(); ++v)
      for (auto [a, stride] : incidence_[v]) index_[a] += x_[v] * stride;
    score_ = 0.0;
    violatedList_.clear();
    position_.assign(g_.numFactors(), kNone);
    for (std::size_t a = 0; a < g_.numFactors(); ++a) {
      const double l = logTables_[a][index_[a]];
      if (l == kNegInf) mark(a, true);
      else score_ += l;
    }
  }

  // Change in (violations, score) if v took state s.
  std::pair<long, double> delta(VarId v, std::size_t s) const {
    long dv = 0;
    double ds = 0.0;
    const long shift = static_cast<long>(s) - static_cast<long>(x_[v]);
    for (auto [a, stride] : incidence_[v]) {
      const double before = logTables_[a][index_[a]];
      const double after = logTables_[a][static_cast<std::size_t>(static_cast<long>(index_[a]) + shift * static_cast<long>(stride))];
      dv += (after == kNegInf) - (before == kNegInf);
      ds += (after == kNegInf ? 0.0 : after) - (before == kNegInf ? 0.0 : before);
    }
    return {dv, ds};
  }

  void set(VarId v, std::size_t s) {
    if (s == x_[v]) return;
    const long shift = static_cast<long>(s) - static_cast<long>(x_[v]);
    for (auto [a, stride] : incidence_[v]) {
      const double before = logTables_[a][index_[a]];
      index_[a] = static_cast<std::size_t>(static_cast<long>(index_[a]) + shift * static_cast<long>(stride));
      const double after = logTables_[a][index_[a]];
      if (before != kNegInf) score_ -= before;
      if (after != kNegInf) score_ += after;
      if ((before == kNegInf) != (after == kNegInf)) mark(a, after == kNegInf);
    }
    x_[v] = s;
  }

  // Recomputed from scratch to shed floating-point drift of the running sum.
  double exactScore() const { return g_.logScore(x_); }

  const std::vector<std::size_t>& x() const { return x_; }
  std::size_t violations() const { return violatedList_.size(); }
  double score() const { return score_; }
  // A violated factor drawn uniformly (violations() > 0).
  std::size_t randomViolated(std::mt19937_64& rng) const {
    return violatedList_[std::uniform_int_distribution<std::size_t>(0, violatedList_.size() - 1)(rng)];
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // The violated factors as a list with each one's position: O(1) updates and draws.
  void mark(std::size_t a, bool violated) {
    if (violated) {
      position_[a] = violatedList_.size();
      violatedList_.push_back(a);
    } else {
      const std::size_t p = position_[a], last = violatedList_.back();
      violatedList_[p] = last;
      position_[last] = p;
      violatedList_.pop_back();
      position_[a] = kNone;
    }
  }

  struct Incidence {
    std::size_t factor, stride;
  };
  const FactorGraph& g_;
  std::vector<std::vector<double>> logTables_;
  std::vector<std::vector<Incidence>> incidence_;
  std::vector<std::size_t> x_, index_;
  std::vector<std::size_t> violatedList_, position_;
  double score_ = 0.0;
};

bool better(std::pair<long, double> a, std::pair<long, double> b) {
  return a.first < b.first || (a.first == b.first && a.second > b.second + 1e-12);
}

}  // namespace

MapResult LocalSearchMap::run(const FactorGraph& g, std::vector<std::size_t> initial) const {
  const Stopwatch clock;
  auto elapsed = [&] { return clock.seconds(); };
  const std::size_t n = g.numVariables();
  if (initial.empty()) initial.assign(n, 0);
  LOCI_REQUIRE(initial.size() == n, "local search: initial assignment has the wrong size");
  for (VarId v = 0; v < n; ++v)
    LOCI_REQUIRE(initial[v] < g.variable(v).card(), "local search: initial state out of range");

  std::mt19937_64 rng(params_.seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  SearchState st(g);
  st.reset(initial);

  std::vector<std::size_t> best = initial;
  std::pair<long, double> bestObj{static_cast<long>(st.violations()), st.score()};

  for (std::size_t round = 0; round <= params_.restarts && elapsed() < params_.timeLimitSeconds; ++round) {
    // Repair.
    for (std::size_t flip = 0; flip < params_.maxFlipsPerRestart && st.violations() > 0; ++flip) {
      if ((flip & 255) == 0 && elapsed() >= params_.timeLimitSeconds) break;
      const Factor& f = g.factor(st.randomViolated(rng));
      if (f.arity() == 0) break;  // a zero constant: nothing can repair it
      if (coin(rng) < params_.noise) {
        const VarId v = f.vars()[std::uniform_int_distribution<std::size_t>(0, f.arity() - 1)(rng)];
        st.set(v, std::uniform_int_distribution<std::size_t>(0, g.variable(v).card() - 1)(rng));
        continue;
      }
      VarId bv = f.vars()[0];
      std::size_t bs = st.x()[bv];
      std::pair<long, double> bd{std::numeric_limits<long>::max(), 0.0};
      for (VarId v : f.vars())
        for (std::size_t s = 0; s < g.variable(v).card(); ++s) {
          if (s == st.x()[v]) continue;
          const auto d = st.delta(v, s);
          if (better(d, bd)) {
            bd = d;
            bv = v;
            bs = s;
          }
        }
      st.set(bv, bs);
    }
    // Improve by ICM while feasible (or while reducing violations).
    for (bool changed = true; changed && elapsed() < params_.timeLimitSeconds;) {
      changed = false;
      for (VarId v = 0; v < n; ++v) {
        std::size_t bs = st.x()[v];
        std::pair<long, double> bd{0, 0.0};
        for (std::size_t s = 0; s < g.variable(v).card(); ++s) {
          if (s == st.x()[v]) continue;
          const auto d = st.delta(v, s);
          if (better(d, bd)) {
            bd = d;
            bs = s;
          }
        }
        if (bs != st.x()[v]) {
          st.set(v, bs);
          changed = true;
        }
      }
    }
    const std::pair<long, double> obj{static_cast<long>(st.violations()), st.exactScore()};
    if (better(obj, bestObj)) {
      bestObj = obj;
      best = st.x();
    }
    // Perturb the best so far.
    std::vector<std::size_t> next = best;
    const std::size_t kMax = std::max<std::size_t>(1, static_cast<std::size_t>(params_.perturbFraction * static_cast<double>(n)));
    const std::size_t k = std::uniform_int_distribution<std::size_t>(1, kMax)(rng);
    for (std::size_t i = 0; i < k && n > 0; ++i) {
      const VarId v = static_cast<VarId>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
      next[v] = std::uniform_int_distribution<std::size_t>(0, g.variable(v).card() - 1)(rng);
    }
    st.reset(next);
  }

  MapResult r;
  r.assignment = best;
  r.logScore = g.logScore(best);
  r.feasible = r.logScore != kNegInf;
  r.exact = false;
  return r;
}

}  // namespace loci
