// The Python module `loci`, for embedding (a planner is the first client): factor graphs
// and inference, the conceptual map, scene reasoning and object search (loci.search).
// Errors become Python exceptions (loci.Error and its subclasses) carrying loci's message.
#include <pybind11/pybind11.h>

#include "bindings/python/bindings.h"

namespace loci::python {

pybind11::object toPython(const nlohmann::ordered_json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}

}  // namespace loci::python

PYBIND11_MODULE(loci, m) {
  m.doc() = "loci: probabilistic inference for spatial knowledge";
  loci::python::bindEngine(m);
  loci::python::bindMap(m);
  loci::python::bindScene(m);
  loci::python::bindSearch(m);
}
