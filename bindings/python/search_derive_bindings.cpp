// The Python module's derived object search, in `loci.search`: the explicit problem
// derived from a conceptual map and scenes (search/problem_derivation.h), and simulated
// episodes against a hidden placement (sim/search_episode.h), so that a planner written
// in Python can run the loop itself:
//   derived = loci.search.derive_problem(map, "book", scenes={"4": perception_json})
//   episode = loci.search.Episode(derived, seed=3)
//   while not episode.found and (a := planner.next_action(episode.state)) is not None:
//       episode.execute(a)          # runs the views; Bayes' rule on the state if it failed
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "perception/perception_json.h"
#include "search/problem_derivation.h"
#include "sim/episode_table.h"
#include "sim/map_demo.h"
#include "sim/search_episode.h"

namespace py = pybind11;

namespace loci::python {
namespace {

ProblemDerivationParams derivationParams(std::size_t views, double cell, const std::optional<std::string>& start,
                                         bool placeholders, double stopThreshold, double explorationCost) {
  ProblemDerivationParams p;
  p.views.count = views;
  p.cellSize = cell;
  p.start = start.value_or("");
  p.rooms.placeholders = placeholders;
  p.stopThreshold = stopThreshold;
  p.explorationCost = explorationCost;
  return p;
}

DerivedProblem derive(const ConceptualMap& map, const std::string& target, const std::map<std::string, std::string>& scenes,
                      const std::optional<std::string>& objects, std::size_t views, double cell,
                      const std::optional<std::string>& start, bool placeholders, double stopThreshold,
                      double explorationCost) {
  std::vector<PerceivedRoom> perceived;
  for (const auto& [room, text] : scenes)
    perceived.push_back({room, parsePerceptionText(text), "the scene of room '" + room + "'"});
  const ObjectPrototypes proto =
      ObjectPrototypes::fromFile(objects.value_or(ObjectPrototypes::defaultFile(MapDemo::sourceRoot())));
  const ProblemDerivationParams p = derivationParams(views, cell, start, placeholders, stopThreshold, explorationCost);
  py::gil_scoped_release release;
  return ProblemDerivation::derive(map, proto, target, perceived, p);
}

py::list roomsOf(const DerivedProblem& d) {
  py::list out;
  for (const DerivedRoom& r : d.rooms) {
    py::dict x;
    x["id"] = r.room.id;
    x["area"] = r.room.area ? py::object(py::int_(*r.room.area)) : py::object(py::none());
    x["placeholder"] = r.room.placeholder();
    x["target_presence"] = r.targetPresence;
    x["landmarks"] = r.landmarks;
    x["perceived"] = r.perceived;
    std::map<std::string, double> belief;
    for (std::size_t c = 0; c < r.room.categoryBelief.size(); ++c) belief[d.categories.at(c)] = r.room.categoryBelief[c];
    x["category_belief"] = belief;
    out.append(x);
  }
  return out;
}

HiddenPlacement placementFor(const DerivedProblem& d, const std::optional<std::string>& configuration,
                             SeededRandom& rng) {
  if (!configuration) return HiddenPlacement::draw(d, rng);
  if (*configuration == "absent") return HiddenPlacement::absent();
  const auto c = d.problem.findConfiguration(*configuration);
  if (!c) throw InvalidArgument("search: no configuration '" + *configuration + "'");
  return HiddenPlacement::place(d, *c, rng);
}

// An episode with its placement, seeded as `loci search run` seeds its one episode.
struct PyEpisode {
  const DerivedProblem& problem;
  SearchEpisode episode;
};

PyEpisode* makeEpisode(const DerivedProblem& d, const std::optional<std::string>& configuration, std::uint64_t seed,
                       double detection, const std::string& policy, std::size_t depth) {
  SeededRandom rng(EpisodeTable::episodeSeed(seed, 0));
  SearchEpisodeParams p;
  p.seed = rng.next();
  p.detection = detection;
  p.planner.policy = policyNamed(policy);
  p.planner.depth = depth;
  HiddenPlacement h = placementFor(d, configuration, rng);
  return new PyEpisode{d, SearchEpisode(d, std::move(h), p)};
}

}  // namespace

void bindSearchDerivation(py::module_& s) {
  py::class_<DerivedProblem>(s, "DerivedProblem", "An explicit problem derived from a map, with its geometry.")
      .def_property_readonly(
          "problem", [](const DerivedProblem& d) -> const search::Problem& { return d.problem; },
          py::return_value_policy::reference_internal)
      .def_property_readonly("target_class", [](const DerivedProblem& d) { return d.targetClass; })
      .def_property_readonly("rooms", &roomsOf,
                             "[{id, area, placeholder, target_presence, landmarks, perceived, category_belief}]")
      .def_property_readonly("notes", [](const DerivedProblem& d) { return d.notes; });
  s.def("derive_problem", &derive, py::arg("map"), py::arg("target"),
        py::arg("scenes") = std::map<std::string, std::string>{}, py::arg("objects") = std::nullopt,
        py::arg("views") = 500, py::arg("cell") = 0.1, py::arg("start") = std::nullopt, py::arg("placeholders") = true,
        py::arg("stop_threshold") = 0.05, py::arg("exploration_cost") = 8.0,
        "The explicit problem of finding an object of class `target` with the map (docs/object-search.md, 'Where\n"
        "the numbers come from'); scenes: {room ('area<A>' or a place id): perception JSON text}.");
  py::class_<PyEpisode>(s, "Episode", "A simulated search: a hidden placement, views run against it, Bayes' rule.")
      .def(py::init(&makeEpisode),
           py::arg("derived"), py::arg("configuration") = std::nullopt, py::arg("seed") = 1, py::arg("detection") = 1.0,
           py::arg("policy") = "eq8", py::arg("depth") = 3, py::keep_alive<1, 2>(),
           "The placement drawn from the prior (seeded), or in `configuration` (an id, or 'absent').")
      .def_property_readonly(
          "state", [](const PyEpisode& e) -> const search::BeliefState& { return e.episode.state(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("found", [](const PyEpisode& e) { return e.episode.found(); })
      .def_property_readonly("views", [](const PyEpisode& e) { return e.episode.views(); })
      .def_property_readonly("configuration",
                             [](const PyEpisode& e) -> std::optional<std::string> {
                               const auto& c = e.episode.placement().configuration;
                               if (!c) return std::nullopt;
                               return e.problem.problem.configuration(*c).id;
                             })
      .def(
          "execute",
          [](PyEpisode& e, const std::string& action) {
            const std::size_t a = e.problem.problem.actionIndex(action);
            nlohmann::ordered_json j;
            {
              py::gil_scoped_release release;
              j = e.episode.execute(a).toJson(e.problem);
            }
            return toPython(j);
          },
          py::arg("action"),
          "Runs the action's views against the placement; on failure Bayes' rule updates `state`.\n"
          "{action, room, success_probability, views, landmarks_found, success, belief}.")
      .def(
          "run",
          [](PyEpisode& e) {
            nlohmann::ordered_json j;
            {
              py::gil_scoped_release release;
              j = e.episode.run().toJson(e.problem);
            }
            return toPython(j);
          },
          "The planner's loop to the end: {placement, actions, success, views, stop}.");
  s.def(
      "run_episodes",
      [](const DerivedProblem& d, std::size_t episodes, std::uint64_t seed, double detection, const std::string& policy,
         std::size_t depth) {
        SearchEpisodeParams p;
        p.seed = seed;
        p.detection = detection;
        p.planner.policy = policyNamed(policy);
        p.planner.depth = depth;
        nlohmann::ordered_json j;
        {
          py::gil_scoped_release release;
          j = EpisodeTable::run(d, episodes, p).toJson();
        }
        return toPython(j);
      },
      py::arg("derived"), py::arg("episodes"), py::arg("seed") = 1, py::arg("detection") = 1.0,
      py::arg("policy") = "eq8", py::arg("depth") = 3,
      "Placements drawn from the prior: {episodes, rows: [{configuration, frequency, success, average_views}], overall}.");
}

}  // namespace loci::python
