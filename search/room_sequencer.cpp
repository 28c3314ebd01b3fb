#include "search/room_sequencer.h"

#include <algorithm>
#include <optional>
#include <utility>

namespace loci::search {

namespace {

// The index rule's next action among `acts`, or none when no available one is left.
std::optional<std::size_t> greedyNext(const Projection& pr, const std::vector<std::size_t>& acts) {
  std::optional<std::size_t> best;
  double bestPi = 0, bestCf = 0;
  for (std::size_t a : acts) {
    if (pr.executed(a)) continue;
    const double pi = pr.successMass(a);
    if (!(pi > 0)) continue;
    const double cf = pr.localCosts(a).failure;
    if (!best || pi * bestCf > bestPi * cf) best = a, bestPi = pi, bestCf = cf;  // pi / cf larger
  }
  return best;
}

// Completes the projection greedily and returns its cost C; appends the actions to `out`
// when given. `pr` is restored.
double complete(Projection& pr, const std::vector<std::size_t>& acts, std::vector<std::size_t>* out) {
  std::size_t pushed = 0;
  while (const auto a = greedyNext(pr, acts)) {
    pr.push(*a);
    ++pushed;
    if (out) out->push_back(*a);
  }
  const double c = pr.cost();
  for (; pushed > 0; --pushed) pr.pop();
  return c;
}

struct Candidate {
  std::vector<std::size_t> prefix;
  double cost;
};

// The enablers of the room's special pairs: available actions whose failure lowers a
// cost of another available action of the room.
std::vector<std::size_t> enablers(const Projection& pr, const std::vector<std::size_t>& acts) {
  std::vector<std::size_t> out;
  for (std::size_t s : acts) {
    const Action& a = pr.problem().action(s);
    for (const CostAfterFailure& f : a.afterFailed) {
      const bool cheaper = f.costSuccess < pr.localCosts(s).success || f.costFailure < pr.localCosts(s).failure;
      if (cheaper && pr.available(f.action) && std::find(out.begin(), out.end(), f.action) == out.end())
        out.push_back(f.action);
    }
  }
  return out;
}

}  // namespace

std::vector<std::size_t> RoomSequencer::order(Projection& pr, std::size_t room) {
  std::vector<std::size_t> acts;
  for (std::size_t a : pr.problem().actionsIn(room))
    if (pr.available(a)) acts.push_back(a);
  std::vector<std::size_t> best;
  double bestCost = complete(pr, acts, &best);
  const std::vector<std::size_t> special = enablers(pr, acts);
  if (special.empty()) return best;

  std::vector<std::vector<std::size_t>> beam{{}};
  for (std::size_t step = 0; step < acts.size(); ++step) {
    std::vector<Candidate> cands;
    for (const auto& prefix : beam) {
      for (std::size_t x : prefix) pr.push(x);
      for (std::size_t a : acts) {
        if (!pr.available(a)) continue;
        pr.push(a);
        const double c = complete(pr, acts, nullptr);
        if (c < bestCost) {
          bestCost = c;
          best = prefix;
          best.push_back(a);
          complete(pr, acts, &best);
        }
        pr.pop();
        cands.push_back({prefix, c});
        cands.back().prefix.push_back(a);
      }
      for (std::size_t k = 0; k < prefix.size(); ++k) pr.pop();
    }
    if (cands.empty()) break;
    // Keep the cheapest, and the cheapest holding each enabler.
    std::vector<std::size_t> keep;
    const auto cheapest = [&](auto&& admits) {
      std::optional<std::size_t> i;
      for (std::size_t k = 0; k < cands.size(); ++k)
        if (admits(cands[k]) && (!i || cands[k].cost < cands[*i].cost)) i = k;
      if (i && std::find(keep.begin(), keep.end(), *i) == keep.end()) keep.push_back(*i);
    };
    cheapest([](const Candidate&) { return true; });
    for (std::size_t e : special)
      cheapest([e](const Candidate& c) { return std::find(c.prefix.begin(), c.prefix.end(), e) != c.prefix.end(); });
    beam.clear();
    for (std::size_t k : keep) beam.push_back(std::move(cands[k].prefix));
    // Once the cheapest prefix holds every enabler, the special pairs are settled and
    // its greedy completion (already valued) is the rest of the list.
    const auto holds = [&](std::size_t e) { return std::find(beam[0].begin(), beam[0].end(), e) != beam[0].end(); };
    if (beam.size() == 1 && std::all_of(special.begin(), special.end(), holds)) break;
  }
  return best;
}

}  // namespace loci::search
