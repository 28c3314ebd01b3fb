// An independent implementation of the search model for the tests, written from the
// equations and the document's meaning, not from the library's code: the belief by
// direct conditioning on all failures so far (no sequential update), travel by its own
// shortest paths, eqs. (4)-(6) and the future-cost estimates (7)-(9) term by term, and
// the best sequence by brute-force enumeration of every order of the actions.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "engine/base/seeded_random.h"
#include "search/problem.h"

namespace loci::searchtest {

using namespace ::loci::search;

class ReferenceSearch {
 public:
  explicit ReferenceSearch(const ProblemData& d) : d_(d) {
    const std::size_t R = d.rooms.size();
    start_ = R;
    for (std::size_t r = 0; r < R; ++r)
      if (d.rooms[r] == d.start) start_ = r;
    P_ = start_ == R ? R + 1 : R;
    dist_.assign(P_, std::vector<double>(P_, std::numeric_limits<double>::infinity()));
    for (std::size_t p = 0; p < P_; ++p) dist_[p][p] = 0;
    for (const TravelLeg& t : d.travel) dist_[t.a][t.b] = dist_[t.b][t.a] = std::min(dist_[t.a][t.b], t.cost);
    for (std::size_t k = 0; k < P_; ++k)
      for (std::size_t i = 0; i < P_; ++i)
        for (std::size_t j = 0; j < P_; ++j) dist_[i][j] = std::min(dist_[i][j], dist_[i][k] + dist_[k][j]);
  }

  double detect(std::size_t a, std::size_t c) const {
    for (const Detection& e : d_.actions[a].detect)
      if (e.configuration == c) return e.p;
    return 0;
  }

  // P(configuration | every action in `failed` failed), absent last.
  std::vector<double> posterior(const std::vector<std::size_t>& failed) const {
    std::vector<double> w;
    for (std::size_t c = 0; c < d_.configurations.size(); ++c) {
      double x = d_.configurations[c].p;
      for (std::size_t a : failed) x *= 1 - detect(a, c);
      w.push_back(x);
    }
    w.push_back(d_.absent);
    const double z = std::accumulate(w.begin(), w.end(), 0.0);
    for (double& x : w) x /= z;
    return w;
  }

  double success(std::size_t a, const std::vector<std::size_t>& failed) const {
    const std::vector<double> b = posterior(failed);
    double p = 0;
    for (std::size_t c = 0; c < d_.configurations.size(); ++c) p += b[c] * detect(a, c);
    return p;
  }

  // Costs of `a` after `failed` with the robot at `place`: (c_s, c_f).
  std::pair<double, double> costs(std::size_t a, const std::vector<std::size_t>& failed, std::size_t place) const {
    const Action& x = d_.actions[a];
    double cs = x.costSuccess, cf = x.costFailure;
    for (const CostAfterFailure& f : x.afterFailed)
      if (std::find(failed.begin(), failed.end(), f.action) != failed.end()) {
        cs = std::min(cs, f.costSuccess);
        cf = std::min(cf, f.costFailure);
      }
    const double t = dist_[place][x.room];
    return {cs + t, cf + t};
  }

  bool stopped(const std::vector<std::size_t>& failed) const {
    const std::vector<double> b = posterior(failed);
    bool anyRoomAbove = false;
    for (std::size_t r = 0; r < d_.rooms.size(); ++r) {
      double m = 0;
      for (std::size_t c = 0; c < d_.configurations.size(); ++c)
        if (d_.configurations[c].room == r) m += b[c];
      if (!(m < d_.stopThreshold)) anyRoomAbove = true;
    }
    if (!anyRoomAbove) return true;
    for (std::size_t a = 0; a < d_.actions.size(); ++a)
      if (std::find(failed.begin(), failed.end(), a) == failed.end() && success(a, failed) > 0) return false;
    return true;
  }

  struct Walk {
    double c = 0, q = 1;
    std::size_t steps = 0;
    bool stopped = false;
  };

