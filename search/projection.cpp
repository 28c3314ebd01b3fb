#include "search/projection.h"

#include <algorithm>

#include "engine/base/error.h"

namespace loci::search {

Projection::Projection(const Problem& problem, std::span<const double> belief, double absent,
                       std::vector<char> executed, std::size_t place)
    : problem_(&problem),
      u_(belief.begin(), belief.end()),
      absent_(absent),
      room_(problem.numRooms(), 0.0),
      done_(std::move(executed)),
      place_(place) {
  LOCI_REQUIRE(u_.size() == problem.numConfigurations(), "projection: one mass per configuration");
  LOCI_REQUIRE(done_.size() == problem.numActions(), "projection: one executed flag per action");
  LOCI_REQUIRE(place < problem.numPlaces(), "projection: no place " + std::to_string(place));
  q_ = absent_;
  for (std::size_t c = 0; c < u_.size(); ++c) {
    room_[problem.configuration(c).room] += u_[c];
    q_ += u_[c];
  }
}

double Projection::successMass(std::size_t action) const {
  const Problem::PackedAction& a = problem_->packed(action);
  double pi = 0;
  for (std::uint32_t i = a.detectBegin; i < a.detectEnd; ++i) {
    const Detection& d = problem_->packedDetection(i);
    pi += u_[d.configuration] * d.p;
  }
  return pi;
}

bool Projection::anyAvailable() const {
  for (std::size_t a = 0; a < done_.size(); ++a)
    if (available(a)) return true;
  return false;
}

ActionCosts Projection::localCosts(std::size_t action) const {
  const Problem::PackedAction& a = problem_->packed(action);
  ActionCosts k{a.costSuccess, a.costFailure};
  for (std::uint32_t i = a.afterBegin; i < a.afterEnd; ++i)
    if (const CostAfterFailure& f = problem_->packedAfter(i); done_[f.action]) {
      k.success = std::min(k.success, f.costSuccess);
      k.failure = std::min(k.failure, f.costFailure);
    }
  return k;
}

ActionCosts Projection::costs(std::size_t action) const {
  ActionCosts k = localCosts(action);
  const double t = problem_->travelCost(place_, problem_->packed(action).room);
  return {k.success + t, k.failure + t};
}

bool Projection::below(double q, std::size_t lowered, double minus) const {
  if (!(q > 0)) return true;
  const double limit = problem_->stopThreshold() * q;
  for (std::size_t r = 0; r < room_.size(); ++r)
    if (!((r == lowered ? room_[r] - minus : room_[r]) < limit)) return false;
  return true;
}

bool Projection::belowThreshold() const { return below(q_, room_.size(), 0); }

Projection::Step Projection::advance(double pi, ActionCosts k) const {
  Step s;
  s.pi = pi;
  // Q - pi >= 0 in exact arithmetic; rounding must not make a failure weight negative.
  s.failure = std::max(0.0, q_ - pi);
  s.cost = c_ + pi * k.success + s.failure * k.failure;
  return s;
}

Projection::Step Projection::peek(std::size_t room, double pi, ActionCosts costs) const {
  Step s = advance(pi, costs);
  s.belowThreshold = below(s.failure, room, pi);
  return s;
}

Projection::Step Projection::peek(std::size_t action) const {
  return peek(problem_->packed(action).room, successMass(action), costs(action));
}

void Projection::push(std::size_t action) {
  LOCI_REQUIRE(!done_[action], "projection: action '" + problem_->action(action).id + "' was already executed");
  const Problem::PackedAction& a = problem_->packed(action);
  const Step s = advance(successMass(action), costs(action));
  undo_.push_back({action, place_, saved_.size(), c_, q_, room_[a.room]});
  for (std::uint32_t i = a.detectBegin; i < a.detectEnd; ++i) {
    const Detection& d = problem_->packedDetection(i);
    saved_.push_back(u_[d.configuration]);
    u_[d.configuration] *= 1 - d.p;
  }
  c_ = s.cost;
  q_ = s.failure;
  room_[a.room] -= s.pi;
  done_[action] = 1;
  place_ = a.room;
}

void Projection::pop() {
  LOCI_REQUIRE(!undo_.empty(), "projection: nothing to pop");
  const Undo x = undo_.back();
  undo_.pop_back();
  const Problem::PackedAction& a = problem_->packed(x.action);
  for (std::uint32_t i = a.detectBegin; i < a.detectEnd; ++i)
    u_[problem_->packedDetection(i).configuration] = saved_[x.saved + (i - a.detectBegin)];
  saved_.resize(x.saved);
  c_ = x.c;
  q_ = x.q;
  room_[a.room] = x.room;
  done_[x.action] = 0;
  place_ = x.place;
}

void Projection::normalize() {
  double sum = absent_;
  for (double u : u_) sum += u;
  LOCI_REQUIRE(sum > 0, "projection: no probability mass left to normalise");
  for (double& u : u_) u /= sum;
  absent_ /= sum;
  std::fill(room_.begin(), room_.end(), 0.0);
  for (std::size_t c = 0; c < u_.size(); ++c) room_[problem_->configuration(c).room] += u_[c];
  q_ = 1;
  c_ = 0;
  undo_.clear();
  saved_.clear();
}

}  // namespace loci::search
