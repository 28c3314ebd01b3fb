#include "search/decomposed_planner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "engine/base/error.h"
#include "search/room_sequencer.h"

namespace loci::search {

namespace {

// A state of the look-ahead packed exactly: each room's list position, then the place.
struct StateKey {
  std::uint64_t lo = 0, hi = 0;
  bool operator==(const StateKey&) const = default;
};

// The least C per reached state: open addressing with linear probing, grown at half
// load. The slots are kept per thread from one look-ahead to the next and told apart by
// a generation stamp: a fresh table per look-ahead (or an unordered_map, one allocation
// per state) costs more than the look-ahead itself.
class ReachedStates {
 public:
  ReachedStates() {
    if (++pool().generation == 0) {  // the stamp wrapped: forget every slot
      std::fill(pool().slots.begin(), pool().slots.end(), Slot{});
      pool().generation = 1;
    }
    now_ = pool().generation;
    if (pool().slots.empty()) pool().slots.resize(1024);
  }
  ReachedStates(const ReachedStates&) = delete;
  ReachedStates& operator=(const ReachedStates&) = delete;

  // True when `key` was reached before at no greater cost; otherwise records `cost`.
  bool seenCheaper(const StateKey& key, double cost) {
    std::vector<Slot>& slots = pool().slots;
    if (2 * (size_ + 1) > slots.size()) grow();
    const std::uint32_t now = now_;
    const std::size_t mask = slots.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      Slot& s = slots[i];
      if (s.generation != now) {
        s = {key, cost, now};
        ++size_;
        return false;
      }
      if (s.key == key) {
        if (s.cost <= cost) return true;
        s.cost = cost;
        return false;
      }
    }
  }

 private:
  struct Slot {
    StateKey key;
    double cost = 0;
    std::uint32_t generation = 0;  // 0: never used
  };
  struct Pool {
    std::vector<Slot> slots;
    std::uint32_t generation = 0;
  };
  static Pool& pool() {
    thread_local Pool p;
    return p;
  }
  static std::size_t hash(const StateKey& k) {
    return static_cast<std::size_t>(((k.lo ^ (k.hi * 0xC2B2AE3D27D4EB4Full)) * 0x9E3779B97F4A7C15ull) >> 17);
  }
  void grow() {
    std::vector<Slot> old(2 * pool().slots.size());
    old.swap(pool().slots);
    size_ = 0;
    for (const Slot& s : old)
      if (s.generation == now_) seenCheaper(s.key, s.cost);
  }
  // A table of another (older) instance on this thread may overwrite slots of this
  // one: a lost state is only explored again, never wrongly pruned.
  std::uint32_t now_ = 0;
  std::size_t size_ = 0;
};

class StateCodec {
 public:
  StateCodec(const std::vector<std::vector<std::size_t>>& lists, std::size_t numPlaces) {
    unsigned total = placeWidth_ = static_cast<unsigned>(std::bit_width(numPlaces - 1));
    for (const auto& l : lists) total += widths_.emplace_back(static_cast<unsigned>(std::bit_width(l.size())));
    fits_ = total <= 128;
  }
  bool fits() const { return fits_; }
  StateKey key(const std::vector<std::size_t>& next, std::size_t place) const {
    StateKey k;
    unsigned bit = 0;
    const auto put = [&](std::uint64_t v, unsigned w) {
      if (bit < 64) {
        k.lo |= v << bit;
        if (bit > 0 && bit + w > 64) k.hi |= v >> (64 - bit);
      } else {
        k.hi |= v << (bit - 64);
      }
      bit += w;
    };
    for (std::size_t r = 0; r < next.size(); ++r) put(next[r], widths_[r]);
    put(place, placeWidth_);
    return k;
  }

 private:
  std::vector<unsigned> widths_;
  unsigned placeWidth_ = 0;
  bool fits_ = false;
};

// A room's next available list entry with its success mass and own costs. Pushing an
// action changes these for its room only (detections and after_failed stay in the
// room), so each depth copies its parent's heads and recomputes one.
struct Head {
  std::size_t index = 0;  // == list size: the room has nothing left
  double pi = 0;
  ActionCosts local;
};

class Search {
 public:
  Search(const FutureCostModel& model, std::size_t depth, const Projection& start,
         std::vector<std::vector<std::size_t>> lists, bool mergeStates)
      : model_(model),
        depth_(depth),
        pr_(start),
        lists_(std::move(lists)),
        next_(lists_.size(), 0),
        codec_(lists_, start.problem().numPlaces()),
        merge_(mergeStates && codec_.fits()),
        heads_((depth + 1) * lists_.size()) {
    for (std::size_t r = 0; r < lists_.size(); ++r) heads_[r] = headFrom(r, 0);
  }

