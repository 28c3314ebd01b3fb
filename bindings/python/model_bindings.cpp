// The Python module's model files and model language: .uai/.fg files read and written
// (engine/io/model_file.h, by extension), and a model text or files grounded against
// instances into a factor graph with named variables.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "bindings/python/bindings.h"
#include "dsl/ground/grounder.h"
#include "dsl/parser/diagnostic.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/parameter_set.h"
#include "dsl/semantic/semantic.h"
#include "engine/base/error.h"
#include "engine/io/model_file.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map_grounding.h"

namespace py = pybind11;

namespace loci::python {
namespace {

dsl::Instances instancesOf(const py::handle& instances) {
  if (py::isinstance<py::dict>(instances))
    return dsl::Instances::fromJson(nlohmann::json::parse(jsonText(instances)));
  return dsl::Instances::fromFile(instances.cast<std::filesystem::path>().string());
}

// One path (str or os.PathLike) or a list of them.
std::vector<std::string> pathsOf(const py::handle& files) {
  std::vector<std::string> out;
  if (py::isinstance<py::str>(files) || py::hasattr(files, "__fspath__"))
    out.push_back(files.cast<std::filesystem::path>().string());
  else
    for (const auto& f : files.cast<std::vector<std::filesystem::path>>()) out.push_back(f.string());
  return out;
}

dsl::GroundModel ground(const py::object& files, const std::optional<std::string>& text, const py::object& instances,
                        const std::vector<std::filesystem::path>& parameters, const KnowledgeBase* knowledge) {
  if (files.is_none() == !text.has_value())
    throw py::value_error("ground: give the model as files (a path or a list of paths) or as text=, not both");
  std::vector<std::string> paths = files.is_none() ? std::vector<std::string>{} : pathsOf(files), params;
  for (const auto& f : parameters) params.push_back(f.string());
  std::unique_ptr<dsl::ParameterSet> ps;
  if (knowledge || !params.empty()) {
    ps = std::make_unique<dsl::ParameterSet>();
    if (knowledge) ps->layer(ConceptualMapGrounding::parameters(knowledge->knowledge()));
    if (!params.empty()) ps->layer(dsl::ParameterSet::fromFiles(params));
  }
  const dsl::Instances inst = instancesOf(instances);
  py::gil_scoped_release release;
  dsl::Program program = text ? dsl::parseModel(*text, "<text>") : dsl::loadModels(paths);
  const dsl::Model model = dsl::checkModel(std::move(program), ps.get());
  return dsl::Grounder().ground(model, inst, ps.get());
}

void bindGroundModel(py::module_& m) {
  py::class_<dsl::GroundModel>(m, "GroundModel",
                               "A grounded model: its factor graph (variables named like On(A,B)), which of them\n"
                               "are the model's own (not auxiliary), and a report per template.")
      .def_property_readonly(
          "graph", [](const dsl::GroundModel& g) -> const FactorGraph& { return g.graph; },
          py::return_value_policy::reference_internal, "The ground factor graph.")
      .def_property_readonly(
          "model_variables",
          [](const dsl::GroundModel& g) {
            std::vector<std::string> out;
            for (VarId v : g.modelVariables()) out.push_back(g.graph.variable(v).name());
            return out;
          },
          "The names of the non-auxiliary variables.")
      .def_property_readonly(
          "report", [](const dsl::GroundModel& g) { return toPython(g.report.toJson()); },
          "Variables and factors per template, as `loci ground --json` reports them.")
      .def("__repr__", [](const dsl::GroundModel& g) {
        return reprOf("GroundModel", std::to_string(g.graph.numVariables()) + " variables (" +
                                         std::to_string(g.modelVariables().size()) + " of the model), " +
                                         std::to_string(g.graph.numFactors()) + " factors");
      });
}

}  // namespace

void bindModels(py::module_& m) {
  py::register_exception<dsl::ModelError>(m, "ModelError", m.attr("Error").ptr());
  m.def(
      "load_model", [](const std::filesystem::path& p) { return readModelFile(p.string()); }, py::arg("path"),
      "Reads a factor graph from a model file, by its extension: .uai (variables named '0', '1', ...),\n"
      ".fg (libDAI, variables named by their labels), .bif or .xmlbif/.xml (Bayesian networks, names kept).\n"
      "A names sidecar PATH.names.json, when present, names the variables of a .uai or .fg\n"
      "(docs/formats.md). Raises loci.FormatError naming file:line:column.");
  m.def(
      "save_model",
      [](const FactorGraph& g, const std::filesystem::path& p) { writeModelFile(p.string(), g); }, py::arg("graph"),
      py::arg("path"), "Writes a factor graph to a model file, by its extension (.uai, .fg, .bif, .xmlbif or .xml); names\n"
      "of a .uai or .fg go to PATH.names.json. BIF and XMLBIF need a Bayesian network (loci.InvalidArgument otherwise).");
  bindGroundModel(m);
  m.def(
      "ground",
      [](const py::object& files, const py::object& instances,
         const std::optional<std::string>& text, const std::vector<std::filesystem::path>& parameters,
         const KnowledgeBase* knowledge) { return ground(files, text, instances, parameters, knowledge); },
      py::arg("files") = py::none(), py::kw_only(), py::arg("instances"), py::arg("text") = py::none(),
      py::arg("parameters") = std::vector<std::filesystem::path>{}, py::arg("knowledge") = py::none(),
      "Grounds a model in the model language (docs/model-language.md) against instances\n"
      "(docs/instances-json.md): files is a model file or a list of them (includes followed), or text= a model\n"
      "text; instances a dict or the path of a JSON file; parameters YAML parameter files, layered over\n"
      "the parameters of `knowledge` (a KnowledgeBase) when given. Model errors raise loci.ModelError\n"
      "with file:line:column; returns a GroundModel.");
}

}  // namespace loci::python
