// The Python module's engine part: factor graphs, evidence and inference.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "engine/graph/factor_graph.h"
#include "engine/inference.h"

namespace py = pybind11;

namespace loci::python {

void bindEngine(py::module_& m) {
  auto base = py::register_exception<loci::Error>(m, "Error");
  py::register_exception<loci::InvalidArgument>(m, "InvalidArgument", base.ptr());
  py::register_exception<loci::InconsistentEvidence>(m, "InconsistentEvidence", base.ptr());
  py::register_exception<loci::ModelTooLarge>(m, "ModelTooLarge", base.ptr());
  py::register_exception<loci::FormatError>(m, "FormatError", base.ptr());
  py::register_exception<loci::DataError>(m, "DataError", base.ptr());

  py::enum_<loci::Method>(m, "Method")
      .value("JunctionTree", loci::Method::JunctionTree)
      .value("LoopyBP", loci::Method::LoopyBP)
      .value("BruteForce", loci::Method::BruteForce);

  py::class_<loci::FactorGraph>(m, "FactorGraph")
      .def(py::init<>())
      .def(
          "add_variable",
          [](loci::FactorGraph& g, const std::string& name, const std::vector<std::string>& states) {
            return g.addVariable(loci::Variable(name, states));
          },
          py::arg("name"), py::arg("states"), "Adds a variable with named states; returns its id.")
      .def(
          "add_factor",
          [](loci::FactorGraph& g, const std::vector<loci::VarId>& vars, const std::vector<double>& values) {
            std::vector<std::size_t> cards;
            for (auto v : vars) cards.push_back(g.variable(v).card());
            return g.addFactor(loci::Factor(vars, cards, values));
          },
          py::arg("vars"), py::arg("values"),
          "Adds a factor; values list the table with the first variable changing fastest.")
      .def("id", &loci::FactorGraph::id, py::arg("name"))
      .def_property_readonly("num_variables", &loci::FactorGraph::numVariables)
      .def_property_readonly("num_factors", &loci::FactorGraph::numFactors)
      .def("__repr__", [](const loci::FactorGraph& g) {
        std::ostringstream os;
        os << "<loci.FactorGraph " << g.numVariables() << " variables, " << g.numFactors() << " factors>";
        return os.str();
      });

  py::class_<loci::MapResult>(m, "MapResult")
      .def_readonly("assignment", &loci::MapResult::assignment)
      .def_readonly("log_score", &loci::MapResult::logScore)
      .def_readonly("log_probability", &loci::MapResult::logProbability)
      .def_readonly("feasible", &loci::MapResult::feasible)
      .def_readonly("exact", &loci::MapResult::exact);

  py::class_<loci::InferenceResult>(m, "Result")
      .def_readonly("method", &loci::InferenceResult::method)
      .def_readonly("marginals", &loci::InferenceResult::marginals)
      .def_readonly("log_z", &loci::InferenceResult::logZ)
      .def_readonly("map", &loci::InferenceResult::map)
      .def_readonly("iterations", &loci::InferenceResult::iterations)
      .def_readonly("seconds", &loci::InferenceResult::seconds)
      .def_property_readonly("converged", &loci::InferenceResult::converged)
      .def_property_readonly("stop_reason", [](const loci::InferenceResult& r) { return loci::toString(r.stop); });

  m.def(
      "infer",
      [](const loci::FactorGraph& g, const std::map<std::string, std::string>& evidence, loci::Method method,
         bool map) {
        loci::Evidence e;
        for (const auto& [name, state] : evidence) {
          const loci::VarId v = g.id(name);
          const auto s = g.variable(v).stateIndex(state);
          if (!s) throw loci::InvalidArgument("variable '" + name + "' has no state '" + state + "'");
          e.clamp(v, *s);
        }
        loci::InferOptions o;
        o.method = method;
        o.map = map;
        py::gil_scoped_release release;
        return loci::infer(g, e, o);
      },
      py::arg("graph"), py::arg("evidence") = std::map<std::string, std::string>{},
      py::arg("method") = loci::Method::JunctionTree, py::arg("map") = false,
      "Marginals (and MAP) given evidence {variable name: state name}.");
}

}  // namespace loci::python
