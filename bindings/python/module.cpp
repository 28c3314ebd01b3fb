// The Python module `loci._loci` (the package `loci` re-exports it), for embedding (a
// planner is the first client): factor graphs and inference with numpy arrays, model
// files and the model language, the conceptual map, scene reasoning and object search
// (loci.search). Errors become Python exceptions (loci.Error and its subclasses) carrying
// loci's message; a bad argument of the Python API itself raises ValueError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings/python/bindings.h"

namespace py = pybind11;

namespace loci::python {

py::object toPython(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

std::string jsonText(const py::handle& doc) {
  if (py::isinstance<py::str>(doc)) return doc.cast<std::string>();
  return py::module_::import("json").attr("dumps")(doc).cast<std::string>();
}

std::optional<long long> integerOf(const py::handle& h) {
  if (py::isinstance<py::str>(h) || py::isinstance<py::array>(h) || !PyIndex_Check(h.ptr())) return std::nullopt;
  return py::reinterpret_steal<py::int_>(PyNumber_Index(h.ptr())).cast<long long>();
}

std::string reprOf(const std::string& name, const std::string& text) { return "<loci." + name + " " + text + ">"; }

}  // namespace loci::python

PYBIND11_MODULE(_loci, m) {
  m.doc() = "loci: probabilistic inference for spatial knowledge (the compiled part of the package loci)";
  m.attr("__version__") = LOCI_VERSION;
  loci::python::bindEngine(m);
  loci::python::bindInference(m);
  loci::python::bindModels(m);
  loci::python::bindMap(m);
  loci::python::bindScene(m);
  loci::python::bindSearch(m);
  py::list all;
  for (const auto& item : m.attr("__dict__").cast<py::dict>()) {
    const auto name = item.first.cast<std::string>();
    if (name[0] != '_') all.append(name);
  }
  m.attr("__all__") = all;
}
