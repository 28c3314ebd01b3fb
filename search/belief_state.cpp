#include "search/belief_state.h"

#include <cmath>
#include <ostream>

#include "engine/base/error.h"

namespace loci::search {

namespace {

std::vector<double> prior(const Problem& p) {
  std::vector<double> b;
  for (std::size_t c = 0; c < p.numConfigurations(); ++c) b.push_back(p.configuration(c).p);
  return b;
}

std::vector<char> flags(const Problem& p, const std::vector<std::size_t>& executed) {
  std::vector<char> done(p.numActions(), 0);
  for (std::size_t a : executed) {
    LOCI_REQUIRE(a < done.size(), "belief state: no action " + std::to_string(a));
    LOCI_REQUIRE(!done[a], "belief state: action '" + p.action(a).id + "' is listed as executed twice");
    done[a] = 1;
  }
  return done;
}

const std::vector<double>& checked(const Problem& p, const std::vector<double>& belief) {
  LOCI_REQUIRE(belief.size() == p.numConfigurations() + 1,
               "belief state: expected one probability per configuration and one for absent (" +
                   std::to_string(p.numConfigurations() + 1) + "), got " + std::to_string(belief.size()));
  double sum = 0;
  for (double b : belief) {
    LOCI_REQUIRE(std::isfinite(b) && b >= 0 && b <= 1, "belief state: probability outside [0, 1]");
    sum += b;
  }
  LOCI_REQUIRE(std::abs(sum - 1) <= kProbabilitySumTolerance,
               "belief state: the probabilities sum to " + std::to_string(sum) + ", not 1");
  return belief;
}

}  // namespace

std::string toString(StopReason r) {
  switch (r) {
    case StopReason::None:
      return "none";
    case StopReason::BelowThreshold:
      return "below_threshold";
    case StopReason::NoActionLeft:
      return "no_action_left";
    case StopReason::CertainSuccess:
      break;
  }
  return "certain_success";
}

BeliefState::BeliefState(const Problem& problem)
    : projection_(problem, prior(problem), problem.absent(), std::vector<char>(problem.numActions(), 0),
                  problem.startPlace()) {}

BeliefState::BeliefState(const Problem& problem, const std::vector<double>& belief,
                         const std::vector<std::size_t>& executed, std::size_t place)
    : projection_(problem, std::span(checked(problem, belief)).first(problem.numConfigurations()), belief.back(),
                  flags(problem, executed), place),
      history_(executed) {}

StopReason BeliefState::stopReason() const {
  if (projection_.belowThreshold()) return StopReason::BelowThreshold;
  if (!projection_.anyAvailable()) return StopReason::NoActionLeft;
  return StopReason::None;
}

void BeliefState::fail(std::size_t action) {
  LOCI_REQUIRE(action < problem().numActions(), "belief state: no action " + std::to_string(action));
  LOCI_REQUIRE(!executed(action), "belief state: action '" + problem().action(action).id + "' was already executed");
  const double p = successProbability(action);
  if (!(1 - p > 0))
    throw InconsistentEvidence("belief state: action '" + problem().action(action).id +
                               "' finds the target with certainty, it cannot fail");
  projection_.push(action);  // b(c) (1 - detect(a, c)) ...
  projection_.normalize();   // ... / (1 - p)
  history_.push_back(action);
}

void BeliefState::print(std::ostream& os) const {
  const Problem& p = problem();
  os << "belief after " << history_.size() << " failed actions, robot at " << p.placeName(place()) << ", absent "
     << absent() << "\n";
  for (std::size_t r = 0; r < p.numRooms(); ++r) {
    os << "  " << p.rooms()[r] << ": " << roomProbability(r) << "\n";
    for (std::size_t c : p.configurationsIn(r)) os << "    " << p.configuration(c).id << ": " << probability(c) << "\n";
  }
}

bool BeliefState::equals(const BeliefState& o, double tol) const {
  if (&problem() != &o.problem() || place() != o.place() || history_ != o.history_ ||
      std::abs(absent() - o.absent()) > tol)
    return false;
  for (std::size_t c = 0; c < problem().numConfigurations(); ++c)
    if (std::abs(probability(c) - o.probability(c)) > tol) return false;
  return true;
}

}  // namespace loci::search