  // Eqs. (5)-(6) along `order` for at most `depth` actions; `stopped` when the stop rule
  // ended it. A planner never picks an action that cannot find the target: `skipUseless`
  // leaves those out (a given sequence pays for them).
  Walk walk(const std::vector<std::size_t>& order, std::size_t depth, bool skipUseless) const {
    Walk w;
    std::vector<std::size_t> failed;
    std::size_t place = start_;
    for (std::size_t a : order) {
      if (stopped(failed)) return w.stopped = true, w;
      if (w.steps == depth) return w;
      const double p = success(a, failed);
      if (skipUseless && !(p > 0)) continue;
      const auto [cs, cf] = costs(a, failed, place);
      w.c += w.q * (p * cs + (1 - p) * cf);
      w.q *= 1 - p;
      ++w.steps;
      failed.push_back(a);
      place = d_.actions[a].room;
    }
    w.stopped = true;  // every action was used
    return w;
  }

  // Eq. (6) of a given sequence with E = 0 at the stop.
  double expectedCost(const std::vector<std::size_t>& order) const {
    return walk(order, std::numeric_limits<std::size_t>::max(), false).c;
  }

  // 7, 8 or 9: E_0 of a walk, exact when it stopped.
  double value(const Walk& w, int equation) const {
    if (w.stopped) return w.c;
    const double qbar = d_.absent;
    if (equation == 7) return w.c + w.q * d_.futureCost;
    if (equation == 8) return w.c / (1 - w.q);
    return w.c / (1 - w.q * (w.q - qbar) / (1 - qbar));
  }

  // The least E_0 over every order of all actions, cut at `depth` (from the prior).
  double bestValue(std::size_t depth, int equation) const {
    std::vector<std::size_t> order(d_.actions.size());
    std::iota(order.begin(), order.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do best = std::min(best, value(walk(order, depth, true), equation));
    while (std::next_permutation(order.begin(), order.end()));
    return best;
  }

 private:
  const ProblemData d_;
  std::size_t start_ = 0, P_ = 0;
  std::vector<std::vector<double>> dist_;
};

// Small random problems. independent: each action detects one configuration of its
// room and each configuration has at most one action, no after_failed.
struct SmallProblemParams {
  std::size_t rooms = 2;
  std::size_t configurationsPerRoom = 2;
  std::size_t actionsPerRoom = 2;
  bool independent = false;
  double stopThreshold = 0.05;
};

inline ProblemData smallProblem(SeededRandom& rng, const SmallProblemParams& p) {
  ProblemData d;
  d.target = "mug";
  d.start = "hall";
  d.stopThreshold = p.stopThreshold;
  d.futureCost = 20 + 60 * rng.uniform();
  d.absent = 0.1 * rng.uniform();
  for (std::size_t r = 0; r < p.rooms; ++r) {
    d.rooms.push_back("r" + std::to_string(r));
    d.travel.push_back({p.rooms, r, 1 + 9 * rng.uniform()});
    if (r > 0 && rng.bernoulli(0.5)) d.travel.push_back({r - 1, r, 1 + 15 * rng.uniform()});
  }
  double sum = 0;
  for (std::size_t r = 0; r < p.rooms; ++r)
    for (std::size_t c = 0; c < p.configurationsPerRoom; ++c) {
      d.configurations.push_back({"c" + std::to_string(r) + std::to_string(c), r, 0.05 + rng.uniform()});
      sum += d.configurations.back().p;
    }
  for (Configuration& c : d.configurations) c.p *= (1 - d.absent) / sum;
  for (std::size_t r = 0; r < p.rooms; ++r) {
    const std::size_t first = d.actions.size();
    for (std::size_t k = 0; k < p.actionsPerRoom; ++k) {
      Action a;
      a.id = "a" + std::to_string(r) + std::to_string(k);
      a.room = r;
      a.costFailure = 1 + 10 * rng.uniform();
      a.costSuccess = a.costFailure * (0.3 + 0.7 * rng.uniform());
      const std::size_t c0 = r * p.configurationsPerRoom;
      if (p.independent) {
        a.detect.push_back({c0 + k % p.configurationsPerRoom, 0.3 + 0.65 * rng.uniform()});
      } else {
        for (std::size_t c = 0; c < p.configurationsPerRoom; ++c)
          if (c == k % p.configurationsPerRoom || rng.bernoulli(0.4))
            a.detect.push_back({c0 + c, 0.1 + 0.85 * rng.uniform()});
        if (k > 0 && rng.bernoulli(0.5))
          a.afterFailed.push_back({first + rng.index(k), a.costSuccess * 0.3, a.costFailure * 0.3});
      }
      d.actions.push_back(std::move(a));
    }
  }
  return d;
}

}  // namespace loci::searchtest
