#include "sim/search_episode.h"

#include <iomanip>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

SearchEpisode::SearchEpisode(const DerivedProblem& problem, HiddenPlacement placement, Params params)
    : problem_(problem),
      placement_(std::move(placement)),
      params_(params),
      rng_(params.seed),
      state_(problem.problem),
      planner_(params.planner) {
  LOCI_REQUIRE(params_.detection >= 0 && params_.detection <= 1, "SearchEpisode: the detection must be in [0, 1]");
  LOCI_REQUIRE(!placement_.configuration || placement_.room == problem.configurations.at(*placement_.configuration).room,
               "SearchEpisode: the placement's room is not its configuration's");
}

Eigen::Vector3d SearchEpisode::landmarkPosition(std::size_t room, const StepEvaluation& step,
                                                const ChainObject& searched) {
  const auto key = std::make_pair(room, searched.id);
  const auto it = placement_.landmarks.find(key);
  if (it != placement_.landmarks.end()) return it->second;
  const StepDensityBuilder& densities = problem_.evaluators[room].densities();
  const std::size_t cell = HiddenPlacement::drawCell(step.density.cells, rng_);
  const Eigen::Vector3d at =
      HiddenPlacement::positionIn(searched, densities.region(), densities.lattice().grid(), cell);
  placement_.landmarks[key] = at;
  return at;
}

std::vector<double> SearchEpisode::roomBelief() const {
  std::vector<double> out;
  for (std::size_t r = 0; r < problem_.problem.numRooms(); ++r) out.push_back(state_.roomProbability(r));
  out.push_back(state_.absent());
  return out;
}

EpisodeAction SearchEpisode::execute(std::size_t action) {
  LOCI_REQUIRE(!found_, "SearchEpisode: the target was found already");
  LOCI_REQUIRE(action < problem_.actions.size(), "SearchEpisode: no action " + std::to_string(action));
  LOCI_REQUIRE(!state_.executed(action), "SearchEpisode: action '" + problem_.problem.action(action).id +
                                             "' was executed already");
  const DerivedAction& da = problem_.actions[action];
  const std::size_t room = da.room;
  const StrategyEvaluator& evaluator = problem_.evaluators[room];
  EpisodeAction out;
  out.action = action;
  out.successProbability = state_.successProbability(action);
  SearchStrategy s = da.strategy;
  Eigen::Vector2d at = problem_.rooms[room].room.entry;
  bool success = true;
  for (;;) {
    const bool isTarget = s.searchFirst.empty();
    // The remaining strategy from here, with the landmarks found where they are: its
    // first step is the one to run.
    const StrategyEvaluation e = evaluator.evaluate(s, at);
    const StepEvaluation& step = e.steps.front();
    std::optional<std::size_t> cell;
    if (isTarget) {
      if (placement_.configuration && placement_.room == room) cell = placement_.targetCell;
    } else {
      const ChainObject& l = s.configuration.links[s.searchFirst.front()].landmark;
      cell = step.density.cells.cellOf(landmarkPosition(room, step, l));
    }
    const DensityGrid& grid = step.density.cells.grid();
    bool found = false;
    double covered = 0;
    for (std::size_t m = 0; m < step.views.size() && !found; ++m) {
      EpisodeView v{step.object, step.views[m], false, false, covered += step.gains[m]};
      v.covers = cell && v.view.covers(grid.cellCentre(*cell));
      found = v.found = v.covers && rng_.bernoulli(params_.detection);
      if (found) at = v.view.position.head<2>();
      ++views_;
      out.views.push_back(v);
    }
    if (!found) {
      success = false;
      break;
    }
    if (isTarget) break;
    ChainObject& l = s.configuration.links[s.searchFirst.front()].landmark;
    Pose pose;
    pose.position = placement_.landmarks.at({room, l.id});
    pose.orientation = l.orientation.normalized();
    l.pose = pose;
    l.located = true;
    s.searchFirst.erase(s.searchFirst.begin());
    out.landmarksFound.push_back(l.id);
  }
  out.success = success;
  if (success)
    found_ = true;
  else
    state_.fail(action);
  out.roomBelief = roomBelief();
  return out;
}

