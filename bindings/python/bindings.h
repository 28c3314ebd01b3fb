// The parts of the Python module `loci`, one per area of the library; module.cpp
// registers them in this order (the engine's exception types first).
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace loci::python {

void bindEngine(pybind11::module_& m);
void bindMap(pybind11::module_& m);
void bindScene(pybind11::module_& m);
void bindSearch(pybind11::module_& m);

// A JSON document as Python dicts and lists (through Python's json module, so that
// numbers, nulls and key order come out as json.loads gives them).
pybind11::object toPython(const nlohmann::ordered_json& j);

}  // namespace loci::python