  Lookahead run() {
    descend();
    return best_;
  }

  // An upper bound on the leaves: R^depth for R open rooms; merged, the multisets of
  // depth - 1 room choices, times the room last visited, times the children.
  double maxLeaves() const {
    double r = 0;
    for (const auto& l : lists_) r += !l.empty();
    const double n = static_cast<double>(depth_);
    const double plain = std::pow(r, n);
    if (!merge_ || depth_ < 2 || r < 1) return plain;
    return std::min(plain, std::exp(std::lgamma(r + n - 1) - std::lgamma(n) - std::lgamma(r)) * r * r);
  }

 private:
  Head headFrom(std::size_t r, std::size_t i) const {
    // Entries that can no longer find the target (their configurations were searched
    // with certainty) are skipped.
    for (; i < lists_[r].size(); ++i)
      if (const double pi = pr_.successMass(lists_[r][i]); pi > 0) return {i, pi, pr_.localCosts(lists_[r][i])};
    return {lists_[r].size(), 0, {}};
  }

  void record(double value, std::size_t last) {
    ++best_.leaves;
    if (value < best_.value) {
      best_.value = value;
      best_.sequence = path_;
      if (last != kNone) best_.sequence.push_back(last);
    }
  }

  void descend() {
    const std::size_t d = path_.size(), R = lists_.size();
    const Head* h = &heads_[d * R];
    std::size_t open = 0;
    for (std::size_t r = 0; r < R; ++r) open += h[r].index < lists_[r].size();
    if (open == 0) return record(pr_.cost(), kNone);                                    // nothing left: exact
    if (d == depth_) return record(model_.estimate(pr_.cost(), pr_.failure()), kNone);  // estimate the rest
    // At the last level with another room still open, a child stops only by the
    // threshold, which peek() tells without pushing.
    const bool peekLeaves = d + 1 == depth_ && open > 1;
    for (std::size_t r = 0; r < R; ++r) {
      if (h[r].index == lists_[r].size()) continue;
      const std::size_t a = lists_[r][h[r].index];
      if (peekLeaves) {
        const double t = pr_.problem().travelCost(pr_.place(), r);
        const Projection::Step s = pr_.peek(r, h[r].pi, {h[r].local.success + t, h[r].local.failure + t});
        record(s.belowThreshold ? s.cost : model_.estimate(s.cost, s.failure), a);
        continue;
      }
      const std::size_t saved = next_[r];
      next_[r] = h[r].index + 1;
      path_.push_back(a);
      pr_.push(a);
      if (pr_.belowThreshold()) {
        record(pr_.cost(), kNone);
      } else if (!(merge_ && d + 1 < depth_ && seenCheaper())) {
        Head* c = &heads_[(d + 1) * R];
        std::copy(h, h + R, c);
        c[r] = headFrom(r, next_[r]);
        descend();
      }
      pr_.pop();
      path_.pop_back();
      next_[r] = saved;
    }
  }

  // A state reached before at no greater C has nothing new to offer.
  bool seenCheaper() { return reached_.seenCheaper(codec_.key(next_, pr_.place()), pr_.cost()); }

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const FutureCostModel model_;
  const std::size_t depth_;
  Projection pr_;
  const std::vector<std::vector<std::size_t>> lists_;
  std::vector<std::size_t> next_;  // per room: the first list entry not yet consumed
  std::vector<std::size_t> path_;
  Lookahead best_;
  const StateCodec codec_;
  const bool merge_;
  ReachedStates reached_;
  std::vector<Head> heads_;  // per depth, per room
};

}  // namespace

DecomposedPlanner::DecomposedPlanner(const Params& params) : params_(params) {
  LOCI_REQUIRE(params.depth >= 1, "decomposed planner: the depth must be at least 1");
}

std::vector<std::vector<std::size_t>> DecomposedPlanner::roomLists(const BeliefState& state) {
  Projection pr = state.projection();
  std::vector<std::vector<std::size_t>> lists;
  for (std::size_t r = 0; r < state.problem().numRooms(); ++r) lists.push_back(RoomSequencer::order(pr, r));
  return lists;
}

Lookahead DecomposedPlanner::lookahead(const BeliefState& state) const {
  if (state.stopReason() != StopReason::None) return {};
  const FutureCostModel model{params_.futureCost, state.absent(), state.problem().futureCost()};
  Search search(model, params_.depth, state.projection(), roomLists(state), params_.mergeStates);
  requireLookaheadSize(search.maxLeaves(), params_.maxSequences,
                       "decomposed planner: depth " + std::to_string(params_.depth) + " over " +
                           std::to_string(state.problem().numRooms()) + " rooms");
  return search.run();
}

}  // namespace loci::search