EpisodeResult SearchEpisode::run() {
  EpisodeResult r;
  while (!found_) {
    const std::optional<std::size_t> a = planner_.nextAction(state_);
    if (!a) {
      r.stop = state_.stopReason();
      break;
    }
    r.actions.push_back(execute(*a));
  }
  r.placement = placement_;
  r.success = found_;
  r.views = views_;
  return r;
}

namespace {

nlohmann::ordered_json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json beliefJson(const DerivedProblem& problem, const std::vector<double>& b) {
  nlohmann::ordered_json j;
  for (std::size_t r = 0; r < problem.problem.numRooms(); ++r) j[problem.problem.rooms()[r]] = b.at(r);
  j["absent"] = b.back();
  return j;
}

void printBelief(std::ostream& os, const DerivedProblem& problem, const std::vector<double>& b) {
  for (std::size_t r = 0; r < problem.problem.numRooms(); ++r) os << " " << problem.problem.rooms()[r] << " " << b[r];
  os << ", absent " << b.back();
}

}  // namespace

nlohmann::ordered_json EpisodeAction::toJson(const DerivedProblem& problem) const {
  nlohmann::ordered_json j;
  j["action"] = problem.problem.action(action).id;
  j["room"] = problem.problem.rooms()[problem.problem.action(action).room];
  j["success_probability"] = successProbability;
  j["views"] = nlohmann::ordered_json::array();
  for (const EpisodeView& v : views)
    j["views"].push_back({{"object", v.object},
                          {"position", vec(v.view.position)},
                          {"pan", v.view.pan},
                          {"tilt", v.view.tilt},
                          {"covers", v.covers},
                          {"found", v.found},
                          {"covered", v.coveredFraction}});
  j["landmarks_found"] = landmarksFound;
  j["success"] = success;
  j["belief"] = beliefJson(problem, roomBelief);
  return j;
}

void EpisodeAction::print(std::ostream& os, const DerivedProblem& problem) const {
  os << "action '" << problem.problem.action(action).id << "' (p " << std::setprecision(4) << successProbability
     << ")\n";
  for (std::size_t m = 0; m < views.size(); ++m) {
    const EpisodeView& v = views[m];
    os << "  view " << std::setw(2) << m + 1 << "  " << std::left << std::setw(10) << v.object << std::right
       << std::fixed << std::setprecision(2) << " at (" << v.view.position.x() << ", " << v.view.position.y() << ", "
       << v.view.position.z() << ") pan " << std::setw(7) << v.view.pan * 180 / M_PI << " tilt " << std::setw(6)
       << v.view.tilt * 180 / M_PI << "  covered " << std::setprecision(3) << v.coveredFraction << std::defaultfloat
       << (v.found ? "  found" : (v.covers ? "  in view, missed" : "")) << "\n";
  }
  if (success) {
    os << "  found the target\n";
    return;
  }
  os << "  failed; belief:" << std::setprecision(4);
  printBelief(os, problem, roomBelief);
  os << std::setprecision(6) << "\n";
}

nlohmann::ordered_json EpisodeResult::toJson(const DerivedProblem& problem) const {
  nlohmann::ordered_json j;
  nlohmann::ordered_json p;
  p["configuration"] = placement.configuration ? nlohmann::ordered_json(problem.problem.configuration(*placement.configuration).id)
                                               : nlohmann::ordered_json("absent");
  p["room"] = placement.configuration ? nlohmann::ordered_json(problem.problem.rooms()[placement.room])
                                      : nlohmann::ordered_json();
  p["target"] = placement.configuration ? vec(placement.target) : nlohmann::ordered_json();
  j["placement"] = p;
  j["actions"] = nlohmann::ordered_json::array();
  for (const EpisodeAction& a : actions) j["actions"].push_back(a.toJson(problem));
  j["success"] = success;
  j["views"] = views;
  j["stop"] = success ? "found" : search::toString(stop);
  return j;
}

void EpisodeResult::print(std::ostream& os, const DerivedProblem& problem) const {
  os << "hidden: ";
  if (placement.configuration)
    os << problem.problem.configuration(*placement.configuration).id << ", target at (" << placement.target.x()
       << ", " << placement.target.y() << ", " << placement.target.z() << ")\n";
  else
    os << "absent (the target is not in the environment)\n";
  for (const EpisodeAction& a : actions) a.print(os, problem);
  os << (success ? "found" : "not found (" + search::toString(stop) + ")") << " after " << views << " views and "
     << actions.size() << " actions\n";
}

}  // namespace loci
