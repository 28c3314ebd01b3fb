// The Python module's derived object search, in `loci.search`: the explicit problem
// derived from a conceptual map and scenes (search/problem_derivation.h), which the
// module's planners and belief states then take:
//   derived = loci.search.derive_problem(map, "book", scenes={"area4": perception_json})
//   state = loci.search.BeliefState(derived.problem)
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "perception/perception_json.h"
#include "search/problem_derivation.h"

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

DerivedProblem derive(const ConceptualMap& map, const std::string& target, const std::map<std::string, py::object>& scenes,
                      const std::optional<std::string>& objects, std::size_t views, double cell,
                      const std::optional<std::string>& start, bool placeholders, double stopThreshold,
                      double explorationCost) {
  std::vector<PerceivedRoom> perceived;
  for (const auto& [room, text] : scenes)
    perceived.push_back({room, parsePerceptionText(jsonText(text)), "the scene of room '" + room + "'"});
  const ObjectPrototypes proto =
      ObjectPrototypes::fromFile(objects.value_or(ObjectPrototypes::defaultFile()));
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

}  // namespace

void bindSearchDerivation(py::module_& s) {
  py::class_<DerivedProblem>(s, "DerivedProblem", "An explicit problem derived from a map, with its geometry.")
      .def_property_readonly(
          "problem", [](const DerivedProblem& d) -> const search::Problem& { return d.problem; },
          py::return_value_policy::reference_internal, "The explicit problem.")
      .def_property_readonly(
          "target_class", [](const DerivedProblem& d) { return d.targetClass; }, "The object class searched for.")
      .def_property_readonly("rooms", &roomsOf,
                             "[{id, area, placeholder, target_presence, landmarks, perceived, category_belief}]")
      .def_property_readonly(
          "notes", [](const DerivedProblem& d) { return d.notes; }, "What the derivation assumed or left out.")
      .def("__repr__", [](const DerivedProblem& d) {
        return reprOf("search.DerivedProblem",
                      "target '" + d.targetClass + "', " + std::to_string(d.rooms.size()) + " rooms");
      });
  s.def("derive_problem", &derive, py::arg("map"), py::arg("target"),
        py::arg("scenes") = std::map<std::string, py::object>{}, py::arg("objects") = std::nullopt,
        py::arg("views") = 500, py::arg("cell") = 0.1, py::arg("start") = std::nullopt, py::arg("placeholders") = true,
        py::arg("stop_threshold") = 0.05, py::arg("exploration_cost") = 8.0,
        "The explicit problem of finding an object of class `target` with the map (docs/object-search.md, 'Where\n"
        "the numbers come from'); scenes: {room ('area<A>' or a place id): perception document, a dict or JSON text}.");
}

}  // namespace loci::python
