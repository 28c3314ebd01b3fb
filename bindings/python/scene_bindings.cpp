// The Python module's scene part: a perception document (docs/perception-json.md, a dict or
// JSON text) in, the
// qualitative description and relation probabilities out, as `loci scene --json`.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"

namespace py = pybind11;

namespace loci::python {

void bindScene(py::module_& m) {
  m.def(
      "reason_scene",
      [](const py::object& perception, const std::string& method) {
        const auto mth = parseSceneMethod(method);
        if (!mth) throw InvalidArgument("unknown scene method '" + method + "' (auto, exact, approximate)");
        const Scene scene = parsePerceptionText(jsonText(perception));
        SceneReasonerParams p;
        p.method = *mth;
        nlohmann::ordered_json out;
        {
          py::gil_scoped_release release;
          out = SceneReasoner(p).run(scene).toJson();
        }
        return toPython(out);
      },
      py::arg("perception"), py::arg("method") = "auto",
      "Scene reasoning on a perception document (docs/perception-json.md), a dict or JSON text;\n"
      "method 'auto', 'exact' or 'approximate'. Returns {method, relations, description,\n"
      "map_log_probability, ...} as `loci scene --json` prints it.");
}

}  // namespace loci::python
