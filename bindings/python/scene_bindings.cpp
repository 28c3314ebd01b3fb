// The Python module's scene part: perception JSON (docs/perception-json.md) in, the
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
      [](const std::string& perceptionJson, const std::string& method) {
        const auto mth = parseSceneMethod(method);
        if (!mth) throw InvalidArgument("unknown scene method '" + method + "' (auto, exact, approximate)");
        const Scene scene = parsePerceptionText(perceptionJson);
        SceneReasonerParams p;
        p.method = *mth;
        nlohmann::ordered_json out;
        {
          py::gil_scoped_release release;
          out = SceneReasoner(p).run(scene).toJson();
        }
        return toPython(out);
      },
      py::arg("perception_json"), py::arg("method") = "auto",
      "Scene reasoning on a perception JSON document: {method, relations, description, map_log_probability, ...}.");
}

}  // namespace loci::python
